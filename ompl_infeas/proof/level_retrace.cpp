#include "ompl_infeas/proof/level_retrace.h"

#include <algorithm>
#include <cmath>

#include "ompl_infeas/proof/level_patches.h"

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

    InfeasibilityProof traceShiftedLevel(const InfeasibilityProof &original, double shift, unsigned threads)
    {
        const manifold::RbfFunction function = original.function();
        return traceFunction(original, function.withBias(function.bias() + shift), threads);
    }

    std::vector<double> failureValues(const InfeasibilityProof &proof, const FacetCertification &certification)
    {
        return patchSites(proof, certification).values;
    }
}  // namespace ompl_infeas::proof
