#include "ompl_infeas/learning/medial_labels.h"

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
}  // namespace ompl_infeas::learning
