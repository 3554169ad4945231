#include "ompl_infeas/learning/inner_side.h"

namespace ompl_infeas::learning
{
    double unitSpread(const std::vector<std::vector<double>> &rows, const Eigen::VectorXd &lower,
                      const Eigen::VectorXd &width)
    {
        if (rows.size() < 2)
            return 0.0;
        const Eigen::Index n = lower.size();
        Eigen::VectorXd sum = Eigen::VectorXd::Zero(n), sumSquares = Eigen::VectorXd::Zero(n);
        for (const std::vector<double> &q : rows)
            for (Eigen::Index i = 0; i < n; ++i)
            {
                const double u = (q[static_cast<std::size_t>(i)] - lower(i)) / width(i);
                sum(i) += u;
                sumSquares(i) += u * u;
            }
        const auto count = static_cast<double>(rows.size());
        const Eigen::VectorXd mean = sum / count;
        const double spread = (sumSquares / count - mean.cwiseProduct(mean)).sum();
        return spread > 0.0 ? spread : 0.0;  // rounding can leave a tiny negative
    }

    bool startIsInner(const std::vector<std::vector<double>> &startSide,
                      const std::vector<std::vector<double>> &goalSide, const Eigen::VectorXd &lower,
                      const Eigen::VectorXd &width)
    {
        const double startSpread = unitSpread(startSide, lower, width);
        const double goalSpread = unitSpread(goalSide, lower, width);
        if (startSpread != goalSpread)
            return startSpread < goalSpread;
        return startSide.size() <= goalSide.size();
    }
}  // namespace ompl_infeas::learning
