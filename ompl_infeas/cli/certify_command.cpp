// ompl_infeas certify: a saved proof brought to level certified where it can be, by tracing its
// own function at shifted levels (docs/planner.md, "Shifted levels"), as the planner does after
// a refusal.
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "ompl_infeas/core/parse_number.h"
#include "ompl_infeas/planner/level_search.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/level_retrace.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/proof/proof_input.h"
#include "ompl_infeas/scene/scene_checker.h"

namespace ompl_infeas::cli
{
    namespace
    {
        const char *const kCertifyUsage =
            "usage: ompl_infeas certify SCENE PROOF OUT [--levels N]\n"
            "certifies PROOF's facets; where certification fails on one side of its surface only, traces its\n"
            "function again at up to N shifted levels (default 3) and writes the first proof certified to OUT\n"
            "exit: 0 certified (OUT written), 1 not certified (OUT not written), 2 bad input\n";
    }  // namespace

    int certify(const std::vector<std::string> &args)
    {
        std::vector<std::string> files;
        int levels = 3;
        for (std::size_t a = 0; a < args.size(); ++a)
        {
            if (args[a] == "--levels")
            {
                if (a + 1 >= args.size())
                    return badInput("certify", "--levels needs a count", kCertifyUsage);
                long n = 0;
                if (!parseWhole(args[++a], n) || n < 0 || n > 16)
                    return badInput("certify", "--levels must be an integer 0-16, got '" + args[a] + "'",
                                    kCertifyUsage);
                levels = static_cast<int>(n);
            }
            else if (!args[a].empty() && args[a][0] == '-')
                return badInput("certify", "unknown option '" + args[a] + "'", kCertifyUsage);
            else
                files.push_back(args[a]);
        }
        if (files.size() != 3)
            return badInput("certify", "needs SCENE, PROOF and OUT", kCertifyUsage);
        try
        {
            const proof::ProofInput in = proof::loadProofInput(files[0], files[1]);
            const proof::InfeasibilityProof &original = in.proof;
            if (!in.sameProblem)
            {
                std::printf("%s: its start or goal is not the scene's\nnot certified\n", files[1].c_str());
                return 1;
            }
            for (const std::string &reason : in.held.notInert)
                std::printf("%s: %s\n", files[1].c_str(), reason.c_str());
            if (!in.held.notInert.empty())
            {
                std::printf("not certified\n");
                return 1;
            }
            const scene::SceneChecker checker(in.held.scene);
            const auto validity = [&checker](const double *q) { return !checker.collides(q); };
            proof::CertificationOptions options;
            const proof::CertificationModel model = proof::certificationModel(*in.held.scene);
            // Enough failures to say which side they are on; more only cost time.
            options.maxFailures = 256;
            options.examples = options.maxFailures;
            detail::LevelSearch search;
            proof::InfeasibilityProof p = original;
            for (int level = 0;; ++level)
            {
                // The vertices first (and closure, parity, the start and goal): a shifted level that
                // meets free space is too far, and an invalid proof is not certified at any level.
                const proof::ProofVerdict vertices = proof::verifyProof(p, validity);
                const bool freeVertices = vertices.pointsInvalid < p.edges.size();
                std::printf("level M = %.4g: %zu edges, %zu free vertices", level == 0 ? 0.0 : -search.shift(),
                            p.edges.size(), p.edges.size() - vertices.pointsInvalid);
                bool another = false;
                if (vertices.valid)
                {
                    const proof::FacetCertification c = proof::certifyFacets(p, model, options);
                    std::printf("; %s\n", proof::describe(c).c_str());
                    if (c.complete())
                    {
                        p.level = "certified";
                        proof::saveProof(p, files[2]);
                        std::printf("certified: written to %s\n", files[2].c_str());
                        return 0;
                    }
                    another = search.refused(proof::failureValues(p, c));
                }
                else
                {
                    std::printf("; not valid at level vertices\n");
                    if (level == 0)
                        return 1;
                    another = freeVertices && search.tooFar();
                }
                if (!another || level >= levels)
                {
                    std::printf("not certified\n");
                    return 1;
                }
                p = proof::traceShiftedLevel(original, search.shift());
            }
        }
        catch (const std::exception &e)
        {
            std::cerr << "ompl_infeas certify: " << e.what() << "\n";
            return kBadInput;
        }
    }
}  // namespace ompl_infeas::cli
