#include "ompl_infeas/planner/free_near.h"

namespace ompl_infeas::detail
{
    std::vector<std::vector<double>> freeNear(const std::vector<Eigen::VectorXd> &points, const Eigen::VectorXd &width,
                                              const std::function<bool(const double *)> &isValid, ompl::RNG &rng,
                                              int tries, std::vector<std::vector<double>> &without)
    {
        std::vector<std::vector<double>> found;
        for (const Eigen::VectorXd &q : points)
        {
            bool done = false;
            Eigen::VectorXd x(q.size()), direction(q.size());
            for (const double distance : {1e-4, 3e-4, 1e-3, 3e-3})
                for (int t = 0; t < tries && !done; ++t)
                {
                    for (Eigen::Index i = 0; i < q.size(); ++i)
                        direction(i) = rng.gaussian01();
                    const double norm = direction.norm();
                    if (!(norm > 0.0))
                        continue;
                    x = q + (distance / norm) * direction.cwiseProduct(width);
                    if (isValid(x.data()))
                    {
                        found.emplace_back(x.data(), x.data() + x.size());
                        done = true;
                    }
                }
            if (!done)
                without.emplace_back(q.data(), q.data() + q.size());
        }
        return found;
    }
}  // namespace ompl_infeas::detail
