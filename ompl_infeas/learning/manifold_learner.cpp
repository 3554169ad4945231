#include "ompl_infeas/learning/manifold_learner.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "ompl_infeas/learning/smo_solver.h"

namespace ompl_infeas::learning
{
    namespace
    {
        // Exact coordinates as a key: a training row is the same configuration mapped the same
        // way every cycle, so equal points are equal bit for bit.
        std::string pointKey(const double *p, Eigen::Index n)
        {
            return std::string(reinterpret_cast<const char *>(p), static_cast<std::size_t>(n) * sizeof(double));
        }
    }  // namespace

    Eigen::VectorXd warmStartAlpha(const Eigen::MatrixXd &points, const std::vector<signed char> &labels,
                                   const manifold::RbfFunction &previous, double C)
    {
        const Eigen::Index l = points.rows(), n = points.cols();
        Eigen::VectorXd alpha = Eigen::VectorXd::Zero(l);
        const manifold::RbfView view = previous.view();
        if (view.dimension != n || view.count == 0)
            return alpha;
        std::unordered_map<std::string, double> coefficientOf;
        coefficientOf.reserve(static_cast<std::size_t>(view.count));
        for (int s = 0; s < view.count; ++s)
            coefficientOf.emplace(pointKey(view.supportVectors + static_cast<std::ptrdiff_t>(s) * n, n),
                                  view.coefficients[s]);
        const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = points;
        double positive = 0.0, negative = 0.0;
        for (Eigen::Index t = 0; t < l; ++t)
        {
            const auto found = coefficientOf.find(pointKey(rows.data() + t * n, n));
            if (found == coefficientOf.end())
                continue;
            const signed char y = labels[static_cast<std::size_t>(t)];
            if ((found->second > 0.0) != (y > 0))
                continue;  // relabelled since (its component or its nearest free sample changed)
            alpha(t) = std::min(std::abs(found->second), C);
            coefficientOf.erase(found);  // a duplicate row starts at zero
            (y > 0 ? positive : negative) += alpha(t);
        }
        // Scale the heavier class down: both sums equal, every multiplier still in [0, C].
        const double target = std::min(positive, negative);
        for (Eigen::Index t = 0; t < l; ++t)
        {
            const double sum = labels[static_cast<std::size_t>(t)] > 0 ? positive : negative;
            alpha(t) = sum > 0.0 ? alpha(t) * (target / sum) : 0.0;
        }
        return alpha;
    }

    LearnedManifold learnManifold(const Eigen::MatrixXd &inner, const Eigen::MatrixXd &outer,
                                  const SvmOptions &options)
    {
        if (inner.rows() == 0 || outer.rows() == 0)
            throw std::invalid_argument("learnManifold: both classes need points (inner " +
                                        std::to_string(inner.rows()) + ", outer " + std::to_string(outer.rows()) +
                                        ")");
        if (inner.cols() != outer.cols() || inner.cols() < 1)
            throw std::invalid_argument("learnManifold: inner and outer points must have the same dimension");
        const auto n = inner.cols();
        Eigen::MatrixXd points(inner.rows() + outer.rows(), n);
        points << inner, outer;
        std::vector<signed char> labels(static_cast<std::size_t>(points.rows()), -1);
        std::fill(labels.begin(), labels.begin() + inner.rows(), static_cast<signed char>(1));

        double gamma = options.gamma;
        if (gamma <= 0.0)
        {
            // scikit-learn's "scale": 1 / (n var) over all coordinates of all points.
            const double mean = points.mean();
            const double variance = (points.array() - mean).square().mean();
            gamma = options.gammaFactor * (variance > 0.0 ? 1.0 / (static_cast<double>(n) * variance) : 1.0);
        }
        SmoSettings settings;
        settings.gamma = gamma;
        settings.C = options.C;
        settings.tolerance = options.tolerance;
        settings.cacheMegabytes = options.cacheMegabytes;
        settings.shouldStop = options.shouldStop;
        Eigen::VectorXd start;
        if (options.warmStart != nullptr)
        {
            start = warmStartAlpha(points, labels, *options.warmStart, options.C);
            settings.initialAlpha = &start;
        }
        const SmoSolution solution = solveRbfSvm(points, labels, settings);

        // The support vectors are the rows with a non-zero multiplier.
        std::vector<Eigen::Index> support;
        for (Eigen::Index t = 0; t < points.rows(); ++t)
            if (solution.alpha(t) > 0.0)
                support.push_back(t);
        Eigen::MatrixXd sv(static_cast<Eigen::Index>(support.size()), n);
        Eigen::VectorXd coefficients(static_cast<Eigen::Index>(support.size()));
        for (std::size_t s = 0; s < support.size(); ++s)
        {
            sv.row(static_cast<Eigen::Index>(s)) = points.row(support[s]);
            coefficients(static_cast<Eigen::Index>(s)) = labels[static_cast<std::size_t>(support[s])] *
                                                         solution.alpha(support[s]);
        }
        if (support.empty())
        {
            // Stopped before the first step: the zero function, marked stopped like any stopped result.
            sv = points.topRows(1);
            coefficients = Eigen::VectorXd::Zero(1);
        }
        LearnedManifold learned{manifold::RbfFunction(sv, coefficients, gamma, solution.bias), gamma, 0.0,
                                solution.stopped, solution.iterations};
        if (learned.stopped)
            return learned;
        std::vector<double> values(static_cast<std::size_t>(points.rows()));
        const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = points;
        learned.function.values(rows.data(), values.size(), values.data());
        std::size_t right = 0;
        for (std::size_t k = 0; k < values.size(); ++k)
            right += (values[k] > 0.0) == (labels[k] > 0) ? 1 : 0;
        learned.trainingAccuracy = static_cast<double>(right) / static_cast<double>(values.size());
        return learned;
    }
}  // namespace ompl_infeas::learning
