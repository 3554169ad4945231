#ifndef OMPL_INFEAS_LEARNING_INNER_SIDE_H
#define OMPL_INFEAS_LEARNING_INNER_SIDE_H

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ompl_infeas::learning
{
    /// \brief How the inner class (label +1) is chosen between the start's and the goal's
    /// roadmap components (the planner's inner_class parameter).
    enum class InnerClassRule
    {
        Fewer,   ///< the component with fewer milestones, ties to the start (the default)
        Spread,  ///< the one whose milestones spread less (unitSpread), ties to Fewer
        Start,   ///< always the start's
        Goal     ///< always the goal's
    };

    /// \brief The rule named "fewer", "spread", "start" or "goal"; nothing for any other name.
    std::optional<InnerClassRule> innerClassRule(const std::string &name);

    /// \brief The name of a rule, as innerClassRule reads it.
    std::string innerClassRuleName(InnerClassRule rule);

    /// \brief The spread of a set of configurations: their mean squared distance to their
    /// centroid in the unit cube of the bounds [lower, lower + width] (the trace of their
    /// covariance). 0 for fewer than two rows.
    double unitSpread(const std::vector<std::vector<double>> &rows, const Eigen::VectorXd &lower,
                      const Eigen::VectorXd &width);

    /// \brief Whether the start's roadmap component, not the goal's, is the inner class under
    /// a rule (docs/planner.md, "Which component is inner", says why Fewer is the default).
    bool startIsInner(InnerClassRule rule, const std::vector<std::vector<double>> &startSide,
                      const std::vector<std::vector<double>> &goalSide, const Eigen::VectorXd &lower,
                      const Eigen::VectorXd &width);
}  // namespace ompl_infeas::learning

#endif
