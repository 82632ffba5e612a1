# libFuzzer harnesses (configure with clang++ and -DBEAMS_FUZZ=ON; scripts/fuzz.sh runs them).
# The libraries are built with -fsanitize=fuzzer-no-link,address,undefined by the top level.
set(BEAMS_FUZZ_HARNESSES rational code limits json engine candidates family observed identification)
foreach(harness IN LISTS BEAMS_FUZZ_HARNESSES)
  add_executable(fuzz_${harness} ${harness}_fuzz.cpp)
  target_include_directories(fuzz_${harness} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(fuzz_${harness} PRIVATE beams::beams beams::search)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
