# Finds every dependency and gives each an imported target. All come from Debian packages except
# OMPL >= 1.6, which scripts/build-ompl provides (pass its prefix in CMAKE_PREFIX_PATH).

find_package(ompl 1.6 CONFIG)
if(NOT ompl_FOUND)
  message(FATAL_ERROR "OMPL >= 1.6 (1.x) not found: Debian bookworm's 1.5.2 lacks "
    "PlannerStatus::INFEASIBLE. Run scripts/build-ompl and pass the prefix it prints in "
    "CMAKE_PREFIX_PATH (scripts/build does this for you).")
endif()
include(ompl_infeasOmplTarget)
message(STATUS "ompl_infeas: OMPL ${ompl_VERSION} from ${ompl_DIR}")

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp 0.6 REQUIRED CONFIG)
find_package(urdfdom REQUIRED CONFIG)
if(NOT urdfdom_VERSION)
  # urdfdom's CMake package carries no version; its pkg-config file does.
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(URDFDOM_PC QUIET urdfdom)
    set(urdfdom_VERSION "${URDFDOM_PC_VERSION}")
  endif()
endif()
find_package(NLoptCxx REQUIRED)
# Cairo draws the pictures (SVG and PNG from one drawing code); Debian: libcairo2-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(cairo REQUIRED IMPORTED_TARGET cairo)

# GUDHI (the tracer's oracle), FCL (the collision checks' oracle and baseline) and libsvm (the
# SVM solver's reference) serve the tests and benchmarks only; the library does not link them.
if(OMPL_INFEAS_BUILD_TESTS)
  find_package(Catch2 3 REQUIRED CONFIG)
endif()
if(OMPL_INFEAS_BUILD_TESTS OR OMPL_INFEAS_BUILD_BENCHMARKS)
  find_package(GUDHI REQUIRED)
  find_package(fcl 0.7 REQUIRED CONFIG)
  find_package(libsvm REQUIRED)
endif()
