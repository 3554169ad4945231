// How soon solve() returns after its termination condition fires: InfeasibilityPRM on shipped
// scenes, stopped at random moments of a solve (so that every stage gets hit: roadmap, learning,
// seeds, tracing, checking), reporting the overrun (return time minus stop time) per scene, and
// per stage the planner was in when the condition fired (InfeasibilityPRM::getStage()).
// The planner's target is 0.2 s (the planner issue); this measures it, it does not assert it.
//   ptc_latency [--quick] [RUNS]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "bench_main.h"
#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/scene/ompl_setup.h"

static int run(const std::vector<std::string> &args);

int main(int argc, char **argv)
{
    return bench_main::reportingErrors("ptc_latency", argc, argv, run);
}

static int run(const std::vector<std::string> &args)
{
    if (args.size() > 1 || (args.size() == 1 && args[0].rfind("--", 0) == 0 && args[0] != "--quick"))
        bench_main::unknownArgument(args.back(), "ptc_latency [--quick | RUNS]");
    const bool quick = args.size() == 1 && args[0] == "--quick";
    const int runs = quick ? 1 : (args.empty() ? 20 : static_cast<int>(bench_main::wholeNumber("RUNS", args[0], 1)));
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::vector<std::string> scenes =
        quick ? std::vector<std::string>{"point2d_enclosed_goal.yaml"}
              : std::vector<std::string>{"planar3_post.yaml", "packbot_5dof_crate.yaml", "ur5_6dof_cup.yaml",
                                         "lwa4d_6dof_shelf.yaml", "ur5_5dof_ball.yaml", "ur5_6dof_ball.yaml"};
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> stopAt(quick ? 0.2 : 0.5, quick ? 1.0 : 8.0);
    std::printf("%-26s %5s | %9s %9s %9s | %s\n", "scene", "runs", "median s", "p90 s", "max s", "over 0.2 s");
    std::map<std::string, std::vector<double>> byStage;  // over all scenes
    for (const std::string &name : scenes)
    {
        std::vector<double> overrun;
        for (int r = 0; r < runs; ++r)
        {
            auto setup = ompl_infeas::scene::makeSimpleSetup(std::string(OMPL_INFEAS_SCENE_DIR "/") + name);
            auto planner = std::make_shared<ompl_infeas::InfeasibilityPRM>(setup->getSpaceInformation());
            setup->setPlanner(planner);
            setup->setup();
            const double limit = stopAt(rng);
            const auto begin = std::chrono::steady_clock::now();
            const auto deadline = begin + std::chrono::duration<double>(limit);
            // The stage at the first evaluation past the deadline (any thread may evaluate it).
            std::once_flag once;
            std::string stage = "none";
            const ompl::base::PlannerTerminationCondition ptc([&] {
                if (std::chrono::steady_clock::now() < deadline)
                    return false;
                std::call_once(once, [&] { stage = planner->getStage(); });
                return true;
            });
            setup->solve(ptc);
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            overrun.push_back(std::max(0.0, elapsed - limit));
            byStage[stage].push_back(overrun.back());
        }
        std::sort(overrun.begin(), overrun.end());
        const auto over = std::count_if(overrun.begin(), overrun.end(), [](double o) { return o > 0.2; });
        std::printf("%-26s %5d | %9.3f %9.3f %9.3f | %ld\n", name.c_str(), runs, overrun[overrun.size() / 2],
                    overrun[std::min(overrun.size() - 1, overrun.size() * 9 / 10)], overrun.back(),
                    static_cast<long>(over));
    }
    std::printf("\n%-26s %5s | %9s %9s %9s | %s\n", "stage when it fired", "runs", "median s", "p90 s", "max s",
                "over 0.2 s");
    for (auto &[stage, values] : byStage)
    {
        std::sort(values.begin(), values.end());
        const auto over = std::count_if(values.begin(), values.end(), [](double o) { return o > 0.2; });
        std::printf("%-26s %5zu | %9.3f %9.3f %9.3f | %ld\n", stage.c_str(), values.size(), values[values.size() / 2],
                    values[std::min(values.size() - 1, values.size() * 9 / 10)], values.back(),
                    static_cast<long>(over));
    }
    return 0;
}
