include(GoogleTest)

# One binary per area keeps rebuilds small; all register with CTest.
function(jamsim_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE jamsim_sim GTest::gtest GTest::gmock GTest::gtest_main jamsim_warnings)
  target_compile_definitions(${name} PRIVATE JAMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "JAMSIM_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endfunction()

file(GLOB JAMSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${JAMSIM_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  jamsim_test(${name} ${src})
endforeach()

# The plain baseline planner of bench/ checks the real one. bench/ is added after tests/ (or not
# at all, without Google Benchmark), so whichever comes first defines the library.
if(NOT TARGET jamsim_baseline)
  add_library(jamsim_baseline ${CMAKE_SOURCE_DIR}/bench/baseline_planner.cpp)
  target_link_libraries(jamsim_baseline PUBLIC jamsim_players PRIVATE jamsim_warnings)
endif()
target_link_libraries(test_baseline_planner PRIVATE jamsim_baseline)

# Formatting is part of the suite where clang-format is installed (scripts/setup.sh installs it).
find_program(JAMSIM_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(JAMSIM_CLANG_FORMAT AND EXISTS ${CMAKE_SOURCE_DIR}/.git)
  add_test(NAME Format.EveryTrackedFileMatchesClangFormat
           COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-format.sh ${JAMSIM_CLANG_FORMAT})
endif()
