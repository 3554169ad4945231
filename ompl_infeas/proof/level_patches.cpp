#include "ompl_infeas/proof/level_patches.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Cholesky>

#include "ompl_infeas/proof/level_retrace.h"
#include "ompl_infeas/tracing/batch_triangulation.h"
#include "ompl_infeas/tracing/separation.h"

namespace ompl_infeas::proof
{
    PatchSites patchSites(const InfeasibilityProof &proof, const FacetCertification &certification)
    {
        const manifold::RbfFunction function = proof.function();
        PatchSites sites;
        for (const auto *examples : {&certification.freeExamples, &certification.uncertifiedExamples})
            for (const Eigen::VectorXd &q : *examples)
            {
                sites.points.push_back(proof.toUnit(q));
                sites.values.push_back(function.value(sites.points.back()));
            }
        return sites;
    }

    manifold::RbfFunction addPatches(const manifold::RbfFunction &function, const PatchSites &sites,
                                     const PatchOptions &options)
    {
        std::vector<std::size_t> order;
        for (std::size_t s = 0; s < sites.values.size(); ++s)
            if (sites.values[s] != 0.0 && std::isfinite(sites.values[s]))
                order.push_back(s);
        // The deepest failures first: each places a patch unless one lies within the spacing.
        std::stable_sort(order.begin(), order.end(), [&sites](std::size_t a, std::size_t b) {
            return std::abs(sites.values[a]) > std::abs(sites.values[b]);
        });
        const double apart = options.spacing * options.halfWidth;
        std::vector<std::size_t> centres;
        for (const std::size_t s : order)
        {
            const bool near = std::any_of(centres.begin(), centres.end(), [&](std::size_t c) {
                return (sites.points[c] - sites.points[s]).norm() < apart;
            });
            if (!near)
                centres.push_back(s);
        }
        if (centres.empty())
            return function;
        const auto m = static_cast<Eigen::Index>(centres.size());
        const int n = function.dimension();
        const double patchGamma = std::log(2.0) / (options.halfWidth * options.halfWidth);
        Eigen::MatrixXd at(m, n), kernel(m, m);
        Eigen::VectorXd change(m);
        for (Eigen::Index i = 0; i < m; ++i)
        {
            at.row(i) = sites.points[centres[static_cast<std::size_t>(i)]].transpose();
            change(i) = options.step * sites.values[centres[static_cast<std::size_t>(i)]];
        }
        for (Eigen::Index i = 0; i < m; ++i)
            for (Eigen::Index j = 0; j < m; ++j)
                kernel(i, j) = std::exp(-patchGamma * (at.row(i) - at.row(j)).squaredNorm());
        // A Gaussian kernel matrix of distinct points is positive definite; the centres are
        // spaced, so it is well conditioned too. If rounding says otherwise, each bump alone.
        const Eigen::LLT<Eigen::MatrixXd> llt(kernel);
        Eigen::VectorXd coefficients = llt.info() == Eigen::Success ? Eigen::VectorXd(llt.solve(change)) : change;
        if (!coefficients.allFinite())
            coefficients = change;
        return function.withPatches(at, coefficients, patchGamma);
    }

    InfeasibilityProof traceFunction(const InfeasibilityProof &original, const manifold::RbfFunction &function,
                                     unsigned threads)
    {
        InfeasibilityProof p = original;
        p.level = "vertices";
        p.bias = function.bias();
        p.patchCentres = function.patchCentres();
        p.patchCoefficients = function.patchCoefficients();
        p.patchGamma = function.patchGamma();
        const int n = p.dimension;
        // A few thousand seeds spread over the old surface reach every component of the new one
        // that lies near it; batch triangulation's closure finds the rest of each.
        const std::size_t stride = std::max<std::size_t>(1, original.edges.size() / 4000);
        Eigen::MatrixXd seeds((original.edges.size() + stride - 1) / stride, n);
        Eigen::Index row = 0;
        for (std::size_t e = 0; e < original.edges.size(); e += stride)
            seeds.row(row++) =
                ontoZeroSet(function, Eigen::Map<const Eigen::VectorXd>(&original.points[e * n], n)).transpose();
        tracing::TracingOptions tracing;
        tracing.threads = threads;
        tracing::BatchOptions batch;
        batch.k = p.k;
        batch.threads = threads;
        const tracing::BoundsBox unit{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n)};
        const coxeter::CoxeterTriangulation fine = p.triangulation();
        const tracing::BatchTriangulation traced = tracing::batchTriangulate(function, fine, seeds, unit, tracing, batch);
        p.edges = traced.fine.edges;
        p.points = traced.fine.points;
        const Eigen::VectorXd startUnit = p.toUnit(p.start), goalUnit = p.toUnit(p.goal);
        p.valueAtStart = function.value(startUnit);
        p.valueAtGoal = function.value(goalUnit);
        p.crossings = tracing::countCrossings(function, fine, p.edges, startUnit, goalUnit).crossings;
        return p;
    }
}  // namespace ompl_infeas::proof
