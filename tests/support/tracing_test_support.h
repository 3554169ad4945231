// Test functions and GUDHI's tracer run on our functions, for the tracing tests and benchmark.
#ifndef OMPL_INFEAS_TESTS_TRACING_TEST_SUPPORT_H
#define OMPL_INFEAS_TESTS_TRACING_TEST_SUPPORT_H

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <gudhi/Coxeter_triangulation.h>
#include <gudhi/Implicit_manifold_intersection_oracle.h>
#include <gudhi/Manifold_tracing.h>

#include "coxeter_test_support.h"
#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/tracing/manifold_tracer.h"

namespace tracing_test
{
    using namespace ompl_infeas;

    // Our function, seen through GUDHI's function interface (amb_d, cod_d, seed, operator()).
    class GudhiFunction
    {
    public:
        explicit GudhiFunction(const manifold::ImplicitFunction &f) : f_(&f)
        {
        }
        std::size_t amb_d() const
        {
            return static_cast<std::size_t>(f_->dimension());
        }
        std::size_t cod_d() const
        {
            return 1;
        }
        Eigen::VectorXd seed() const
        {
            return Eigen::VectorXd::Zero(f_->dimension());
        }
        Eigen::VectorXd operator()(const Eigen::VectorXd &p) const
        {
            return Eigen::VectorXd::Constant(1, f_->value(p));
        }

    private:
        const manifold::ImplicitFunction *f_;
    };

    struct GudhiTrace
    {
        std::vector<coxeter::EdgeKey> edges;  // sorted
        std::vector<double> points;           // in the order of edges
    };

    template <int N>
    GudhiTrace gudhiTrace(const manifold::ImplicitFunction &f,
                          const Gudhi::coxeter_triangulation::Coxeter_triangulation<> &cox,
                          const Eigen::MatrixXd &seeds)
    {
        using namespace Gudhi::coxeter_triangulation;
        std::vector<Eigen::VectorXd> seedList;
        for (Eigen::Index r = 0; r < seeds.rows(); ++r)
            seedList.push_back(seeds.row(r).transpose());
        Implicit_manifold_intersection_oracle<GudhiFunction> oracle{GudhiFunction(f)};
        Manifold_tracing<Coxeter_triangulation<>>::Out_simplex_map out;
        manifold_tracing_algorithm(seedList, cox, oracle, out);
        std::vector<std::pair<coxeter::EdgeKey, Eigen::VectorXd>> rows;
        for (const auto &entry : out)
        {
            const coxeter::Simplex<N> s = coxeter_test::fromGudhi<N>(entry.first);
            coxeter::EdgeKey k{};
            coxeter::packEdgeKey<N>(coxeter::Edge<N>{s.base, s.parts[0]}, k);
            rows.emplace_back(k, entry.second);
        }
        std::sort(rows.begin(), rows.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
        GudhiTrace trace;
        for (const auto &r : rows)
        {
            trace.edges.push_back(r.first);
            trace.points.insert(trace.points.end(), r.second.data(), r.second.data() + N);
        }
        return trace;
    }

    // A 200-centre RBF sum whose zero set is a closed, lumpy surface around the origin:
    // positive weights near the origin, negative ones farther out, negative bias.
    inline manifold::RbfFunction lumpyRbf(int n, int centres, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::normal_distribution<double> normal(0.0, 1.0);
        Eigen::MatrixXd x(centres, n);
        Eigen::VectorXd a(centres);
        for (int s = 0; s < centres; ++s)
        {
            const bool inner = s % 2 == 0;
            for (int i = 0; i < n; ++i)
                x(s, i) = (inner ? 0.35 : 0.9) * normal(rng);
            a(s) = inner ? 0.08 : -0.03;
        }
        return manifold::RbfFunction(x, a, 1.5, -0.25);
    }

    // Points on M = 0 found by bisection along a few rays from the origin (M at the origin and
    // at distance \e far must differ in sign).
    inline Eigen::MatrixXd raySeeds(const manifold::ImplicitFunction &f, int count, double far, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::normal_distribution<double> normal(0.0, 1.0);
        const int n = f.dimension();
        const bool originPositive = f.value(Eigen::VectorXd::Zero(n)) > 0.0;
        Eigen::MatrixXd seeds(count, n);
        for (int k = 0; k < count; ++k)
        {
            Eigen::VectorXd d(n);
            for (int i = 0; i < n; ++i)
                d(i) = normal(rng);
            d.normalize();
            double lo = 0.0, hi = far;
            for (int it = 0; it < 60; ++it)
            {
                const double mid = 0.5 * (lo + hi);
                ((f.value(mid * d) > 0.0) == originPositive ? lo : hi) = mid;
            }
            seeds.row(k) = (0.5 * (lo + hi) * d).transpose();
        }
        return seeds;
    }

    inline tracing::BoundsBox box(int n, double halfWidth)
    {
        return tracing::BoundsBox{Eigen::VectorXd::Constant(n, -halfWidth), Eigen::VectorXd::Constant(n, halfWidth)};
    }
}  // namespace tracing_test

#endif
