#ifndef OMPL_INFEAS_COXETER_DIMENSION_DISPATCH_H
#define OMPL_INFEAS_COXETER_DIMENSION_DISPATCH_H

#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "ompl_infeas/coxeter/simplex.h"

namespace ompl_infeas::coxeter
{
    /// \brief Calls f(std::integral_constant<int, N>{}) for the runtime dimension n, so that code
    /// written for a compile-time N (fixed-size arrays, unrolled loops) serves any N in
    /// [kMinDimension, kMaxDimension]. Throws std::invalid_argument for any other n.
    template <class F>
    decltype(auto) dispatchDimension(int n, F &&f)
    {
        static_assert(kMinDimension == 2 && kMaxDimension == 8, "update the cases below");
        switch (n)
        {
            case 2:
                return std::forward<F>(f)(std::integral_constant<int, 2>{});
            case 3:
                return std::forward<F>(f)(std::integral_constant<int, 3>{});
            case 4:
                return std::forward<F>(f)(std::integral_constant<int, 4>{});
            case 5:
                return std::forward<F>(f)(std::integral_constant<int, 5>{});
            case 6:
                return std::forward<F>(f)(std::integral_constant<int, 6>{});
            case 7:
                return std::forward<F>(f)(std::integral_constant<int, 7>{});
            case 8:
                return std::forward<F>(f)(std::integral_constant<int, 8>{});
            default:
                throw std::invalid_argument("dimension " + std::to_string(n) + " is not supported: expected " +
                                            std::to_string(kMinDimension) + " to " + std::to_string(kMaxDimension));
        }
    }
}  // namespace ompl_infeas::coxeter

#endif
