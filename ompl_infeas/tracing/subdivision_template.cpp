#include "ompl_infeas/tracing/subdivision_template.h"

#include <map>
#include <stdexcept>
#include <string>

namespace ompl_infeas::tracing
{
    namespace
    {
        // All l with k >= l_0 >= ... >= l_{N-1} >= 0, in lexicographic order.
        template <int N>
        void enumeratePoints(int j, int limit, coxeter::Vertex<N> &l, std::vector<coxeter::Vertex<N>> &out)
        {
            if (j == N)
            {
                out.push_back(l);
                return;
            }
            for (int value = 0; value <= limit; ++value)
            {
                l.c[j] = value;
                enumeratePoints<N>(j + 1, value, l, out);
            }
        }
    }  // namespace

    template <int N>
    SubdivisionTemplate<N> makeSubdivisionTemplate(int k)
    {
        if (k < 1 || k > 512)
            throw std::invalid_argument("subdivision factor k is " + std::to_string(k) + "; expected 1 to 512");
        SubdivisionTemplate<N> t;
        t.k = k;
        coxeter::Vertex<N> l{};
        enumeratePoints<N>(0, k, l, t.points);
        if (t.points.size() > (1u << 30))
            throw std::invalid_argument("subdivision factor k = " + std::to_string(k) + " gives " +
                                        std::to_string(t.points.size()) + " points per simplex; use a smaller k");
        std::map<std::vector<int>, std::uint32_t> index;
        for (std::size_t p = 0; p < t.points.size(); ++p)
            index.emplace(std::vector<int>(t.points[p].c, t.points[p].c + N), static_cast<std::uint32_t>(p));
        for (std::size_t p = 0; p < t.points.size(); ++p)
            for (unsigned mask = 1; mask < (1u << N); ++mask)
            {
                coxeter::Vertex<N> end = t.points[p];
                coxeter::addPart<N>(end, static_cast<coxeter::PartMask>(mask));
                if (!insideCanonicalSimplex<N>(end, k))
                    continue;
                t.edges.push_back({static_cast<std::uint32_t>(p), index.at(std::vector<int>(end.c, end.c + N)),
                                   static_cast<coxeter::PartMask>(mask)});
            }
        return t;
    }

    template SubdivisionTemplate<2> makeSubdivisionTemplate<2>(int);
    template SubdivisionTemplate<3> makeSubdivisionTemplate<3>(int);
    template SubdivisionTemplate<4> makeSubdivisionTemplate<4>(int);
    template SubdivisionTemplate<5> makeSubdivisionTemplate<5>(int);
    template SubdivisionTemplate<6> makeSubdivisionTemplate<6>(int);
    template SubdivisionTemplate<7> makeSubdivisionTemplate<7>(int);
    template SubdivisionTemplate<8> makeSubdivisionTemplate<8>(int);
}  // namespace ompl_infeas::tracing
