find_package(GTest REQUIRED)
include(GoogleTest)

# One line per test: vbi_test(<dir>/<name>) builds <dir>/<name>.cpp into a gtest binary.
function(vbi_test path)
  get_filename_component(name ${path} NAME_WE)
  get_filename_component(dir ${path} DIRECTORY)
  string(REPLACE "/" "_" prefix ${dir})
  set(target ${prefix}_${name})
  add_executable(${target} ${path}.cpp)
  target_link_libraries(${target} PRIVATE vbi GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${target} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       TEST_PREFIX "${dir}/"
                       PROPERTIES LABELS ${dir})
endfunction()

# Every test source under unit/, verification/, regression/ (files ending in _test.cpp).
file(GLOB_RECURSE VBI_TEST_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/verification/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/regression/*_test.cpp)
foreach(src ${VBI_TEST_SOURCES})
  string(REGEX REPLACE "\\.cpp$" "" path ${src})
  vbi_test(${path})
endforeach()

# Every shipped experiment and bridge as a CLI smoke test (MFEM's examples).
file(GLOB VBI_BRIDGES ${CMAKE_SOURCE_DIR}/bridges/*.toml)
foreach(b ${VBI_BRIDGES})
  get_filename_component(n ${b} NAME_WE)
  add_test(NAME smoke_modes_${n}
           COMMAND vbi_cli modes ${b} --out ${CMAKE_BINARY_DIR}/smoke/modes_${n} --force)
endforeach()
file(GLOB VBI_EXPERIMENTS ${CMAKE_SOURCE_DIR}/experiments/*.toml)
foreach(e ${VBI_EXPERIMENTS})
  get_filename_component(n ${e} NAME_WE)
  add_test(NAME smoke_run_${n}
           COMMAND vbi_cli run ${e} --out ${CMAKE_BINARY_DIR}/smoke/run_${n} --force --quiet)
endforeach()

# The CLI tests drive the built `vbi` binary: build it first.
if(TARGET regression_cli_test)
  add_dependencies(regression_cli_test vbi_cli)
endif()

# The fuzz targets' corpus replay (every build) and the libFuzzer runs (VBI_FUZZ=ON).
add_subdirectory(fuzz)

# The Python module's tests (pytest) and examples (experiments/python/*.py), when it is built.
if(VBI_PYTHON)
  add_subdirectory(python)
endif()
