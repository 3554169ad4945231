#ifndef OMPL_INFEAS_LEARNING_MEDIAL_LABELS_H
#define OMPL_INFEAS_LEARNING_MEDIAL_LABELS_H

#include <vector>

#include <Eigen/Core>

#include "ompl_infeas/learning/unit_cloud.h"

namespace ompl_infeas::learning
{
    /// \brief Tells for a colliding configuration whether its nearest free sample (Euclidean, in
    /// the unit cube of the bounds [lower, lower + width]) is an inner one (ties go outer).
    ///
    /// Why: a proof surface must lie in the obstacle region between the inner component and the
    /// rest of the free space. Labelled outer, as in the paper, the colliding samples pull the
    /// SVM's boundary onto the inner component's own edge, where about half of the traced points
    /// are free however many cycles run (the UR5 cup scenes never converged that way). Split by
    /// their nearest free sample, they put the boundary on the medial surface of the obstacle
    /// band, as far from free space on both sides as the samples allow.
    class NearestFreeClass
    {
    public:
        /// \brief Indexes the free samples (copied: the vectors may change afterwards).
        NearestFreeClass(const std::vector<std::vector<double>> &innerFree,
                         const std::vector<std::vector<double>> &outerFree, const Eigen::VectorXd &lower,
                         const Eigen::VectorXd &width);

        /// \brief True when \e q (configuration coordinates) is nearer an inner free sample than
        /// every outer one; false without inner samples, true without outer ones.
        bool nearerToInner(const std::vector<double> &q) const;

        /// \brief The \e quantile (in [0, 1]) of the distances from the inner free samples
        /// (at most \e probes of them, evenly spread) to the nearest outer one: the width of the
        /// obstacle band between the classes where it is thinnest, for a kernel width that can
        /// bend inside it. +inf when either class is empty.
        double gapQuantile(double quantile, std::size_t probes = 512) const;

    private:
        UnitCloud inner_, outer_;
        Eigen::VectorXd lower_, width_;
    };
}  // namespace ompl_infeas::learning

#endif
