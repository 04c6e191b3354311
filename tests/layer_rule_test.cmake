# cmake -DSOURCE_DIR=<repository> -DWORK_DIR=<scratch> -P layer_rule_test.cmake
# The layer check (cmake/check_layers.cmake) passes on the repository and fails, naming the
# file and line, on a scratch tree where a lower layer includes a higher one.
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${SOURCE_DIR} -P ${SOURCE_DIR}/cmake/check_layers.cmake
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "the repository breaks the layer rule:\n${err}")
endif()

function(expect_violation file include expected)
  file(REMOVE_RECURSE ${WORK_DIR})
  file(WRITE ${WORK_DIR}/${file} "#pragma once\n\n#include <vector>\n#include \"${include}\"\n")
  execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK_DIR} -P ${SOURCE_DIR}/cmake/check_layers.cmake
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc)
    message(FATAL_ERROR "${file} including ${include} passed the layer check")
  endif()
  if(NOT err MATCHES "${expected}")
    message(FATAL_ERROR "${file} including ${include}: expected '${expected}' in:\n${err}")
  endif()
endfunction()
expect_violation(spectral/io/reader.cpp image/atomic_write.hpp "spectral/io/reader.cpp:4: spectral/ includes image/atomic_write.hpp")
expect_violation(shading/render/prepared_scene.hpp analysis/comparison.hpp "shading/render/prepared_scene.hpp:4: shading/ includes analysis")
expect_violation(shading/models/metal.hpp shading/render/renderer.hpp "shading/models/metal.hpp:4: shading/models/ includes shading/render/renderer.hpp")
expect_violation(report/html.cpp cli/commands.hpp "report/html.cpp:4: report/ includes cli/commands.hpp")
