# A project that consumes an installed specshade through find_package, as a user's would.
cmake_minimum_required(VERSION 3.21)
project(specshade_consumer LANGUAGES CXX)
find_package(specshade 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE specshade::spectral)
# One source per installed header (written by cmake/test_install_consumer.cmake).
if(HEADER_SOURCES)
  add_library(installed_headers OBJECT ${HEADER_SOURCES})
  target_link_libraries(installed_headers PRIVATE specshade::report)
  # Whether each header compiles on its own is a question for the front end: parsed and
  # checked, no code generated (no object file is written, which Ninja accepts).
  target_compile_options(installed_headers PRIVATE -fsyntax-only)
endif()
