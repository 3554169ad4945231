#include <cstdio>
#include <memory>
#include <iostream>

#include "commands.h"
#include "usage.h"
#include "ompl_infeas/proof/proof_scene.h"
#include "render_output.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/render/canvas.h"

namespace ompl_infeas::cli
{
    namespace
    {
        int bad(const std::string &message)
        {
            return badInput("render", message, kRenderUsage);
        }
    }  // namespace

    int render(const std::vector<std::string> &args)
    {
        std::string sceneFile, proofFile, out;
        render::View view = render::View::Automatic;
        for (std::size_t i = 0; i < args.size(); ++i)
        {
            const std::string &a = args[i];
            if (a == "--proof" || a == "--out" || a == "--view")
            {
                if (i + 1 >= args.size())
                    return bad(a + " expects a value");
                const std::string &v = args[++i];
                if (a == "--proof")
                    proofFile = v;
                else if (a == "--out")
                    out = v;
                else if (!render::parseView(v, view))
                    return bad("--view expects auto, cspace or workspace, not '" + v + "'");
            }
            else if (const auto error = takeSceneArgument(a, sceneFile))
                return bad(*error);
        }
        if (sceneFile.empty())
            return bad("no scene file given");
        try
        {
            auto loaded = std::make_shared<const scene::Scene>(scene::loadScene(sceneFile));
            proof::InfeasibilityProof p;
            render::PictureInput input;
            if (!proofFile.empty())
            {
                p = proof::loadProof(proofFile);
                input.proof = &p;
                // A proof that holds joints is drawn in the problem of the others; one whose held
                // joint moves geometry here is still drawn, as verify would refuse it, with a warning.
                const proof::ProofScene held = proof::proofScene(loaded, p);
                for (const std::string &line : held.notInert)
                    std::fprintf(stderr, "ompl_infeas render: warning: %s: %s; the proof is not valid for it\n",
                                 sceneFile.c_str(), line.c_str());
                loaded = held.scene;
            }
            const scene::Scene &s = *loaded;
            input.scene = &s;
            if (out.empty())
                out = s.name + ".svg";
            writeRenderOutput(input, out, view);
            std::printf("wrote %s\n", out.c_str());
            return 0;
        }
        catch (const std::exception &e)
        {
            return bad(e.what());
        }
    }
}  // namespace ompl_infeas::cli
