find_package(CLI11 REQUIRED)

# The wbgrasp command-line tool (the main job): build/bin/wbgrasp
file(GLOB _tool_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tool/*.cpp)
add_executable(wbgrasp ${_tool_srcs})
target_link_libraries(wbgrasp PRIVATE wbgrasp::core CLI11::CLI11)
if(TARGET wbgrasp::simbody)
  target_link_libraries(wbgrasp PRIVATE wbgrasp::simbody)
  target_compile_definitions(wbgrasp PRIVATE WBGRASP_HAVE_SIMBODY=1)
endif()
target_compile_options(wbgrasp PRIVATE -Wall -Wextra)
if(WBGRASP_INSTALL)
  install(TARGETS wbgrasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
