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
option(JAMSIM_FUZZ "Build the libFuzzer targets of fuzz/ (needs clang++; scripts/fuzz.sh)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# MPI studies (`mpirun -n R jamsim sweep`, docs/studies.md): on by default where MPI is found
# (scripts/setup.sh installs OpenMPI); without it jamsim builds the same, refusing mpirun.
# Only MPI's C API is used (MPI::MPI_CXX without the deprecated C++ bindings: the project enables
# no C compiler, which FindMPI's C component would need).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX QUIET)
option(JAMSIM_MPI "Build the MPI executor of jamsim sweep (needs MPI, e.g. libopenmpi-dev)"
       ${MPI_CXX_FOUND})
if(JAMSIM_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "JAMSIM_MPI=ON but no MPI was found: install libopenmpi-dev openmpi-bin")
endif()
if(JAMSIM_MPI)
  message(STATUS "jamsim: MPI studies ON (MPI ${MPI_CXX_VERSION}, ${MPIEXEC_EXECUTABLE})")
else()
  message(STATUS "jamsim: MPI studies OFF (no MPI found, or JAMSIM_MPI=OFF): jamsim sweep runs "
                 "on threads only and refuses to start as one of several mpirun ranks")
endif()

add_library(jamsim_warnings INTERFACE)
target_compile_options(jamsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wsign-conversion)
if(JAMSIM_WERROR)
  target_compile_options(jamsim_warnings INTERFACE -Werror)
endif()
if(JAMSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(JAMSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "JAMSIM_FUZZ=ON needs libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # The libraries are instrumented for coverage and checked by ASan+UBSan; only the targets in
  # fuzz/ link libFuzzer's main (-fsanitize=fuzzer there).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/JamsimLayers.cmake)

# The layers, bottom up (docs/architecture.md): sim (the kernel) <- agents <- players <- app.
add_subdirectory(sim)
add_subdirectory(agents)
add_subdirectory(players)
add_subdirectory(app)

# The decision cases the benchmarks time and the baseline tests compare.
add_library(jamsim_bench_cases INTERFACE)
jamsim_expose(jamsim_bench_cases bench HEADERS cases.hpp)
target_link_libraries(jamsim_bench_cases INTERFACE jamsim_players_core)

if(JAMSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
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

# Installing: the jamsim command, the public headers (the kernel, the model, the Strategy interface
# and the planners) and a CMake package, so that a project of its own can build a strategy against
# jamsim::players (tests/install does exactly that).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS jamsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS jamsim_warnings jamsim_step jamsim_kernel jamsim_agents jamsim_agents_generate
                jamsim_agents_process jamsim_players_core
                jamsim_players_game jamsim_players_search jamsim_players_codec jamsim_players_strategies jamsim_players
        EXPORT jamsimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY sim agents players DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/jamsim
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT jamsimTargets NAMESPACE jamsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/jamsim)
configure_package_config_file(cmake/jamsimConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/jamsimConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/jamsim)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/jamsimConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/jamsimConfig.cmake ${CMAKE_BINARY_DIR}/jamsimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/jamsim)
