# The core's layering rule, checked on every header under INCLUDE_DIR/wbgrasp/<module>/:
#
#   base, detail < concepts < optimization, geometry < robot < demonstration < selection < adaptation
#     < control < adjustment < planning < pipeline < io
#
# (modules of one layer may include each other's headers: optimization and geometry never do.)
#
# A header may include headers of its own module and of lower ones only: algorithms never depend
# on file formats (io sits on top), and the concepts are written in their own vocabulary. Every
# module directory must have a place in the list. The umbrella headers (wbgrasp/<module>.hpp) are
# not checked. With LINKED (a ;-list of package names) it also checks that the third-party
# libraries the headers include are exactly those the core target links.
#
#   cmake -DINCLUDE_DIR=include [-DLINKED="Eigen3;nlohmann_json"] -P cmake/check_layers.cmake
#
# Exit code 0 and no output when the rules hold; otherwise one line per broken include and a
# fatal error. CMakeLists.txt runs it at configure time; tests/CMakeLists.txt runs it as a test and
# on a deliberately broken tree (tests/failtest/layering) that must fail.
cmake_minimum_required(VERSION 3.20)
if(NOT INCLUDE_DIR)
  message(FATAL_ERROR "check_layers.cmake: give -DINCLUDE_DIR=<dir holding wbgrasp/>")
endif()
get_filename_component(INCLUDE_DIR "${INCLUDE_DIR}" ABSOLUTE)

set(_layer_base 0)
set(_layer_detail 0)
set(_layer_concepts 1)
set(_layer_optimization 2)
set(_layer_geometry 2)
set(_layer_robot 3)
set(_layer_demonstration 4)
set(_layer_selection 5)
set(_layer_adaptation 6)
set(_layer_control 7)
set(_layer_adjustment 8)
set(_layer_planning 9)
set(_layer_pipeline 10)
set(_layer_io 11)
# third-party include prefixes and the package that provides them
set(_pkg_Eigen3 "<Eigen/;<Eigen>")
set(_pkg_nlohmann_json "<nlohmann/")
set(_pkg_nanoflann "<nanoflann")
set(_pkg_Boost "<boost/")
set(_pkg_NLopt "<nlopt")
set(_packages Eigen3 nlohmann_json nanoflann Boost NLopt)

set(_problems "")
set(_used "")
file(GLOB _modules LIST_DIRECTORIES true "${INCLUDE_DIR}/wbgrasp/*")
foreach(_dir IN LISTS _modules)
  if(NOT IS_DIRECTORY "${_dir}")
    continue()
  endif()
  get_filename_component(_module "${_dir}" NAME)
  if(NOT DEFINED _layer_${_module})
    list(APPEND _problems "wbgrasp/${_module}/: a module with no place in the layer list of cmake/check_layers.cmake")
    continue()
  endif()
  file(GLOB_RECURSE _headers "${_dir}/*.hpp")
  foreach(_h IN LISTS _headers)
    file(RELATIVE_PATH _rel "${INCLUDE_DIR}" "${_h}")
    file(STRINGS "${_h}" _lines REGEX "^[ \t]*#[ \t]*include")
    foreach(_line IN LISTS _lines)
      if(_line MATCHES "\"wbgrasp/([a-z_]+)/")
        set(_target "${CMAKE_MATCH_1}")
        if(NOT DEFINED _layer_${_target})
          list(APPEND _problems "${_rel}: includes wbgrasp/${_target}/, a module with no layer")
        elseif(_layer_${_target} GREATER _layer_${_module})
          list(APPEND _problems "${_rel}: ${_module} (layer ${_layer_${_module}}) includes ${_target} (layer ${_layer_${_target}}): ${_line}")
        endif()
      endif()
      foreach(_p IN LISTS _packages)
        foreach(_prefix IN LISTS _pkg_${_p})
          string(FIND "${_line}" "${_prefix}" _at)
          if(_at GREATER -1)
            list(APPEND _used ${_p})
          endif()
        endforeach()
      endforeach()
    endforeach()
  endforeach()
endforeach()

if(DEFINED LINKED)
  list(REMOVE_DUPLICATES _used)
  foreach(_p IN LISTS _used)
    if(NOT _p IN_LIST LINKED)
      list(APPEND _problems "the headers include ${_p}, which wbgrasp::core does not link")
    endif()
  endforeach()
  foreach(_p IN LISTS LINKED)
    if(NOT _p IN_LIST _used)
      list(APPEND _problems "wbgrasp::core links ${_p}, which no header includes")
    endif()
  endforeach()
endif()

if(_problems)
  list(JOIN _problems "\n  " _text)
  message(FATAL_ERROR "layering:\n  ${_text}")
endif()
