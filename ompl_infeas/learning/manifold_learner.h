#ifndef OMPL_INFEAS_LEARNING_MANIFOLD_LEARNER_H
#define OMPL_INFEAS_LEARNING_MANIFOLD_LEARNER_H

#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "ompl_infeas/manifold/implicit_function.h"

namespace ompl_infeas::learning
{
    /// \brief Settings of the RBF-SVM (C-SVC, solved by solveRbfSvm).
    struct SvmOptions
    {
        /// \brief Kernel width in unit-cube coordinates; 0 picks 1 / (n var(X)) over the training
        /// points (scikit-learn's "scale" rule).
        double gamma{0.0};
        /// \brief Multiplies the automatic gamma (gamma = 0); the planner raises it while the
        /// learned surface fails to separate start from goal (a pocket with few samples).
        double gammaFactor{1.0};
        /// \brief Soft-margin penalty; large values approach a hard margin (the classes are
        /// separable by construction: free samples of one roadmap component against the rest).
        double C{1e4};
        /// \brief The solver's stopping tolerance and kernel cache size.
        double tolerance{1e-3};
        double cacheMegabytes{200.0};
        /// \brief Polled during training (the planner's termination condition); true ends it
        /// and the result is marked stopped.
        std::function<bool()> shouldStop;
        /// \brief The previous cycle's manifold, if any: its support vectors that are training
        /// rows again (same coordinates, same label) start at their old multipliers, which the
        /// solver then only corrects (see warmStartAlpha).
        const manifold::RbfFunction *warmStart{nullptr};
    };

    /// \brief A feasible start for the dual of \e points and \e labels from \e previous: a row
    /// equal to one of its support vectors, of the same sign, gets that vector's multiplier
    /// (clipped to C); the class whose multipliers then outweigh the other's is scaled down
    /// until sum y a = 0. Zero where nothing matches.
    Eigen::VectorXd warmStartAlpha(const Eigen::MatrixXd &points, const std::vector<signed char> &labels,
                                   const manifold::RbfFunction &previous, double C);

    /// \brief An RBF-SVM decision function over the unit cube, positive on the inner class.
    struct LearnedManifold
    {
        manifold::RbfFunction function;
        double gamma;
        /// \brief Fraction of the training points on their own class's side.
        double trainingAccuracy;
        /// \brief Training ended by shouldStop before convergence: the function is not a
        /// trained surface and must not be used.
        bool stopped{false};
        /// \brief Solver iterations, for reports.
        std::size_t iterations{0};
    };

    /// \brief Trains a C-SVC with an RBF kernel on points of the unit cube (one row each):
    /// \e inner (label +1) against \e outer (label -1), and returns the decision function
    /// M(u) = sum_i a_i exp(-gamma |u - x_i|^2) + b with M > 0 on the inner side.
    /// Throws std::invalid_argument when a class is empty, dimensions differ or a setting is not
    /// positive.
    LearnedManifold learnManifold(const Eigen::MatrixXd &inner, const Eigen::MatrixXd &outer,
                                  const SvmOptions &options = {});
}  // namespace ompl_infeas::learning

#endif
