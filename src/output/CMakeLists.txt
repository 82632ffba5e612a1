# The output layer of the command line: files written safely (and, later, the text, JSON, CSV,
# Markdown and C-header writers). Code includes its headers as "output/<name>.hpp": the public
# include directory is src/, so the folder name is part of every include.
add_library(beams_output
  atomic_file.cpp
  printable.cpp
)
add_library(beams::output ALIAS beams_output)
target_compile_features(beams_output PUBLIC cxx_std_20)

target_include_directories(beams_output PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(beams_output PUBLIC beams::beams)
