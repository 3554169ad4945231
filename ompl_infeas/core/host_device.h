#ifndef OMPL_INFEAS_CORE_HOST_DEVICE_H
#define OMPL_INFEAS_CORE_HOST_DEVICE_H

/// \file
/// \brief Marks code that the CPU backend and the CUDA kernels share.
///
/// Queries, kinematics and collision tests are written once, as inline header code tagged
/// OMPL_INFEAS_HD, so that the CPU backend is the exact reference for the GPU. Such code must not
/// allocate, throw or use the standard library beyond <cstdint>/<cmath>-level arithmetic.

#if defined(__CUDACC__)
#define OMPL_INFEAS_HD __host__ __device__
#else
#define OMPL_INFEAS_HD
#endif

#endif
