#ifndef OMPL_INFEAS_TRACING_SORT_BY_KEY_H
#define OMPL_INFEAS_TRACING_SORT_BY_KEY_H

#include <vector>

#include "ompl_infeas/coxeter/edge_key.h"

namespace ompl_infeas::tracing
{
    /// \brief Sorts edges ascending and permutes the row-major points (\e dimension per edge)
    /// with them, so that traced output is the same whatever order it was found in.
    void sortByKey(std::vector<coxeter::EdgeKey> &edges, std::vector<double> &points, int dimension);
}  // namespace ompl_infeas::tracing

#endif
