#include <string>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>
#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>

#include "ompl_infeas/core/config.h"
#include "ompl_infeas/core/version.h"
#include "ompl_infeas/cuda/devices.h"

using Catch::Matchers::ContainsSubstring;

// The whole project rests on OMPL's INFEASIBLE status, which first appeared in 1.6.0.
static_assert(OMPL_VERSION_VALUE >= 1006000, "OMPL >= 1.6 is required");
static_assert(ompl::base::PlannerStatus::INFEASIBLE == 9, "OMPL's INFEASIBLE status is 9");

TEST_CASE("version() is the project version", "[core][version]")
{
    CHECK(std::string(ompl_infeas::version()) == OMPL_INFEAS_VERSION);
    CHECK(OMPL_INFEAS_VERSION_MAJOR * 10000 + OMPL_INFEAS_VERSION_MINOR * 100 + OMPL_INFEAS_VERSION_PATCH > 0);
}

TEST_CASE("buildReport names the libraries it runs with", "[core][version]")
{
    const std::string report = ompl_infeas::buildReport();
    CHECK_THAT(report, ContainsSubstring(std::string("ompl_infeas ") + OMPL_INFEAS_VERSION));
    CHECK_THAT(report, ContainsSubstring(std::string("OMPL ") + OMPL_VERSION));
    CHECK_THAT(report, ContainsSubstring("NLopt 2."));
    CHECK_THAT(report, ContainsSubstring("CUDA backend: "));
}

TEST_CASE("the device query agrees with how the library was built", "[core][cuda-query]")
{
    // Runs everywhere: without a GPU it must answer "none" with a reason, never throw or abort.
    const ompl_infeas::cuda::DeviceReport report = ompl_infeas::cuda::queryDevices();
    CHECK(report.compiled == (OMPL_INFEAS_WITH_CUDA == 1));
    CHECK(ompl_infeas::cuda::available() == !report.devices.empty());
    if (report.devices.empty())
        CHECK_FALSE(report.whyNone.empty());
    for (const auto &device : report.devices)
    {
        CHECK(device.computeMajor >= 5);
        CHECK(device.totalBytes >= device.freeBytes);
    }
}
