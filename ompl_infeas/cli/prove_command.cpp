#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "commands.h"
#include "usage.h"
#include "render_output.h"
#include "ompl_infeas/core/parse_number.h"
#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/scene/inert_joints.h"
#include "ompl_infeas/scene/ompl_setup.h"

namespace ompl_infeas::cli
{
    namespace
    {
        int bad(const std::string &message)
        {
            return badInput("prove", message, kProveUsage);
        }

        // The roadmap as PlannerData sees it (milestones and edges, in configuration coordinates).
        render::Roadmap roadmapOf(const InfeasibilityPRM &planner, const ompl::base::SpaceInformationPtr &si)
        {
            ompl::base::PlannerData data(si);
            planner.getPlannerData(data);
            render::Roadmap roadmap;
            const unsigned n = si->getStateDimension();
            for (unsigned v = 0; v < data.numVertices(); ++v)
            {
                const auto *state = data.getVertex(v).getState()->as<ompl::base::RealVectorStateSpace::StateType>();
                roadmap.vertices.emplace_back(state->values, state->values + n);
            }
            for (unsigned v = 0; v < data.numVertices(); ++v)
            {
                std::vector<unsigned> out;
                data.getEdges(v, out);
                for (const unsigned w : out)
                    if (v < w || !data.edgeExists(w, v))
                        roadmap.edges.emplace_back(v, w);
            }
            return roadmap;
        }

        // Draws the scene after a solve: the roadmap, and the proof when there is one. A picture
        // that cannot be written is reported but does not change the solve's exit code.
        void drawOutcome(const ompl::geometric::SimpleSetup &setup, const InfeasibilityPRM &planner,
                         const std::string &file)
        {
            const auto *checker = dynamic_cast<const scene::SceneValidityChecker *>(
                setup.getSpaceInformation()->getStateValidityChecker().get());
            if (checker == nullptr)
                return;
            const render::Roadmap roadmap = roadmapOf(planner, setup.getSpaceInformation());
            render::PictureInput input;
            input.scene = &checker->checker()->scene();
            input.roadmap = &roadmap;
            const auto proof = planner.getProof();
            input.proof = proof.get();
            try
            {
                writeRenderOutput(input, file, render::View::Automatic);
                std::printf("picture written to %s\n", file.c_str());
            }
            catch (const std::exception &e)
            {
                std::cerr << "ompl_infeas prove: " << e.what() << "\n";
            }
        }
    }  // namespace

    int prove(const std::vector<std::string> &args)
    {
        std::string sceneFile, proofFile, refusedFile, renderFile, backend = "auto";
        double seconds = 60.0, seed = -1, lambda = -1, subdivision = -1;
        bool quiet = false, keepInert = false;
        std::vector<std::pair<std::string, std::string>> settings;
        for (std::size_t i = 0; i < args.size(); ++i)
        {
            const std::string &a = args[i];
            auto value = [&](double &out) {
                return i + 1 < args.size() && parseWhole(args[++i], out);
            };
            if (a == "--time")
            {
                if (!value(seconds) || !(seconds > 0))
                    return bad("--time expects a positive number of seconds");
            }
            else if (a == "--seed")
            {
                if (!value(seed) || seed < 0)
                    return bad("--seed expects a non-negative integer");
            }
            else if (a == "--lambda")
            {
                if (!value(lambda) || !(lambda >= 0))
                    return bad("--lambda expects a simplex size >= 0 (unit cube of the joint limits; 0 = automatic)");
            }
            else if (a == "--subdivision")
            {
                if (!value(subdivision) || subdivision < 1)
                    return bad("--subdivision expects an integer >= 1");
            }
            else if (a == "--backend")
            {
                if (i + 1 >= args.size())
                    return bad("--backend expects auto, cpu or cuda");
                backend = args[++i];
            }
            else if (a == "--proof")
            {
                if (i + 1 >= args.size())
                    return bad("--proof expects a file name");
                proofFile = args[++i];
            }
            else if (a == "--refused")
            {
                if (i + 1 >= args.size())
                    return bad("--refused expects a file name");
                refusedFile = args[++i];
            }
            else if (a == "--render")
            {
                if (i + 1 >= args.size())
                    return bad("--render expects a file name ending in .svg, .png or .html");
                renderFile = args[++i];
            }
            else if (a == "--set")
            {
                const std::string setting = i + 1 < args.size() ? args[++i] : std::string();
                const std::size_t equals = setting.find('=');
                if (equals == std::string::npos || equals == 0)
                    return bad("--set expects PARAMETER=VALUE, got '" + setting + "'");
                settings.emplace_back(setting.substr(0, equals), setting.substr(equals + 1));
            }
            else if (a == "--quiet")
                quiet = true;
            else if (a == "--keep-inert-joints")
                keepInert = true;
            else if (const auto error = takeSceneArgument(a, sceneFile))
                return bad(*error);
        }
        if (sceneFile.empty())
            return bad("no scene file given");
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        if (seed >= 0)
            ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
        try
        {
            auto scene = std::make_shared<const scene::Scene>(scene::loadScene(sceneFile));
            // A joint that moves no collision geometry leaves every path's validity unchanged:
            // the problem of the other joints is the same problem, one dimension lower.
            std::vector<std::string> held;
            if (!keepInert)
            {
                const std::vector<int> inert = scene::inertJoints(*scene);
                if (!inert.empty() && static_cast<int>(inert.size()) < scene->dimension())
                {
                    for (const int j : inert)
                    {
                        held.push_back(scene->robot.jointNames[j]);
                        if (!quiet)
                            std::printf("joint '%s' moves no collision geometry: held at its start value %.6g\n",
                                        held.back().c_str(), scene->start[j]);
                    }
                    scene = std::make_shared<const scene::Scene>(scene::holdJoints(*scene, inert));
                    if (!quiet)
                        std::printf("planning in the %d-D problem of the other joints (--keep-inert-joints: all %d)\n",
                                    scene->dimension(), scene->dimension() + static_cast<int>(inert.size()));
                }
            }
            auto setup = scene::makeSimpleSetup(scene);
            auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
            planner->setBackend(backend);
            if (lambda >= 0)
                planner->setLambda(lambda);
            if (subdivision >= 1)
                planner->setSubdivision(static_cast<int>(subdivision));
            for (const auto &[name, text] : settings)
            {
                if (!planner->params().hasParam(name))
                    return bad("--set: the planner has no parameter '" + name + "'");
                // OMPL's setParam reports a rejected value by returning false or by throwing.
                bool accepted = false;
                std::string why;
                try
                {
                    accepted = planner->params().setParam(name, text);
                }
                catch (const std::exception &e)
                {
                    why = std::string(": ") + e.what();
                }
                if (!accepted)
                    return bad("--set: parameter '" + name + "' rejected the value '" + text + "'" + why);
            }
            if (!quiet)
                planner->setCycleCallback([](const CycleReport &r) {
                    std::printf("cycle %3d: %6zu samples (%zu colliding), inner %s %zu, %5zu support vectors (gamma %.3g, lambda %.3g), "
                                "%7zu edges, %6zu free points | roadmap %.2fs learn %.2fs seeds %.2fs triangulate %.2fs "
                                "check %.2fs | %s\n",
                                r.cycle, r.milestones, r.invalidSamples, r.innerSide.empty() ? "-" : r.innerSide.c_str(),
                                r.innerMilestones, r.supportVectors, r.gamma, r.lambda, r.tracedEdges, r.freePoints,
                                r.roadmap, r.learn, r.seeds, r.triangulate, r.check, r.outcome.c_str());
                    const MilestonePlacement &p = r.freePlacement;
                    if (p.start + p.goal + p.elsewhere > 0)
                        std::printf("           the free points joined: start %zu, goal %zu, elsewhere %zu (%zu without "
                                    "an edge)\n",
                                    p.start, p.goal, p.elsewhere, p.unconnected);
                    std::fflush(stdout);
                });
            setup->setPlanner(planner);
            const ompl::base::PlannerStatus status = setup->solve(seconds);
            const double elapsed = setup->getLastPlanComputationTime();
            if (!renderFile.empty())
                drawOutcome(*setup, *planner, renderFile);
            if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
            {
                std::printf("path found: %zu states, length %.4f, %.2f s%s\n",
                            setup->getSolutionPath().getStateCount(), setup->getSolutionPath().length(), elapsed,
                            held.empty() ? "" : " (in the joints not held; the held ones may move as they like)");
                return kPathFound;
            }
            if (status == ompl::base::PlannerStatus::INFEASIBLE)
            {
                auto proof = std::make_shared<proof::InfeasibilityProof>(*planner->getProof());
                proof->heldJoints = held;
                std::printf("proven infeasible in %.2f s: %zu intersection points, all in collision; closed surface; "
                            "start and goal separated (%d crossings); level '%s'%s\n",
                            elapsed, proof->edges.size(), proof->crossings, proof->level.c_str(),
                            proof->level == "certified" ? " (every point of the surface in collision)" : "");
                if (!proofFile.empty())
                {
                    proof::saveProof(*proof, proofFile);
                    std::printf("proof written to %s\n", proofFile.c_str());
                }
                return kInfeasible;
            }
            if (status == ompl::base::PlannerStatus::INVALID_START || status == ompl::base::PlannerStatus::INVALID_GOAL)
                return bad(sceneFile + ": the " +
                           std::string(status == ompl::base::PlannerStatus::INVALID_START ? "start" : "goal") +
                           " configuration is in collision");
            std::printf("time limit reached after %.2f s: no path and no proof\n", elapsed);
            if (const auto refused = planner->getRefusedProof(); refused && !refusedFile.empty())
            {
                proof::InfeasibilityProof out = *refused;
                out.heldJoints = held;
                proof::saveProof(out, refusedFile);
                std::printf("refused proof (level vertices, %zu intersection points, cycle %d) written to %s\n",
                            out.edges.size(), out.cycles, refusedFile.c_str());
            }
            return kTimeLimit;
        }
        catch (const scene::SceneError &e)
        {
            return bad(e.what());
        }
        catch (const ompl::Exception &e)
        {
            return bad(e.what());
        }
        catch (const proof::ProofFileError &e)
        {
            return bad(e.what());
        }
    }
}  // namespace ompl_infeas::cli
