# The Python package `specshade` (issue 13): a compiled module `_specshade` over the C++
# libraries (nothing computed in Python) and the package directory around it.
#
# Laid out in the build tree as <build>/python/specshade/ (the .py files copied next to the
# module), so that `PYTHONPATH=<build>/python python3 -c "import specshade"` works without
# installing; installed to ${CMAKE_INSTALL_PREFIX}/lib/python3/dist-packages/specshade, where
# Debian's python3 looks (/usr/local/lib/python3/dist-packages for the default prefix).
# The top-level CMakeLists.txt has found Python3 (Interpreter, Development.Module) and
# pybind11 before adding this folder; pybind11 2.10 then uses that Python3 (its "new" FindPython
# mode, chosen because Python3_FOUND is set).

set(SPECSHADE_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/specshade)
set(SPECSHADE_PYTHON_INSTALL_DIR lib/python3/dist-packages/specshade)

pybind11_add_module(_specshade src/module.cpp src/spectral_image_bindings.cpp)
target_link_libraries(_specshade PRIVATE specshade::spectral specshade::shading specshade::analysis specshade::image
                      specshade_warnings)
set_target_properties(_specshade PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SPECSHADE_PYTHON_PACKAGE_DIR})

# The pure-Python files, copied into the build tree's package (re-copied when they change).
set(package_files __init__.py __init__.pyi py.typed dask.py dask.pyi)
foreach(file IN LISTS package_files)
  configure_file(specshade/${file} ${SPECSHADE_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()
list(TRANSFORM package_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/specshade/)

install(TARGETS _specshade LIBRARY DESTINATION ${SPECSHADE_PYTHON_INSTALL_DIR})
install(FILES ${package_files} DESTINATION ${SPECSHADE_PYTHON_INSTALL_DIR})

if(SPECSHADE_BUILD_TESTS AND BUILD_TESTING)
  # pytest from Debian's python3-pytest (.ci/debian-test-packages), run by the interpreter the
  # module was built for (Python3_EXECUTABLE, /usr/bin/python3 by default: a pyenv python3
  # earlier on PATH has no numpy). The CLI's path lets the tests compare with `specshade colour`.
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set(test_environment "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}")
  if(TARGET specshade)
    list(APPEND test_environment "SPECSHADE_CLI=$<TARGET_FILE:specshade>")
  endif()
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${test_environment}")
endif()
