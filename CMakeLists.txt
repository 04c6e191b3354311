cmake_minimum_required(VERSION 3.21)
project(specshade VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Spectral colorimetry engine: spectra, colour-matching functions and the RGB shortcut")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release at -O2 instead of CMake's -O3: 10% less compile time, the same results bit for bit
# (no -ffast-math, no -march: every -O level keeps IEEE arithmetic; the main job's and the
# renders' 105 outputs compared identical) and renders no slower. Any other explicit
# -DCMAKE_CXX_FLAGS_RELEASE=... is kept.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_CXX_FLAGS_RELEASE STREQUAL "-O3 -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags used by the CXX compiler during RELEASE builds." FORCE)
endif()

# Unity builds (CMake's UNITY_BUILD: each target's sources #included 8 at a time into one
# translation unit) unless -DCMAKE_UNITY_BUILD=OFF: the headers every file includes (Eigen,
# fmt, the standard library, GoogleTest) are parsed and their templates instantiated once per
# batch instead of once per file. Measured from scratch on the 2-core CI machine against file
# by file (the commands in their two groups, cli/CMakeLists.txt): the Release build of
# everything (tests, benchmarks, Python module) in 3 min 13 s instead of 6 min 37 s (CPU 361 s
# instead of 723 s), the sanitizer build of .ci/sanitizers in 6 min 48 s instead of 9 min 36 s
# (CPU 689 s instead of 1083 s). Names in the anonymous namespaces of one target's sources
# must therefore differ (shared helpers live in headers). Editing one file recompiles its
# batch: -DCMAKE_UNITY_BUILD=OFF compiles file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

option(SPECSHADE_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(SPECSHADE_BUILD_BENCHMARKS "Build the Google Benchmark targets" ${PROJECT_IS_TOP_LEVEL})
option(SPECSHADE_BUILD_CLI "Build the specshade command-line program" ON)

include(GNUInstallDirs)
include(cmake/SpecshadeWarnings.cmake)
include(cmake/SpecshadeLibrary.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt CONFIG REQUIRED)  # number formatting in every layer

# The layers, each a folder and a library, each including only the ones before it
# (cmake/check_layers.cmake, run before any library is compiled):
#   spectral/  distributions, interpolation, observers and illuminants, integration rules,
#              colour spaces and differences, spectral file readers, datasets
#   image/     image types, EXR and PNG, display transforms, atomic writes, contact sheets
#   shading/   the paper's models (models/), scenes (scene/), the renderer and its paths (render/)
#   analysis/  comparisons, the atlas, method studies, the lobe fit, the paper's figures
#   report/    HTML reports, SVG plots, heat maps
#   cli/       the specshade program
set(SPECSHADE_LAYERS spectral image shading analysis report cli)
set(layer_sources "")
foreach(layer IN LISTS SPECSHADE_LAYERS)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${layer}/*.hpp ${PROJECT_SOURCE_DIR}/${layer}/*.cpp)
  list(APPEND layer_sources ${sources})
endforeach()
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/layers.checked
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DSTAMP=${PROJECT_BINARY_DIR}/layers.checked
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  DEPENDS ${layer_sources} ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking the layer rule (cmake/check_layers.cmake)"
  VERBATIM)
add_custom_target(specshade_layer_check DEPENDS ${PROJECT_BINARY_DIR}/layers.checked)

add_subdirectory(spectral)
add_subdirectory(image)
add_subdirectory(shading)
add_subdirectory(analysis)
add_subdirectory(report)
if(SPECSHADE_BUILD_CLI)
  add_subdirectory(cli)
endif()

# The Python package (python/, issue 13): on by default when pybind11 (Debian's pybind11-dev)
# and Python's headers (python3-dev) are found. Debian's own interpreter unless
# -DPython3_EXECUTABLE=... says otherwise: the package installs into Debian's dist-packages and
# its tests need Debian's numpy (a pyenv python3 earlier on PATH has none). pybind11 2.10 reads
# PYTHON_EXECUTABLE in its old mode; it is set to the same interpreter.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the specshade package")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND AND NOT DEFINED PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE FILEPATH "Python interpreter (pybind11's name)")
endif()
find_package(pybind11 CONFIG QUIET)
if(Python3_FOUND AND pybind11_FOUND)
  set(specshade_python_default ON)
else()
  set(specshade_python_default OFF)
  message(STATUS "specshade: the Python package is off (needs pybind11-dev and python3-dev; "
                 "pybind11 found: ${pybind11_FOUND}, Python3 development files found: ${Python3_FOUND})")
endif()
option(SPECSHADE_BUILD_PYTHON "Build the Python package specshade (python/)" ${specshade_python_default})
if(SPECSHADE_BUILD_PYTHON AND NOT (Python3_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "SPECSHADE_BUILD_PYTHON=ON needs pybind11 (pybind11-dev) and Python 3 with its headers (python3-dev)")
endif()

if(SPECSHADE_BUILD_TESTS)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
endif()
if(SPECSHADE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SPECSHADE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/SpecshadeInstall.cmake)

option(SPECSHADE_BUILD_FUZZERS "Build libFuzzer harnesses (clang)" OFF)
if(SPECSHADE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
