#ifndef OMPL_INFEAS_TRACING_EDGE_BUDGET_H
#define OMPL_INFEAS_TRACING_EDGE_BUDGET_H

#include <cstddef>

#include <Eigen/Core>

#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/tracing/manifold_tracer.h"

namespace ompl_infeas::tracing
{
    /// \brief What a pilot trace said about the size of a surface.
    struct EdgeBudgetChoice
    {
        /// \brief The scale to trace at: the wanted one, or coarser where that would exceed the budget.
        double lambda{0.0};
        /// \brief Intersecting edges of the last (finest) pilot trace (0 when none was needed).
        std::size_t pilotEdges{0};
        /// \brief The last pilot stopped at its edge cap: its count, and so the scale, is a lower bound.
        bool pilotTruncated{false};
        /// \brief Intersecting edges expected at \e lambda.
        double expectedEdges{0.0};
    };

    /// \brief The finest scale, no finer than \e wanted, at which tracing M = 0 from \e seeds
    /// within \e bounds is expected to find at most \e budget intersecting edges.
    ///
    /// A piece of surface of dimension n - 1 crosses about 2^(n-1) times as many edges when
    /// lambda halves. Pilot traces at wanted * 2^j, from the coarsest j with wanted * 2^j <=
    /// \e pilotLambda down to j = 1, each predict the count at \e wanted; the first that predicts
    /// more than the budget, from at least 2,000 edges (or the finest level), sets a coarser
    /// scale, else \e wanted is kept. One coarse level is not enough: a lattice coarser than the
    /// surface's features misses some of them or adds others. A pilot stops at budget / 2^(n-1)
    /// edges (a bound that already exceeds the budget), so the pilots cost about a 2^(n-1)-th of
    /// the budget at most. The lattice at scale lambda is the Coxeter triangulation with offset
    /// \e offsetPerLambda * lambda (the same fraction of a simplex at every level).
    /// options.shouldStop firing returns \e wanted.
    EdgeBudgetChoice lambdaWithinEdgeBudget(const manifold::ImplicitFunction &function, const Eigen::MatrixXd &seeds,
                                            const BoundsBox &bounds, double wanted, std::size_t budget,
                                            double pilotLambda, const Eigen::VectorXd &offsetPerLambda,
                                            TracingOptions options);
}  // namespace ompl_infeas::tracing

#endif
