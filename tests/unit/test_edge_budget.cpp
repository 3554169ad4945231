// The edge budget's pilot predicts how many edges a finer trace finds, and coarsens the scale
// only when the prediction exceeds the budget.
#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/coxeter/coxeter_triangulation.h"
#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/tracing/edge_budget.h"
#include "ompl_infeas/tracing/manifold_tracer.h"
#include "tracing_test_support.h"

using namespace ompl_infeas;

namespace
{
    std::size_t edgesAt(const manifold::ImplicitFunction &f, const Eigen::MatrixXd &seeds, double lambda, int n)
    {
        const auto t = coxeter::CoxeterTriangulation::coxeter(n, lambda, Eigen::VectorXd::Constant(n, 0.013));
        return tracing::traceManifold(f, t, seeds, tracing_test::box(n, 2.0)).edges.size();
    }
}  // namespace

TEST_CASE("the pilot's prediction of a finer trace's edges is within a factor of 1.5", "[tracing][budget]")
{
    for (int n = 2; n <= 4; ++n)
    {
        INFO("n = " << n);
        const manifold::SphereFunction sphere(Eigen::VectorXd::Zero(n), 1.0);
        const Eigen::MatrixXd seeds = tracing_test::raySeeds(sphere, 4, 2.0, 7);
        const double pilot = 0.4, wanted = n == 4 ? 0.1 : 0.05;
        const auto choice = tracing::lambdaWithinEdgeBudget(sphere, seeds, tracing_test::box(n, 2.0), wanted,
                                                            1'000'000'000, pilot, Eigen::VectorXd::Zero(n), {});
        CHECK(choice.lambda == wanted);  // far within the budget: the wanted scale
        CHECK_FALSE(choice.pilotTruncated);
        REQUIRE(choice.pilotEdges > 0);
        const double actual = static_cast<double>(edgesAt(sphere, seeds, wanted, n));
        INFO("expected " << choice.expectedEdges << ", traced " << actual);
        CHECK(choice.expectedEdges > actual / 1.5);
        CHECK(choice.expectedEdges < actual * 1.5);
    }
}

TEST_CASE("a budget the wanted scale would exceed coarsens the scale to about the budget", "[tracing][budget]")
{
    const int n = 4;
    const manifold::SphereFunction sphere(Eigen::VectorXd::Zero(n), 1.0);
    const Eigen::MatrixXd seeds = tracing_test::raySeeds(sphere, 4, 2.0, 11);
    const std::size_t full = edgesAt(sphere, seeds, 0.08, n);
    const std::size_t budget = full / 8;
    const auto choice = tracing::lambdaWithinEdgeBudget(sphere, seeds, tracing_test::box(n, 2.0), 0.08, budget, 0.4,
                                                        Eigen::VectorXd::Zero(n), {});
    INFO("budget " << budget << ", lambda " << choice.lambda);
    CHECK(choice.lambda > 0.08 * 1.6);  // 8x fewer edges in 3 surface dimensions: about 2x coarser
    CHECK(choice.lambda < 0.4);
    const double traced = static_cast<double>(edgesAt(sphere, seeds, choice.lambda, n));
    CHECK(traced < 1.5 * static_cast<double>(budget));
    CHECK(traced > static_cast<double>(budget) / 1.5);
}

TEST_CASE("no pilot when the wanted scale is as coarse as the pilot's; bad arguments are refused",
          "[tracing][budget]")
{
    const manifold::SphereFunction sphere(Eigen::VectorXd::Zero(3), 1.0);
    const Eigen::MatrixXd seeds = tracing_test::raySeeds(sphere, 2, 2.0, 3);
    const auto choice =
        tracing::lambdaWithinEdgeBudget(sphere, seeds, tracing_test::box(3, 2.0), 0.5, 10, 0.4, Eigen::VectorXd::Zero(3), {});
    CHECK(choice.lambda == 0.5);
    CHECK(choice.pilotEdges == 0);
    CHECK_THROWS_AS(tracing::lambdaWithinEdgeBudget(sphere, seeds, tracing_test::box(3, 2.0), 0.1, 0, 0.4,
                                                    Eigen::VectorXd::Zero(3), {}),
                    std::invalid_argument);
    tracing::TracingOptions stopped;
    stopped.shouldStop = [] { return true; };
    CHECK(tracing::lambdaWithinEdgeBudget(sphere, seeds, tracing_test::box(3, 2.0), 0.1, 10, 0.4,
                                          Eigen::VectorXd::Zero(3), stopped)
              .lambda == 0.1);
}
