# The search engine: candidate necklaces under receiver constraints, scores, families.
add_library(beams_search
  candidates.cpp
  check.cpp
  cliques.cpp
  family.cpp
  fast_score.cpp
  identified.cpp
  scoring.cpp
  search.cpp
  verify.cpp
)
add_library(beams::search ALIAS beams_search)
target_compile_features(beams_search PUBLIC cxx_std_20)
set_target_properties(beams_search PROPERTIES EXPORT_NAME search)
target_include_directories(beams_search PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The search headers need only the core library; oneTBB, fmt and Boost.Graph stay inside the
# implementation.
target_link_libraries(beams_search PUBLIC beams::beams PRIVATE TBB::tbb fmt::fmt Boost::graph)
# The core library's internal headers (src/parallel.hpp), not installed.
target_include_directories(beams_search PRIVATE ${PROJECT_SOURCE_DIR}/src)
# GCC's -O2 vectorizes only loops without a scalar remainder (its very cheap cost model);
# the graph's vertex-set loops (a row's words ORed, ANDed and scanned) need the dynamic one.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(beams_search PRIVATE -fvect-cost-model=dynamic)
endif()
