#include "ompl_infeas/learning/pocket_samples.h"

#include <cmath>
#include <random>

namespace ompl_infeas::learning
{
    std::vector<std::vector<double>> samplesNearClass(const std::vector<std::vector<double>> &rows,
                                                      const Eigen::VectorXd &lower, const Eigen::VectorXd &width,
                                                      const PocketSampling &sampling)
    {
        std::vector<std::vector<double>> out;
        if (rows.empty() || sampling.count == 0)
            return out;
        const auto n = static_cast<std::size_t>(lower.size());
        std::mt19937_64 rng(sampling.seed);
        std::uniform_int_distribution<std::size_t> pick(0, rows.size() - 1);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::normal_distribution<double> normal(0.0, 1.0);
        const double logMin = std::log(sampling.minRadius), logMax = std::log(sampling.maxRadius);
        out.reserve(sampling.count);
        std::vector<double> direction(n);
        for (std::size_t s = 0; s < sampling.count; ++s)
        {
            const std::vector<double> &centre = rows[pick(rng)];
            double norm = 0.0;
            for (double &d : direction)
            {
                d = normal(rng);
                norm += d * d;
            }
            norm = std::sqrt(norm);
            const double radius = std::exp(logMin + (logMax - logMin) * unit(rng));
            std::vector<double> q(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                const double step = norm > 0.0 ? radius * direction[i] / norm : 0.0;
                q[i] = centre[i] + step * width(static_cast<Eigen::Index>(i));
            }
            out.push_back(std::move(q));
        }
        return out;
    }
}  // namespace ompl_infeas::learning
