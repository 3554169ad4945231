#include "ompl_infeas/tracing/edge_budget.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "ompl_infeas/coxeter/coxeter_triangulation.h"

namespace ompl_infeas::tracing
{
    namespace
    {
        constexpr std::size_t minimumPilotEdges = 2000;
    }  // namespace

    EdgeBudgetChoice lambdaWithinEdgeBudget(const manifold::ImplicitFunction &function, const Eigen::MatrixXd &seeds,
                                            const BoundsBox &bounds, double wanted, std::size_t budget,
                                            double pilotLambda, const Eigen::VectorXd &offsetPerLambda,
                                            TracingOptions options)
    {
        if (!(wanted > 0.0) || !(pilotLambda > 0.0) || budget == 0)
            throw std::invalid_argument("lambdaWithinEdgeBudget: wanted, pilotLambda and budget must be positive");
        EdgeBudgetChoice choice;
        choice.lambda = wanted;
        const int n = function.dimension();
        const double surfaceDimension = n - 1;
        const auto total = static_cast<double>(budget);
        // Edges at scale \e at of a surface that crosses \e count edges at scale \e from.
        const auto edgesAt = [&](double from, double count, double at) {
            return count * std::pow(from / at, surfaceDimension);
        };
        // The scale at which \e count edges at \e from become the budget.
        const auto atBudget = [&](double from, double count) {
            return from * std::pow(count / total, 1.0 / surfaceDimension);
        };
        std::vector<double> levels;  // wanted * 2^j, coarsest first
        for (double lambda = 2.0 * wanted; lambda <= pilotLambda; lambda *= 2.0)
            levels.insert(levels.begin(), lambda);
        // A level that reaches this cap already predicts more than the budget at the wanted scale.
        options.maxEdges =
            std::max<std::size_t>(static_cast<std::size_t>(total / std::pow(2.0, surfaceDimension)), 1000);
        double coarserLambda = 0.0, coarserEdges = 0.0;
        for (std::size_t level = 0; level < levels.size(); ++level)
        {
            const double lambda = levels[level];
            const auto lattice = coxeter::CoxeterTriangulation::coxeter(n, lambda, offsetPerLambda * lambda);
            const TracedManifold traced = traceManifold(function, lattice, seeds, bounds, options);
            if (options.shouldStop && options.shouldStop())
                return EdgeBudgetChoice{wanted, 0, false, 0.0};
            const auto edges = static_cast<double>(traced.edges.size());
            choice.pilotEdges = traced.edges.size();
            choice.pilotTruncated = traced.truncated;
            choice.expectedEdges = edgesAt(lambda, edges, wanted);
            if (traced.truncated)
            {
                // A lower bound: at least half this level's scale; the last complete (coarser)
                // level, when there is one, says more.
                double chosen = atBudget(lambda, edges);
                if (coarserLambda > 0.0)
                    chosen = std::max(chosen, std::min(coarserLambda, atBudget(coarserLambda, coarserEdges)));
                choice.lambda = std::max(wanted, chosen);
                choice.expectedEdges = edgesAt(lambda, edges, choice.lambda);
                return choice;
            }
            // A coarse level that crosses few edges sees the surface too roughly to judge by
            // (off by a factor of 20 either way on the 5-DoF scenes); the next finer one decides.
            const bool enoughToJudge = traced.edges.size() >= minimumPilotEdges || level + 1 == levels.size();
            if (enoughToJudge && choice.expectedEdges > total)
            {
                choice.lambda = std::clamp(atBudget(lambda, edges), wanted, lambda);
                choice.expectedEdges = edgesAt(lambda, edges, choice.lambda);
                return choice;
            }
            coarserLambda = lambda;
            coarserEdges = edges;
        }
        return choice;
    }
}  // namespace ompl_infeas::tracing
