// Fuzz target: the proof file loader, and verify on what it loads. Bad input must be a
// ProofFileError with a message; a loaded proof of the point robot's size is verified (with
// facet certification) against its scene, which must give a verdict, never throw or crash.
// An input whose length is even gets its payload checksum made right before loading, so that
// mutated payloads reach verifyProof (a random mutation almost never keeps the checksum); odd
// lengths keep the loader's checksum test in play.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <utility>

#include <unistd.h>

#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/scene/scene_checker.h"
#include "scene_dir.h"

namespace
{
    // The input with its header's payload_fnv1a value replaced by the checksum of what follows
    // end_header (64-bit FNV-1a, as docs/proof-format.md says); unchanged without those.
    std::string withPayloadChecksum(std::string text)
    {
        const std::string endHeader = "end_header\n", key = "\npayload_fnv1a ";
        const std::size_t end = text.find(endHeader);
        if (end == std::string::npos)
            return text;
        const std::size_t field = text.rfind(key, end);
        if (field == std::string::npos)
            return text;
        const std::size_t valueBegin = field + key.size();
        const std::size_t valueEnd = text.find('\n', valueBegin);
        if (valueEnd == std::string::npos || valueEnd > end)
            return text;
        std::uint64_t h = 14695981039346656037ULL;
        for (std::size_t i = end + endHeader.size(); i < text.size(); ++i)
        {
            h ^= static_cast<unsigned char>(text[i]);
            h *= 1099511628211ULL;
        }
        return text.replace(valueBegin, valueEnd - valueBegin, std::to_string(h));
    }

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
        std::string text(reinterpret_cast<const char *>(data), size);
        if (size % 2 == 0)
            text = withPayloadChecksum(std::move(text));
        std::ofstream out(f.file, std::ios::binary | std::ios::trunc);
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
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
