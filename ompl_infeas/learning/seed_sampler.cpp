#include "ompl_infeas/learning/seed_sampler.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <nlopt.hpp>

namespace ompl_infeas::learning
{
    namespace
    {
        double squaredValue(unsigned n, const double *x, double *gradient, void *data)
        {
            const auto *f = static_cast<const manifold::ImplicitFunction *>(data);
            double value = 0.0;
            std::vector<double> g(n);
            f->valuesAndGradients(x, 1, &value, g.data());
            if (gradient != nullptr)
                for (unsigned i = 0; i < n; ++i)
                    gradient[i] = 2.0 * value * g[i];
            return value * value;
        }
    }  // namespace

    Eigen::MatrixXd sampleSeeds(const manifold::ImplicitFunction &function, const Eigen::MatrixXd &starts,
                                const tracing::BoundsBox &box, const SeedOptions &options)
    {
        const int n = function.dimension();
        if (starts.cols() != n || box.lower.size() != n || box.upper.size() != n)
            throw std::invalid_argument("sampleSeeds: starts and box must have the function's dimension " +
                                        std::to_string(n));
        std::vector<Eigen::VectorXd> found;
        for (Eigen::Index r = 0; r < starts.rows(); ++r)
        {
            nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
            opt.set_lower_bounds(std::vector<double>(box.lower.data(), box.lower.data() + n));
            opt.set_upper_bounds(std::vector<double>(box.upper.data(), box.upper.data() + n));
            opt.set_min_objective(&squaredValue, const_cast<manifold::ImplicitFunction *>(&function));
            opt.set_stopval(options.tolerance * options.tolerance);
            opt.set_maxeval(options.maxEvaluations);
            opt.set_xtol_rel(1e-14);
            std::vector<double> x(n);
            for (int i = 0; i < n; ++i)
                x[i] = std::min(std::max(starts(r, i), box.lower(i)), box.upper(i));
            double objective = 0.0;
            try
            {
                opt.optimize(x, objective);
            }
            catch (const std::exception &)
            {
                continue;  // NLopt's roundoff or failure: this start gives no seed
            }
            const Eigen::Map<const Eigen::VectorXd> q(x.data(), n);
            if (std::abs(function.value(q)) <= options.tolerance)
                found.emplace_back(q);
        }
        Eigen::MatrixXd seeds(static_cast<Eigen::Index>(found.size()), n);
        for (std::size_t k = 0; k < found.size(); ++k)
            seeds.row(static_cast<Eigen::Index>(k)) = found[k].transpose();
        return seeds;
    }
}  // namespace ompl_infeas::learning
