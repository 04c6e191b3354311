# The specshade command-line program.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

# The commands as a library, so that tests drive them in-process.
add_library(specshade_cli STATIC ${CLI_SOURCES})
target_include_directories(specshade_cli PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(specshade_cli PUBLIC specshade::report CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json fmt::fmt specshade_warnings)

# Compile time: every file that includes CLI11 (header-only, 2.1 has no precompiled mode)
# compiles its ~100 KB of code again, ~20 s of a file's time at -O3 (~25 s under ASan); a
# precompiled header saves only the parsing. So the commands' unity sources (CMAKE_UNITY_BUILD,
# on by default, CMakeLists.txt) are two groups instead of batches of 8: CLI11 is compiled
# twice, once per core on this project's 2-core machines, instead of once per batch. The groups
# are of about equal size; a new file not named here compiles on its own. Names in the files'
# anonymous namespaces must differ across a group.
set_target_properties(specshade_cli PROPERTIES UNITY_BUILD_MODE GROUP)
set_source_files_properties(bench_command.cpp colour_command.cpp colour_options.cpp csv_output.cpp datasets_command.cpp delta_e_command.cpp
                            display_options.cpp light_command.cpp output_paths.cpp
                            run.cpp spectral_inputs.cpp PROPERTIES UNITY_GROUP commands_1)
set_source_files_properties(atlas_command.cpp compare_command.cpp figures_command.cpp plot_command.cpp render_command.cpp
                            upsample_command.cpp image_command.cpp
                            PROPERTIES UNITY_GROUP commands_2)

# The version is the project's (CMakeLists.txt), written nowhere else. (On the target, not on
# run.cpp: a source with its own definitions is left out of the unity sources.)
target_compile_definitions(specshade_cli PRIVATE "SPECSHADE_VERSION=\"${PROJECT_VERSION}\"")

add_executable(specshade main.cpp)
target_link_libraries(specshade PRIVATE specshade_cli specshade_warnings)
install(TARGETS specshade RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
