# A user's project: finds the installed beams package and links its two libraries.
cmake_minimum_required(VERSION 3.25)
project(beams_consumer LANGUAGES CXX)

find_package(beams 0.1 REQUIRED)

# The package must come from the prefix under test, not from a build tree or a registry.
if(DEFINED EXPECTED_PREFIX)
  file(REAL_PATH "${beams_DIR}" found)
  file(REAL_PATH "${EXPECTED_PREFIX}" expected)
  string(FIND "${found}" "${expected}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "beams found at ${found}, not under the test prefix ${expected}")
  endif()
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE beams::beams beams::search)
# The installed headers are not system headers here, so they must compile warning-free.
set_target_properties(consumer PROPERTIES NO_SYSTEM_FROM_IMPORTED ON)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(consumer PRIVATE -Wall -Wextra -Wshadow -Werror)
endif()
