cmake_minimum_required(VERSION 3.25)
project(wbgrasp VERSION 0.1.0 DESCRIPTION "Imitation learning of whole-body grasps" LANGUAGES CXX)

if(PROJECT_IS_TOP_LEVEL)
  set(_wbgrasp_top ON)
else()
  set(_wbgrasp_top OFF)
endif()
option(WBGRASP_BUILD_TESTS "Build the doctest suite" ${_wbgrasp_top})
option(WBGRASP_BUILD_EXAMPLES "Build the wbgrasp tool and the examples" ${_wbgrasp_top})
option(WBGRASP_BUILD_BENCHMARKS "Build the Google Benchmark suite" OFF)
option(WBGRASP_BUILD_FUZZERS "Build the libFuzzer targets of the file formats (clang only; scripts/fuzz.sh)" OFF)
option(WBGRASP_BUILD_SIMBODY "Build the Simbody adapter" ON)
option(WBGRASP_INSTALL "Generate install rules" ${_wbgrasp_top})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(_wbgrasp_top AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(nanoflann 1.4 REQUIRED)  # selection/nearest_features.hpp: the k-d tree (header-only)
# optimization/nlopt_minimizer.hpp: <nlopt.hpp> is a header over the C library. Debian installs two
# configurations named NLopt (nlopt: the C library, target NLopt::nlopt; nlopt_cxx: a build with
# the C++ algorithms, NLopt::nlopt_cxx); either serves, the installed config bridges the two.
find_package(NLopt 2.4 REQUIRED)
if(TARGET NLopt::nlopt)
  set(WBGRASP_NLOPT_TARGET NLopt::nlopt)
else()
  set(WBGRASP_NLOPT_TARGET NLopt::nlopt_cxx)
endif()

# ---- wbgrasp::core: header-only ---------------------------------------------------------------
add_library(wbgrasp_core INTERFACE)
add_library(wbgrasp::core ALIAS wbgrasp_core)
set_target_properties(wbgrasp_core PROPERTIES EXPORT_NAME core)
target_compile_features(wbgrasp_core INTERFACE cxx_std_20)
target_include_directories(wbgrasp_core INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The link interface is what the headers include, no more (a check in tests/ keeps it so):
# Boost.Graph joins it with the stage that uses it (trajectories).
target_link_libraries(wbgrasp_core INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json nanoflann::nanoflann
                                             ${WBGRASP_NLOPT_TARGET})
# the layering rule and the link interface, checked on every configure (cmake/check_layers.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
                        "-DLINKED=Eigen3;nlohmann_json;nanoflann;NLopt" -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
                RESULT_VARIABLE _layers_rc ERROR_VARIABLE _layers_err)
if(NOT _layers_rc EQUAL 0)
  message(FATAL_ERROR "${_layers_err}")
endif()

# ---- wbgrasp::simbody: the simulator adapter ---------------------------------------------------
if(WBGRASP_BUILD_SIMBODY)
  add_subdirectory(adapters/simbody)
endif()

if(WBGRASP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(WBGRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(WBGRASP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(WBGRASP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WBGRASP_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_subdirectory(tests/fuzz)
endif()

# ---- install and package ---------------------------------------------------------------------
if(WBGRASP_INSTALL)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS wbgrasp_core EXPORT wbgraspTargets)
  set(_cfgdir ${CMAKE_INSTALL_LIBDIR}/cmake/wbgrasp)
  install(EXPORT wbgraspTargets NAMESPACE wbgrasp:: DESTINATION ${_cfgdir})
  configure_package_config_file(cmake/wbgraspConfig.cmake.in ${PROJECT_BINARY_DIR}/wbgraspConfig.cmake
                                INSTALL_DESTINATION ${_cfgdir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/wbgraspConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/wbgraspConfig.cmake ${PROJECT_BINARY_DIR}/wbgraspConfigVersion.cmake
          DESTINATION ${_cfgdir})
  install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/wbgrasp)
endif()
