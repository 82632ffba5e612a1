# Installs the libraries, the public headers, the tool and the package files that let another
# CMake project write find_package(beams) and link beams::beams and beams::search.
#
# What a consumer gets, and why:
# - PUBLIC: Boost headers (include/beams/rational.hpp exposes boost::multiprecision) and C++20.
# - PRIVATE: fmt, oneTBB and Boost.Graph; no public header includes them. The libraries are
#   static by default, so the linker still needs fmt and TBB: the exported targets carry them
#   as link-only dependencies and beamsConfig.cmake finds them (find_dependency).
# - Not installed: headers beside the sources (src/, search/*.hpp, src/output/): they are not
#   part of the contract, which is exactly include/beams/.
include(CMakePackageConfigHelpers)

set(BEAMS_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/beams CACHE STRING
    "Where beamsConfig.cmake is installed, relative to the prefix")

install(TARGETS beams beams_search EXPORT beams_targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS beams-design RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/beams
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")

install(EXPORT beams_targets
  NAMESPACE beams::
  FILE beamsTargets.cmake
  DESTINATION ${BEAMS_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/beamsConfig.cmake.in
  ${PROJECT_BINARY_DIR}/beamsConfig.cmake
  INSTALL_DESTINATION ${BEAMS_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the interface, so only the same minor version matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/beamsConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/beamsConfig.cmake ${PROJECT_BINARY_DIR}/beamsConfigVersion.cmake
  DESTINATION ${BEAMS_INSTALL_CMAKEDIR})
