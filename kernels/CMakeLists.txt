# The CUDA backend: thin kernels over the shared OMPL_INFEAS_HD header code, in a static
# library of their own that libompl_infeas links privately.
add_library(ompl_infeas_kernels STATIC
  devices.cu
  key_hash.cu)
set_target_properties(ompl_infeas_kernels PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CUDA_RESOLVE_DEVICE_SYMBOLS ON
  CUDA_RUNTIME_LIBRARY Static)
target_include_directories(ompl_infeas_kernels PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ompl_infeas_kernels
  PUBLIC ompl_infeas_headers CUDA::cudart_static
  PRIVATE ompl_infeas_warnings)
target_link_libraries(ompl_infeas PRIVATE ompl_infeas_kernels)
