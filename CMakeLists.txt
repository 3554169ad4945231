cmake_minimum_required(VERSION 3.24)
project(ompl_infeas VERSION 0.1.0
  DESCRIPTION "OMPL planner that finds a path or proves that none exists, with a CUDA backend"
  LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(Options)
include(CudaSetup)
include(Dependencies)
include(Viewer)

add_subdirectory(ompl_infeas)
if(OMPL_INFEAS_HAVE_CUDA)
  add_subdirectory(kernels)
endif()
add_subdirectory(ompl_infeas/cli)

if(OMPL_INFEAS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(OMPL_INFEAS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(OMPL_INFEAS_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(Install)
