# The Python module `vbi` (docs/python.md): the compiled part `vbi._vbi` (pybind11) and the
# pure-Python package around it, laid out in build/python/vbi so that PYTHONPATH=build/python
# imports it from the build tree. `cmake --install build --component python --prefix SITE`
# copies the package into SITE (a virtual environment's site-packages; README).
# (no link-time optimisation: the layers are plain static libraries; LTO only slows the link)
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_vbi MODULE module.cpp experiment.cpp run.cpp diagnose_binding.cpp)
target_link_libraries(_vbi PRIVATE vbi)
target_compile_options(_vbi PRIVATE -Wall -Wextra)
set_target_properties(_vbi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/vbi)

# The package's Python files, copied beside the module (a change re-runs the copy).
file(GLOB VBI_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vbi/*.py)
foreach(f ${VBI_PY_FILES})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${CMAKE_BINARY_DIR}/python/vbi/${n} COPYONLY)
endforeach()

install(TARGETS _vbi LIBRARY DESTINATION vbi COMPONENT python EXCLUDE_FROM_ALL)
install(FILES ${VBI_PY_FILES} DESTINATION vbi COMPONENT python EXCLUDE_FROM_ALL)
