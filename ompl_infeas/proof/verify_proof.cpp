#include <algorithm>
#include <cmath>
#include <sstream>

#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/coxeter/edge_key_check.h"
#include "ompl_infeas/coxeter/lattice_map.h"
#include "ompl_infeas/coxeter/queries.h"
#include "ompl_infeas/proof/infeasibility_proof.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/intersection_points.h"
#include "ompl_infeas/proof/vertex_values.h"
#include "ompl_infeas/tracing/crossing.h"
#include "ompl_infeas/tracing/separation.h"

namespace ompl_infeas::proof
{
    manifold::RbfFunction InfeasibilityProof::function() const
    {
        const manifold::RbfFunction learned(supportVectors, coefficients, gamma, bias);
        return patchCentres.rows() == 0 ? learned : learned.withPatches(patchCentres, patchCoefficients, patchGamma, patchShape);
    }

    coxeter::CoxeterTriangulation InfeasibilityProof::triangulation() const
    {
        return coxeter::CoxeterTriangulation(matrix, offset);
    }

    Eigen::VectorXd InfeasibilityProof::toConfiguration(const double *unitPoint) const
    {
        return lower + Eigen::Map<const Eigen::VectorXd>(unitPoint, dimension).cwiseProduct(width);
    }

    Eigen::VectorXd InfeasibilityProof::toUnit(const Eigen::VectorXd &q) const
    {
        return (q - lower).cwiseQuotient(width);
    }

    namespace
    {
        // Collects reasons, keeping a few examples per kind and counting the rest.
        class Reasons
        {
        public:
            void add(const std::string &kind, const std::string &example)
            {
                auto it = std::find_if(kinds_.begin(), kinds_.end(), [&](const auto &k) { return k.first == kind; });
                if (it == kinds_.end())
                {
                    kinds_.push_back({kind, {}});
                    counts_.push_back(0);
                    it = kinds_.end() - 1;
                }
                const auto i = static_cast<std::size_t>(it - kinds_.begin());
                if (++counts_[i] <= 3)
                    it->second.push_back(example);
            }
            bool empty() const
            {
                return kinds_.empty();
            }
            std::vector<std::string> list() const
            {
                std::vector<std::string> out;
                for (std::size_t i = 0; i < kinds_.size(); ++i)
                {
                    std::ostringstream s;
                    s << kinds_[i].first << " (" << counts_[i] << "x";
                    for (const std::string &e : kinds_[i].second)
                        s << "; " << e;
                    s << ")";
                    out.push_back(s.str());
                }
                return out;
            }

        private:
            std::vector<std::pair<std::string, std::vector<std::string>>> kinds_;
            std::vector<std::size_t> counts_;
        };

        std::string where(int n, const double *p)
        {
            std::ostringstream s;
            s << "at (";
            for (int i = 0; i < n; ++i)
                s << (i ? ", " : "") << p[i];
            s << ")";
            return s.str();
        }

        bool structureOk(const InfeasibilityProof &p, Reasons &r)
        {
            const long n = p.dimension;
            if (n < coxeter::kMinDimension || n > coxeter::kMaxDimension)
            {
                r.add("dimension out of range", std::to_string(n));
                return false;
            }
            if (p.lower.size() != n || p.width.size() != n || p.matrix.rows() != n || p.matrix.cols() != n ||
                p.offset.size() != n || p.supportVectors.cols() != n || p.start.size() != n || p.goal.size() != n)
                r.add("arrays disagree with the dimension", std::to_string(n));
            if (p.coefficients.size() != p.supportVectors.rows() || p.supportVectors.rows() == 0)
                r.add("coefficients and support vectors disagree", std::to_string(p.coefficients.size()));
            if (p.patchCentres.rows() > 0 &&
                (p.patchCentres.cols() != n || p.patchCoefficients.size() != p.patchCentres.rows() ||
                 !(p.patchGamma > 0.0) || !std::isfinite(p.patchGamma) || !p.patchCentres.allFinite() ||
                 !p.patchCoefficients.allFinite()))
                r.add("patches malformed", "centres, coefficients and a finite width > 0 expected");
            if (p.points.size() != p.edges.size() * static_cast<std::size_t>(std::max<long>(n, 0)))
                r.add("points and edges disagree", std::to_string(p.points.size()));
            if (p.edges.empty())
                r.add("no traced edges", "an empty surface separates nothing");
            if (!std::is_sorted(p.edges.begin(), p.edges.end()) ||
                std::adjacent_find(p.edges.begin(), p.edges.end()) != p.edges.end())
                r.add("edges not sorted and distinct", "");
            if (p.innerSide != "start" && p.innerSide != "goal")
                r.add("innerSide is neither start nor goal", p.innerSide);
            if (p.k < 1)
                r.add("subdivision factor below 1", std::to_string(p.k));
            return r.empty();
        }

        template <int N>
        void verifyGeometry(const InfeasibilityProof &p, const ValidityFunction &isValid, ProofVerdict &v, Reasons &r)
        {
            const manifold::RbfFunction f = p.function();
            const coxeter::CoxeterTriangulation t = p.triangulation();
            const coxeter::LatticeMap<N> map = t.latticeMap<N>();
            detail::VertexValues<N> valueAt(f, map);
            // One coarse simplex beyond the unit cube, as the planner's closure stops there.
            double margin[N];
            coxeter::simplexExtent<N>(map, margin);
            auto beyond = [&](const double *x) {
                for (int i = 0; i < N; ++i)
                    if (x[i] < -p.k * margin[i] || x[i] > 1.0 + p.k * margin[i])
                        return true;
                return false;
            };
            for (std::size_t e = 0; e < p.edges.size(); ++e)
            {
                const coxeter::Edge<N> edge = coxeter::unpackEdgeKey<N>(p.edges[e]);
                if (!coxeter::edgeClearOfKeyLimits<N>(edge))
                {
                    r.add("a traced edge's lattice coordinates are at the edge key's limits",
                          where(N, p.points.data() + e * N));
                    continue;
                }
                const coxeter::Vertex<N> w = coxeter::edgeEnd<N>(edge);
                const double f0 = valueAt(edge.base), f1 = valueAt(w);
                double x0[N], x1[N], expected[N];
                coxeter::cartesian<N>(map, edge.base, x0);
                coxeter::cartesian<N>(map, w, x1);
                const double *point = p.points.data() + e * N;
                ++v.edgesChecked;
                if (!tracing::crosses(f0, f1))
                {
                    r.add("a traced edge does not cross M = 0", where(N, point));
                    continue;
                }
                tracing::crossingPoint<N>(x0, x1, f0, f1, expected);
                double off = 0.0;
                for (int i = 0; i < N; ++i)
                    off = std::max(off, std::abs(point[i] - expected[i]));
                if (!(off <= kPointTolerance))
                    r.add("an intersection point is not on its edge", where(N, point));
                const Eigen::VectorXd q = p.toConfiguration(point);
                if (isValid(q.data()))
                    r.add("an intersection point is valid (collision-free)", where(N, q.data()));
                else
                    ++v.pointsInvalid;
                if (beyond(x0) && beyond(x1))
                    continue;
                coxeter::forEachTriangleCoface<N>(edge, [&](const coxeter::Simplex<N> &tri) {
                    coxeter::forEachEdge<N>(tri, [&](const coxeter::Edge<N> &side) {
                        if (side == edge)
                            return;
                        if (!tracing::crosses(valueAt(side.base), valueAt(coxeter::edgeEnd<N>(side))))
                            return;
                        if (!std::binary_search(p.edges.begin(), p.edges.end(), coxeter::packEdgeKeyOrThrow<N>(side)))
                            r.add("the surface is open: a crossing edge next to a traced one is not traced",
                                  where(N, point));
                    });
                });
            }
            const tracing::Separation s = tracing::countCrossings(f, t, p.edges, p.toUnit(p.start), p.toUnit(p.goal));
            if (s.pathTooLong)
                r.add("separation undecided", "the lattice path from start to goal has more than " +
                                                  std::to_string(tracing::kMaxSeparationSteps) +
                                                  " steps (lambda or the matrix is not a planner's)");
            else if (!s.decided)
                r.add("separation undecided", "start, goal or the path between them lies on M = 0");
            else if (s.crossings != p.crossings)
                r.add("crossing count differs from the proof's", std::to_string(s.crossings));
            if (s.decided && !s.separated())
                r.add("start and goal are on the same side of the traced surface",
                      std::to_string(s.crossings) + " crossings");
            const double ms = f.value(p.toUnit(p.start)), mg = f.value(p.toUnit(p.goal));
            if (!(ms * mg < 0.0))
                r.add("M(start) and M(goal) do not have opposite signs", std::to_string(ms) + ", " + std::to_string(mg));
            if ((p.innerSide == "start" && !(ms > 0.0)) || (p.innerSide == "goal" && !(mg > 0.0)))
                r.add("the inner side is not where M > 0", p.innerSide);
        }
    }  // namespace

    namespace
    {
        ProofVerdict verifyVertices(const InfeasibilityProof &proof, const ValidityFunction &isValid)
        {
            ProofVerdict verdict;
            Reasons reasons;
            try
            {
                if (structureOk(proof, reasons))
                    coxeter::dispatchDimension(proof.dimension, [&](auto n) {
                        verifyGeometry<decltype(n)::value>(proof, isValid, verdict, reasons);
                    });
                if (!isProofLevel(proof.level))
                    reasons.add("unknown level claimed", proof.level);
            }
            catch (const std::exception &e)
            {
                reasons.add("the proof's data is unusable", e.what());
            }
            verdict.reasons = reasons.list();
            verdict.valid = reasons.empty();
            verdict.level = verdict.valid ? "vertices" : "none";
            return verdict;
        }

        // A proof that claims a level it does not reach is invalid at every level.
        void refuseClaim(ProofVerdict &verdict, const std::string &why)
        {
            verdict.valid = false;
            verdict.level = "none";
            verdict.reasons.push_back("the proof claims level certified, " + why);
        }
    }  // namespace

    ProofVerdict verifyProof(const InfeasibilityProof &proof, const ValidityFunction &isValid)
    {
        ProofVerdict verdict = verifyVertices(proof, isValid);
        if (verdict.valid && proof.level == "certified")
            refuseClaim(verdict, "which only the scene's sphere model can check (verify it against its scene)");
        return verdict;
    }

    ProofVerdict verifyProof(const InfeasibilityProof &proof, const ValidityFunction &isValid,
                             const CertificationModel &model, const CertificationOptions &options)
    {
        ProofVerdict verdict = verifyVertices(proof, isValid);
        if (!verdict.valid)
            return verdict;
        try
        {
            // certify may have retried up to kMostRetryFacets facets to certify this proof; a
            // smaller retry here would refuse what it rightly certified (the Schunk key's seed-4
            // proof, certified with --retry-facets 1024 and 70 facets retried, was refused by a
            // verify that retried at most 64).
            CertificationOptions checked = options;
            checked.retryFacets = std::max(checked.retryFacets, kMostRetryFacets);
            if (checked.maxFailures != 0)
                checked.maxFailures = std::max(checked.maxFailures, kMostRetryFacets + 1);
            const FacetCertification c = certifyFacets(proof, model, checked);
            verdict.facets = c.facets;
            verdict.facetsCertified = c.certified;
            verdict.notes.push_back(describe(c));
            for (const Eigen::VectorXd &q : c.freeExamples)
                verdict.notes.push_back("collision-free on a facet " + where(proof.dimension, q.data()));
            for (const Eigen::VectorXd &q : c.uncertifiedExamples)
                verdict.notes.push_back("a piece without a witness, centred " + where(proof.dimension, q.data()));
            if (c.complete())
                verdict.level = "certified";
        }
        catch (const std::exception &e)
        {
            verdict.notes.push_back(std::string("facet certification failed: ") + e.what());
        }
        if (proof.level == "certified" && verdict.level != "certified")
            refuseClaim(verdict, "but not every facet is: " +
                                     (verdict.notes.empty() ? std::string() : verdict.notes.front()));
        return verdict;
    }
}  // namespace ompl_infeas::proof
