#ifndef OMPL_INFEAS_TRACING_FINE_CROSSING_BATCH_H
#define OMPL_INFEAS_TRACING_FINE_CROSSING_BATCH_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ompl_infeas/coxeter/edge_key.h"

namespace ompl_infeas::tracing
{
    /// \brief The fine crossings of one batch of coarse simplices, as a device subdivider
    /// returns them: in the CPU's order (by simplex, then by template edge).
    struct FineCrossingBatch
    {
        std::vector<coxeter::EdgeKey> keys;
        /// \brief The crossing points, N coordinates each.
        std::vector<double> points;
        /// \brief Per crossing: bit 0, an endpoint outside the bounds; bit 1, both endpoints
        /// beyond the one-simplex margin.
        std::vector<std::uint8_t> flags;
        /// \brief Per crossing, when the device also checked the points (a fused check): 1 when
        /// the point mapped into the bounds collides or is outside the limits. Empty otherwise.
        std::vector<std::uint8_t> collides;
        /// \brief M evaluations the device made for the batch.
        std::size_t evaluations{0};
    };
}  // namespace ompl_infeas::tracing

#endif
