#ifndef OMPL_INFEAS_LEARNING_SMO_SOLVER_H
#define OMPL_INFEAS_LEARNING_SMO_SOLVER_H

#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace ompl_infeas::learning
{
    /// \brief Settings of the RBF C-SVC dual solver.
    struct SmoSettings
    {
        double gamma{1.0};
        double C{1.0};
        /// \brief Stop when the largest KKT violation (max over the up set of -y G minus min
        /// over the low set) falls below this.
        double tolerance{1e-3};
        /// \brief Memory for cached kernel rows (floats).
        double cacheMegabytes{200.0};
        /// \brief Polled every few hundred iterations; true ends the solve early (stopped).
        std::function<bool()> shouldStop;
        /// \brief Iterations at most; 0 means max(10^7, 100 * rows).
        std::size_t maxIterations{0};
        /// \brief A feasible start (0 <= a_t <= C, sum y_t a_t = 0), for instance the previous
        /// solution of a problem that changed a little; null or empty starts from a = 0.
        const Eigen::VectorXd *initialAlpha{nullptr};
    };

    /// \brief The dual solution: f(x) = sum_t coefficients_t K(x_t, x) + bias, with
    /// coefficients_t = y_t alpha_t.
    struct SmoSolution
    {
        Eigen::VectorXd alpha;
        double bias{0.0};
        std::size_t iterations{0};
        bool converged{false};
        /// \brief shouldStop returned true before convergence.
        bool stopped{false};
    };

    /// \brief Solves min 1/2 a'Qa - sum a subject to 0 <= a <= C and y'a = 0, with
    /// Q_st = y_s y_t exp(-gamma |x_s - x_t|^2), by sequential minimal optimisation with the
    /// second-order working-set choice of Fan, Chen and Lin (JMLR 2005) and an LRU cache of
    /// kernel rows. Rows of \e points are the training points, \e labels are +1 or -1.
    ///
    /// Written here rather than calling libsvm so that the planner's termination condition can
    /// end a long training (libsvm has no way to interrupt svm_train) and so that the state is
    /// ours to warm-start or move to the GPU later. Throws std::invalid_argument for mismatched
    /// sizes, labels other than +-1, or settings that are not positive.
    SmoSolution solveRbfSvm(const Eigen::MatrixXd &points, const std::vector<signed char> &labels,
                            const SmoSettings &settings);
}  // namespace ompl_infeas::learning

#endif
