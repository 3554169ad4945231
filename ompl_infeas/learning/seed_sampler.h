#ifndef OMPL_INFEAS_LEARNING_SEED_SAMPLER_H
#define OMPL_INFEAS_LEARNING_SEED_SAMPLER_H

#include <Eigen/Core>

#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/tracing/manifold_tracer.h"

namespace ompl_infeas::learning
{
    /// \brief Settings of seed sampling on M = 0.
    struct SeedOptions
    {
        /// \brief A seed is kept when |M| <= tolerance.
        double tolerance{1e-8};
        int maxEvaluations{200};
    };

    /// \brief Points on M = 0 inside the box: from each start point (one row), NLopt's SLSQP
    /// minimises M(q)^2 (analytic gradient 2 M grad M) within the box; converged points with
    /// |M| <= tolerance are returned, one row each (possibly fewer than the starts).
    Eigen::MatrixXd sampleSeeds(const manifold::ImplicitFunction &function, const Eigen::MatrixXd &starts,
                                const tracing::BoundsBox &box, const SeedOptions &options = {});
}  // namespace ompl_infeas::learning

#endif
