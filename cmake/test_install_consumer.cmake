# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P test_install_consumer.cmake
# Installs the built specshade into a scratch prefix, then configures, builds and runs
# tests/install_consumer against it with find_package(specshade): a program on
# specshade::spectral, and one translation unit including every installed header on its own
# (so that a public header needing a header that is not installed fails here).
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
file(GLOB_RECURSE installed_headers RELATIVE "${WORK_DIR}/prefix/include/specshade"
     "${WORK_DIR}/prefix/include/specshade/*.hpp")
list(LENGTH installed_headers header_count)
if(header_count EQUAL 0)
  message(FATAL_ERROR "no headers installed below ${WORK_DIR}/prefix/include/specshade")
endif()
set(header_sources "")
foreach(header IN LISTS installed_headers)
  string(MAKE_C_IDENTIFIER "${header}" name)
  file(WRITE "${WORK_DIR}/headers/${name}.cpp" "#include \"${header}\"\n")
  list(APPEND header_sources "${WORK_DIR}/headers/${name}.cpp")
endforeach()
message(STATUS "compiling each of the ${header_count} installed headers on its own")
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/install_consumer" -B "${WORK_DIR}/build"
                        "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" "-DHEADER_SOURCES=${header_sources}"
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the consumer failed: ${rc}")
endif()
# On every core: the 67 header sources make this the longest test of the suite when built one
# at a time (135 s of a 160 s `ctest -j2` run on 2 cores).
cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" --parallel ${cores} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer failed: ${rc}")
endif()
execute_process(COMMAND "${WORK_DIR}/build/consumer" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the consumer failed: ${rc}")
endif()
