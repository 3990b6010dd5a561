# wbgrasp::simbody: the only place that includes <Simbody.h>.
find_package(Simbody REQUIRED CONFIG)

# Simbody 3.7's headers do not compile as C++20 (src/bridge.hpp says why): the translation units
# that include them are C++17 and meet the C++20 side through the plain structs of the public
# include/wbgrasp/simbody/specs.hpp and the internal src/bridge.hpp.
file(GLOB _backend_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/backend/*.cpp)
add_library(wbgrasp_simbody_backend OBJECT ${_backend_srcs})
set_target_properties(wbgrasp_simbody_backend PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
target_link_libraries(wbgrasp_simbody_backend PRIVATE Eigen3::Eigen SimTKsimbody SimTKmath SimTKcommon)
target_include_directories(wbgrasp_simbody_backend PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Debian's libSimTKcommon 3.7 is built without NDEBUG, and its StateImpl.h changes class layouts
# under NDEBUG (CacheEntryInfo's debug version fields): a Release TU with -DNDEBUG crashes in
# realizeTopology. Compile every backend TU as the library was.
target_compile_options(wbgrasp_simbody_backend PRIVATE -UNDEBUG)

file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wbgrasp_simbody ${_srcs} $<TARGET_OBJECTS:wbgrasp_simbody_backend>)
add_library(wbgrasp::simbody ALIAS wbgrasp_simbody)
set_target_properties(wbgrasp_simbody PROPERTIES EXPORT_NAME simbody POSITION_INDEPENDENT_CODE ON)
target_include_directories(wbgrasp_simbody PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wbgrasp_simbody PUBLIC wbgrasp::core PRIVATE SimTKsimbody SimTKmath SimTKcommon)

if(WBGRASP_INSTALL)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS wbgrasp_simbody EXPORT wbgraspTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
