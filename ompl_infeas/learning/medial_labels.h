#ifndef OMPL_INFEAS_LEARNING_MEDIAL_LABELS_H
#define OMPL_INFEAS_LEARNING_MEDIAL_LABELS_H

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace ompl_infeas::learning
{
    /// \brief For each colliding configuration, 1 when its nearest free sample (Euclidean, in
    /// the unit cube of the bounds [lower, lower + width]) is one of \e innerFree, else 0 (ties
    /// go to the outer class).
    ///
    /// Why: a proof surface must lie in the obstacle region between the inner component and the
    /// rest of the free space. Labelled outer, as in the paper, the colliding samples pull the
    /// SVM's boundary onto the inner component's own edge, where about half of the traced points
    /// are free however many cycles run (the UR5 cup scenes never converged that way). Split by
    /// their nearest free sample, they put the boundary on the medial surface of the obstacle
    /// band, as far from free space on both sides as the samples allow.
    std::vector<std::uint8_t> nearerToInner(const std::vector<std::vector<double>> &colliding,
                                            const std::vector<std::vector<double>> &innerFree,
                                            const std::vector<std::vector<double>> &outerFree,
                                            const Eigen::VectorXd &lower, const Eigen::VectorXd &width);
}  // namespace ompl_infeas::learning

#endif
