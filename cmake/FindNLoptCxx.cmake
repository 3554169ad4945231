# Finds NLopt's C++ API (Debian: libnlopt-cxx-dev) and defines NLopt::nlopt_cxx.
# Debian installs two NLoptConfig.cmake files (C and C++ builds) under one package name, so a
# plain find_package(NLopt) may pick either; we look for the C++ library itself.
find_path(NLOPTCXX_INCLUDE_DIR nlopt.hpp)
find_library(NLOPTCXX_LIBRARY NAMES nlopt_cxx)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(NLoptCxx REQUIRED_VARS NLOPTCXX_LIBRARY NLOPTCXX_INCLUDE_DIR)
if(NLoptCxx_FOUND AND NOT TARGET NLopt::nlopt_cxx)
  add_library(NLopt::nlopt_cxx UNKNOWN IMPORTED)
  set_target_properties(NLopt::nlopt_cxx PROPERTIES
    IMPORTED_LOCATION "${NLOPTCXX_LIBRARY}" INTERFACE_INCLUDE_DIRECTORIES "${NLOPTCXX_INCLUDE_DIR}")
endif()
mark_as_advanced(NLOPTCXX_INCLUDE_DIR NLOPTCXX_LIBRARY)
