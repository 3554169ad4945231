// Fuzz target: the scene loader over all three of its inputs. The first byte picks the file the
// rest replaces (0: the scene YAML, 1: the UR5's URDF, 2: its sphere file); the other two are the
// shipped ones, in a private copy of scenes/robots. Bad input must be a SceneError with a
// message; any other exception, a crash, a hang or a leak is a bug the fuzzer reports.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#include "ompl_infeas/scene/scene.h"
#include "scene_dir.h"

namespace
{
    namespace fs = std::filesystem;

    std::string readFile(const fs::path &p)
    {
        std::ifstream in(p, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    void writeFile(const fs::path &p, const char *data, std::size_t size)
    {
        std::ofstream out(p, std::ios::binary | std::ios::trunc);
        out.write(data, static_cast<std::streamsize>(size));
    }

    struct Workspace
    {
        fs::path dir, scene, urdf, spheres;
        std::string sceneText, urdfText, spheresText;

        Workspace()
        {
            std::string pattern = (fs::temp_directory_path() / "fuzz_scene_XXXXXX").string();
            dir = mkdtemp(pattern.data());
            fs::copy(fs::path(fuzzSceneDir()) / "robots", dir / "robots", fs::copy_options::recursive);
            scene = dir / "scene.yaml";
            urdf = dir / "robots/ur5/ur5.urdf";
            spheres = dir / "robots/ur5/spheres.yaml";
            sceneText = readFile(fs::path(fuzzSceneDir()) / "ur5_5dof_ball.yaml");
            urdfText = readFile(urdf);
            spheresText = readFile(spheres);
        }
        ~Workspace()
        {
            std::error_code ignored;
            fs::remove_all(dir, ignored);
        }
    };
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static Workspace w;
    if (size == 0)
        return 0;
    const int which = data[0] % 3;
    const char *text = reinterpret_cast<const char *>(data + 1);
    const std::size_t length = size - 1;
    writeFile(w.scene, which == 0 ? text : w.sceneText.data(), which == 0 ? length : w.sceneText.size());
    writeFile(w.urdf, which == 1 ? text : w.urdfText.data(), which == 1 ? length : w.urdfText.size());
    writeFile(w.spheres, which == 2 ? text : w.spheresText.data(), which == 2 ? length : w.spheresText.size());
    try
    {
        const ompl_infeas::scene::Scene s = ompl_infeas::scene::loadScene(w.scene.string());
        (void)s.view();
    }
    catch (const ompl_infeas::scene::SceneError &e)
    {
        if (std::string(e.what()).empty())
            std::abort();  // an error must say what is wrong
    }
    return 0;
}
