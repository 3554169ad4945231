// libsvm's C-SVC with an RBF kernel, as the reference our SMO solver is compared against in the
// tests and the SVM benchmark (the library itself no longer uses libsvm).
#ifndef OMPL_INFEAS_TESTS_LIBSVM_REFERENCE_H
#define OMPL_INFEAS_TESTS_LIBSVM_REFERENCE_H

#include <memory>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>
#include <svm.h>

namespace libsvm_reference
{
    /// The decision function f(x) = sum coefficient K(sv, x) + bias, with f > 0 on label +1.
    struct Model
    {
        Eigen::MatrixXd supportVectors;
        Eigen::VectorXd coefficients;
        double bias{0.0};

        double value(const Eigen::VectorXd &x, double gamma) const
        {
            double f = bias;
            for (Eigen::Index s = 0; s < supportVectors.rows(); ++s)
                f += coefficients(s) * std::exp(-gamma * (supportVectors.row(s).transpose() - x).squaredNorm());
            return f;
        }
    };

    inline Model train(const Eigen::MatrixXd &points, const std::vector<signed char> &labels, double gamma, double C,
                       double tolerance)
    {
        const int l = static_cast<int>(points.rows()), n = static_cast<int>(points.cols());
        std::vector<svm_node> nodes(static_cast<std::size_t>(l) * (n + 1));
        std::vector<svm_node *> rows(l);
        std::vector<double> y(l);
        for (int k = 0; k < l; ++k)
        {
            svm_node *row = nodes.data() + static_cast<std::size_t>(k) * (n + 1);
            for (int i = 0; i < n; ++i)
                row[i] = svm_node{i + 1, points(k, i)};
            row[n] = svm_node{-1, 0.0};
            rows[k] = row;
            y[k] = labels[k];
        }
        svm_problem problem{};
        problem.l = l;
        problem.y = y.data();
        problem.x = rows.data();
        svm_parameter param{};
        param.svm_type = C_SVC;
        param.kernel_type = RBF;
        param.gamma = gamma;
        param.C = C;
        param.eps = tolerance;
        param.cache_size = 200;
        param.shrinking = 1;
        svm_set_print_string_function([](const char *) {});
        svm_model *model = svm_train(&problem, &param);
        if (model == nullptr)
            throw std::runtime_error("libsvm failed to train");
        const double sign = model->label[0] == 1 ? 1.0 : -1.0;
        Model m;
        m.supportVectors = Eigen::MatrixXd::Zero(model->l, n);
        m.coefficients.resize(model->l);
        for (int s = 0; s < model->l; ++s)
        {
            for (const svm_node *node = model->SV[s]; node->index != -1; ++node)
                m.supportVectors(s, node->index - 1) = node->value;
            m.coefficients(s) = sign * model->sv_coef[0][s];
        }
        m.bias = -sign * model->rho[0];
        svm_free_and_destroy_model(&model);
        return m;
    }
}  // namespace libsvm_reference

#endif
