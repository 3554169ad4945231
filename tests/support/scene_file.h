#ifndef OMPL_INFEAS_TESTS_SCENE_FILE_H
#define OMPL_INFEAS_TESTS_SCENE_FILE_H

#include <cstdlib>
#include <string>

namespace test_support
{
    /// A shipped scene's path: under $OMPL_INFEAS_SCENES when set (the device machine, where the
    /// bundle runs from another checkout path), else the source tree's scenes/.
    inline std::string sceneFile(const std::string &name)
    {
        const char *dir = std::getenv("OMPL_INFEAS_SCENES");
        return std::string(dir != nullptr ? dir : OMPL_INFEAS_SCENE_DIR) + "/" + name;
    }
}  // namespace test_support

#endif
