# Decides whether the CUDA backend is built. Sets OMPL_INFEAS_HAVE_CUDA.
#
# AUTO enables CUDA when nvcc is found (on PATH, in $CUDA_PATH/$CUDA_HOME, or /usr/local/cuda);
# ON requires it; OFF builds the CPU-only library, whose public API is the same.

set(OMPL_INFEAS_HAVE_CUDA OFF)
if(NOT OMPL_INFEAS_CUDA STREQUAL "OFF")
  if(NOT CMAKE_CUDA_COMPILER AND NOT DEFINED ENV{CUDACXX})
    find_program(OMPL_INFEAS_NVCC nvcc
      HINTS ENV CUDA_PATH ENV CUDA_HOME PATH_SUFFIXES bin
      PATHS /usr/local/cuda/bin)
    if(OMPL_INFEAS_NVCC)
      set(CMAKE_CUDA_COMPILER "${OMPL_INFEAS_NVCC}" CACHE FILEPATH "CUDA compiler")
    endif()
  endif()
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      # With a GPU here, build for it alone; without one, cover Ampere, Ada and Hopper
      # (the H100 we test on is sm_90). Override with -DCMAKE_CUDA_ARCHITECTURES=...
      execute_process(COMMAND nvidia-smi -L RESULT_VARIABLE _smi OUTPUT_QUIET ERROR_QUIET)
      if(_smi EQUAL 0)
        set(CMAKE_CUDA_ARCHITECTURES native)
      else()
        set(CMAKE_CUDA_ARCHITECTURES 80 86 89 90)
      endif()
    endif()
    enable_language(CUDA)
    set(CMAKE_CUDA_STANDARD 17)
    set(CMAKE_CUDA_STANDARD_REQUIRED ON)
    find_package(CUDAToolkit REQUIRED)
    set(OMPL_INFEAS_HAVE_CUDA ON)
    message(STATUS "ompl_infeas: CUDA backend ON (nvcc ${CMAKE_CUDA_COMPILER_VERSION}, architectures ${CMAKE_CUDA_ARCHITECTURES})")
  elseif(OMPL_INFEAS_CUDA STREQUAL "ON")
    message(FATAL_ERROR "OMPL_INFEAS_CUDA=ON but no CUDA compiler was found: install the CUDA "
      "toolkit, put nvcc on PATH or set CMAKE_CUDA_COMPILER; or configure with OMPL_INFEAS_CUDA=OFF")
  else()
    message(STATUS "ompl_infeas: CUDA backend OFF (no nvcc found; OMPL_INFEAS_CUDA=AUTO)")
  endif()
else()
  message(STATUS "ompl_infeas: CUDA backend OFF (OMPL_INFEAS_CUDA=OFF)")
endif()
