#ifndef OMPL_INFEAS_CORE_KEY_HASH_H
#define OMPL_INFEAS_CORE_KEY_HASH_H

#include <cstdint>

#include "ompl_infeas/core/host_device.h"

namespace ompl_infeas
{
    /// \brief Scrambles a packed 64-bit key (a simplex or edge key) into a well-spread hash.
    ///
    /// Packed lattice keys differ in a few low bits of each coordinate field, so using them directly
    /// as open-addressing slots clusters badly. This is the splitmix64 finaliser (xor-shift,
    /// multiply, twice); it is a bijection, so distinct keys never collide before the modulo.
    /// Shared by host and device so that both backends probe the same slots in the same order.
    OMPL_INFEAS_HD inline std::uint64_t mixKey(std::uint64_t key)
    {
        key ^= key >> 30;
        key *= 0xbf58476d1ce4e5b9ULL;
        key ^= key >> 27;
        key *= 0x94d049bb133111ebULL;
        key ^= key >> 31;
        return key;
    }
}  // namespace ompl_infeas

#endif
