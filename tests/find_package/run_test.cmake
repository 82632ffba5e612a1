# ctest's find_package test: installs the current build tree into a fresh prefix, then
# configures, builds and runs the consumer project in tests/find_package/ against it.
# Run as: cmake -D BEAMS_BUILD_DIR=... -D CONSUMER_SOURCE_DIR=... -D WORK_DIR=... -D GENERATOR=...
#   [-D CXX_COMPILER=...] [-D CXX_COMPILER_LAUNCHER=...] [-D BUILD_TYPE=...] -P run_test.cmake
cmake_minimum_required(VERSION 3.25)

foreach(required BEAMS_BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR GENERATOR)
  if(NOT ${required})
    message(FATAL_ERROR "run_test.cmake: ${required} is not set")
  endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer)
# Fresh every time: a stale prefix or consumer cache would hide a broken install.
file(REMOVE_RECURSE ${WORK_DIR})

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "find_package test: ${what} failed (${status})")
  endif()
endfunction()

# Installing copies what the build produced; it does not rebuild the project.
run_step("installing the build tree" ${CMAKE_COMMAND} --install ${BEAMS_BUILD_DIR} --prefix ${prefix})
foreach(installed include/beams/analysis.hpp include/beams/search/scoring.hpp)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "find_package test: ${installed} was not installed")
  endif()
endforeach()

set(configure_args -S ${CONSUMER_SOURCE_DIR} -B ${consumer_build} -G ${GENERATOR}
  -D CMAKE_PREFIX_PATH=${prefix} -D EXPECTED_PREFIX=${prefix}
  -D CMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
foreach(forwarded CXX_COMPILER CXX_COMPILER_LAUNCHER BUILD_TYPE)
  if(${forwarded})
    list(APPEND configure_args -D CMAKE_${forwarded}=${${forwarded}})
  endif()
endforeach()
run_step("configuring the consumer" ${CMAKE_COMMAND} ${configure_args})
run_step("building the consumer" ${CMAKE_COMMAND} --build ${consumer_build})
run_step("running the consumer" ${consumer_build}/consumer)
