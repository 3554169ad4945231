#ifndef OMPL_INFEAS_CORE_VERSION_H
#define OMPL_INFEAS_CORE_VERSION_H

#include <string>

namespace ompl_infeas
{
    /// \brief This library's version, "major.minor.patch".
    const char *version();

    /// \brief Several lines naming this library, the libraries it runs with (OMPL, NLopt,
    /// Eigen, Boost, yaml-cpp, urdfdom) and the CUDA backend: compiled in or not, runtime and
    /// driver versions, and the devices visible now. Never throws for a missing GPU.
    std::string buildReport();
}  // namespace ompl_infeas

#endif
