#ifndef OMPL_INFEAS_COXETER_EDGE_KEY_H
#define OMPL_INFEAS_COXETER_EDGE_KEY_H

/// \file
/// \brief Canonical edges packed into 128-bit integer keys, for hashing, sorting and dedupe on
/// both backends.
///
/// Layout, from the least significant bit: the mask (N bits), then each base coordinate c_i,
/// biased by 2^(B-1), in B = min(32, floor((128 - N) / N)) bits. So |c_i| may reach
/// 2^(B-1) - 1 on the positive side and 2^(B-1) on the negative side:
/// N = 2, 3: B = 32 (all of int32); N = 4: 31 (about 1.07e9); N = 5: 24 (8.4e6);
/// N = 6: 20 (524,288); N = 7: 17 (65,536); N = 8: 15 (16,384).
/// Lattice coordinates grow as configuration distance over the scale lambda, so at N = 8 the
/// box [-pi, pi]^8 fits for lambda above about 2e-4. Host code reports an overflow through
/// packEdgeKeyOrThrow (edge_key_check.h) with the coordinate and the bound.

#include <cstdint>

#include "ompl_infeas/coxeter/simplex.h"
#include "ompl_infeas/core/key_hash.h"

namespace ompl_infeas::coxeter
{
    /// \brief A packed edge; ordered by (hi, lo).
    struct EdgeKey
    {
        std::uint64_t hi;
        std::uint64_t lo;
    };

    OMPL_INFEAS_HD inline bool operator==(const EdgeKey &a, const EdgeKey &b)
    {
        return a.hi == b.hi && a.lo == b.lo;
    }
    OMPL_INFEAS_HD inline bool operator!=(const EdgeKey &a, const EdgeKey &b)
    {
        return !(a == b);
    }
    OMPL_INFEAS_HD inline bool operator<(const EdgeKey &a, const EdgeKey &b)
    {
        return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo);
    }

    /// \brief Hash of a key for open addressing (both words mixed).
    OMPL_INFEAS_HD inline std::uint64_t hashEdgeKey(const EdgeKey &k)
    {
        return mixKey(k.lo ^ mixKey(k.hi + 0x9e3779b97f4a7c15ULL));
    }

    /// \brief Bits per packed coordinate for dimension N.
    template <int N>
    OMPL_INFEAS_HD constexpr int edgeKeyCoordinateBits()
    {
        return (128 - N) / N < 32 ? (128 - N) / N : 32;
    }

    /// \brief Largest and smallest base coordinate a key of dimension N can hold.
    template <int N>
    OMPL_INFEAS_HD constexpr std::int64_t edgeKeyMaxCoordinate()
    {
        return (std::int64_t{1} << (edgeKeyCoordinateBits<N>() - 1)) - 1;
    }
    template <int N>
    OMPL_INFEAS_HD constexpr std::int64_t edgeKeyMinCoordinate()
    {
        return -(std::int64_t{1} << (edgeKeyCoordinateBits<N>() - 1));
    }

    /// \brief Whether every base coordinate of \e e lies strictly inside what a key holds: then
    /// the vertices of its cofaces, within one step of the base in every coordinate, pack too.
    /// A traced surface never gets near the limits; an edge read from a file may.
    template <int N>
    OMPL_INFEAS_HD bool edgeClearOfKeyLimits(const Edge<N> &e)
    {
        for (int i = 0; i < N; ++i)
            if (!(e.base.c[i] > edgeKeyMinCoordinate<N>() && e.base.c[i] < edgeKeyMaxCoordinate<N>()))
                return false;
        return true;
    }

    namespace detail
    {
        OMPL_INFEAS_HD inline void putBits(EdgeKey &k, int at, std::uint64_t value, int bits)
        {
            if (at < 64)
            {
                k.lo |= value << at;
                if (at + bits > 64)
                    k.hi |= value >> (64 - at);
            }
            else
                k.hi |= value << (at - 64);
        }

        OMPL_INFEAS_HD inline std::uint64_t getBits(const EdgeKey &k, int at, int bits)
        {
            const std::uint64_t m = bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
            std::uint64_t v;
            if (at < 64)
            {
                v = k.lo >> at;
                if (at + bits > 64)
                    v |= k.hi << (64 - at);
            }
            else
                v = k.hi >> (at - 64);
            return v & m;
        }
    }  // namespace detail

    /// \brief Packs an edge. Returns false (key unspecified) when a coordinate is out of range.
    template <int N>
    OMPL_INFEAS_HD inline bool packEdgeKey(const Edge<N> &e, EdgeKey &key)
    {
        constexpr int bits = edgeKeyCoordinateBits<N>();
        key.hi = 0;
        key.lo = static_cast<std::uint64_t>(e.mask);
        for (int i = 0; i < N; ++i)
        {
            const std::int64_t c = e.base.c[i];
            if (c < edgeKeyMinCoordinate<N>() || c > edgeKeyMaxCoordinate<N>())
                return false;
            detail::putBits(key, N + i * bits, static_cast<std::uint64_t>(c - edgeKeyMinCoordinate<N>()), bits);
        }
        return true;
    }

    /// \brief The edge a key was packed from.
    template <int N>
    OMPL_INFEAS_HD inline Edge<N> unpackEdgeKey(const EdgeKey &key)
    {
        constexpr int bits = edgeKeyCoordinateBits<N>();
        Edge<N> e{};
        e.mask = static_cast<PartMask>(key.lo & ((1u << N) - 1u));
        for (int i = 0; i < N; ++i)
            e.base.c[i] = static_cast<std::int32_t>(static_cast<std::int64_t>(detail::getBits(key, N + i * bits, bits)) +
                                                    edgeKeyMinCoordinate<N>());
        return e;
    }
}  // namespace ompl_infeas::coxeter

#endif
