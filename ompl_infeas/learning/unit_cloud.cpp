#include "ompl_infeas/learning/unit_cloud.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace ompl_infeas::learning
{
    namespace
    {
        constexpr std::uint32_t leafRows = 16;
    }

    UnitCloud::UnitCloud(const std::vector<std::vector<double>> &rows, const Eigen::VectorXd &lower,
                         const Eigen::VectorXd &width)
      : n_(static_cast<int>(lower.size())), count_(rows.size())
    {
        if (rows.size() >= std::numeric_limits<std::uint32_t>::max())
            throw std::length_error("UnitCloud: more than 2^32 - 1 rows");
        const auto n = static_cast<std::size_t>(n_);
        coordinates_.resize(rows.size() * n);
        for (std::size_t r = 0; r < rows.size(); ++r)
            for (std::size_t i = 0; i < n; ++i)
            {
                const auto e = static_cast<Eigen::Index>(i);
                coordinates_[r * n + i] = (rows[r][i] - lower(e)) / width(e);
            }
        order_.resize(rows.size());
        std::iota(order_.begin(), order_.end(), 0u);
        if (!rows.empty())
            build(0, static_cast<std::uint32_t>(rows.size()), 64);
    }

    // Splits at the median of the widest axis; returns the node's index.
    std::uint32_t UnitCloud::build(std::uint32_t begin, std::uint32_t end, int depthLeft)
    {
        const auto index = static_cast<std::uint32_t>(nodes_.size());
        nodes_.push_back(Node{begin, end, -1, 0.0, 0, 0});
        if (end - begin <= leafRows || depthLeft == 0)
            return index;
        int axis = 0;
        double widest = -1.0;
        for (int i = 0; i < n_; ++i)
        {
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (std::uint32_t k = begin; k < end; ++k)
            {
                const double v = row(order_[k])[i];
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
            if (hi - lo > widest)
            {
                widest = hi - lo;
                axis = i;
            }
        }
        if (widest <= 0.0)
            return index;  // all rows equal: a leaf
        const std::uint32_t middle = begin + (end - begin) / 2;
        std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                         [&](std::uint32_t a, std::uint32_t b) { return row(a)[axis] < row(b)[axis]; });
        const double split = row(order_[middle])[axis];
        const std::uint32_t left = build(begin, middle, depthLeft - 1);
        const std::uint32_t right = build(middle, end, depthLeft - 1);
        nodes_[index].axis = axis;
        nodes_[index].split = split;
        nodes_[index].left = left;
        nodes_[index].right = right;
        return index;
    }

    void UnitCloud::search(std::uint32_t node, const double *q, double &best) const
    {
        const Node &d = nodes_[node];
        if (d.axis < 0)
        {
            for (std::uint32_t k = d.begin; k < d.end; ++k)
            {
                const double *p = row(order_[k]);
                double sum = 0.0;
                for (int i = 0; i < n_ && sum < best; ++i)
                {
                    const double x = p[i] - q[i];
                    sum += x * x;
                }
                best = std::min(best, sum);
            }
            return;
        }
        // Left holds rows <= split, right rows >= split on the axis: the near side first, the
        // far side only if the splitting plane is closer than the best so far.
        const double gap = q[d.axis] - d.split;
        const std::uint32_t nearSide = gap < 0.0 ? d.left : d.right, farSide = gap < 0.0 ? d.right : d.left;
        search(nearSide, q, best);
        if (gap * gap < best)
            search(farSide, q, best);
    }

    double UnitCloud::nearestDistance(const double *q) const
    {
        if (count_ == 0)
            return std::numeric_limits<double>::infinity();
        double best = std::numeric_limits<double>::infinity();
        search(0, q, best);
        return std::sqrt(best);
    }
}  // namespace ompl_infeas::learning
