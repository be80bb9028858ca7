# A project of its own that builds a custom strategy against an installed jamsim.
cmake_minimum_required(VERSION 3.22)
project(jamsim_scratch LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(jamsim REQUIRED)
add_executable(greedy_jammer greedy_jammer.cpp)
target_link_libraries(greedy_jammer PRIVATE jamsim::players)
