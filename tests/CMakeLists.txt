find_package(doctest REQUIRED)
include(doctest)

add_library(wbgrasp_test_main OBJECT test_main.cpp)
target_link_libraries(wbgrasp_test_main PUBLIC doctest::doctest wbgrasp::core)

# One test executable per module folder; every TEST_CASE becomes a CTest test.
# Tests that take long carry the doctest decorator test_suite("slow") and the CTest label "slow";
# test_suite("physics-long") labels the long physics tests of the default run that the sanitizer
# run skips; test_suite("learning-long") the long learning runs (leave-one-out) and
# test_suite("robustness-long") the 1,000-object robustness run, which it skips too. A
# labelled test's name must not contain a comma or a semicolon: doctest's CMake looks the suite up
# with --test-case=<name>, and doctest splits filters at commas.
function(wbgrasp_test_module dir)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT _srcs)
    return()
  endif()
  set(_t test_${dir})
  add_executable(${_t} ${_srcs} $<TARGET_OBJECTS:wbgrasp_test_main>)
  target_link_libraries(${_t} PRIVATE doctest::doctest wbgrasp::core ${ARGN})
  target_compile_definitions(${_t} PRIVATE WBGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                           WBGRASP_TOOL="$<TARGET_FILE_DIR:${_t}>/wbgrasp")
  target_compile_options(${_t} PRIVATE -Wall -Wextra)
  # Unity batches: each test file alone would compile the header-only library's parts it uses
  # again; batches of four share that work (a file's helpers live in a named namespace or carry
  # the file's own names, so that batching cannot clash).
  set_target_properties(${_t} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
  doctest_discover_tests(${_t} TEST_PREFIX "${dir}: " ADD_LABELS 1 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

wbgrasp_test_module(concepts)
wbgrasp_test_module(demonstration)
wbgrasp_test_module(geometry)
wbgrasp_test_module(io)
wbgrasp_test_module(robot)
wbgrasp_test_module(selection)
wbgrasp_test_module(optimization)
wbgrasp_test_module(adaptation)
wbgrasp_test_module(control)
wbgrasp_test_module(adjustment)
if(TARGET wbgrasp::simbody)
  wbgrasp_test_module(simbody wbgrasp::simbody)
endif()
if(WBGRASP_BUILD_EXAMPLES)
  wbgrasp_test_module(tool)
  if(TARGET test_tool)
    add_dependencies(test_tool wbgrasp)
  endif()
  # The teleoperation window in its own virtual X server, keys typed by xdotool (label gui):
  # skipped (exit 77) where xvfb-run or xdotool is not installed (scripts/install-deps.sh has them).
  set(_gui_dir ${CMAKE_CURRENT_BINARY_DIR}/gui)
  file(MAKE_DIRECTORY ${_gui_dir})
  add_test(NAME "gui: demo teleop under xvfb"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tool/demo_teleop_xvfb.sh $<TARGET_FILE:wbgrasp>
           WORKING_DIRECTORY ${_gui_dir})
  set_tests_properties("gui: demo teleop under xvfb" PROPERTIES LABELS gui TIMEOUT 120 SKIP_RETURN_CODE 77
                                                                 RESOURCE_LOCK xvfb)
endif()

# ---- compile-fail pairs: the ok file must build, the ko file must fail with a readable message.
# Each pair is one source built twice, with and without WBGRASP_FAILTEST_KO.
file(GLOB _fail_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/failtest/*.cpp)
foreach(_src ${_fail_srcs})
  get_filename_component(_n ${_src} NAME_WE)
  file(STRINGS ${_src} _expect REGEX "^// expect: ")
  string(REPLACE "// expect: " "" _expect "${_expect}")
  foreach(_kind ok ko)
    add_library(failtest_${_n}_${_kind} OBJECT EXCLUDE_FROM_ALL ${_src})
    target_link_libraries(failtest_${_n}_${_kind} PRIVATE wbgrasp::core)
    if(_kind STREQUAL "ko")
      target_compile_definitions(failtest_${_n}_${_kind} PRIVATE WBGRASP_FAILTEST_KO)
    endif()
    add_test(NAME "failtest: ${_n} ${_kind}"
             COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target failtest_${_n}_${_kind})
    set_tests_properties("failtest: ${_n} ${_kind}" PROPERTIES RESOURCE_LOCK failtest_build)
  endforeach()
  set_tests_properties("failtest: ${_n} ko" PROPERTIES PASS_REGULAR_EXPRESSION "${_expect}")
endforeach()

# ---- layering (cmake/check_layers.cmake): the tree passes, and a deliberate upward include fails
# with the line that names it. The same check runs at configure time (CMakeLists.txt).
set(_core_links Eigen3 nlohmann_json nanoflann NLopt)
add_test(NAME "layering: every header includes only its own and lower modules, the core links what they include"
         COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include "-DLINKED=${_core_links}"
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME "layering: an upward include (geometry including io) fails the check"
         COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/failtest/layering/include
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties("layering: an upward include (geometry including io) fails the check" PROPERTIES
  PASS_REGULAR_EXPRESSION "wbgrasp/geometry/upward.hpp: geometry \\(layer 2\\) includes io \\(layer 11\\)")
add_test(NAME "layering: a core linking a library no header includes fails the check"
         COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include "-DLINKED=${_core_links};Boost"
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties("layering: a core linking a library no header includes fails the check" PROPERTIES
  PASS_REGULAR_EXPRESSION "wbgrasp::core links Boost, which no header includes")
