# The specshade command-line program.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

# The commands as a library, so that tests drive them in-process.
add_library(specshade_cli STATIC ${CLI_SOURCES})
target_include_directories(specshade_cli PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(specshade_cli PUBLIC specshade::report CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json fmt::fmt specshade_warnings)

# Compile time: every file that includes CLI11 (header-only) compiles its ~100 KB of code
# again, ~6 s of its ~10 s at -O2; a precompiled header saves only the parsing. So the
# commands are compiled as three unity sources (files of one group #included into one
# translation unit): CLI11 is compiled 4 times instead of 10 (run.cpp, with its own
# definition, stays on its own) — measured 104 instead of 183 CPU-seconds for these files.
# Three groups because bench_command, colour_command and compare_command each have their
# own number() in an anonymous namespace; a new file not named here compiles on its own.
set_target_properties(specshade_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(bench_command.cpp datasets_command.cpp output_paths.cpp PROPERTIES UNITY_GROUP commands_1)
set_source_files_properties(colour_command.cpp render_command.cpp spectral_inputs.cpp PROPERTIES UNITY_GROUP commands_2)
set_source_files_properties(compare_command.cpp atlas_command.cpp figures_command.cpp PROPERTIES UNITY_GROUP commands_3)

# The version is the project's (CMakeLists.txt), written nowhere else.
set_source_files_properties(run.cpp PROPERTIES COMPILE_DEFINITIONS "SPECSHADE_VERSION=\"${PROJECT_VERSION}\"")

add_executable(specshade main.cpp)
target_link_libraries(specshade PRIVATE specshade_cli specshade_warnings)
install(TARGETS specshade RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
