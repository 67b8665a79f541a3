# The Python module's tests: the binding tests with pytest (tests/python/test_*.py) and every
# example of experiments/python/ run as a script, all with the interpreter the module was
# built for (Python3_EXECUTABLE: /usr/bin/python3 from ./setup.sh), the module from the build
# tree, a non-interactive Matplotlib backend and no bytecode or pytest cache in the sources.
set(VBI_PY_ENV "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1"
               "VBI_CLI=$<TARGET_FILE:vbi_cli>")
add_test(NAME python/pytest
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(python/pytest PROPERTIES ENVIRONMENT "${VBI_PY_ENV}" LABELS python)

file(GLOB VBI_PY_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/experiments/python/*.py)
foreach(e ${VBI_PY_EXAMPLES})
  get_filename_component(n ${e} NAME_WE)
  add_test(NAME python/example_${n}
           COMMAND ${Python3_EXECUTABLE} ${e} --out ${CMAKE_BINARY_DIR}/python_examples/${n}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(python/example_${n} PROPERTIES ENVIRONMENT "${VBI_PY_ENV}" LABELS python)
endforeach()
