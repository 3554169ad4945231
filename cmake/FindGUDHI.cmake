# Finds GUDHI's headers (Debian: libgudhi-dev), used by tests and benchmarks only, as the oracle
# for the Coxeter triangulation. Defines GUDHI::GUDHI (header-only). GUDHI's headers carry no
# version number; Debian bookworm's libgudhi-dev is 3.7.1.
find_path(GUDHI_INCLUDE_DIR gudhi/Coxeter_triangulation.h)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(GUDHI REQUIRED_VARS GUDHI_INCLUDE_DIR)
if(GUDHI_FOUND AND NOT TARGET GUDHI::GUDHI)
  add_library(GUDHI::GUDHI INTERFACE IMPORTED)
  set_target_properties(GUDHI::GUDHI PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${GUDHI_INCLUDE_DIR}")
  target_link_libraries(GUDHI::GUDHI INTERFACE Eigen3::Eigen Boost::boost)
endif()
mark_as_advanced(GUDHI_INCLUDE_DIR)
