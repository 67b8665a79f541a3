cmake_minimum_required(VERSION 3.20)
project(vbi VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VBI_BUILD_TESTS "Build the tests" ON)
option(VBI_BUILD_BENCH "Build the benchmarks" ON)
option(VBI_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer (tests/sanitize.sh)" OFF)
option(VBI_FUZZ "Also build the libFuzzer targets of tests/fuzz and their tests (clang only; docs/testing.md)" OFF)
# The Python module `vbi` (src/python, docs/python.md): AUTO builds it when pybind11 and the
# Python headers are found, ON requires them (./setup.sh), OFF never builds it.
set(VBI_BUILD_PYTHON AUTO CACHE STRING "Build the Python module: AUTO, ON or OFF")
set_property(CACHE VBI_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)

# --- Sanitizers: ASan + UBSan, plus float-cast-overflow (GCC's `undefined` group leaves it
# out); any report aborts the process, so a test with a report fails (docs/testing.md). The
# fuzz build uses them too, with clang's coverage instrumentation for libFuzzer.
if(VBI_SANITIZE OR VBI_FUZZ)
  set(VBI_SANITIZE_FLAGS -fsanitize=address,undefined,float-cast-overflow
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${VBI_SANITIZE_FLAGS})
  add_link_options(${VBI_SANITIZE_FLAGS})
endif()
if(VBI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VBI_FUZZ=ON needs clang (libFuzzer): configure a separate build with "
                        "-DCMAKE_CXX_COMPILER=clang++-14 (apt-get install clang-14 libclang-rt-14-dev)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# --- Dependencies: each missing one names the Debian package that installs it.
macro(vbi_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "vbi needs ${pkg}: install it with  apt-get install ${debian}  (or run ./setup.sh)")
  endif()
endmacro()

vbi_require(Eigen3 libeigen3-dev 3.3 NO_MODULE)
vbi_require(tomlplusplus libtomlplusplus-dev)
vbi_require(fmt libfmt-dev)
vbi_require(nlohmann_json nlohmann-json3-dev 3)   # core/json.*: result files (diagnosis.json)
vbi_require(Ceres libceres-dev)   # diagnose/: bounded least squares (only in diagnose/fit.cpp)
find_path(SPECTRA_INCLUDE_DIR Spectra/SymGEigsShiftSolver.h)
if(NOT SPECTRA_INCLUDE_DIR)
  message(FATAL_ERROR "vbi needs Spectra: install it with  apt-get install libspectra-dev")
endif()
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp)
if(NOT CLI11_INCLUDE_DIR)
  message(FATAL_ERROR "vbi needs CLI11: install it with  apt-get install libcli11-dev")
endif()
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h)
find_library(SUNDIALS_CVODE_LIB sundials_cvode)
find_library(SUNDIALS_NVECSERIAL_LIB sundials_nvecserial)
find_library(SUNDIALS_SUNLINSOLDENSE_LIB sundials_sunlinsoldense)
find_library(SUNDIALS_SUNMATRIXDENSE_LIB sundials_sunmatrixdense)
if(NOT SUNDIALS_INCLUDE_DIR OR NOT SUNDIALS_CVODE_LIB OR NOT SUNDIALS_NVECSERIAL_LIB)
  message(FATAL_ERROR "vbi needs SUNDIALS (CVODE): install it with  apt-get install libsundials-dev")
endif()

# --- Python: pybind11 from Debian, for the interpreter Python3_EXECUTABLE names (./setup.sh
# passes the system one, /usr/bin/python3, whose numpy/pytest/scipy come from Debian too). The
# static layers are then compiled position-independent, to link into the module
# (docs/performance.md: the crossing benchmark with and without).
set(VBI_PYTHON OFF)
if(NOT VBI_BUILD_PYTHON STREQUAL "OFF" AND NOT VBI_SANITIZE AND NOT VBI_FUZZ)
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(VBI_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  elseif(VBI_BUILD_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "VBI_BUILD_PYTHON=ON needs Python 3 with its headers and pybind11: install them "
                        "with  apt-get install python3-dev python3-pybind11 python3-numpy  (or run ./setup.sh)")
  else()
    message(STATUS "Python module skipped: apt-get install python3-dev python3-pybind11 python3-numpy")
  endif()
endif()

# --- The library: one static library per layer (folder of src/vbi), each linking only the
# layers below it, so dependencies point one way (docs/architecture.md):
#   core <- road, vehicle, bridge <- coupling <- integrate, compare <- observe <- study
#        <- report <- diagnose <- studies <- app      (commandline: core <- commandline <- studies)
# studies/ holds one sub-folder per study (a plug-in, studies/<name>/*.cpp); a study may not
# include another study's headers (checked below). Its registration, studies/registry.cpp, is
# an object library compiled into every program that links `vbi` (a static registrar that no
# symbol references would be dropped from a static library).
# vbi_layer(NAME DEPS...) builds src/vbi/NAME/*.cpp into vbi_NAME and checks at configure time
# that its sources include only headers of NAME itself and of the layers it is allowed to
# use (DEPS and theirs): an include that points up or sideways is a configure error.
# Where the tests, benchmarks and fuzz targets find the shipped data (bridges/, vehicles/,
# experiments/, test data): the source tree unless set. tests/mutate.sh builds a mutated copy of
# the sources with it set to the original tree, so that the copy's compile commands are the
# original's and every file it does not mutate comes from ccache.
set(VBI_SOURCE_DIR "${CMAKE_SOURCE_DIR}" CACHE PATH "tree holding the data files the tests read")
set(VBI_LAYERS "")
function(vbi_layer name)
  set(allowed ${name})
  foreach(d ${ARGN})
    list(APPEND allowed ${d} ${VBI_ALLOWED_${d}})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  set(VBI_ALLOWED_${name} ${allowed} PARENT_SCOPE)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/vbi/${name}/*.cpp
                                   ${CMAKE_SOURCE_DIR}/src/vbi/${name}/*.hpp
                                   ${CMAKE_SOURCE_DIR}/src/vbi/${name}/*/*.cpp
                                   ${CMAKE_SOURCE_DIR}/src/vbi/${name}/*/*.hpp)
  foreach(f ${srcs})
    file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${f})
    # (a file in a sub-folder, src/vbi/NAME/<part>/: the part it belongs to)
    string(REGEX MATCH "^src/vbi/${name}/([a-z0-9_]+)/" in_part "${rel}")
    set(part "${CMAKE_MATCH_1}")
    file(STRINGS ${f} incs REGEX "^#include \"vbi/[a-z_]+/")
    foreach(inc ${incs})
      string(REGEX REPLACE "^#include \"vbi/([a-z_]+)/.*" "\\1" layer "${inc}")
      if(NOT layer IN_LIST allowed)
        message(FATAL_ERROR "${rel}: ${inc}: layer '${name}' may not use layer '${layer}' "
                            "(it may use: ${allowed}); see docs/architecture.md")
      endif()
      # Parts of one layer (the studies) are independent of each other (files at the top of the
      # layer, its interfaces and registry, may use every part).
      if(layer STREQUAL name AND inc MATCHES "^#include \"vbi/${name}/([a-z0-9_]+)/")
        if(NOT part STREQUAL "" AND NOT CMAKE_MATCH_1 STREQUAL part)
          message(FATAL_ERROR "${rel}: ${inc}: '${name}/${part}' may not use '${name}/${CMAKE_MATCH_1}' "
                              "(each part of ${name}/ stands alone); see docs/architecture.md")
        endif()
      endif()
    endforeach()
  endforeach()
  list(FILTER srcs INCLUDE REGEX "\\.cpp$")
  list(FILTER srcs EXCLUDE REGEX "/src/vbi/studies/registry\\.cpp$")  # the registrar: an object library (below)
  add_library(vbi_${name} STATIC ${srcs})
  target_include_directories(vbi_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_compile_options(vbi_${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(vbi_${name} PUBLIC VBI_SOURCE_DIR="${VBI_SOURCE_DIR}")
  foreach(d ${ARGN})
    target_link_libraries(vbi_${name} PUBLIC vbi_${d})
  endforeach()
  set(VBI_LAYERS ${VBI_LAYERS} vbi_${name} PARENT_SCOPE)
endfunction()

vbi_layer(core)
target_link_libraries(vbi_core PUBLIC Eigen3::Eigen fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
vbi_layer(road core)
vbi_layer(vehicle core)
vbi_layer(bridge core)
target_include_directories(vbi_bridge SYSTEM PRIVATE ${SPECTRA_INCLUDE_DIR})   # modal_bridge.cpp
vbi_layer(coupling road vehicle bridge)
vbi_layer(integrate coupling)
target_include_directories(vbi_integrate SYSTEM PRIVATE ${SUNDIALS_INCLUDE_DIR})  # cvode_integrator.cpp
target_link_libraries(vbi_integrate PRIVATE ${SUNDIALS_CVODE_LIB} ${SUNDIALS_NVECSERIAL_LIB}
                      ${SUNDIALS_SUNLINSOLDENSE_LIB} ${SUNDIALS_SUNMATRIXDENSE_LIB})
vbi_layer(compare coupling)
vbi_layer(observe compare)
vbi_layer(study observe integrate)
vbi_layer(report study)
vbi_layer(diagnose report)
target_link_libraries(vbi_diagnose PRIVATE Ceres::ceres)  # fit.cpp
vbi_layer(commandline core)
target_include_directories(vbi_commandline SYSTEM PUBLIC ${CLI11_INCLUDE_DIR})
vbi_layer(studies diagnose commandline)
add_library(vbi_studies_registry OBJECT ${CMAKE_SOURCE_DIR}/src/vbi/studies/registry.cpp)
target_link_libraries(vbi_studies_registry PUBLIC vbi_studies)
target_compile_options(vbi_studies_registry PRIVATE -Wall -Wextra)
# `vbi`: every layer, for the CLI, the tests and the benchmarks, with the studies registered.
add_library(vbi INTERFACE)
target_link_libraries(vbi INTERFACE ${VBI_LAYERS})
target_sources(vbi INTERFACE $<TARGET_OBJECTS:vbi_studies_registry>)

# --- The CLI.
file(GLOB VBI_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
add_executable(vbi_cli ${VBI_APP_SOURCES})
set_target_properties(vbi_cli PROPERTIES OUTPUT_NAME vbi)
target_include_directories(vbi_cli SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(vbi_cli PRIVATE vbi)

# --- The Python module (build/python/vbi; PYTHONPATH=build/python).
if(VBI_PYTHON)
  add_subdirectory(src/python)
endif()

if(VBI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VBI_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found (apt-get install libbenchmark-dev): no benchmarks")
  endif()
endif()
