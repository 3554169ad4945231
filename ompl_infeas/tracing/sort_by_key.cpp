#include "ompl_infeas/tracing/sort_by_key.h"

#include <algorithm>
#include <numeric>

namespace ompl_infeas::tracing
{
    void sortByKey(std::vector<coxeter::EdgeKey> &edges, std::vector<double> &points, int dimension)
    {
        const auto n = static_cast<std::size_t>(dimension);
        std::vector<std::size_t> order(edges.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return edges[a] < edges[b]; });
        std::vector<coxeter::EdgeKey> sortedEdges(order.size());
        std::vector<double> sortedPoints(order.size() * n);
        for (std::size_t k = 0; k < order.size(); ++k)
        {
            sortedEdges[k] = edges[order[k]];
            std::copy_n(points.begin() + static_cast<std::ptrdiff_t>(order[k] * n), n,
                        sortedPoints.begin() + static_cast<std::ptrdiff_t>(k * n));
        }
        edges.swap(sortedEdges);
        points.swap(sortedPoints);
    }
}  // namespace ompl_infeas::tracing
