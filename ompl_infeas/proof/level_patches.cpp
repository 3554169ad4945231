#include "ompl_infeas/proof/level_patches.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Cholesky>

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

    PatchSites sitesAsking(std::vector<Eigen::VectorXd> points, const manifold::RbfFunction &function, double change)
    {
        PatchSites sites;
        sites.points = std::move(points);
        for (const Eigen::VectorXd &u : sites.points)
            sites.values.push_back(function.value(u));
        sites.changes.assign(sites.points.size(), change);
        return sites;
    }

    PatchSites freeVertexSites(const InfeasibilityProof &proof, const ValidityFunction &isValid, double change,
                               std::size_t most)
    {
        const auto n = static_cast<std::size_t>(proof.dimension);
        std::vector<Eigen::VectorXd> free;
        for (std::size_t k = 0; k < proof.edges.size() && free.size() < most; ++k)
        {
            const double *u = proof.points.data() + k * n;
            if (isValid(proof.toConfiguration(u).data()))
                free.emplace_back(Eigen::Map<const Eigen::VectorXd>(u, proof.dimension));
        }
        return sitesAsking(std::move(free), proof.function(), change);
    }

    PatchSites stepBackSites(PatchSites sites, const manifold::RbfFunction &before, const manifold::RbfFunction &patched,
                             double share)
    {
        sites.values.resize(sites.points.size());
        sites.changes.resize(sites.points.size());
        for (std::size_t s = 0; s < sites.points.size(); ++s)
        {
            const Eigen::VectorXd &u = sites.points[s];
            sites.values[s] = patched.value(u);
            sites.changes[s] = share * (before.value(u) - sites.values[s]);
        }
        return sites;
    }

    namespace
    {
        double bump(manifold::PatchShape shape, int dimension, double patchGamma, double d2)
        {
            return shape == manifold::PatchShape::Gaussian ? std::exp(-patchGamma * d2)
                                                            : manifold::wendlandBump(patchGamma * d2, dimension, nullptr);
        }
    }  // namespace

    double patchGammaFor(manifold::PatchShape shape, int dimension, double halfWidth)
    {
        if (shape == manifold::PatchShape::Gaussian)
            return std::log(2.0) / (halfWidth * halfWidth);
        // Wendland's bump falls from 1 at t = 0 to 0 at t = 1: bisect for its half value.
        double lo = 0.0, hi = 1.0;
        for (int i = 0; i < 80; ++i)
        {
            const double mid = 0.5 * (lo + hi);
            (manifold::wendlandBump(mid * mid, dimension, nullptr) > 0.5 ? lo : hi) = mid;
        }
        const double t = 0.5 * (lo + hi);
        return (t * t) / (halfWidth * halfWidth);
    }

    manifold::RbfFunction addPatches(const manifold::RbfFunction &function, const PatchSites &sites,
                                     const PatchOptions &options)
    {
        const bool probed = !sites.changes.empty();
        const std::vector<double> &given = probed ? sites.changes : sites.values;
        if (given.size() != sites.points.size())
            throw std::invalid_argument(std::string("addPatches: sites.") + (probed ? "changes" : "values") + " has " +
                                        std::to_string(given.size()) + " entries for " +
                                        std::to_string(sites.points.size()) + " sites");
        std::vector<double> wanted(sites.points.size());
        for (std::size_t s = 0; s < wanted.size(); ++s)
            wanted[s] = probed ? sites.changes[s] : options.step * sites.values[s];
        std::vector<std::size_t> order;
        for (std::size_t s = 0; s < wanted.size(); ++s)
            if (wanted[s] != 0.0 && std::isfinite(wanted[s]))
                order.push_back(s);
        // The deepest failures first: each places a patch unless one lies within the spacing.
        std::stable_sort(order.begin(), order.end(),
                         [&wanted](std::size_t a, std::size_t b) { return std::abs(wanted[a]) > std::abs(wanted[b]); });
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
        const double patchGamma = patchGammaFor(options.shape, n, options.halfWidth);
        Eigen::MatrixXd at(m, n), kernel(m, m);
        Eigen::VectorXd change(m);
        for (Eigen::Index i = 0; i < m; ++i)
        {
            at.row(i) = sites.points[centres[static_cast<std::size_t>(i)]].transpose();
            change(i) = wanted[centres[static_cast<std::size_t>(i)]];
        }
        for (Eigen::Index i = 0; i < m; ++i)
            for (Eigen::Index j = 0; j < m; ++j)
                kernel(i, j) = bump(options.shape, n, patchGamma, (at.row(i) - at.row(j)).squaredNorm());
        // A Gaussian kernel matrix of distinct points is positive definite, and so is Wendland's
        // of the exponent function_views.h takes for the dimension; the centres are spaced, so it
        // is well conditioned too. If rounding says otherwise, each bump alone.
        const Eigen::LLT<Eigen::MatrixXd> llt(kernel);
        Eigen::VectorXd coefficients = llt.info() == Eigen::Success ? Eigen::VectorXd(llt.solve(change)) : change;
        if (!coefficients.allFinite())
            coefficients = change;
        return function.withPatches(at, coefficients, patchGamma, options.shape);
    }
}  // namespace ompl_infeas::proof
