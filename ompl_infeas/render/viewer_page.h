#ifndef OMPL_INFEAS_RENDER_VIEWER_PAGE_H
#define OMPL_INFEAS_RENDER_VIEWER_PAGE_H

#include <string>

namespace ompl_infeas::render
{
    /// \brief The viewer page around its scripts: head and controls (titled \e sceneName), the
    /// viewer's own script (reads VIEWER_DATA, draws with THREE), and the closing tags.
    std::string viewerPageHead(const std::string &sceneName);
    std::string viewerPageScript();
    std::string viewerPageTail();
}  // namespace ompl_infeas::render

#endif
