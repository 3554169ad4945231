#ifndef OMPL_INFEAS_COXETER_QUERIES_H
#define OMPL_INFEAS_COXETER_QUERIES_H

/// \file
/// \brief Face and coface queries of the permutahedral representation that manifold tracing
/// needs (codimension 1): the edges of a simplex, the 2-simplex cofaces of an edge, and the
/// N-simplex cofaces of an edge. Each calls a visitor per result, so nothing is allocated and
/// the same code runs in CUDA kernels.

#include "ompl_infeas/coxeter/simplex.h"

namespace ompl_infeas::coxeter
{
    /// \brief Number of set bits of a part mask.
    OMPL_INFEAS_HD inline int partSize(PartMask m)
    {
        int n = 0;
        for (; m != 0; m = static_cast<PartMask>(m & (m - 1)))
            ++n;
        return n;
    }

    /// \brief Calls visit(Edge) for each of the dim(dim+1)/2 edges of a canonical simplex. The
    /// edge between vertices a < b has base u_a and mask P_a u ... u P_{b-1}.
    template <int N, class Visit>
    OMPL_INFEAS_HD inline void forEachEdge(const Simplex<N> &s, Visit &&visit)
    {
        Vertex<N> ua = s.base;
        for (int a = 0; a < s.dim; ++a)
        {
            PartMask mask = 0;
            for (int b = a + 1; b <= s.dim; ++b)
            {
                mask = static_cast<PartMask>(mask | s.parts[b - 1]);
                visit(Edge<N>{ua, mask});
            }
            addPart<N>(ua, s.parts[a]);
        }
    }

    /// \brief Number of 2-simplex cofaces of an edge: 2^|p1| + 2^|p2| - 4, p2 holding N.
    template <int N>
    OMPL_INFEAS_HD inline int triangleCofaceCount(const Edge<N> &e)
    {
        const int p1 = partSize(e.mask);
        const int p2 = N + 1 - p1;
        return (1 << p1) + (1 << p2) - 4;
    }

    /// \brief Calls visit(Simplex) for every 2-simplex coface of edge (v, p1), p2 = the rest.
    /// The third vertex is v + 1_A (A a nonempty proper subset of p1), v + 1_p1 + 1_B or
    /// v - 1_C (B, C nonempty subsets of p2 without N); facts.md gives the derivation.
    template <int N, class Visit>
    OMPL_INFEAS_HD inline void forEachTriangleCoface(const Edge<N> &e, Visit &&visit)
    {
        const PartMask p1 = e.mask;
        const PartMask p2 = static_cast<PartMask>(fullMask<N>() ^ p1);
        const PartMask q = static_cast<PartMask>(p2 & ~lastBit<N>());
        Simplex<N> t{};
        t.dim = 2;
        // Split p1: (A, p1 \ A, p2).
        for (PartMask a = static_cast<PartMask>((p1 - 1) & p1); a != 0; a = static_cast<PartMask>((a - 1) & p1))
        {
            t.base = e.base;
            t.parts[0] = a;
            t.parts[1] = static_cast<PartMask>(p1 ^ a);
            t.parts[2] = p2;
            visit(t);
        }
        for (PartMask b = q; b != 0; b = static_cast<PartMask>((b - 1) & q))
        {
            // Beyond the far end: (p1, B, p2 \ B).
            t.base = e.base;
            t.parts[0] = p1;
            t.parts[1] = b;
            t.parts[2] = static_cast<PartMask>(p2 ^ b);
            visit(t);
            // Before the base: (C, p1, p2 \ C) from v - 1_C.
            t.base = e.base;
            addPart<N>(t.base, b, -1);
            t.parts[0] = b;
            t.parts[1] = p1;
            t.parts[2] = static_cast<PartMask>(p2 ^ b);
            visit(t);
        }
    }

    namespace detail
    {
        OMPL_INFEAS_HD inline void reverse(std::uint8_t *a, int l, int r)
        {
            for (; l < r; ++l, --r)
            {
                const std::uint8_t tmp = a[l];
                a[l] = a[r];
                a[r] = tmp;
            }
        }

        /// Next lexicographic permutation of a[0..n) in place. After the last one it restores
        /// ascending order and returns false (as std::next_permutation, which is not __device__).
        OMPL_INFEAS_HD inline bool nextPermutation(std::uint8_t *a, int n)
        {
            int i = n - 2;
            while (i >= 0 && a[i] >= a[i + 1])
                --i;
            if (i < 0)
            {
                reverse(a, 0, n - 1);
                return false;
            }
            int j = n - 1;
            while (a[j] <= a[i])
                --j;
            const std::uint8_t tmp = a[i];
            a[i] = a[j];
            a[j] = tmp;
            reverse(a, i + 1, n - 1);
            return true;
        }

        OMPL_INFEAS_HD inline int maskElements(PartMask m, std::uint8_t *out)
        {
            int n = 0;
            for (int i = 0; i < 16; ++i)
                if (((m >> i) & 1u) != 0)
                    out[n++] = static_cast<std::uint8_t>(i);
            return n;
        }

        OMPL_INFEAS_HD inline int factorial(int n)
        {
            int f = 1;
            for (int i = 2; i <= n; ++i)
                f *= i;
            return f;
        }
    }  // namespace detail

    /// \brief Number of N-simplex cofaces of an edge: |p1|! |p2|!.
    template <int N>
    OMPL_INFEAS_HD inline int fullCofaceCount(const Edge<N> &e)
    {
        const int p1 = partSize(e.mask);
        return detail::factorial(p1) * detail::factorial(N + 1 - p1);
    }

    /// \brief Calls visit(Simplex) for every N-simplex coface of a canonical simplex: each part
    /// is refined into singletons in every order (an odometer over the parts' permutations),
    /// then the result is brought to canonical form. An N-simplex is its own only coface.
    template <int N, class Visit>
    OMPL_INFEAS_HD inline void forEachFullCoface(const Simplex<N> &face, Visit &&visit)
    {
        std::uint8_t elements[N + 1];
        int start[N + 2];
        int filled = 0;
        for (int p = 0; p <= face.dim; ++p)
        {
            start[p] = filled;
            filled += detail::maskElements(face.parts[p], elements + filled);
        }
        start[face.dim + 1] = filled;
        for (;;)
        {
            Simplex<N> s{};
            s.base = face.base;
            s.dim = N;
            for (int i = 0; i <= N; ++i)
                s.parts[i] = static_cast<PartMask>(1u << elements[i]);
            canonicalize<N>(s);
            visit(s);
            int p = face.dim;
            while (p >= 0 && !detail::nextPermutation(elements + start[p], start[p + 1] - start[p]))
                --p;
            if (p < 0)
                return;
        }
    }

    /// \brief Calls visit(Simplex) for every N-simplex coface of an edge (|p1|! |p2|! of them).
    template <int N, class Visit>
    OMPL_INFEAS_HD inline void forEachFullCoface(const Edge<N> &e, Visit &&visit)
    {
        forEachFullCoface<N>(toSimplex<N>(e), visit);
    }
}  // namespace ompl_infeas::coxeter

#endif
