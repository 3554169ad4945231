#include "ompl_infeas/learning/manifold_learner.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <svm.h>

namespace ompl_infeas::learning
{
    namespace
    {
        void silent(const char *)
        {
        }

        struct ModelDeleter
        {
            void operator()(svm_model *m) const
            {
                svm_free_and_destroy_model(&m);
            }
        };
    }  // namespace

    LearnedManifold learnManifold(const Eigen::MatrixXd &inner, const Eigen::MatrixXd &outer,
                                  const SvmOptions &options)
    {
        if (inner.rows() == 0 || outer.rows() == 0)
            throw std::invalid_argument("learnManifold: both classes need points (inner " +
                                        std::to_string(inner.rows()) + ", outer " + std::to_string(outer.rows()) +
                                        ")");
        if (inner.cols() != outer.cols() || inner.cols() < 1)
            throw std::invalid_argument("learnManifold: inner and outer points must have the same dimension");
        const int n = static_cast<int>(inner.cols());
        const int count = static_cast<int>(inner.rows() + outer.rows());

        // Dense rows for libsvm: n (index, value) nodes and the -1 terminator per point.
        std::vector<svm_node> nodes(static_cast<std::size_t>(count) * (n + 1));
        std::vector<svm_node *> rows(count);
        std::vector<double> labels(count);
        double sum = 0.0, sumSquares = 0.0;
        for (int k = 0; k < count; ++k)
        {
            const bool isInner = k < inner.rows();
            svm_node *row = nodes.data() + static_cast<std::size_t>(k) * (n + 1);
            for (int i = 0; i < n; ++i)
            {
                const double v = isInner ? inner(k, i) : outer(k - inner.rows(), i);
                row[i] = svm_node{i + 1, v};
                sum += v;
                sumSquares += v * v;
            }
            row[n] = svm_node{-1, 0.0};
            rows[k] = row;
            labels[k] = isInner ? 1.0 : -1.0;
        }
        const double mean = sum / (static_cast<double>(count) * n);
        const double variance = sumSquares / (static_cast<double>(count) * n) - mean * mean;
        double gamma = options.gamma;
        if (gamma <= 0.0)
            gamma = options.gammaFactor * (variance > 0.0 ? 1.0 / (n * variance) : 1.0);

        svm_problem problem{};
        problem.l = count;
        problem.y = labels.data();
        problem.x = rows.data();
        svm_parameter param{};
        param.svm_type = C_SVC;
        param.kernel_type = RBF;
        param.gamma = gamma;
        param.C = options.C;
        param.eps = options.tolerance;
        param.cache_size = options.cacheMegabytes;
        param.shrinking = 1;
        param.probability = 0;
        param.nr_weight = 0;
        if (const char *error = svm_check_parameter(&problem, &param))
            throw std::invalid_argument(std::string("learnManifold: libsvm rejects the parameters: ") + error);
        svm_set_print_string_function(&silent);
        const std::unique_ptr<svm_model, ModelDeleter> model(svm_train(&problem, &param));
        if (!model)
            throw std::runtime_error("learnManifold: libsvm failed to train");

        // libsvm's decision value is positive for its first label; make it positive on inner.
        const double sign = model->label[0] == 1 ? 1.0 : -1.0;
        Eigen::MatrixXd sv(model->l, n);
        Eigen::VectorXd coefficients(model->l);
        for (int s = 0; s < model->l; ++s)
        {
            for (int i = 0; i < n; ++i)
                sv(s, i) = 0.0;
            for (const svm_node *node = model->SV[s]; node->index != -1; ++node)
                sv(s, node->index - 1) = node->value;
            coefficients(s) = sign * model->sv_coef[0][s];
        }
        LearnedManifold learned{manifold::RbfFunction(sv, coefficients, gamma, -sign * model->rho[0]), gamma, 0.0};
        int right = 0;
        for (int k = 0; k < count; ++k)
        {
            const bool isInner = k < inner.rows();
            const Eigen::VectorXd x = isInner ? Eigen::VectorXd(inner.row(k).transpose())
                                              : Eigen::VectorXd(outer.row(k - inner.rows()).transpose());
            right += (learned.function.value(x) > 0.0) == isInner ? 1 : 0;
        }
        learned.trainingAccuracy = static_cast<double>(right) / count;
        return learned;
    }
}  // namespace ompl_infeas::learning
