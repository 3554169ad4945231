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

    int RbfFunction::supportVectorCount() const
    {
        return static_cast<int>(coefficients_.size());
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
        return RbfView{supportVectors_.data(), coefficients_.data(), supportVectorCount(), dimension_, gamma_, bias_};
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
