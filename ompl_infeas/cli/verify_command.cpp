#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "usage.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/proof/proof_input.h"
#include "ompl_infeas/scene/scene_checker.h"

namespace ompl_infeas::cli
{
    int verify(const std::vector<std::string> &args)
    {
        if (args.size() != 2)
        {
            std::cerr << kVerifyUsage;
            return kBadInput;
        }
        try
        {
            const proof::ProofInput in = proof::loadProofInput(args[0], args[1]);
            const proof::InfeasibilityProof &p = in.proof;
            const auto &scene = in.held.scene;
            if (!p.heldJoints.empty())
                std::printf("%s holds %zu joint(s) of %s at their start values; checked against the %d-D problem of "
                            "the others\n",
                            args[1].c_str(), p.heldJoints.size(), args[0].c_str(), scene->dimension());
            const scene::SceneChecker checker(scene);
            // The scene's sphere model also certifies the facets between the points; once more
            // facets have failed than certify may retry, the answer (level vertices at most) is
            // clear. (verifyProof stops no sooner than that whatever it is asked.)
            proof::CertificationOptions certification;
            certification.maxFailures = proof::kMostRetryFacets + 1;
            const proof::CertificationModel model = proof::certificationModel(*in.held.scene);
            const proof::ProofVerdict verdict =
                proof::verifyProof(p, [&checker](const double *q) { return !checker.collides(q); }, model,
                                   certification);
            std::printf("%s: %zu edges checked, %zu of %zu points in collision\n", args[1].c_str(), verdict.edgesChecked,
                        verdict.pointsInvalid, p.edges.size());
            for (const std::string &note : verdict.notes)
                std::printf("  facets: %s\n", note.c_str());
            for (const std::string &reason : verdict.reasons)
                std::printf("  invalid: %s\n", reason.c_str());
            for (const std::string &reason : in.held.notInert)
                std::printf("  invalid: %s\n", reason.c_str());
            if (!in.sameProblem)
                std::printf("  invalid: the proof's start or goal is not the scene's\n");
            const bool valid = verdict.valid && in.sameProblem && in.held.notInert.empty();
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
