#ifndef OMPL_INFEAS_PLANNER_MILESTONE_PLACEMENT_H
#define OMPL_INFEAS_PLANNER_MILESTONE_PLACEMENT_H

#include <cstddef>

namespace ompl_infeas
{
    /// \brief Where the free points of a trace went when they joined the roadmap: the start's
    /// component, the goal's, or another one (of those, how many have no roadmap edge at all).
    /// A free point that joins neither start nor goal is an outer row of the next training,
    /// wherever it lies.
    struct MilestonePlacement
    {
        std::size_t start{0}, goal{0}, elsewhere{0}, unconnected{0};
    };
}  // namespace ompl_infeas

#endif
