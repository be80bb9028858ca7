cmake_minimum_required(VERSION 3.22)
project(jamsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(JAMSIM_WERROR "Treat warnings as errors (on in CI)" OFF)
option(JAMSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(JAMSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(JAMSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_library(jamsim_warnings INTERFACE)
target_compile_options(jamsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(JAMSIM_WERROR)
  target_compile_options(jamsim_warnings INTERFACE -Werror)
endif()
if(JAMSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(sim/version.hpp.in ${CMAKE_BINARY_DIR}/generated/sim/version.hpp @ONLY)

# Libraries, bottom up: jamsim_kernel (sim/) <- jamsim_agents <- jamsim_players <- jamsim_sim
# (sim/: scenario loading, trace, runner) <- the jamsim command. CMake resolves target names at
# generate time, so sim/ can define both ends of the chain.
add_subdirectory(sim)
add_subdirectory(agents)
add_subdirectory(players)

if(JAMSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(JAMSIM_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
