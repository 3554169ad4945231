#include "ompl_infeas/core/version.h"

#include <sstream>

#include <Eigen/Core>
#include <boost/version.hpp>
#include <nlopt.hpp>
#include <ompl/config.h>

#include "ompl_infeas/core/config.h"
#include "ompl_infeas/cuda/devices.h"

namespace ompl_infeas
{
    const char *version()
    {
        return OMPL_INFEAS_VERSION;
    }

    namespace
    {
        std::string cudaVersion(int v)
        {
            if (v <= 0)
                return "unknown";
            return std::to_string(v / 1000) + "." + std::to_string((v % 1000) / 10);
        }

        void reportCuda(std::ostream &out)
        {
            const cuda::DeviceReport report = cuda::queryDevices();
            if (!report.compiled)
            {
                out << "CUDA backend: not compiled in (" << report.whyNone << ")\n";
                return;
            }
            out << "CUDA backend: compiled for sm " << OMPL_INFEAS_CUDA_ARCHITECTURES << "; runtime "
                << cudaVersion(report.runtimeVersion) << ", driver " << cudaVersion(report.driverVersion)
                << "\n";
            if (report.devices.empty())
                out << "CUDA devices: none (" << report.whyNone << "); the CPU backend will be used\n";
            for (const cuda::DeviceInfo &d : report.devices)
                out << "CUDA device " << d.index << ": " << d.name << ", sm_" << d.computeMajor << d.computeMinor
                    << ", " << d.multiprocessors << " SMs, " << (d.freeBytes >> 20) << " of " << (d.totalBytes >> 20)
                    << " MiB free\n";
        }
    }  // namespace

    std::string buildReport()
    {
        std::ostringstream out;
        int nloptMajor = 0, nloptMinor = 0, nloptBugfix = 0;
        nlopt::version(nloptMajor, nloptMinor, nloptBugfix);
        out << "ompl_infeas " << OMPL_INFEAS_VERSION << "\n"
            << "OMPL " << OMPL_VERSION << " (PlannerStatus::INFEASIBLE available)\n"
            << "NLopt " << nloptMajor << "." << nloptMinor << "." << nloptBugfix << "\n"
            << "Eigen " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION << "\n"
            << "Boost " << BOOST_VERSION / 100000 << "." << BOOST_VERSION / 100 % 1000 << "." << BOOST_VERSION % 100
            << "\n"
            << "yaml-cpp " << OMPL_INFEAS_BUILT_WITH_YAML_CPP << ", urdfdom " << OMPL_INFEAS_BUILT_WITH_URDFDOM
            << " (versions built against)\n";
        reportCuda(out);
        return out.str();
    }
}  // namespace ompl_infeas
