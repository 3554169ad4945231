#include "ompl_infeas/learning/inner_side.h"

namespace ompl_infeas::learning
{
    std::optional<InnerClassRule> innerClassRule(const std::string &name)
    {
        if (name == "fewer")
            return InnerClassRule::Fewer;
        if (name == "spread")
            return InnerClassRule::Spread;
        if (name == "start")
            return InnerClassRule::Start;
        if (name == "goal")
            return InnerClassRule::Goal;
        return std::nullopt;
    }

    std::string innerClassRuleName(InnerClassRule rule)
    {
        switch (rule)
        {
            case InnerClassRule::Fewer:
                return "fewer";
            case InnerClassRule::Spread:
                return "spread";
            case InnerClassRule::Start:
                return "start";
            case InnerClassRule::Goal:
                return "goal";
        }
        return "fewer";
    }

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

    bool startIsInner(InnerClassRule rule, const std::vector<std::vector<double>> &startSide,
                      const std::vector<std::vector<double>> &goalSide, const Eigen::VectorXd &lower,
                      const Eigen::VectorXd &width)
    {
        switch (rule)
        {
            case InnerClassRule::Start:
                return true;
            case InnerClassRule::Goal:
                return false;
            case InnerClassRule::Spread:
            {
                const double startSpread = unitSpread(startSide, lower, width);
                const double goalSpread = unitSpread(goalSide, lower, width);
                if (startSpread != goalSpread)
                    return startSpread < goalSpread;
                break;
            }
            case InnerClassRule::Fewer:
                break;
        }
        return startSide.size() <= goalSide.size();
    }
}  // namespace ompl_infeas::learning
