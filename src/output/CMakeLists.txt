# The output layer: the only code that formats results (exact and decimal text, JSON, CSV,
# Markdown, the one C-header writer) and writes files, atomically. The libraries return data;
# the CLI calls this. Code includes its headers as "output/<name>.hpp": the public include
# directory is src/, so the folder name is part of every include.
add_library(beams_output
  analysis_output.cpp
  atomic_file.cpp
  c_header.cpp
  candidates_output.cpp
  check_output.cpp
  curve_output.cpp
  decoder_output.cpp
  family_output.cpp
  field_output.cpp
  flag_names.cpp
  identification_output.cpp
  printable.cpp
  search_output.cpp
  simulate_output.cpp
  table_output.cpp
  text.cpp
  turret_output.cpp
  units_output.cpp
)
add_library(beams::output ALIAS beams_output)
target_compile_features(beams_output PUBLIC cxx_std_20)
target_include_directories(beams_output PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(beams_output PUBLIC beams::beams beams::search PRIVATE fmt::fmt)
