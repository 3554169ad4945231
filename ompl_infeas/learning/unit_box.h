#ifndef OMPL_INFEAS_LEARNING_UNIT_BOX_H
#define OMPL_INFEAS_LEARNING_UNIT_BOX_H

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace ompl_infeas::learning
{
    /// \brief The affine map between configuration space (the joint-limit box) and the unit cube
    /// [0, 1]^n, where the manifold is learned and traced: the SVM's RBF kernel is isotropic, so
    /// its features must be scaled by the bounds (fixed, not fitted to the data).
    class UnitBox
    {
    public:
        /// \brief Throws std::invalid_argument unless lower < upper, finite, on every axis.
        UnitBox(const Eigen::VectorXd &lower, const Eigen::VectorXd &upper) : lower_(lower), width_(upper - lower)
        {
            if (lower.size() != upper.size() || lower.size() < 1)
                throw std::invalid_argument("UnitBox: lower and upper bounds must have the same, nonzero size");
            for (Eigen::Index i = 0; i < lower.size(); ++i)
                if (!(width_(i) > 0) || !std::isfinite(width_(i)) || !std::isfinite(lower(i)))
                    throw std::invalid_argument("UnitBox: bounds on axis " + std::to_string(i) +
                                                " must be finite with lower < upper");
        }

        int dimension() const
        {
            return static_cast<int>(lower_.size());
        }

        Eigen::VectorXd toUnit(const Eigen::VectorXd &q) const
        {
            return (q - lower_).cwiseQuotient(width_);
        }

        Eigen::VectorXd fromUnit(const Eigen::VectorXd &u) const
        {
            return lower_ + u.cwiseProduct(width_);
        }

        const Eigen::VectorXd &lower() const
        {
            return lower_;
        }

        const Eigen::VectorXd &width() const
        {
            return width_;
        }

    private:
        Eigen::VectorXd lower_;
        Eigen::VectorXd width_;
    };
}  // namespace ompl_infeas::learning

#endif
