#ifndef OMPL_INFEAS_COXETER_SIMPLEX_H
#define OMPL_INFEAS_COXETER_SIMPLEX_H

/// \file
/// \brief Simplices of the A~n Coxeter (Freudenthal-Kuhn) triangulation in permutahedral
/// representation, as fixed-size values shared by the CPU backend and the CUDA kernels.
///
/// A k-simplex is a base vertex v in Z^N and an ordered partition (P_0, ..., P_k) of {0, ..., N}.
/// Its vertices are u_0 = v and u_{j+1} = u_j + e(P_j), where e(P) is the sum of e_i over i in P
/// and e_N = -(1, ..., 1). Rotating the partition and moving the base gives the same simplex; the
/// canonical form, used everywhere here, puts the part that holds N last, so that
/// u_j = v + 1_{P_0 u ... u P_{j-1}} and v is the componentwise (hence lexicographic) smallest
/// vertex. Parts are bit masks, so they are sorted by construction.

#include <cstdint>

#include "ompl_infeas/core/host_device.h"

namespace ompl_infeas::coxeter
{
    /// \brief Smallest and largest supported ambient dimension N.
    constexpr int kMinDimension = 2;
    constexpr int kMaxDimension = 8;

    /// \brief A subset of {0, ..., N} as a bit mask (bit i set when i is in the set).
    using PartMask = std::uint16_t;

    /// \brief The set {0, ..., N} and the bit of the special index N.
    template <int N>
    OMPL_INFEAS_HD constexpr PartMask fullMask()
    {
        return static_cast<PartMask>((1u << (N + 1)) - 1u);
    }
    template <int N>
    OMPL_INFEAS_HD constexpr PartMask lastBit()
    {
        return static_cast<PartMask>(1u << N);
    }

    /// \brief A lattice point (coordinates of the triangulation's integer lattice).
    template <int N>
    struct Vertex
    {
        std::int32_t c[N];
    };

    template <int N>
    OMPL_INFEAS_HD inline bool operator==(const Vertex<N> &a, const Vertex<N> &b)
    {
        for (int i = 0; i < N; ++i)
            if (a.c[i] != b.c[i])
                return false;
        return true;
    }

    /// \brief Adds (sign = +1) or subtracts (sign = -1) the indicator vector of \e mask's bits
    /// below N; bit N (e_N = -(1, ..., 1)) adds -sign to every coordinate.
    template <int N>
    OMPL_INFEAS_HD inline void addPart(Vertex<N> &v, PartMask mask, int sign = 1)
    {
        const int all = (mask & lastBit<N>()) != 0 ? -sign : 0;
        for (int i = 0; i < N; ++i)
            v.c[i] += ((mask >> i) & 1u) != 0 ? sign + all : all;
    }

    /// \brief A k-simplex, 0 <= k <= N, in canonical permutahedral representation.
    template <int N>
    struct Simplex
    {
        Vertex<N> base;
        /// Parts P_0 .. P_dim of the ordered partition; parts[dim] holds bit N.
        PartMask parts[N + 1];
        int dim;
    };

    template <int N>
    OMPL_INFEAS_HD inline bool operator==(const Simplex<N> &a, const Simplex<N> &b)
    {
        if (a.dim != b.dim || !(a.base == b.base))
            return false;
        for (int j = 0; j <= a.dim; ++j)
            if (a.parts[j] != b.parts[j])
                return false;
        return true;
    }

    /// \brief An edge (1-simplex): endpoints base and base + 1_mask, with mask a nonempty subset
    /// of {0, ..., N-1} (the partition is (mask, complement u {N})).
    template <int N>
    struct Edge
    {
        Vertex<N> base;
        PartMask mask;
    };

    template <int N>
    OMPL_INFEAS_HD inline bool operator==(const Edge<N> &a, const Edge<N> &b)
    {
        return a.mask == b.mask && a.base == b.base;
    }

    /// \brief The j-th vertex (0 <= j <= dim) of a canonical simplex.
    template <int N>
    OMPL_INFEAS_HD inline Vertex<N> vertexOf(const Simplex<N> &s, int j)
    {
        Vertex<N> v = s.base;
        for (int p = 0; p < j; ++p)
            addPart<N>(v, s.parts[p]);
        return v;
    }

    /// \brief All dim + 1 vertices of a full simplex: u_0 = base, u_j = u_{j-1} + e(P_{j-1}).
    template <int N>
    OMPL_INFEAS_HD inline void fullSimplexVertices(const Simplex<N> &s, Vertex<N> *u)
    {
        u[0] = s.base;
        for (int j = 1; j <= N; ++j)
        {
            u[j] = u[j - 1];
            addPart<N>(u[j], s.parts[j - 1]);
        }
    }

    /// \brief The second endpoint of an edge (the first is its base).
    template <int N>
    OMPL_INFEAS_HD inline Vertex<N> edgeEnd(const Edge<N> &e)
    {
        Vertex<N> v = e.base;
        addPart<N>(v, e.mask);
        return v;
    }

    /// \brief An edge as a general simplex.
    template <int N>
    OMPL_INFEAS_HD inline Simplex<N> toSimplex(const Edge<N> &e)
    {
        Simplex<N> s{};
        s.base = e.base;
        s.parts[0] = e.mask;
        s.parts[1] = static_cast<PartMask>(fullMask<N>() ^ e.mask);
        s.dim = 1;
        return s;
    }

    /// \brief Brings any permutahedral representation (the part with N anywhere) to canonical
    /// form by rotating the partition and moving the base to the matching vertex.
    template <int N>
    OMPL_INFEAS_HD inline void canonicalize(Simplex<N> &s)
    {
        int t = 0;
        while (t < s.dim && (s.parts[t] & lastBit<N>()) == 0)
            ++t;
        if (t == s.dim)
            return;
        // New base u_{t+1}; new order P_{t+1} .. P_dim, P_0 .. P_t.
        for (int p = 0; p <= t; ++p)
            addPart<N>(s.base, s.parts[p]);
        PartMask rotated[N + 1];
        int k = 0;
        for (int p = t + 1; p <= s.dim; ++p)
            rotated[k++] = s.parts[p];
        for (int p = 0; p <= t; ++p)
            rotated[k++] = s.parts[p];
        for (int p = 0; p <= s.dim; ++p)
            s.parts[p] = rotated[p];
    }
    /// \brief The ordered partition of a point with fractional parts z[0..N] (z[N] = 0, the
    /// smallest): indices by decreasing z, a new part wherever z drops by more than
    /// \e tolerance. Shared by the float and the exact locate, which differ only in the number
    /// type of z. Leaves the base alone; the part holding N comes out last (canonical).
    template <int N, class T>
    OMPL_INFEAS_HD inline void partitionByFraction(const T *z, T tolerance, Simplex<N> &out)
    {
        // Insertion sort of the indices (N <= 8: no heap, no recursion); stable, so N, inserted
        // last, ends after every index tied with it.
        std::uint8_t order[N + 1];
        for (int i = 0; i <= N; ++i)
        {
            int k = i;
            while (k > 0 && z[order[k - 1]] < z[i])
            {
                order[k] = order[k - 1];
                --k;
            }
            order[k] = static_cast<std::uint8_t>(i);
        }
        out.dim = 0;
        out.parts[0] = static_cast<PartMask>(1u << order[0]);
        for (int i = 1; i <= N; ++i)
        {
            if (z[order[i - 1]] > z[order[i]] + tolerance)
                out.parts[++out.dim] = 0;
            out.parts[out.dim] = static_cast<PartMask>(out.parts[out.dim] | (1u << order[i]));
        }
    }
}  // namespace ompl_infeas::coxeter

#endif
