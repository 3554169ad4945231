#ifndef OMPL_INFEAS_COXETER_EDGE_KEY_CHECK_H
#define OMPL_INFEAS_COXETER_EDGE_KEY_CHECK_H

#include <stdexcept>
#include <string>

#include "ompl_infeas/coxeter/edge_key.h"

namespace ompl_infeas::coxeter
{
    /// \brief Host-side packing that names the offending coordinate and the bound on overflow.
    template <int N>
    EdgeKey packEdgeKeyOrThrow(const Edge<N> &e)
    {
        EdgeKey key{};
        if (packEdgeKey<N>(e, key))
            return key;
        for (int i = 0; i < N; ++i)
            if (e.base.c[i] < edgeKeyMinCoordinate<N>() || e.base.c[i] > edgeKeyMaxCoordinate<N>())
                throw std::out_of_range("edge key: lattice coordinate " + std::to_string(i) + " = " +
                                        std::to_string(e.base.c[i]) + " is outside [" +
                                        std::to_string(edgeKeyMinCoordinate<N>()) + ", " +
                                        std::to_string(edgeKeyMaxCoordinate<N>()) + "], the range a " +
                                        std::to_string(N) +
                                        "-D edge key holds; use a larger lambda or smaller bounds");
        throw std::logic_error("edge key: packing failed with every coordinate in range");
    }
}  // namespace ompl_infeas::coxeter

#endif
