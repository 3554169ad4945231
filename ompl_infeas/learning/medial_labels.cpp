#include "ompl_infeas/learning/medial_labels.h"

#include "ompl_infeas/learning/unit_cloud.h"

namespace ompl_infeas::learning
{
    std::vector<std::uint8_t> nearerToInner(const std::vector<std::vector<double>> &colliding,
                                            const std::vector<std::vector<double>> &innerFree,
                                            const std::vector<std::vector<double>> &outerFree,
                                            const Eigen::VectorXd &lower, const Eigen::VectorXd &width)
    {
        std::vector<std::uint8_t> toInner(colliding.size(), 0);
        if (colliding.empty() || innerFree.empty())
            return toInner;
        const UnitCloud inner(innerFree, lower, width), outer(outerFree, lower, width);
        const UnitCloud queries(colliding, lower, width);
        for (std::size_t c = 0; c < colliding.size(); ++c)
        {
            const double *q = queries.row(c);
            toInner[c] = inner.nearestDistance(q) < outer.nearestDistance(q) ? 1 : 0;
        }
        return toInner;
    }
}  // namespace ompl_infeas::learning
