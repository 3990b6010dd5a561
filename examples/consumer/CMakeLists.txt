# A downstream project using an installed wbgrasp: what a user's CMakeLists.txt needs.
cmake_minimum_required(VERSION 3.25)
project(wbgrasp_consumer LANGUAGES CXX)

find_package(wbgrasp 0.1 REQUIRED)

add_executable(wbgrasp_consumer main.cpp)
target_link_libraries(wbgrasp_consumer PRIVATE wbgrasp::core wbgrasp::simbody)
