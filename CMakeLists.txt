cmake_minimum_required(VERSION 3.25)
project(beams_design VERSION 0.1.0 LANGUAGES CXX)

set(BEAMS_MASTER_PROJECT OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(BEAMS_MASTER_PROJECT ON)
endif()
option(BEAMS_TESTS "Build the doctest suite" ${BEAMS_MASTER_PROJECT})
option(BEAMS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BEAMS_FUZZ "Build the libFuzzer harnesses of tests/fuzz (needs clang++)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Boost 1.74 REQUIRED COMPONENTS program_options graph)
find_package(TBB REQUIRED)
find_package(fmt REQUIRED)

if(BEAMS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BEAMS_FUZZ=ON needs clang++: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every library is instrumented for coverage and checked by ASan + UBSan; the harnesses
  # link libFuzzer's main (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(BEAMS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The analysis library: code model, exact one-window analysis, exact curves, simulation,
# tables and pictures. Public headers in include/beams/, internal ones beside the sources.
add_library(beams
  src/analysis.cpp
  src/code.cpp
  src/curve.cpp
  src/exact_real.cpp
  src/json.cpp
  src/plot.cpp
  src/polynomial.cpp
  src/rational.cpp
  src/run_control.cpp
  src/simulation.cpp
  src/svg.cpp
  src/table.cpp
  src/turret.cpp
)
add_library(beams::beams ALIAS beams)
target_compile_features(beams PUBLIC cxx_std_20)
target_compile_options(beams PRIVATE -Wall -Wextra)
target_include_directories(beams
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(beams PUBLIC Boost::headers fmt::fmt TBB::tbb)

# The code-family search engine (candidates, scores, families, verification, exports).
add_subdirectory(search)

# The command line: a thin shell, one small file per subcommand.
add_executable(beams-design
  src/cli/main.cpp
  src/cli/options.cpp
  src/cli/analyze_command.cpp
  src/cli/candidates_command.cpp
  src/cli/curve_command.cpp
  src/cli/plot_command.cpp
  src/cli/search_command.cpp
  src/cli/search_options.cpp
  src/cli/simulate_command.cpp
  src/cli/table_command.cpp
  src/cli/turret_command.cpp
  src/cli/verify_command.cpp
)
target_include_directories(beams-design PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(beams-design PRIVATE -Wall -Wextra)
target_link_libraries(beams-design PRIVATE beams::beams beams::search Boost::program_options)

# Benchmarks (results/bench.md): the exact engine against the report's phase simulation etc.
add_executable(beams-bench src/bench/bench_main.cpp src/bench/engine_bench.cpp src/bench/turret_bench.cpp src/bench/search_bench.cpp)
target_include_directories(beams-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(beams-bench PRIVATE beams::beams beams::search)

if(BEAMS_TESTS)
  find_package(doctest REQUIRED)
  enable_testing()
  add_executable(beams_test
    tests/main_test.cpp
    tests/analysis_test.cpp
    tests/cli_test.cpp
    tests/code_test.cpp
    tests/curve_test.cpp
    tests/exact_real_test.cpp
    tests/json_test.cpp
    tests/plot_test.cpp
    tests/rational_test.cpp
    tests/simulation_test.cpp
    tests/table_test.cpp
    tests/run_control_test.cpp
    tests/turret_test.cpp
    tests/search/candidates_test.cpp
    tests/search/family_test.cpp
    tests/search/verify_test.cpp
    tests/search/export_test.cpp
  )
  target_include_directories(beams_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_compile_definitions(beams_test PRIVATE BEAMS_CLI="$<TARGET_FILE:beams-design>")
  target_link_libraries(beams_test PRIVATE beams::beams beams::search doctest::doctest)
  add_dependencies(beams_test beams-design)
  add_test(NAME beams_test COMMAND beams_test)
endif()

if(BEAMS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
