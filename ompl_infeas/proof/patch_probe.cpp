#include "ompl_infeas/proof/patch_probe.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ompl_infeas::proof
{
    namespace
    {
        bool insideUnitCube(const Eigen::VectorXd &q)
        {
            return (q.array() >= 0.0).all() && (q.array() <= 1.0).all();
        }

        // The offset along the line, in steps, of the middle of the chosen colliding run; false
        // when no probed point collides.
        bool bandMiddle(const std::vector<bool> &colliding, int half, double &middle)
        {
            const int count = static_cast<int>(colliding.size());
            int bestFirst = -1, bestLast = -1, bestGap = 0;
            for (int first = 0; first < count;)
            {
                if (!colliding[static_cast<std::size_t>(first)])
                {
                    ++first;
                    continue;
                }
                int last = first;
                while (last + 1 < count && colliding[static_cast<std::size_t>(last + 1)])
                    ++last;
                // Steps from the site (index half) to the run: 0 when the run holds it.
                const int gap = first > half ? first - half : (last < half ? half - last : 0);
                const bool better = bestFirst < 0 || gap < bestGap ||
                                    (gap == bestGap && last - first > bestLast - bestFirst);
                if (better)
                {
                    bestFirst = first;
                    bestLast = last;
                    bestGap = gap;
                }
                first = last + 1;
            }
            if (bestFirst < 0)
                return false;
            middle = 0.5 * (bestFirst + bestLast) - half;
            return true;
        }
    }  // namespace

    void probePatchTargets(PatchSites &sites, const manifold::RbfFunction &function, const UnitCollision &collides,
                           const ProbeOptions &options)
    {
        const int n = function.dimension();
        const int half = std::max(1, static_cast<int>(std::floor(options.reach / options.spacing)));
        sites.changes.assign(sites.points.size(), 0.0);
        std::vector<bool> colliding(static_cast<std::size_t>(2 * half + 1));
        Eigen::VectorXd gradient(n), q(n);
        for (std::size_t s = 0; s < sites.points.size(); ++s)
        {
            const Eigen::VectorXd &p = sites.points[s];
            double value = 0.0;
            function.valuesAndGradients(p.data(), 1, &value, gradient.data());
            const double slope = gradient.norm();
            if (!(slope > 0.0) || !std::isfinite(slope) || !std::isfinite(value))
                continue;
            const Eigen::VectorXd u = gradient / slope;
            for (int k = -half; k <= half; ++k)
            {
                q = p + (k * options.spacing) * u;
                colliding[static_cast<std::size_t>(k + half)] = !insideUnitCube(q) || collides(q);
            }
            double middle = 0.0;
            if (bandMiddle(colliding, half, middle))
                sites.changes[s] =
                    -(value + slope * std::clamp(middle * options.spacing, -options.maxMove, options.maxMove));
        }
    }
}  // namespace ompl_infeas::proof
