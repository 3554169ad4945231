#include "ompl_infeas/tracing/separation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/coxeter/edge_key_check.h"
#include "ompl_infeas/coxeter/lattice_map.h"

namespace ompl_infeas::tracing
{
    namespace
    {
        template <int N>
        double valueAt(const manifold::ImplicitFunction &f, const coxeter::LatticeMap<N> &map,
                       const coxeter::Vertex<N> &v)
        {
            double x[N], value = 0.0;
            coxeter::cartesian<N>(map, v, x);
            f.values(x, 1, &value);
            return value;
        }

        // The vertex of p's simplex where M has the sign of the interpolant at p; false when the
        // interpolant is 0 at p or p cannot be located.
        template <int N>
        bool anchor(const manifold::ImplicitFunction &f, const coxeter::LatticeMap<N> &map, const Eigen::VectorXd &p,
                    coxeter::Vertex<N> &out)
        {
            double y[N + 1];
            coxeter::Vertex<N> base{};
            for (int i = 0; i < N; ++i)
            {
                double v = 0.0;
                for (int j = 0; j < N; ++j)
                    v += map.inverse[i * N + j] * (p(j) - map.offset[j]);
                if (!(std::abs(v) < coxeter::kLocateLimit))
                    return false;
                base.c[i] = static_cast<std::int32_t>(std::floor(v));
                y[i] = v - std::floor(v);
            }
            y[N] = 0.0;
            // Vertices u_0 = base, u_{j+1} = u_j + e_{order[j]}; barycentric weights from the
            // sorted fractional parts.
            int order[N];
            for (int i = 0; i < N; ++i)
                order[i] = i;
            std::sort(order, order + N, [&](int a, int b) { return y[a] > y[b]; });
            double interpolant = 0.0, previous = 1.0;
            coxeter::Vertex<N> u = base, vertices[N + 1];
            double values[N + 1];
            for (int j = 0; j <= N; ++j)
            {
                const double next = j < N ? y[order[j]] : 0.0;
                vertices[j] = u;
                values[j] = valueAt<N>(f, map, u);
                interpolant += (previous - next) * values[j];
                previous = next;
                if (j < N)
                    ++u.c[order[j]];
            }
            if (interpolant == 0.0)
                return false;
            for (int j = 0; j <= N; ++j)
                if ((values[j] > 0.0) == (interpolant > 0.0) && values[j] != 0.0)
                {
                    out = vertices[j];
                    return true;
                }
            return false;
        }

        template <int N>
        Separation count(const manifold::ImplicitFunction &f, const coxeter::CoxeterTriangulation &t,
                         const std::vector<coxeter::EdgeKey> &edges, const Eigen::VectorXd &start,
                         const Eigen::VectorXd &goal)
        {
            const coxeter::LatticeMap<N> map = t.latticeMap<N>();
            coxeter::Vertex<N> from{}, to{};
            Separation s;
            if (!anchor<N>(f, map, start, from) || !anchor<N>(f, map, goal, to))
                return s;
            long long steps = 0;
            for (int i = 0; i < N; ++i)
                steps += std::llabs(static_cast<long long>(to.c[i]) - from.c[i]);
            if (steps > kMaxSeparationSteps)
            {
                s.pathTooLong = true;
                return s;
            }
            coxeter::Vertex<N> v = from;
            if (valueAt<N>(f, map, v) == 0.0)
                return s;
            for (int i = 0; i < N; ++i)
                while (v.c[i] != to.c[i])
                {
                    const int step = to.c[i] > v.c[i] ? 1 : -1;
                    coxeter::Vertex<N> w = v;
                    w.c[i] += step;
                    coxeter::Edge<N> e{step > 0 ? v : w, static_cast<coxeter::PartMask>(1u << i)};
                    const coxeter::EdgeKey key = coxeter::packEdgeKeyOrThrow<N>(e);
                    if (std::binary_search(edges.begin(), edges.end(), key))
                        ++s.crossings;
                    if (valueAt<N>(f, map, w) == 0.0)
                        return s;  // the path touches M = 0 at a vertex: not decisive
                    v = w;
                }
            s.decided = true;
            return s;
        }
    }  // namespace

    Separation countCrossings(const manifold::ImplicitFunction &function,
                              const coxeter::CoxeterTriangulation &triangulation,
                              const std::vector<coxeter::EdgeKey> &edges, const Eigen::VectorXd &start,
                              const Eigen::VectorXd &goal)
    {
        return coxeter::dispatchDimension(triangulation.dimension(), [&](auto n) {
            return count<decltype(n)::value>(function, triangulation, edges, start, goal);
        });
    }
}  // namespace ompl_infeas::tracing
