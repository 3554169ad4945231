#include "data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace ompl_infeas::cli
{
    std::string dataDirectory()
    {
        if (const char *env = std::getenv("OMPL_INFEAS_DATA_DIR"); env != nullptr && *env != '\0')
            return env;
        std::error_code error;
        const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
        if (error)
            return "share/ompl_infeas";
        return (exe.parent_path().parent_path() / "share" / "ompl_infeas").string();
    }
}  // namespace ompl_infeas::cli
