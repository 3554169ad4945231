#ifndef OMPL_INFEAS_LEARNING_POCKET_SAMPLES_H
#define OMPL_INFEAS_LEARNING_POCKET_SAMPLES_H

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace ompl_infeas::learning
{
    /// \brief Where to draw configurations near a class of samples, in the unit cube of the
    /// bounds [lower, lower + width].
    struct PocketSampling
    {
        std::size_t count{0};
        /// \brief Offsets from a class row have a uniform direction and a radius log-uniform in
        /// [minRadius, maxRadius]: a thin pocket is hit by the small radii, the band of
        /// obstacles around it by the large ones.
        double minRadius{0.002};
        double maxRadius{0.05};
        std::uint64_t seed{1};
    };

    /// \brief \e sampling.count configurations, each at a random offset from a random row of
    /// \e rows (configuration coordinates); some may lie outside the bounds (they are invalid
    /// there, and the caller's check says so). Empty when \e rows is.
    std::vector<std::vector<double>> samplesNearClass(const std::vector<std::vector<double>> &rows,
                                                      const Eigen::VectorXd &lower, const Eigen::VectorXd &width,
                                                      const PocketSampling &sampling);
}  // namespace ompl_infeas::learning

#endif
