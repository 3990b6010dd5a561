find_package(CLI11 REQUIRED)

# The wbgrasp command-line tool (the main job): build/bin/wbgrasp
file(GLOB _tool_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tool/*.cpp)
add_executable(wbgrasp ${_tool_srcs})
target_link_libraries(wbgrasp PRIVATE wbgrasp::core CLI11::CLI11)
# the tool needs the simulator (world commands)
target_link_libraries(wbgrasp PRIVATE wbgrasp::simbody)
target_compile_options(wbgrasp PRIVATE -Wall -Wextra)
# One translation unit per command would compile the header-only library's readers, writers and
# CLI11 in each of them: the commands are built in two unity batches instead (half the build).
set_target_properties(wbgrasp PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 5)
target_compile_definitions(wbgrasp PRIVATE WBGRASP_VERSION="${PROJECT_VERSION}"
                                          WBGRASP_SOURCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
if(WBGRASP_INSTALL)
  install(TARGETS wbgrasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/wbgrasp/data)
endif()
