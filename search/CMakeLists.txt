# The search engine: candidate necklaces under receiver constraints, scores, families.
add_library(beams_search
  candidates.cpp
  check.cpp
  cliques.cpp
  export.cpp
  family.cpp
  scoring.cpp
  search.cpp
  verify.cpp
)
add_library(beams::search ALIAS beams_search)
target_compile_features(beams_search PUBLIC cxx_std_20)
target_compile_options(beams_search PRIVATE -Wall -Wextra)
target_include_directories(beams_search PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(beams_search PUBLIC beams::beams TBB::tbb Boost::graph)
