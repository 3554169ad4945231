#include "ompl_infeas/proof/level_retrace.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ompl_infeas/proof/level_patches.h"
#include "ompl_infeas/tracing/batch_triangulation.h"
#include "ompl_infeas/tracing/separation.h"

namespace ompl_infeas::proof
{
    Eigen::VectorXd ontoZeroSet(const manifold::ImplicitFunction &function, Eigen::VectorXd u)
    {
        Eigen::VectorXd gradient(u.size());
        for (int step = 0; step < 30; ++step)
        {
            double value = 0.0;
            function.valuesAndGradients(u.data(), 1, &value, gradient.data());
            const double squared = gradient.squaredNorm();
            if (squared == 0.0 || std::abs(value) < 1e-12)
                break;
            u -= value / squared * gradient;
        }
        return u;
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
        p.patchShape = function.patchShape();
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
    InfeasibilityProof traceShiftedLevel(const InfeasibilityProof &original, double shift, unsigned threads)
    {
        const manifold::RbfFunction function = original.function();
        return traceFunction(original, function.withBias(function.bias() + shift), threads);
    }

    InfeasibilityProof traceOnFinerLattice(const InfeasibilityProof &original, double divisor, unsigned threads)
    {
        if (!std::isfinite(divisor) || divisor < 1.0)
            throw std::invalid_argument("a finer lattice's divisor must be finite and at least 1, got " +
                                        std::to_string(divisor));
        // The old points stay only as seeds: traceFunction replaces them with the new lattice's.
        InfeasibilityProof seeded = original;
        seeded.lambda /= divisor;
        seeded.matrix /= divisor;
        seeded.offset /= divisor;
        return traceFunction(seeded, original.function(), threads);
    }

    std::vector<double> failureValues(const InfeasibilityProof &proof, const FacetCertification &certification)
    {
        return patchSites(proof, certification).values;
    }
}  // namespace ompl_infeas::proof
