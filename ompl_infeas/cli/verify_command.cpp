#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/scene/scene_checker.h"

namespace ompl_infeas::cli
{
    int verify(const std::vector<std::string> &args)
    {
        if (args.size() != 2)
        {
            std::cerr << "usage: ompl_infeas verify SCENE PROOF\nprints the level reached: certified (every point of the surface in collision) or vertices (every intersection point)\nexit: 0 valid, 1 invalid, 2 bad input\n";
            return kBadInput;
        }
        try
        {
            const auto scene = std::make_shared<const scene::Scene>(scene::loadScene(args[0]));
            const proof::InfeasibilityProof p = proof::loadProof(args[1]);
            if (p.dimension != scene->dimension())
            {
                std::cerr << "ompl_infeas verify: " << args[1] << " is a " << p.dimension << "-D proof; " << args[0]
                          << " has " << scene->dimension() << " active joints\n";
                return kBadInput;
            }
            const scene::SceneChecker checker(scene);
            // The scene's sphere model also certifies the facets between the points; after 1,000
            // failed facets the answer (level vertices at most) is clear.
            proof::CertificationOptions certification;
            certification.maxFailures = 1000;
            const proof::ProofVerdict verdict =
                proof::verifyProof(p, [&checker](const double *q) { return !checker.collides(q); },
                                   proof::certificationModel(*scene), certification);
            const Eigen::VectorXd start = Eigen::Map<const Eigen::VectorXd>(scene->start.data(), scene->dimension());
            const Eigen::VectorXd goal = Eigen::Map<const Eigen::VectorXd>(scene->goal.data(), scene->dimension());
            const bool sameProblem = p.start.isApprox(start, 0.0) && p.goal.isApprox(goal, 0.0);
            std::printf("%s: %zu edges checked, %zu of %zu points in collision\n", args[1].c_str(), verdict.edgesChecked,
                        verdict.pointsInvalid, p.edges.size());
            for (const std::string &note : verdict.notes)
                std::printf("  facets: %s\n", note.c_str());
            for (const std::string &reason : verdict.reasons)
                std::printf("  invalid: %s\n", reason.c_str());
            if (!sameProblem)
                std::printf("  invalid: the proof's start or goal is not the scene's\n");
            const bool valid = verdict.valid && sameProblem;
            std::printf("verdict: %s (level %s)\n", valid ? "VALID" : "INVALID", valid ? verdict.level.c_str() : "none");
            return valid ? 0 : 1;
        }
        catch (const std::exception &e)
        {
            std::cerr << "ompl_infeas verify: " << e.what() << "\n";
            return kBadInput;
        }
    }
}  // namespace ompl_infeas::cli
