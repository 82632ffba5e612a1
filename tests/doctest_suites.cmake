# Included by ctest (TEST_INCLUDE_FILES): one test per doctest TEST_SUITE of the test binary,
# listed from the binary itself each time ctest runs, so a new suite needs no CMake edit.
# Expects BEAMS_TEST_EXE and BEAMS_TEST_WORKDIR (set by the generated beams_test_suites.cmake).

set(beams_suites "")
set(beams_cases_outside_suites FALSE)
set(beams_listed FALSE)
if(EXISTS "${BEAMS_TEST_EXE}")
  execute_process(COMMAND "${BEAMS_TEST_EXE}" --list-test-suites --no-version --no-colors
    OUTPUT_VARIABLE listing RESULT_VARIABLE status ERROR_QUIET)
  if(status EQUAL 0)
    # doctest prints the names, one a line, between two "=====" separators; test cases outside
    # any TEST_SUITE belong to the suite "" and show as an empty line.
    string(REPLACE ";" "\\;" listing "${listing}")
    string(REPLACE "\n" ";" lines "${listing}")
    set(separators 0)
    foreach(line IN LISTS lines)
      if(line MATCHES "^=+$")
        math(EXPR separators "${separators} + 1")
      elseif(separators EQUAL 1)
        set(beams_listed TRUE)
        if(line STREQUAL "")
          set(beams_cases_outside_suites TRUE)
        else()
          list(APPEND beams_suites "${line}")
        endif()
      endif()
    endforeach()
  endif()
endif()

if(beams_listed)
  foreach(suite IN LISTS beams_suites)
    # doctest filters treat ',' as a separator and '*', '?' as wildcards: escape the comma;
    # suite names use neither wildcard.
    string(REPLACE "," "\\," filter "${suite}")
    add_test("${suite}" "${BEAMS_TEST_EXE}" "--test-suite=${filter}" --no-version)
    set_tests_properties("${suite}" PROPERTIES WORKING_DIRECTORY "${BEAMS_TEST_WORKDIR}")
  endforeach()
  if(beams_cases_outside_suites)
    # Test cases outside every TEST_SUITE: "?*" matches every non-empty suite name.
    add_test(beams_test.outside_suites "${BEAMS_TEST_EXE}" "--test-suite-exclude=?*" --no-version)
    set_tests_properties(beams_test.outside_suites PROPERTIES
      WORKING_DIRECTORY "${BEAMS_TEST_WORKDIR}")
  endif()
else()
  # Not built yet, or the listing failed: run the whole binary so ctest reports the failure
  # ("could not find executable" or the binary's own error) instead of running nothing.
  add_test(beams_test "${BEAMS_TEST_EXE}")
endif()
