// Conversions between our permutahedral simplices and GUDHI's, and random simplices, for tests.
#ifndef OMPL_INFEAS_TESTS_COXETER_TEST_SUPPORT_H
#define OMPL_INFEAS_TESTS_COXETER_TEST_SUPPORT_H

#include <algorithm>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include <gudhi/Coxeter_triangulation.h>
#include <gudhi/Permutahedral_representation.h>

#include "ompl_infeas/coxeter/simplex.h"

namespace coxeter_test
{
    using namespace ompl_infeas::coxeter;
    using GudhiSimplex = Gudhi::coxeter_triangulation::Permutahedral_representation<
        std::vector<int>, std::vector<std::vector<std::size_t>>>;

    // A simplex as comparable plain data: (dim, base, parts).
    using Flat = std::tuple<int, std::vector<int>, std::vector<int>>;

    template <int N>
    Flat flat(const Simplex<N> &s)
    {
        return {s.dim, std::vector<int>(s.base.c, s.base.c + N), std::vector<int>(s.parts, s.parts + s.dim + 1)};
    }

    template <int N>
    Flat flat(const Edge<N> &e)
    {
        return flat<N>(toSimplex<N>(e));
    }

    template <int N>
    GudhiSimplex toGudhi(const Simplex<N> &s)
    {
        GudhiSimplex g;
        g.vertex().assign(s.base.c, s.base.c + N);
        for (int p = 0; p <= s.dim; ++p)
        {
            std::vector<std::size_t> part;
            for (int i = 0; i <= N; ++i)
                if ((s.parts[p] >> i) & 1u)
                    part.push_back(static_cast<std::size_t>(i));
            g.partition().push_back(part);
        }
        return g;
    }

    // GUDHI's simplices may come in another rotation: canonicalize them like ours.
    template <int N>
    Simplex<N> fromGudhi(const GudhiSimplex &g)
    {
        Simplex<N> s{};
        for (int i = 0; i < N; ++i)
            s.base.c[i] = g.vertex()[static_cast<std::size_t>(i)];
        s.dim = static_cast<int>(g.partition().size()) - 1;
        for (int p = 0; p <= s.dim; ++p)
        {
            PartMask m = 0;
            for (std::size_t i : g.partition()[static_cast<std::size_t>(p)])
                m = static_cast<PartMask>(m | (1u << i));
            s.parts[p] = m;
        }
        canonicalize<N>(s);
        return s;
    }

    // A uniformly random ordered partition of {0..N} into dim+1 nonempty parts, random base.
    template <int N>
    Simplex<N> randomSimplex(std::mt19937 &rng, int dim, int range = 40)
    {
        std::uniform_int_distribution<int> coord(-range, range);
        Simplex<N> s{};
        for (int i = 0; i < N; ++i)
            s.base.c[i] = coord(rng);
        std::vector<int> labels(N + 1);
        for (;;)
        {
            std::uniform_int_distribution<int> part(0, dim);
            for (int &l : labels)
                l = part(rng);
            std::vector<int> used(labels);
            std::sort(used.begin(), used.end());
            if (std::unique(used.begin(), used.end()) - used.begin() == dim + 1)
                break;
        }
        s.dim = dim;
        for (int p = 0; p <= dim; ++p)
            s.parts[p] = 0;
        for (int i = 0; i <= N; ++i)
            s.parts[labels[static_cast<std::size_t>(i)]] =
                static_cast<PartMask>(s.parts[labels[static_cast<std::size_t>(i)]] | (1u << i));
        canonicalize<N>(s);
        return s;
    }

    template <int N>
    Edge<N> randomEdge(std::mt19937 &rng, int range = 40)
    {
        const Simplex<N> s = randomSimplex<N>(rng, 1, range);
        return Edge<N>{s.base, s.parts[0]};
    }
}  // namespace coxeter_test

#endif
