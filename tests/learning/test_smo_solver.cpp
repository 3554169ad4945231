// The SMO dual solver: optimality conditions checked from scratch, agreement with libsvm on the
// same planner-shaped problems, early stop, and bad input.
#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "libsvm_reference.h"
#include "ompl_infeas/learning/manifold_learner.h"
#include "ompl_infeas/learning/smo_solver.h"
#include "svm_training_data.h"

using namespace ompl_infeas;
using Catch::Matchers::ContainsSubstring;

namespace
{
    // With \e asSolver the kernel values are rounded to float as the solver's cached rows are.
    double decision(const Eigen::MatrixXd &x, const std::vector<signed char> &y, const learning::SmoSolution &s,
                    double gamma, const Eigen::VectorXd &at, bool asSolver = false)
    {
        double f = s.bias;
        for (Eigen::Index t = 0; t < x.rows(); ++t)
            if (s.alpha(t) > 0.0)
            {
                double k = std::exp(-gamma * (x.row(t).transpose() - at).squaredNorm());
                if (asSolver)
                    k = static_cast<float>(k);
                f += y[static_cast<std::size_t>(t)] * s.alpha(t) * k;
            }
        return f;
    }

    double scaleGamma(const Eigen::MatrixXd &x)
    {
        return 1.0 / (static_cast<double>(x.cols()) * (x.array() - x.mean()).square().mean());
    }
}  // namespace

TEST_CASE("the SMO solution satisfies the optimality conditions of the C-SVC dual", "[learning][smo]")
{
    for (const char *scene : {"planar3_post.yaml", "packbot_5dof_crate.yaml"})
    {
        const auto d = svm_training_data::sceneData(std::string(OMPL_INFEAS_SCENE_DIR "/") + scene, 2500, 5);
        learning::SmoSettings settings;
        settings.gamma = scaleGamma(d.points);
        settings.C = 1e4;
        settings.tolerance = 1e-3;
        const learning::SmoSolution s = learning::solveRbfSvm(d.points, d.labels, settings);
        INFO(scene);
        REQUIRE(s.converged);
        CHECK_FALSE(s.stopped);
        // sum y a = 0, 0 <= a <= C, and y f(x) >= 1 at a = 0, = 1 when free, <= 1 at a = C, all
        // within the tolerance (f recomputed from scratch with the solver's float kernel values:
        // what remains is the order of summation).
        double balance = 0.0;
        const double slack = settings.tolerance + 1e-6;
        int violations = 0;
        for (Eigen::Index t = 0; t < d.points.rows(); ++t)
        {
            const double a = s.alpha(t);
            const signed char y = d.labels[static_cast<std::size_t>(t)];
            balance += y * a;
            CHECK(a >= 0.0);
            CHECK(a <= settings.C);
            const double margin = y * decision(d.points, d.labels, s, settings.gamma, d.points.row(t).transpose(), true);
            if ((a == 0.0 && margin < 1.0 - slack) || (a > 0.0 && a < settings.C && std::abs(margin - 1.0) > slack) ||
                (a == settings.C && margin > 1.0 + slack))
                ++violations;
        }
        CHECK(std::abs(balance) <= 1e-6 * settings.C);
        CHECK(violations == 0);
    }
}

TEST_CASE("the SMO solver agrees with libsvm on planner-shaped problems", "[learning][smo]")
{
    for (const char *scene : {"planar3_post.yaml", "ur5_5dof_cup.yaml"})
    {
        const auto d = svm_training_data::sceneData(std::string(OMPL_INFEAS_SCENE_DIR "/") + scene, 3000, 9);
        const double gamma = scaleGamma(d.points);
        learning::SmoSettings settings;
        settings.gamma = gamma;
        settings.C = 1e4;
        const learning::SmoSolution s = learning::solveRbfSvm(d.points, d.labels, settings);
        const libsvm_reference::Model reference = libsvm_reference::train(d.points, d.labels, gamma, 1e4, 1e-3);
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        int agree = 0;
        double largestGap = 0.0;
        const int probes = 1000;
        for (int k = 0; k < probes; ++k)
        {
            Eigen::VectorXd x(d.points.cols());
            for (Eigen::Index i = 0; i < x.size(); ++i)
                x(i) = u(rng);
            const double ours = decision(d.points, d.labels, s, gamma, x), theirs = reference.value(x, gamma);
            agree += (ours > 0.0) == (theirs > 0.0) ? 1 : 0;
            largestGap = std::max(largestGap, std::abs(ours - theirs));
        }
        std::size_t support = 0;
        for (Eigen::Index t = 0; t < s.alpha.size(); ++t)
            support += s.alpha(t) > 0.0 ? 1 : 0;
        INFO(scene << ": " << agree << " of " << probes << " agree, largest gap " << largestGap << ", SV " << support
                   << " against " << reference.supportVectors.rows());
        CHECK(agree >= probes - 5);
        CHECK(largestGap < 0.05);
        CHECK(std::abs(static_cast<double>(support) - static_cast<double>(reference.supportVectors.rows())) <=
              0.05 * static_cast<double>(reference.supportVectors.rows()) + 2);
    }
}

TEST_CASE("a warm start from the previous solution converges to the same optimum", "[learning][smo]")
{
    const auto d = svm_training_data::sceneData(OMPL_INFEAS_SCENE_DIR "/planar3_post.yaml", 3000, 4);
    learning::SmoSettings settings;
    settings.gamma = scaleGamma(d.points);
    settings.C = 1e4;
    const learning::SmoSolution cold = learning::solveRbfSvm(d.points, d.labels, settings);
    REQUIRE(cold.converged);

    // From its own solution the solver is optimal at once.
    learning::SmoSettings again = settings;
    again.initialAlpha = &cold.alpha;
    const learning::SmoSolution same = learning::solveRbfSvm(d.points, d.labels, again);
    CHECK(same.converged);
    CHECK(same.iterations < cold.iterations / 20 + 10);

    // The next cycle's problem: a fifth of the rows replaced by new samples. Started from the
    // old multipliers of the rows that stay, it reaches the cold solution's decision function.
    const auto more = svm_training_data::sceneData(OMPL_INFEAS_SCENE_DIR "/planar3_post.yaml", 3000, 5);
    Eigen::MatrixXd next = d.points;
    std::vector<signed char> nextLabels = d.labels;
    for (Eigen::Index t = 0; t < next.rows(); t += 5)
    {
        next.row(t) = more.points.row(t);
        nextLabels[static_cast<std::size_t>(t)] = more.labels[static_cast<std::size_t>(t)];
    }
    Eigen::MatrixXd sv(0, d.points.cols());
    Eigen::VectorXd coefficients(0);
    for (Eigen::Index t = 0; t < d.points.rows(); ++t)
        if (cold.alpha(t) > 0.0)
        {
            sv.conservativeResize(sv.rows() + 1, Eigen::NoChange);
            sv.row(sv.rows() - 1) = d.points.row(t);
            coefficients.conservativeResize(coefficients.size() + 1);
            coefficients(coefficients.size() - 1) = d.labels[static_cast<std::size_t>(t)] * cold.alpha(t);
        }
    const manifold::RbfFunction previous(sv, coefficients, settings.gamma, cold.bias);
    const Eigen::VectorXd start = learning::warmStartAlpha(next, nextLabels, previous, settings.C);
    double balance = 0.0;
    int carried = 0;
    for (Eigen::Index t = 0; t < start.size(); ++t)
    {
        CHECK(start(t) >= 0.0);
        CHECK(start(t) <= settings.C);
        balance += nextLabels[static_cast<std::size_t>(t)] * start(t);
        carried += start(t) > 0.0 ? 1 : 0;
    }
    CHECK(std::abs(balance) <= 1e-9 * settings.C);
    CHECK(carried > 0);
    const learning::SmoSolution fresh = learning::solveRbfSvm(next, nextLabels, settings);
    learning::SmoSettings warmSettings = settings;
    warmSettings.initialAlpha = &start;
    const learning::SmoSolution warm = learning::solveRbfSvm(next, nextLabels, warmSettings);
    REQUIRE(fresh.converged);
    REQUIRE(warm.converged);
    INFO("iterations cold " << fresh.iterations << ", warm " << warm.iterations);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int agree = 0;
    for (int k = 0; k < 1000; ++k)
    {
        Eigen::VectorXd x(next.cols());
        for (Eigen::Index i = 0; i < x.size(); ++i)
            x(i) = u(rng);
        agree += (decision(next, nextLabels, fresh, settings.gamma, x) > 0.0) ==
                         (decision(next, nextLabels, warm, settings.gamma, x) > 0.0)
                     ? 1
                     : 0;
    }
    CHECK(agree >= 995);

    // A stop during the warm start's gradient (its longest unpolled stretch otherwise) is seen.
    learning::SmoSettings stopping = warmSettings;
    stopping.shouldStop = [] { return true; };
    const learning::SmoSolution stopped = learning::solveRbfSvm(next, nextLabels, stopping);
    CHECK(stopped.stopped);
    CHECK_FALSE(stopped.converged);
    CHECK(stopped.iterations == 0);

    // An infeasible start is refused by name.
    Eigen::VectorXd unbalanced = Eigen::VectorXd::Zero(next.rows());
    unbalanced(0) = 1.0;
    warmSettings.initialAlpha = &unbalanced;
    CHECK_THROWS_WITH(learning::solveRbfSvm(next, nextLabels, warmSettings), ContainsSubstring("sum y a"));
    Eigen::VectorXd wrongSize = Eigen::VectorXd::Zero(3);
    warmSettings.initialAlpha = &wrongSize;
    CHECK_THROWS_WITH(learning::solveRbfSvm(next, nextLabels, warmSettings), ContainsSubstring("initial alpha has 3"));
}

TEST_CASE("the SMO solver stops when asked and says so", "[learning][smo]")
{
    const auto d = svm_training_data::sceneData(OMPL_INFEAS_SCENE_DIR "/planar3_post.yaml", 3000, 2);
    learning::SmoSettings settings;
    settings.gamma = scaleGamma(d.points);
    settings.C = 1e4;
    int polls = 0;
    settings.shouldStop = [&polls] { return ++polls > 3; };
    const learning::SmoSolution s = learning::solveRbfSvm(d.points, d.labels, settings);
    CHECK(s.stopped);
    CHECK_FALSE(s.converged);
    CHECK(polls == 4);
    CHECK(s.iterations > 0);
    CHECK(s.iterations <= 3 * 256);
    // An iteration cap ends it too, without claiming convergence.
    learning::SmoSettings capped = settings;
    capped.shouldStop = nullptr;
    capped.maxIterations = 50;
    const learning::SmoSolution c = learning::solveRbfSvm(d.points, d.labels, capped);
    CHECK_FALSE(c.converged);
    CHECK_FALSE(c.stopped);
    CHECK(c.iterations == 50);
}

TEST_CASE("the SMO solver rejects bad input by name", "[learning][smo]")
{
    const Eigen::MatrixXd x = Eigen::MatrixXd::Random(4, 2);
    learning::SmoSettings ok;
    CHECK_THROWS_WITH(learning::solveRbfSvm(x, {1, -1, 1}, ok), ContainsSubstring("3 labels for 4 points"));
    CHECK_THROWS_WITH(learning::solveRbfSvm(x, {1, -1, 1, 0}, ok), ContainsSubstring("labels must be +1 or -1"));
    learning::SmoSettings bad = ok;
    bad.C = 0.0;
    CHECK_THROWS_WITH(learning::solveRbfSvm(x, {1, -1, 1, -1}, bad), ContainsSubstring("must be positive"));
    bad = ok;
    bad.gamma = std::nan("");
    CHECK_THROWS_WITH(learning::solveRbfSvm(x, {1, -1, 1, -1}, bad), ContainsSubstring("must be positive"));
}
