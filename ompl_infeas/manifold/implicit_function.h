#ifndef OMPL_INFEAS_MANIFOLD_IMPLICIT_FUNCTION_H
#define OMPL_INFEAS_MANIFOLD_IMPLICIT_FUNCTION_H

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ompl_infeas/manifold/function_views.h"

namespace ompl_infeas::manifold
{
    /// \brief An implicit hypersurface M(q) = 0 of R^n, evaluated in batches.
    ///
    /// Batches are row-major: point k is points[k * dimension() .. (k + 1) * dimension()).
    /// Implementations must be safe to call from several threads at once.
    class ImplicitFunction
    {
    public:
        virtual ~ImplicitFunction() = default;

        /// \brief The ambient dimension n.
        virtual int dimension() const = 0;

        /// \brief values[k] = M(point k), for \e count points.
        virtual void values(const double *points, std::size_t count, double *values) const = 0;

        /// \brief values[k] = M(point k) and gradients[k * n + i] = dM/dq_i at point k.
        virtual void valuesAndGradients(const double *points, std::size_t count, double *values,
                                        double *gradients) const = 0;

        /// \brief M at one point.
        double value(const Eigen::VectorXd &q) const;
    };

    /// \brief |q - c|^2 - r^2 (for tests and examples): negative inside.
    class SphereFunction : public ImplicitFunction
    {
    public:
        /// \brief Throws std::invalid_argument for a bad dimension or a radius that is not positive.
        SphereFunction(const Eigen::VectorXd &centre, double radius);

        int dimension() const override;
        void values(const double *points, std::size_t count, double *values) const override;
        void valuesAndGradients(const double *points, std::size_t count, double *values,
                                double *gradients) const override;

        /// \brief A view for shared host/device code; valid while this object lives.
        SphereView view() const;

    private:
        std::vector<double> centre_;
        double radius_;
    };

    /// \brief The name of a patch shape as parameters, options and proof files spell it:
    /// "gaussian" or "wendland" (nullptr for a value that is neither).
    const char *patchShapeName(PatchShape shape);

    /// \brief The patch shape named \e name ("gaussian" or "wendland"), or nothing.
    std::optional<PatchShape> patchShapeNamed(const std::string &name);

    /// \brief sum_i a_i exp(-gamma |q - x_i|^2) + b, the decision function of an RBF-kernel SVM.
    class RbfFunction : public ImplicitFunction
    {
    public:
        /// \brief \e supportVectors has one row per support vector; \e coefficients one entry per
        /// row. Throws std::invalid_argument naming the mismatched field.
        RbfFunction(const Eigen::MatrixXd &supportVectors, const Eigen::VectorXd &coefficients, double gamma,
                    double bias);

        int dimension() const override;
        void values(const double *points, std::size_t count, double *values) const override;
        void valuesAndGradients(const double *points, std::size_t count, double *values,
                                double *gradients) const override;

        /// \brief This function with its bias replaced: its zero set is this one's level M = b - bias.
        RbfFunction withBias(double bias) const;

        /// \brief This function plus the local patches sum_j c_j phi(|q - p_j|), bumps of width
        /// \e patchGamma and shape \e shape (function_views.h), after any it has already (which
        /// must have the same width and shape): \e centres one row per p_j, \e coefficients the
        /// c_j. Throws std::invalid_argument naming a mismatched field.
        RbfFunction withPatches(const Eigen::MatrixXd &centres, const Eigen::VectorXd &coefficients,
                                double patchGamma, PatchShape shape = PatchShape::Gaussian) const;

        /// \brief The number of support vectors (the patches not counted).
        int supportVectorCount() const;
        double gamma() const;
        double bias() const;
        /// \brief The number of patches, and their kernel width (0 without patches).
        int patchCount() const;
        double patchGamma() const;
        /// \brief The patches' bump (Gaussian without patches).
        PatchShape patchShape() const;
        /// \brief The patches' centres (one row each) and coefficients.
        Eigen::MatrixXd patchCentres() const;
        Eigen::VectorXd patchCoefficients() const;

        /// \brief A view for shared host/device code; valid while this object lives.
        RbfView view() const;

    private:
        int dimension_;
        std::vector<double> supportVectors_;  // row-major, the support vectors then the patches
        std::vector<double> coefficients_;    // likewise
        double gamma_;
        double bias_;
        int patchCount_{0};
        double patchGamma_{0.0};
        PatchShape patchShape_{PatchShape::Gaussian};
    };
}  // namespace ompl_infeas::manifold

#endif
