find_package(CLI11 REQUIRED)

# The wbgrasp command-line tool (the main job): build/bin/wbgrasp
file(GLOB _tool_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tool/*.cpp)
add_executable(wbgrasp ${_tool_srcs})
target_link_libraries(wbgrasp PRIVATE wbgrasp::core CLI11::CLI11)
# the tool needs the simulator (world commands)
target_link_libraries(wbgrasp PRIVATE wbgrasp::simbody)
target_compile_options(wbgrasp PRIVATE -Wall -Wextra)
target_compile_definitions(wbgrasp PRIVATE WBGRASP_VERSION="${PROJECT_VERSION}"
                                          WBGRASP_SOURCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
if(WBGRASP_INSTALL)
  install(TARGETS wbgrasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/wbgrasp/data)
endif()
