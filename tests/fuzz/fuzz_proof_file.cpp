// Fuzz target: the proof file loader, and verify on what it loads. Bad input must be a
// ProofFileError with a message; a loaded proof of the point robot's size is verified (with
// facet certification) against its scene, which must give a verdict, never throw or crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <unistd.h>

#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/scene/scene_checker.h"
#include "scene_dir.h"

namespace
{
    struct Fixture
    {
        std::string file;
        std::shared_ptr<const ompl_infeas::scene::Scene> scene;
        std::unique_ptr<ompl_infeas::scene::SceneChecker> checker;

        Fixture()
        {
            std::string pattern = (std::filesystem::temp_directory_path() / "fuzz_proof_XXXXXX").string();
            const int fd = mkstemp(pattern.data());
            if (fd >= 0)
                close(fd);
            file = pattern;
            scene = std::make_shared<const ompl_infeas::scene::Scene>(
                ompl_infeas::scene::loadScene(fuzzSceneDir() + "/point2d_enclosed_goal.yaml"));
            checker = std::make_unique<ompl_infeas::scene::SceneChecker>(scene);
        }
        ~Fixture()
        {
            std::remove(file.c_str());
        }
    };
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static Fixture f;
    {
        std::ofstream out(f.file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
    }
    ompl_infeas::proof::InfeasibilityProof p;
    try
    {
        p = ompl_infeas::proof::loadProof(f.file);
    }
    catch (const ompl_infeas::proof::ProofFileError &e)
    {
        if (std::string(e.what()).empty())
            std::abort();
        return 0;
    }
    // Small 2-D proofs only: the point is the checks' robustness, not their run time.
    if (p.dimension != 2 || p.edges.size() > 4096 || p.supportVectors.rows() > 4096)
        return 0;
    const ompl_infeas::scene::SceneChecker &checker = *f.checker;
    ompl_infeas::proof::CertificationOptions options;
    options.threads = 1;
    options.maxDepth = 8;
    const ompl_infeas::proof::ProofVerdict v = ompl_infeas::proof::verifyProof(
        p, [&checker](const double *q) { return !checker.collides(q); },
        ompl_infeas::proof::certificationModel(*f.scene), options);
    if (!v.valid && v.reasons.empty())
        std::abort();  // an invalid verdict must say why
    return 0;
}
