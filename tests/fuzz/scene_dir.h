// Where the fuzz targets find the shipped scenes: OMPL_INFEAS_SCENES when set (a copy of the
// tree elsewhere, as on the device machine), else the source tree's scenes/ at build time.
#ifndef OMPL_INFEAS_TESTS_FUZZ_SCENE_DIR_H
#define OMPL_INFEAS_TESTS_FUZZ_SCENE_DIR_H

#include <cstdlib>
#include <string>

inline std::string fuzzSceneDir()
{
    const char *dir = std::getenv("OMPL_INFEAS_SCENES");
    return dir != nullptr && *dir != '\0' ? std::string(dir) : std::string(OMPL_INFEAS_SCENE_DIR);
}

#endif
