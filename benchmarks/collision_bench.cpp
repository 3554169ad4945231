// Collision checking throughput on a UR5 6-DoF scene: our sphere-primitive checker (1 thread,
// all threads, double and float) against FCL checking the same spheres and primitives (our FK,
// then FCL's narrow phase pair by pair with the same early exit), side by side in one run.
//   collision_bench [--quick] [SCENE]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <fcl/narrowphase/collision.h>

#include "bench_main.h"
#include "bench_timing.h"
#include "fcl_conversions.h"
#include "ompl_infeas/cuda/collision_checker.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/scene/scene_checker.h"

using namespace ompl_infeas::scene;

using bench_timing::medianSeconds;

namespace
{
    class FclChecker
    {
    public:
        explicit FclChecker(const Scene &scene) : view_(scene.view())
        {
            for (const Obstacle<double> &o : scene.obstacles)
                obstacles_.push_back(std::make_unique<fcl::CollisionObjectd>(fcl_conversions::fclShape(o),
                                                                             fcl_conversions::fclPose(o.pose)));
            for (const RobotSphere<double> &s : scene.robot.spheres)
                spheres_.push_back(std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(s.radius)));
        }

        bool collides(const double *q)
        {
            RigidTransform<double> poses[kMaxLinks];
            forwardKinematics(view_, q, poses);
            for (int k = 0; k < view_.sphereCount; ++k)
            {
                double c[3];
                sphereCentre(view_, poses, k, c);
                spheres_[k]->setTranslation(fcl::Vector3d(c[0], c[1], c[2]));
                spheres_[k]->computeAABB();
                for (const auto &o : obstacles_)
                {
                    fcl::CollisionRequestd request;
                    fcl::CollisionResultd result;
                    if (fcl::collide(spheres_[k].get(), o.get(), request, result) > 0)
                        return true;
                }
            }
            return false;
        }

    private:
        SceneView<double> view_;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles_;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> spheres_;
    };

    // The same chain and world in float, as the GPU will check them.
    struct FloatScene
    {
        std::vector<ChainLink<float>> links;
        std::vector<RobotSphere<float>> spheres;
        std::vector<Obstacle<float>> obstacles;
        SceneView<float> view{};

        explicit FloatScene(const Scene &s)
        {
            for (const auto &l : s.robot.links)
                links.push_back({l.parent, l.type, l.variable, static_cast<float>(l.fixedValue),
                                 convertTransform<float>(l.origin),
                                 {static_cast<float>(l.axis[0]), static_cast<float>(l.axis[1]),
                                  static_cast<float>(l.axis[2])}});
            for (const auto &p : s.robot.spheres)
                spheres.push_back({p.link,
                                   {static_cast<float>(p.centre[0]), static_cast<float>(p.centre[1]),
                                    static_cast<float>(p.centre[2])},
                                   static_cast<float>(p.radius)});
            for (const auto &o : s.obstacles)
                obstacles.push_back({o.type, convertTransform<float>(o.pose),
                                     {static_cast<float>(o.size[0]), static_cast<float>(o.size[1]),
                                      static_cast<float>(o.size[2])},
                                     static_cast<float>(o.bound) * 1.0001f});  // rounding must not shrink it
            view = SceneView<float>{convertTransform<float>(s.robot.base), links.data(), static_cast<int>(links.size()),
                                    spheres.data(), static_cast<int>(spheres.size()), obstacles.data(),
                                    static_cast<int>(obstacles.size()), nullptr, 0};
        }
    };

    void row(const char *what, const char *checker, std::size_t count, double seconds, double fclSeconds)
    {
        std::printf("| %s | %s | %.0f | %.0f | %.1fx |\n", what, checker, count / seconds, 1e9 * seconds / count,
                    fclSeconds / seconds);
    }
}  // namespace

static int run(const std::vector<std::string> &args);

int main(int argc, char **argv)
{
    return bench_main::reportingErrors("collision_bench", argc, argv, run);
}

static int run(const std::vector<std::string> &args)
{
    bool quick = false, fileGiven = false;
    std::string file = OMPL_INFEAS_SCENE_DIR "/ur5_6dof_cup.yaml";
    for (const std::string &a : args)
        if (a == "--quick")
            quick = true;
        else if (a.rfind("--", 0) == 0 || a.empty() || fileGiven)
            bench_main::unknownArgument(a, "collision_bench [--quick] [SCENE]");
        else
        {
            file = a;
            fileGiven = true;
        }
    const auto scene = std::make_shared<const Scene>(loadScene(file));
    const SceneChecker checker(scene);
    FclChecker fcl(*scene);
    const FloatScene single(*scene);
    const int n = scene->dimension();
    const std::size_t count = quick ? 2000 : 200000;
    const int repeats = quick ? 1 : 5;

    // Random configurations in the limits, and the collision-free ones among many more (every
    // pair is checked for those: the worst case).
    std::mt19937 rng(42);
    std::vector<double> random(count * n), free;
    for (std::size_t k = 0; k < count; ++k)
        for (int i = 0; i < n; ++i)
            random[k * n + i] =
                std::uniform_real_distribution<double>(scene->robot.lower[i], scene->robot.upper[i])(rng);
    while (free.size() < count * n)
    {
        std::vector<double> q(n);
        for (int i = 0; i < n; ++i)
            q[i] = std::uniform_real_distribution<double>(scene->robot.lower[i], scene->robot.upper[i])(rng);
        if (!checker.collides(q.data()))
            free.insert(free.end(), q.begin(), q.end());
    }
    std::printf("collision_bench: %s, %zu spheres, %zu obstacles, %zu configurations per set, %u hardware threads\n"
                "ns/config = nanoseconds per configuration; speed-up = FCL's time / ours\n\n",
                scene->name.c_str(), scene->robot.spheres.size(), scene->obstacles.size(), count,
                std::thread::hardware_concurrency());
    std::printf("| configurations | checker | configs/s | ns/config | speed-up over FCL |\n|---|---|---|---|---|\n");
    bool agree = true;
    for (const auto &[what, set] : {std::make_pair("random", &random), std::make_pair("collision-free", &free)})
    {
        std::vector<std::uint8_t> ours(count), theirs(count), fl(count);
        const double tFcl = medianSeconds(repeats, [&] {
            for (std::size_t k = 0; k < count; ++k)
                theirs[k] = fcl.collides(set->data() + k * n) ? 1 : 0;
        });
        const double tOne = medianSeconds(repeats, [&] { checker.checkBatch(set->data(), count, ours.data(), nullptr, 1); });
        const double tAll = medianSeconds(repeats, [&] { checker.checkBatch(set->data(), count, ours.data()); });
        std::vector<float> qf(set->begin(), set->end());
        const double tFloat = medianSeconds(repeats, [&] {
            for (std::size_t k = 0; k < count; ++k)
                fl[k] = configurationCollides(single.view, qf.data() + k * n) ? 1 : 0;
        });
        std::size_t mismatches = 0, floatMismatches = 0;
        for (std::size_t k = 0; k < count; ++k)
        {
            mismatches += ours[k] != theirs[k];
            floatMismatches += ours[k] != fl[k];
        }
        row(what, "FCL 0.7, 1 thread", count, tFcl, tFcl);
        row(what, "ours double, 1 thread", count, tOne, tFcl);
        row(what, "ours double, all threads", count, tAll, tFcl);
        row(what, "ours float, 1 thread", count, tFloat, tFcl);
        if (ompl_infeas::cuda::available())
        {
            // The GPU needs millions of configurations to fill: the set, repeated.
            const std::size_t copies = quick ? 1 : 50, big = count * copies;
            std::vector<double> many(big * n);
            for (std::size_t c = 0; c < copies; ++c)
                std::copy(set->begin(), set->end(), many.begin() + static_cast<std::ptrdiff_t>(c * count * n));
            std::vector<std::uint8_t> gpuVerdicts(big);
            ompl_infeas::cuda::DeviceCollisionChecker gpu(*scene);
            gpu.checkBatch(many.data(), big, gpuVerdicts.data());  // warm-up
            std::vector<double> kernel;
            const double tWall = medianSeconds(repeats, [&] {
                gpu.checkBatch(many.data(), big, gpuVerdicts.data());
                kernel.push_back(gpu.lastKernelMilliseconds() / 1000.0);
            });
            std::sort(kernel.begin(), kernel.end());
            const double tKernel = kernel[kernel.size() / 2];
            std::size_t gpuMismatches = 0;
            for (std::size_t k = 0; k < big; ++k)
                gpuMismatches += gpuVerdicts[k] != ours[k % count];
            row(what, "CUDA double, kernel (CUDA events)", big, tKernel, tFcl * copies);
            row(what, "CUDA double, with transfers", big, tWall, tFcl * copies);
            if (gpuMismatches > 0)
                std::printf("| %s | CUDA verdicts differ from the CPU's: %zu | | | |\n", what, gpuMismatches);
            agree = agree && gpuMismatches == 0;
        }
        if (mismatches + floatMismatches > 0)
            std::printf("| %s | verdicts differ from FCL: %zu (double), %zu (float vs double) | | | |\n", what,
                        mismatches, floatMismatches);
        agree = agree && mismatches == 0;
    }
    return agree ? 0 : 1;
}
