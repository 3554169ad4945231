#ifndef OMPL_INFEAS_PLANNER_FREE_NEAR_H
#define OMPL_INFEAS_PLANNER_FREE_NEAR_H

/// \file
/// \brief Valid configurations a hair away from given ones: what the planner hands the roadmap
/// for a facet piece that certification could not cover.

#include <functional>
#include <vector>

#include <Eigen/Core>
#include <ompl/util/RandomNumbers.h>

namespace ompl_infeas::detail
{
    /// \brief For each point, the first valid configuration found at random directions around it,
    /// at distances growing from 1e-4 to 3e-3 of each bound's width (tries at each distance);
    /// points with none found go to \e without. Uncertified pieces are almost all where a surface
    /// grazes free space (benchmarks/RESULTS.md, "Several pairs at once"), and a free sample
    /// there moves the next surface off it; a colliding one does not.
    std::vector<std::vector<double>> freeNear(const std::vector<Eigen::VectorXd> &points, const Eigen::VectorXd &width,
                                              const std::function<bool(const double *)> &isValid, ompl::RNG &rng,
                                              int tries, std::vector<std::vector<double>> &without);
}  // namespace ompl_infeas::detail

#endif
