#include "ompl_infeas/learning/training_set.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "ompl_infeas/learning/unit_cloud.h"

namespace ompl_infeas::learning
{
    namespace
    {
        Eigen::VectorXd toUnit(const std::vector<double> &q, const Eigen::VectorXd &lower, const Eigen::VectorXd &width)
        {
            Eigen::VectorXd u(lower.size());
            for (Eigen::Index i = 0; i < lower.size(); ++i)
                u(i) = (q[static_cast<std::size_t>(i)] - lower(i)) / width(i);
            return u;
        }

        double squaredDistanceToNearest(const Eigen::VectorXd &u, const Eigen::MatrixXd &rows)
        {
            double best = std::numeric_limits<double>::infinity();
            for (Eigen::Index r = 0; r < rows.rows(); ++r)
                best = std::min(best, (rows.row(r).transpose() - u).squaredNorm());
            return best;
        }

        // The distance queries run against a bounded probe set: cost stays linear in the rows.
        constexpr std::size_t probeRows = 256;

        // The indices of the rows of \e cloud kept under \e cap: those nearest \e other first
        // (see TrainingCaps::nearestFirst), in increasing index order.
        std::vector<std::size_t> nearestFirst(const UnitCloud &cloud, const UnitCloud &other, std::size_t cap,
                                              double farShare)
        {
            std::vector<std::pair<double, std::size_t>> byDistance(cloud.size());
            for (std::size_t r = 0; r < cloud.size(); ++r)
                byDistance[r] = {other.nearestDistance(cloud.row(r)), r};
            std::sort(byDistance.begin(), byDistance.end());
            const auto far = static_cast<std::size_t>(std::clamp(farShare, 0.0, 1.0) * static_cast<double>(cap));
            const std::size_t near = cap - far;
            std::vector<std::size_t> picked;
            for (std::size_t r = 0; r < near; ++r)
                picked.push_back(byDistance[r].second);
            for (std::size_t k : evenlySpaced(cloud.size() - near, far))
                picked.push_back(byDistance[near + k].second);
            std::sort(picked.begin(), picked.end());
            return picked;
        }
    }  // namespace

    std::vector<std::size_t> evenlySpaced(std::size_t count, std::size_t cap)
    {
        std::vector<std::size_t> picked;
        if (cap == 0 || count == 0)
            return picked;
        const std::size_t stride = std::max<std::size_t>(1, (count + cap - 1) / cap);
        for (std::size_t k = 0; k < count; k += stride)
            picked.push_back(k);
        return picked;
    }

    TrainingSet selectTrainingSet(const std::vector<std::vector<double>> &inner,
                                  const std::vector<std::vector<double>> &outer, const Eigen::VectorXd &lower,
                                  const Eigen::VectorXd &width, const TrainingCaps &caps, std::size_t gapRows)
    {
        const Eigen::Index n = lower.size();
        TrainingSet set;
        // Both classes indexed once, and only when one of them is thinned by distance.
        std::optional<UnitCloud> innerCloud, outerCloud;
        const bool innerByDistance = (caps.nearestFirst || caps.innerBoundaryFirst) && inner.size() > caps.inner;
        const bool outerByDistance = caps.nearestFirst && outer.size() > caps.outer;
        if (!inner.empty() && !outer.empty() && (innerByDistance || outerByDistance))
        {
            innerCloud.emplace(inner, lower, width);
            outerCloud.emplace(outer, lower, width);
        }
        const double innerFar = caps.nearestFirst ? caps.farShare : caps.innerFarShare;
        const std::vector<std::size_t> innerPick = innerCloud && innerByDistance
                                                       ? nearestFirst(*innerCloud, *outerCloud, caps.inner, innerFar)
                                                       : evenlySpaced(inner.size(), caps.inner);
        set.inner.resize(static_cast<Eigen::Index>(innerPick.size()), n);
        for (std::size_t r = 0; r < innerPick.size(); ++r)
            set.inner.row(static_cast<Eigen::Index>(r)) = toUnit(inner[innerPick[r]], lower, width).transpose();
        if (outer.empty() || inner.empty())
        {
            set.outer.resize(0, n);
            return set;
        }

        const std::vector<std::size_t> outerPick =
            outerCloud && outerByDistance ? nearestFirst(*outerCloud, *innerCloud, caps.outer, caps.farShare)
                                          : evenlySpaced(outer.size(), caps.outer);
        set.outer.resize(static_cast<Eigen::Index>(outerPick.size()), n);
        for (std::size_t r = 0; r < outerPick.size(); ++r)
            set.outer.row(static_cast<Eigen::Index>(r)) = toUnit(outer[outerPick[r]], lower, width).transpose();

        Eigen::Index gapCount = 0;
        for (std::size_t k : outerPick)
            gapCount += k < gapRows ? 1 : 0;
        Eigen::MatrixXd gapOuter(gapCount, n);
        for (std::size_t r = 0, g = 0; r < outerPick.size(); ++r)
            if (outerPick[r] < gapRows)
                gapOuter.row(static_cast<Eigen::Index>(g++)) = set.outer.row(static_cast<Eigen::Index>(r));
        if (gapCount == 0)
            return set;
        const std::vector<std::size_t> probe = evenlySpaced(static_cast<std::size_t>(set.inner.rows()), probeRows);
        std::vector<double> gaps;
        gaps.reserve(probe.size());
        for (std::size_t r : probe)
            gaps.push_back(std::sqrt(squaredDistanceToNearest(set.inner.row(static_cast<Eigen::Index>(r)).transpose(), gapOuter)));
        std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2), gaps.end());
        set.medianGap = gaps[gaps.size() / 2];
        return set;
    }

    void keepRow(Eigen::MatrixXd &rows, const Eigen::VectorXd &row)
    {
        for (Eigen::Index r = 0; r < rows.rows(); ++r)
            if (rows.row(r).transpose() == row)
                return;
        rows.conservativeResize(rows.rows() + 1, row.size());
        rows.row(rows.rows() - 1) = row.transpose();
    }
}  // namespace ompl_infeas::learning
