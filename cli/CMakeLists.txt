# The specshade command-line program.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

# The commands as a library, so that tests drive them in-process.
add_library(specshade_cli STATIC ${CLI_SOURCES})
target_include_directories(specshade_cli PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(specshade_cli PUBLIC specshade::report CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json fmt::fmt specshade_warnings)

add_executable(specshade main.cpp)
target_link_libraries(specshade PRIVATE specshade_cli specshade_warnings)
install(TARGETS specshade RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
