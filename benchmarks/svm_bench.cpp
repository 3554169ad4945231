// RBF-SVM training: our SMO solver (interruptible, what the planner uses) against libsvm 3.x on
// the same planner-shaped training sets, side by side in one run: median wall time of each, their
// ratio, support vectors, and how often the two decision functions agree in sign.
//   svm_bench [--quick]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "bench_main.h"
#include "bench_timing.h"
#include "libsvm_reference.h"
#include "ompl_infeas/learning/smo_solver.h"
#include "ompl_infeas/manifold/implicit_function.h"
#include "svm_training_data.h"

using namespace ompl_infeas;

using bench_timing::medianSeconds;

namespace
{
    double scaleGamma(const Eigen::MatrixXd &x)
    {
        const double variance = (x.array() - x.mean()).square().mean();
        return 1.0 / (static_cast<double>(x.cols()) * variance);
    }
}  // namespace

static int run(const std::vector<std::string> &args);

int main(int argc, char **argv)
{
    return bench_main::reportingErrors("svm_bench", argc, argv, run);
}

static int run(const std::vector<std::string> &args)
{
    bench_main::onlyFlags(args, {"--quick"}, "svm_bench [--quick]");
    const bool quick = !args.empty();
    const int repeats = quick ? 1 : 3;
    struct Case
    {
        const char *scene;
        std::size_t rows;
    };
    const std::vector<Case> cases = quick ? std::vector<Case>{{"planar3_post.yaml", 1500}}
                                          : std::vector<Case>{{"planar3_post.yaml", 4000},
                                                              {"planar3_post.yaml", 11000},
                                                              {"packbot_5dof_crate.yaml", 4000},
                                                              {"packbot_5dof_crate.yaml", 11000},
                                                              {"ur5_6dof_cup.yaml", 11000}};
    const double C = 1e4, tolerance = 1e-3;
    std::printf("%-26s %6s %5s | %9s %9s %6s | %7s %7s | %8s\n", "scene", "rows", "inner", "ours s", "libsvm s",
                "ratio", "SV ours", "SV lib", "agree");
    for (const Case &c : cases)
    {
        const auto data =
            svm_training_data::sceneData(std::string(OMPL_INFEAS_SCENE_DIR "/") + c.scene, c.rows, 7);
        const auto inner = std::count(data.labels.begin(), data.labels.end(), 1);
        const double gamma = scaleGamma(data.points);
        learning::SmoSettings settings;
        settings.gamma = gamma;
        settings.C = C;
        settings.tolerance = tolerance;
        learning::SmoSolution ours;
        libsvm_reference::Model reference;
        const double tOurs = medianSeconds(repeats, [&] { ours = learning::solveRbfSvm(data.points, data.labels, settings); });
        const double tLib = medianSeconds(repeats, [&] { reference = libsvm_reference::train(data.points, data.labels, gamma, C, tolerance); });
        std::size_t sv = 0;
        for (Eigen::Index t = 0; t < ours.alpha.size(); ++t)
            sv += ours.alpha(t) > 0.0 ? 1 : 0;
        // Agreement on fresh uniform points of the cube.
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const int probes = 2000;
        int agree = 0;
        for (int k = 0; k < probes; ++k)
        {
            Eigen::VectorXd x(data.points.cols());
            for (Eigen::Index i = 0; i < x.size(); ++i)
                x(i) = u(rng);
            double f = ours.bias;
            for (Eigen::Index t = 0; t < ours.alpha.size(); ++t)
                if (ours.alpha(t) > 0.0)
                    f += data.labels[static_cast<std::size_t>(t)] * ours.alpha(t) *
                         std::exp(-gamma * (data.points.row(t).transpose() - x).squaredNorm());
            agree += (f > 0.0) == (reference.value(x, gamma) > 0.0) ? 1 : 0;
        }
        std::printf("%-26s %6zu %5ld | %9.3f %9.3f %6.2f | %7zu %7ld | %7.2f%%%s\n", c.scene, c.rows,
                    static_cast<long>(inner), tOurs, tLib, tOurs / tLib, sv,
                    static_cast<long>(reference.supportVectors.rows()), 100.0 * agree / probes,
                    ours.converged ? "" : " (not converged)");
    }
    return 0;
}
