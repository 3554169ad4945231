# Finds libsvm (Debian: libsvm-dev) and defines libsvm::libsvm and libsvm_VERSION.
find_path(LIBSVM_INCLUDE_DIR svm.h PATH_SUFFIXES libsvm)
find_library(LIBSVM_LIBRARY NAMES svm)
if(LIBSVM_INCLUDE_DIR)
  file(STRINGS "${LIBSVM_INCLUDE_DIR}/svm.h" _v REGEX "^#define LIBSVM_VERSION [0-9]+")
  string(REGEX REPLACE "^#define LIBSVM_VERSION ([0-9]+).*" "\\1" _v "${_v}")
  math(EXPR _major "${_v} / 100")
  math(EXPR _minor "${_v} % 100")
  set(libsvm_VERSION "${_major}.${_minor}")
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(libsvm
  REQUIRED_VARS LIBSVM_LIBRARY LIBSVM_INCLUDE_DIR VERSION_VAR libsvm_VERSION)
if(libsvm_FOUND AND NOT TARGET libsvm::libsvm)
  add_library(libsvm::libsvm UNKNOWN IMPORTED)
  set_target_properties(libsvm::libsvm PROPERTIES
    IMPORTED_LOCATION "${LIBSVM_LIBRARY}" INTERFACE_INCLUDE_DIRECTORIES "${LIBSVM_INCLUDE_DIR}")
endif()
mark_as_advanced(LIBSVM_INCLUDE_DIR LIBSVM_LIBRARY)
