# Build-wide options and compiler settings.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Installed binaries find libompl_infeas beside them and OMPL where it was found (our cached
# build lives outside the system's library paths).
include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

option(BUILD_SHARED_LIBS "Build libompl_infeas as a shared library" ON)
option(OMPL_INFEAS_BUILD_TESTS "Build the test suite" ON)
option(OMPL_INFEAS_BUILD_BENCHMARKS "Build the benchmarks (need FCL)" ON)
option(OMPL_INFEAS_WERROR "Treat compiler warnings as errors" OFF)
option(OMPL_INFEAS_FUZZ "Build the libFuzzer targets (clang; everything under ASan and UBSan)" OFF)
if(OMPL_INFEAS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OMPL_INFEAS_FUZZ needs clang (libFuzzer); the compiler is ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz does)")
  endif()
  # Coverage for the fuzzer in every target of ours, and the sanitizers that turn silent memory
  # and undefined-behaviour bugs into reported crashes.
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fsanitize=fuzzer-no-link,address,undefined>
                      $<$<COMPILE_LANGUAGE:CXX>:-fno-sanitize-recover=undefined> -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

set(OMPL_INFEAS_CUDA AUTO CACHE STRING "CUDA backend: AUTO (when nvcc is found), ON (required) or OFF")
set_property(CACHE OMPL_INFEAS_CUDA PROPERTY STRINGS AUTO ON OFF)
string(TOUPPER "${OMPL_INFEAS_CUDA}" OMPL_INFEAS_CUDA)
if(NOT OMPL_INFEAS_CUDA MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "OMPL_INFEAS_CUDA is '${OMPL_INFEAS_CUDA}'; expected AUTO, ON or OFF")
endif()

# Warnings for our own targets only (dependencies' headers come in as SYSTEM).
add_library(ompl_infeas_warnings INTERFACE)
target_compile_options(ompl_infeas_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic>
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<BOOL:${OMPL_INFEAS_WERROR}>>:-Werror>
  $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-Wall,-Wextra>)
