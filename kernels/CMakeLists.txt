# The CUDA backend: thin kernels over the shared OMPL_INFEAS_HD header code, in a static
# library of their own that libompl_infeas links privately.
add_library(ompl_infeas_kernels STATIC
  devices.cu
  collision_checker.cu
  facet_certifier.cu
  rbf_evaluator.cu
  subdivider.cu
  tracer.cu
  tracer.cpp
  dedupe_compare.cu
  key_hash.cu
  fault_injection.cpp)
set_target_properties(ompl_infeas_kernels PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CUDA_RESOLVE_DEVICE_SYMBOLS ON
  CUDA_RUNTIME_LIBRARY Static)
target_include_directories(ompl_infeas_kernels PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ompl_infeas_kernels
  PUBLIC ompl_infeas_headers CUDA::cudart_static
  PRIVATE Eigen3::Eigen
  PRIVATE ompl_infeas_warnings)
# Whole archive: the public CUDA classes (cuda/collision_checker.h) live in the kernels library
# and nothing inside libompl_infeas references them, so a plain link would drop them.
target_link_libraries(ompl_infeas PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,ompl_infeas_kernels>")
# The CPU reference does not contract a*b+c into FMAs (x86-64 without -mfma); neither may the
# kernels, or forward kinematics would round differently and verdicts could differ at contact.
target_compile_options(ompl_infeas_kernels PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--fmad=false>)
