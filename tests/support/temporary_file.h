// Where a test writes a file it reads back: the system's temporary directory, so that a test
// run from the source tree (or any other working directory) leaves nothing there.
#ifndef OMPL_INFEAS_TESTS_SUPPORT_TEMPORARY_FILE_H
#define OMPL_INFEAS_TESTS_SUPPORT_TEMPORARY_FILE_H

#include <filesystem>
#include <string>

namespace test_support
{
    inline std::string temporaryFile(const std::string &name)
    {
        return (std::filesystem::temp_directory_path() / ("ompl_infeas_" + name)).string();
    }
}  // namespace test_support

#endif
