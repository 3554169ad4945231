#ifndef OMPL_INFEAS_LEARNING_INNER_SIDE_H
#define OMPL_INFEAS_LEARNING_INNER_SIDE_H

#include <vector>

#include <Eigen/Core>

namespace ompl_infeas::learning
{
    /// \brief The spread of a set of configurations: their mean squared distance to their
    /// centroid in the unit cube of the bounds [lower, lower + width] (the trace of their
    /// covariance). 0 for fewer than two rows.
    double unitSpread(const std::vector<std::vector<double>> &rows, const Eigen::VectorXd &lower,
                      const Eigen::VectorXd &width);

    /// \brief Whether the start's roadmap component, not the goal's, is the inner class: the one
    /// whose milestones spread less (unitSpread), ties to the fewer milestones, then the start.
    ///
    /// The spread, not the milestone count, because the count follows where samples were drawn:
    /// the pocket sampler (inner_samples) and the manifold points handed back crowd the pocket,
    /// and on ur5_6dof_ball the goal's pocket outgrew the start's component by count; the inner
    /// class flipped to the start, whose surface filled the trace's cap every cycle.
    bool startIsInner(const std::vector<std::vector<double>> &startSide,
                      const std::vector<std::vector<double>> &goalSide, const Eigen::VectorXd &lower,
                      const Eigen::VectorXd &width);
}  // namespace ompl_infeas::learning

#endif
