// Where the tool finds its data files (the viewer's vendored three.js).
#ifndef OMPL_INFEAS_CLI_DATA_DIR_H
#define OMPL_INFEAS_CLI_DATA_DIR_H

#include <string>

namespace ompl_infeas::cli
{
    /// \brief $OMPL_INFEAS_DATA_DIR if set, else share/ompl_infeas beside the executable's bin/
    /// (the build tree and an installed prefix have the same layout).
    std::string dataDirectory();
}  // namespace ompl_infeas::cli

#endif
