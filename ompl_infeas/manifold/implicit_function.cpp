#include "ompl_infeas/manifold/implicit_function.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_infeas::manifold
{
    double ImplicitFunction::value(const Eigen::VectorXd &q) const
    {
        if (q.size() != dimension())
            throw std::invalid_argument("ImplicitFunction::value: point has " + std::to_string(q.size()) +
                                        " coordinates; expected " + std::to_string(dimension()));
        double v = 0.0;
        values(q.data(), 1, &v);
        return v;
    }

    namespace
    {
        template <class View>
        void evaluateBatch(const View &view, int n, const double *points, std::size_t count, double *values)
        {
            for (std::size_t k = 0; k < count; ++k)
                values[k] = evaluate(view, points + k * static_cast<std::size_t>(n));
        }

        template <class View>
        void evaluateBatch(const View &view, int n, const double *points, std::size_t count, double *values,
                           double *gradients)
        {
            for (std::size_t k = 0; k < count; ++k)
                values[k] = evaluate(view, points + k * static_cast<std::size_t>(n),
                                     gradients + k * static_cast<std::size_t>(n));
        }
    }  // namespace

    SphereFunction::SphereFunction(const Eigen::VectorXd &centre, double radius)
      : centre_(centre.data(), centre.data() + centre.size()), radius_(radius)
    {
        if (centre.size() < 1)
            throw std::invalid_argument("SphereFunction: centre is empty; expected at least one coordinate");
        if (!(radius > 0.0) || !std::isfinite(radius) || !centre.allFinite())
            throw std::invalid_argument("SphereFunction: radius " + std::to_string(radius) +
                                        " and centre must be finite, the radius positive");
    }

    int SphereFunction::dimension() const
    {
        return static_cast<int>(centre_.size());
    }

    SphereView SphereFunction::view() const
    {
        return SphereView{centre_.data(), radius_ * radius_, dimension()};
    }

    void SphereFunction::values(const double *points, std::size_t count, double *values) const
    {
        evaluateBatch(view(), dimension(), points, count, values);
    }

    void SphereFunction::valuesAndGradients(const double *points, std::size_t count, double *values,
                                            double *gradients) const
    {
        evaluateBatch(view(), dimension(), points, count, values, gradients);
    }

    RbfFunction::RbfFunction(const Eigen::MatrixXd &supportVectors, const Eigen::VectorXd &coefficients,
                             double gamma, double bias)
      : dimension_(static_cast<int>(supportVectors.cols()))
      , coefficients_(coefficients.data(), coefficients.data() + coefficients.size())
      , gamma_(gamma)
      , bias_(bias)
    {
        if (supportVectors.rows() < 1 || supportVectors.cols() < 1)
            throw std::invalid_argument("RbfFunction: supportVectors is empty; expected one row per support vector");
        if (coefficients.size() != supportVectors.rows())
            throw std::invalid_argument("RbfFunction: coefficients has " + std::to_string(coefficients.size()) +
                                        " entries; expected one per support vector (" +
                                        std::to_string(supportVectors.rows()) + ")");
        if (!(gamma > 0.0) || !std::isfinite(gamma))
            throw std::invalid_argument("RbfFunction: gamma is " + std::to_string(gamma) + "; expected finite > 0");
        if (!supportVectors.allFinite() || !coefficients.allFinite() || !std::isfinite(bias))
            throw std::invalid_argument("RbfFunction: support vectors, coefficients and bias must be finite");
        supportVectors_.resize(static_cast<std::size_t>(supportVectors.size()));
        for (Eigen::Index r = 0; r < supportVectors.rows(); ++r)
            for (Eigen::Index c = 0; c < supportVectors.cols(); ++c)
                supportVectors_[static_cast<std::size_t>(r * supportVectors.cols() + c)] = supportVectors(r, c);
    }

    int RbfFunction::dimension() const
    {
        return dimension_;
    }

    const char *patchShapeName(PatchShape shape)
    {
        switch (shape)
        {
            case PatchShape::Gaussian:
                return "gaussian";
            case PatchShape::Wendland:
                return "wendland";
        }
        return nullptr;
    }

    std::optional<PatchShape> patchShapeNamed(const std::string &name)
    {
        for (const PatchShape shape : {PatchShape::Gaussian, PatchShape::Wendland})
            if (name == patchShapeName(shape))
                return shape;
        return std::nullopt;
    }

    RbfFunction RbfFunction::withBias(double bias) const
    {
        if (!std::isfinite(bias))
            throw std::invalid_argument("RbfFunction: bias must be finite");
        RbfFunction f = *this;
        f.bias_ = bias;
        return f;
    }

    RbfFunction RbfFunction::withPatches(const Eigen::MatrixXd &centres, const Eigen::VectorXd &coefficients,
                                         double patchGamma, PatchShape shape) const
    {
        if (centres.cols() != dimension_)
            throw std::invalid_argument("RbfFunction: patch centres have " + std::to_string(centres.cols()) +
                                        " columns; expected the dimension, " + std::to_string(dimension_));
        if (coefficients.size() != centres.rows())
            throw std::invalid_argument("RbfFunction: patch coefficients has " + std::to_string(coefficients.size()) +
                                        " entries; expected one per patch centre (" +
                                        std::to_string(centres.rows()) + ")");
        if (!(patchGamma > 0.0) || !std::isfinite(patchGamma))
            throw std::invalid_argument("RbfFunction: patchGamma is " + std::to_string(patchGamma) +
                                        "; expected finite > 0");
        if (patchShapeName(shape) == nullptr)
            throw std::invalid_argument("RbfFunction: patch shape " + std::to_string(static_cast<int>(shape)) +
                                        " is neither Gaussian (0) nor Wendland (1)");
        if (patchCount_ > 0 && shape != patchShape_)
            throw std::invalid_argument("RbfFunction: patch shape differs from the existing patches' shape");
        if (patchCount_ > 0 && patchGamma != patchGamma_)
            throw std::invalid_argument("RbfFunction: patchGamma differs from the existing patches' width");
        if (!centres.allFinite() || !coefficients.allFinite())
            throw std::invalid_argument("RbfFunction: patch centres and coefficients must be finite");
        RbfFunction f = *this;
        for (Eigen::Index r = 0; r < centres.rows(); ++r)
        {
            for (Eigen::Index c = 0; c < centres.cols(); ++c)
                f.supportVectors_.push_back(centres(r, c));
            f.coefficients_.push_back(coefficients(r));
        }
        f.patchCount_ += static_cast<int>(centres.rows());
        f.patchGamma_ = f.patchCount_ > 0 ? patchGamma : 0.0;
        f.patchShape_ = f.patchCount_ > 0 ? shape : PatchShape::Gaussian;
        return f;
    }

    int RbfFunction::supportVectorCount() const
    {
        return static_cast<int>(coefficients_.size()) - patchCount_;
    }

    int RbfFunction::patchCount() const
    {
        return patchCount_;
    }

    double RbfFunction::patchGamma() const
    {
        return patchGamma_;
    }

    PatchShape RbfFunction::patchShape() const
    {
        return patchShape_;
    }

    Eigen::MatrixXd RbfFunction::patchCentres() const
    {
        Eigen::MatrixXd centres(patchCount_, dimension_);
        const std::size_t first = static_cast<std::size_t>(supportVectorCount()) * static_cast<std::size_t>(dimension_);
        for (int r = 0; r < patchCount_; ++r)
            for (int c = 0; c < dimension_; ++c)
                centres(r, c) = supportVectors_[first + static_cast<std::size_t>(r * dimension_ + c)];
        return centres;
    }

    Eigen::VectorXd RbfFunction::patchCoefficients() const
    {
        Eigen::VectorXd c(patchCount_);
        for (int r = 0; r < patchCount_; ++r)
            c(r) = coefficients_[static_cast<std::size_t>(supportVectorCount() + r)];
        return c;
    }

    double RbfFunction::gamma() const
    {
        return gamma_;
    }

    double RbfFunction::bias() const
    {
        return bias_;
    }

    RbfView RbfFunction::view() const
    {
        return RbfView{supportVectors_.data(), coefficients_.data(), supportVectorCount(), dimension_, gamma_, bias_,
                       patchCount_, patchGamma_, patchShape_};
    }

    void RbfFunction::values(const double *points, std::size_t count, double *values) const
    {
        evaluateBatch(view(), dimension_, points, count, values);
    }

    void RbfFunction::valuesAndGradients(const double *points, std::size_t count, double *values,
                                         double *gradients) const
    {
        evaluateBatch(view(), dimension_, points, count, values, gradients);
    }
}  // namespace ompl_infeas::manifold
