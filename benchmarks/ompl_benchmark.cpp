// OMPL's benchmark harness over a scene file: InfeasibilityPRM beside PRM, LazyPRM, SPARS
// (OMPL's heuristic INFEASIBLE) and RRTConnect, same time and memory limits, N runs each,
// written as a standard OMPL benchmark log (for ompl_benchmark_statistics.py and Planner Arena).
//   ompl_benchmark SCENE [--runs N] [--time S] [--memory MB] [--log FILE] [--planners a,b,...]
// Each InfeasibilityPRM run also gets "proof verified BOOLEAN": verifyProof on its proof.
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "bench_main.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/scene/ompl_setup.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

static int run(const std::vector<std::string> &args);

int main(int argc, char **argv)
{
    return bench_main::reportingErrors("ompl_benchmark", argc, argv, run);
}

static int run(const std::vector<std::string> &args)
{
    std::string sceneFile, log, planners = "InfeasibilityPRM,PRM,LazyPRM,SPARS,RRTConnect";
    // The GPU backend joins the default list where a device is usable.
    if (ompl_infeas::cuda::available())
        planners = "InfeasibilityPRM,InfeasibilityPRM_cuda,PRM,LazyPRM,SPARS,RRTConnect";
    unsigned runs = 10;
    double seconds = 30.0, memory = 4096.0;
    for (std::size_t i = 0; i < args.size(); ++i)
    {
        const std::string &a = args[i];
        const bool hasValue = i + 1 < args.size();
        if (a == "--runs" && hasValue)
            runs = static_cast<unsigned>(bench_main::wholeNumber(a, args[++i], 1));
        else if (a == "--time" && hasValue)
            seconds = bench_main::positiveNumber(a, args[++i]);
        else if (a == "--memory" && hasValue)
            memory = bench_main::positiveNumber(a, args[++i]);
        else if (a == "--log" && hasValue)
            log = args[++i];
        else if (a == "--planners" && hasValue)
            planners = args[++i];
        else if (!a.empty() && a[0] != '-' && sceneFile.empty())
            sceneFile = a;
        else
            bench_main::unknownArgument(a, "ompl_benchmark SCENE [--runs N] [--time S] [--memory MB] [--log FILE] "
                                           "[--planners InfeasibilityPRM,InfeasibilityPRM_cuda,PRM,LazyPRM,SPARS,"
                                           "RRTConnect]");
    }
    if (sceneFile.empty())
    {
        std::cerr << "ompl_benchmark: no scene file given\n";
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        const auto scene = std::make_shared<const ompl_infeas::scene::Scene>(ompl_infeas::scene::loadScene(sceneFile));
        auto setup = ompl_infeas::scene::makeSimpleSetup(scene);
        const ob::SpaceInformationPtr si = setup->getSpaceInformation();
        ompl::tools::Benchmark benchmark(*setup, scene->name);
        benchmark.addExperimentParameter("scene", "VARCHAR(512)", scene->file);
        std::stringstream list(planners);
        for (std::string name; std::getline(list, name, ',');)
        {
            if (name == "InfeasibilityPRM" || name == "InfeasibilityPRM_cuda")
            {
                // Two names, two backends: Planner Arena tells planners apart by name.
                auto ours = std::make_shared<ompl_infeas::InfeasibilityPRM>(si);
                const bool gpu = name == "InfeasibilityPRM_cuda";
                ours->setBackend(gpu ? "cuda" : "cpu");
                ours->setName(name);
                if (gpu && !ompl_infeas::cuda::available())
                {
                    std::cerr << "ompl_benchmark: InfeasibilityPRM_cuda needs a usable CUDA device ("
                              << ompl_infeas::cuda::queryDevices().whyNone << ")\n";
                    return 2;
                }
                benchmark.addPlanner(ours);
            }
            else if (name == "PRM")
                benchmark.addPlanner(std::make_shared<og::PRM>(si));
            else if (name == "LazyPRM")
                benchmark.addPlanner(std::make_shared<og::LazyPRM>(si));
            else if (name == "SPARS")
                benchmark.addPlanner(std::make_shared<og::SPARS>(si));
            else if (name == "RRTConnect")
                benchmark.addPlanner(std::make_shared<og::RRTConnect>(si));
            else
            {
                std::cerr << "ompl_benchmark: unknown planner '" << name << "'\n";
                return 2;
            }
        }
        // After each run: our planner's proof, re-checked independently, as a run property.
        const ompl_infeas::scene::SceneChecker checker(scene);
        benchmark.setPostRunEvent([&checker](const ob::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run) {
            const auto *ours = dynamic_cast<const ompl_infeas::InfeasibilityPRM *>(planner.get());
            if (ours == nullptr)
                return;
            const auto proof = ours->getProof();
            const bool verified =
                proof && ompl_infeas::proof::verifyProof(*proof, [&checker](const double *q) {
                             return !checker.collides(q);
                         }).valid;
            run["proof verified BOOLEAN"] = verified ? "1" : "0";
        });
        ompl::tools::Benchmark::Request request(seconds, memory, runs);
        request.displayProgress = false;
        benchmark.benchmark(request);
        if (log.empty())
            log = scene->name + ".log";
        if (!benchmark.saveResultsToFile(log.c_str()))
        {
            std::cerr << "ompl_benchmark: could not write " << log << "\n";
            return 1;
        }
        std::printf("ompl_benchmark: %u runs per planner on %s, log in %s\n", runs, scene->name.c_str(), log.c_str());
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "ompl_benchmark: " << e.what() << "\n";
        return 2;
    }
}
