# Google Benchmark suite: one executable per file, benchmarks/<module>/bench_<op>.cpp -> bench_<op>.
find_package(benchmark REQUIRED)

file(GLOB _bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
foreach(_src ${_bench_srcs})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE wbgrasp::core benchmark::benchmark_main)
  target_include_directories(${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # fixtures.hpp
endforeach()
