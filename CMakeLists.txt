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

# Warnings on every target of this project (libraries, CLI, tests, bench, and any target added
# later), from this one place: directory-wide options reach targets nobody has to remember to tag.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wshadow)
endif()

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
  # -O1, as the sanitizers' documentation advises, and executables linked without PIE: a PIE
  # of this build carries 2.3 million relative relocations, and applying them took a third
  # of every process start (the CLI tests start about a thousand). With -O0 and PIE the
  # checked suites took 1397 s on 2 cores, now 271 s. Asserts stay on (no NDEBUG).
  # GCC 12 at -O1 warns "may be used uninitialized" inside libstdc++'s <regex>, a known false
  # positive of its headers.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -O1 -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined
                   $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-no-pie>)
endif()

include(GNUInstallDirs)

# The analysis library: code model, exact one-window analysis, exact curves, simulation,
# tables and pictures. Public headers in include/beams/, internal ones beside the sources.
add_library(beams
  src/analysis.cpp
  src/code.cpp
  src/curve.cpp
  src/error.cpp
  src/exact_real.cpp
  src/field.cpp
  src/field_file.cpp
  src/field_plot.cpp
  src/identification.cpp
  src/identification_plot.cpp
  src/json.cpp
  src/plot.cpp
  src/polynomial.cpp
  src/range.cpp
  src/rational.cpp
  src/run_control.cpp
  src/simulation.cpp
  src/svg.cpp
  src/table.cpp
  src/timing_model.cpp
  src/turret.cpp
  src/family_file.cpp
  src/text_file.cpp
  src/robot.cpp
  src/units.cpp
)
add_library(beams::beams ALIAS beams)
target_compile_features(beams PUBLIC cxx_std_20)
target_include_directories(beams
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Public headers need Boost (rational.hpp: boost::multiprecision) and nothing else; fmt and
# oneTBB are implementation details (see cmake/install.cmake for what consumers get).
target_link_libraries(beams PUBLIC Boost::headers PRIVATE fmt::fmt TBB::tbb)
if(BEAMS_SANITIZE)
  # An instrumented library needs the sanitizer runtimes in whatever links it, installed too.
  target_link_options(beams INTERFACE -fsanitize=address,undefined)
endif()

# The code-family search engine (candidates, scores, families, verification); its outputs
# are written by the output layer (src/output/search_output.cpp).
add_subdirectory(search)

# The output layer: the only code that formats results and writes files (src/output/).
add_subdirectory(src/output)

# The command line: a thin shell, one small file per subcommand.
add_executable(beams-design
  src/cli/main.cpp
  src/cli/options.cpp
  src/cli/analyze_command.cpp
  src/cli/candidates_command.cpp
  src/cli/curve_command.cpp
  src/cli/decode_command.cpp
  src/cli/identification_options.cpp
  src/cli/identify_command.cpp
  src/cli/plot_command.cpp
  src/cli/search_command.cpp
  src/cli/search_options.cpp
  src/cli/simulate_command.cpp
  src/cli/table_command.cpp
  src/cli/turret_command.cpp
  src/cli/verify_command.cpp
  src/cli/unit_options.cpp
  src/cli/family_options.cpp
  src/cli/check_command.cpp
  src/cli/export_command.cpp
  src/cli/field_command.cpp
)
target_include_directories(beams-design PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# --version prints the version of project() above, the one place it is written.
target_compile_definitions(beams-design PRIVATE BEAMS_VERSION="${PROJECT_VERSION}")
target_link_libraries(beams-design PRIVATE beams::beams beams::search beams::output
  Boost::program_options fmt::fmt TBB::tbb)

# Benchmarks (results/bench.md): the exact engine against the report's phase simulation etc.
add_executable(beams-bench src/bench/bench_main.cpp src/bench/engine_bench.cpp src/bench/turret_bench.cpp src/bench/search_bench.cpp
  src/bench/identification_bench.cpp src/bench/field_bench.cpp)
# The identification bench times the tests' brute force as its baseline.
target_include_directories(beams-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_link_libraries(beams-bench PRIVATE beams::beams beams::search fmt::fmt TBB::tbb)

if(BEAMS_TESTS)
  find_package(doctest REQUIRED)
  enable_testing()
  add_executable(beams_test
    tests/main_test.cpp
    tests/analysis_test.cpp
    tests/cli_test.cpp
    tests/code_test.cpp
    tests/curve_test.cpp
    tests/error_test.cpp
    tests/exact_real_test.cpp
    tests/identification_test.cpp
    tests/identification_cli_test.cpp
    tests/timing_test.cpp
    tests/json_test.cpp
    tests/output_test.cpp
    tests/plot_test.cpp
    tests/rational_test.cpp
    tests/simulation_test.cpp
    tests/table_test.cpp
    tests/run_control_test.cpp
    tests/turret_test.cpp
    tests/units_test.cpp
    tests/family_file_test.cpp
    tests/decoder_test.cpp
    tests/robot_test.cpp
    tests/field_test.cpp
    tests/design_constraints_test.cpp
    tests/search/candidates_test.cpp
    tests/search/family_test.cpp
    tests/search/identified_test.cpp
    tests/search/verify_test.cpp
    tests/search/scoring_test.cpp
    tests/search/export_test.cpp
    tests/output/atomic_file_test.cpp
    tests/output/printable_test.cpp
    tests/cli_hostile_test.cpp
    tests/cli_stop_test.cpp
    tests/cli_usage_test.cpp
    tests/time_readme_test.cpp
  )
  target_include_directories(beams_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_compile_definitions(beams_test PRIVATE BEAMS_CLI="$<TARGET_FILE:beams-design>"
    BEAMS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(beams_test PRIVATE beams::beams beams::search beams::output doctest::doctest
    fmt::fmt TBB::tbb)
  add_dependencies(beams_test beams-design)
  # One ctest test per doctest TEST_SUITE, listed from the binary each time ctest runs, so a
  # new suite needs no edit here (tests/doctest_suites.cmake).
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/beams_test_suites.cmake CONTENT
"set(BEAMS_TEST_EXE [==[$<TARGET_FILE:beams_test>]==])
set(BEAMS_TEST_WORKDIR [==[${CMAKE_CURRENT_BINARY_DIR}]==])
include([==[${CMAKE_CURRENT_SOURCE_DIR}/tests/doctest_suites.cmake]==])
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
    ${CMAKE_CURRENT_BINARY_DIR}/beams_test_suites.cmake)
  # A separate CMake project builds against the installed package (tests/find_package/).
  add_test(NAME find_package
    COMMAND ${CMAKE_COMMAND}
      -D BEAMS_BUILD_DIR=${CMAKE_BINARY_DIR}
      -D CONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/tests/find_package
      -D WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/find_package_test
      -D GENERATOR=${CMAKE_GENERATOR}
      -D CXX_COMPILER=${CMAKE_CXX_COMPILER}
      -D CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
      -D BUILD_TYPE=${CMAKE_BUILD_TYPE}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/find_package/run_test.cmake)
endif()

if(BEAMS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# install() rules and the exported package beams::beams / beams::search (find_package(beams)).
include(cmake/install.cmake)
