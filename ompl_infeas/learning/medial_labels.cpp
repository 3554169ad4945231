#include "ompl_infeas/learning/medial_labels.h"

#include <algorithm>
#include <limits>

#include "ompl_infeas/learning/training_set.h"

namespace ompl_infeas::learning
{
    NearestFreeClass::NearestFreeClass(const std::vector<std::vector<double>> &innerFree,
                                       const std::vector<std::vector<double>> &outerFree,
                                       const Eigen::VectorXd &lower, const Eigen::VectorXd &width)
      : inner_(innerFree, lower, width), outer_(outerFree, lower, width), lower_(lower), width_(width)
    {
    }

    bool NearestFreeClass::nearerToInner(const std::vector<double> &q) const
    {
        std::vector<double> unit(static_cast<std::size_t>(lower_.size()));
        for (Eigen::Index i = 0; i < lower_.size(); ++i)
            unit[static_cast<std::size_t>(i)] = (q[static_cast<std::size_t>(i)] - lower_(i)) / width_(i);
        return inner_.nearestDistance(unit.data()) < outer_.nearestDistance(unit.data());
    }

    double NearestFreeClass::gapQuantile(double quantile, std::size_t probes) const
    {
        if (inner_.size() == 0 || outer_.size() == 0)
            return std::numeric_limits<double>::infinity();
        std::vector<double> gaps;
        for (const std::size_t r : evenlySpaced(inner_.size(), probes))
            gaps.push_back(outer_.nearestDistance(inner_.row(r)));
        const auto k = static_cast<std::size_t>(std::clamp(quantile, 0.0, 1.0) * static_cast<double>(gaps.size() - 1));
        std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(k), gaps.end());
        return gaps[k];
    }
}  // namespace ompl_infeas::learning
