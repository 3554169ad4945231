#ifndef OMPL_INFEAS_PROOF_PIECE_CERTIFIER_H
#define OMPL_INFEAS_PROOF_PIECE_CERTIFIER_H

/// \file
/// \brief The examination of one facet of a proof's surface, written once for the CPU's
/// certifyFacets and the CUDA kernel (OMPL_INFEAS_HD, no heap): a piece of the facet is certified
/// by the joint limits or by witnesses, or split by longest-edge bisection, and the facet's
/// pieces are walked depth first on a stack the caller provides. docs/soundness.md, steps 4-7,
/// gives the argument; proof/facet_certification.h the settings.

#include <cmath>

#include "ompl_infeas/core/host_device.h"
#include "ompl_infeas/proof/matrix_game.h"
#include "ompl_infeas/proof/simplex_values.h"
#include "ompl_infeas/scene/kinematic_chain.h"
#include "ompl_infeas/scene/primitives.h"
#include "ompl_infeas/scene/sphere_jacobian.h"
#include "ompl_infeas/scene/sphere_local_speed.h"

namespace ompl_infeas::proof
{
    /// \brief A piece of a facet: a simplex (unit coordinates), M's interpolant at its vertices
    /// (the same surface as the facet's inside it) and how many bisections made it.
    template <int N>
    struct Piece : SimplexValues<N>
    {
        int depth;
    };

    enum class PieceVerdict
    {
        Certified,
        OutsideLimits,
        Free,
        Split,
        Uncertified
    };

    /// \brief How a facet's walk ended. Overflow: the caller's stack was full (a device's fixed
    /// one), so the facet must be walked again where the stack can grow.
    enum class FacetVerdict
    {
        Certified,
        Free,
        Uncertified,
        Overflow
    };

    /// \brief The settings of CertificationOptions that the examination reads (plain data, for
    /// the device too); slack already covers the model's sphere slack.
    struct PieceSettings
    {
        int maxDepth;
        unsigned long long maxPiecesPerFacet;
        bool localBounds, firstOrder, multiPair, vertexWitnessesFirst;
        double slack;
    };

    /// \brief What the examination reads of the proof and the model: plain data and pointers
    /// (host or device memory, wherever it runs).
    template <int N>
    struct PieceGeometry
    {
        scene::SceneView<double> view;
        double proofLower[N], proofWidth[N];  // unit point -> configuration: lower + u * width
        double lower[N], upper[N];            // the joint limits
        double travel[N];                     // prismatic travel bounds (facet_certification.cpp)
        const double *unitSpeed;              // per sphere, per joint: speed per unit-cube step
        const double *curvature;              // per sphere, N x N: sphereCurvatureBounds
    };

    /// \brief How one facet's walk went: its verdict, the pieces examined, those certified by
    /// the joint limits, the deepest bisection, and where (unit coordinates) a free point or an
    /// uncertified piece's centre was found.
    template <int N>
    struct FacetOutcome
    {
        FacetVerdict verdict;
        unsigned long long pieces, outside;
        int deepest;
        double where[N];
    };

    /// \brief The answer of a batch examination for one facet (proof::FacetBatchExaminer):
    /// whether every piece was certified and, if so, the walk's counts. A facet it does not
    /// certify is walked again on the CPU, which then decides it and keeps the examples.
    struct FacetPrecheck
    {
        unsigned long long pieces{0}, outside{0};
        int deepest{0};
        unsigned char certified{0};
    };

    /// \brief The depth of the fixed stack that batch examination walks facets with.
    constexpr int kPrecheckStackDepth = 24;

    namespace detail
    {
        /// A pair that may penetrate somewhere on the piece: a column of the matrix game.
        template <int N>
        struct Candidate
        {
            int a, b;      // sphere a and obstacle b, or spheres a and b (self pair)
            bool self;
            double depth;  // penetration at the witness (negative: apart there)
            // Its penetration bound at the piece's vertices, once computed (bounded): the
            // single-pair test of a penetrating pair has it already.
            bool bounded;
            double bound[kMaxSurfacePoints<N>];
        };
        constexpr int kMaxGamePairs = 12;

        // Is the piece in collision everywhere? Certified by one pair whose penetration at w
        // exceeds how far its spheres can move to any point of the piece, or whose penetration
        // stays positive to first order at the piece's vertices; failing that, by several pairs
        // at once (docs/soundness.md, step 7). Sets freeSeen when w is a valid configuration.
        template <int N>
        OMPL_INFEAS_HD inline bool witnessed(const PieceGeometry<N> &g, const PieceSettings &o, const double *w,
                                             const double (*points)[N], int count, bool &freeSeen)
        {
            const scene::SceneView<double> &s = g.view;
            double q[N];
            for (int i = 0; i < N; ++i)
                q[i] = g.proofLower[i] + w[i] * g.proofWidth[i];
            scene::RigidTransform<double> poses[scene::kMaxLinks];
            scene::forwardKinematics(s, q, poses);
            // Each vertex's distance from w per joint (unit cube), and the piece's extent from w
            // in each joint, in joint units (|q_i - w_i| is convex, so its maximum over the
            // piece is at a vertex). Shared by every sphere's bound below.
            double apart[kMaxSurfacePoints<N>][N];
            double extent[N] = {};
            for (int v = 0; v < count; ++v)
                for (int i = 0; i < N; ++i)
                {
                    apart[v][i] = fabs(points[v][i] - w[i]);
                    extent[i] = larger(extent[i], apart[v][i] * fabs(g.proofWidth[i]));
                }
            // The most sphere k's centre can move within the piece, by the
            // configuration-independent speeds.
            auto globalReach = [&](int k) {
                const double *speed = g.unitSpeed + static_cast<long>(k) * N;
                double most = 0.0;
                for (int v = 0; v < count; ++v)
                {
                    double d = 0.0;
                    for (int i = 0; i < N; ++i)
                        d += speed[i] * apart[v][i];
                    most = larger(most, d);
                }
                return most;
            };
            auto reach = [&](int k) {  // the smaller of that and the speeds at w
                const double most = globalReach(k);
                if (!o.localBounds)
                    return most;
                // The first-order part is convex in the piece's point, so it peaks at a
                // vertex; the second-order part is bounded by the extents.
                double first[N], second[N * N];
                scene::sphereLocalSpeeds(s, poses, k, g.travel, N, first, second);
                double local = 0.0;
                for (int v = 0; v < count; ++v)
                {
                    double dl = 0.0;
                    for (int i = 0; i < N; ++i)
                        dl += first[i] * apart[v][i] * fabs(g.proofWidth[i]);
                    local = larger(local, dl);
                }
                for (int i = 0; i < N; ++i)
                    for (int j = 0; j < N; ++j)
                        local += 0.5 * second[i * N + j] * extent[i] * extent[j];
                return smaller(most, local);
            };
            // To first order: sphere k's centre at each vertex of the piece moved by its
            // Jacobian at w (into moved[v]); returns the bound on the rest over the piece.
            auto linearised = [&](int k, const double *c, double (*moved)[3]) {
                double J[3 * N];
                scene::sphereJacobian(s, poses, k, N, J);
                for (int v = 0; v < count; ++v)
                    for (int r = 0; r < 3; ++r)
                    {
                        moved[v][r] = c[r];
                        for (int i = 0; i < N; ++i)
                            moved[v][r] += J[3 * i + r] * (points[v][i] - w[i]) * g.proofWidth[i];
                    }
                const double *K = g.curvature + static_cast<long>(k) * N * N;
                double rest = 0.0;
                for (int i = 0; i < N; ++i)
                    for (int j = 0; j < N; ++j)
                        rest += 0.5 * K[i * N + j] * extent[i] * extent[j];
                return rest;
            };
            // A lower bound on the pair's penetration at each vertex, to first order (below it
            // at every vertex, and concave over the piece: the signed distance, and |ca - cb|,
            // are convex in the linearly moved centres).
            auto penetrationAtVertices = [&](const Candidate<N> &pair, double *out) {
                double ca[3], moveda[kMaxSurfacePoints<N>][3];
                scene::sphereCentre(s, poses, pair.a, ca);
                const double resta = linearised(pair.a, ca, moveda);
                if (!pair.self)
                {
                    const double r = s.spheres[pair.a].radius;
                    for (int v = 0; v < count; ++v)
                        out[v] = -scene::sphereMargin(s.obstacles[pair.b], moveda[v], r) - resta;
                    return;
                }
                double cb[3], movedb[kMaxSurfacePoints<N>][3];
                scene::sphereCentre(s, poses, pair.b, cb);
                const double rest = resta + linearised(pair.b, cb, movedb);
                const double touching = s.spheres[pair.a].radius + s.spheres[pair.b].radius;
                for (int v = 0; v < count; ++v)
                {
                    const double dx = moveda[v][0] - movedb[v][0], dy = moveda[v][1] - movedb[v][1],
                                 dz = moveda[v][2] - movedb[v][2];
                    out[v] = touching - sqrt(dx * dx + dy * dy + dz * dz) - rest;
                }
            };
            Candidate<N> candidates[kMaxGamePairs];
            int candidateCount = 0;
            // Keeps the deepest kMaxGamePairs pairs that can reach each other on the piece.
            auto consider = [&](const Candidate<N> &pair, double reachable) {
                if (!o.multiPair || pair.depth + reachable < 0.0)
                    return;
                if (candidateCount == kMaxGamePairs)
                {
                    int shallowest = 0;
                    for (int c = 1; c < candidateCount; ++c)
                        if (candidates[c].depth < candidates[shallowest].depth)
                            shallowest = c;
                    if (candidates[shallowest].depth >= pair.depth)
                        return;
                    candidates[shallowest] = pair;
                    return;
                }
                candidates[candidateCount++] = pair;
            };
            auto selfDepth = [&](int a, int b) {  // penetration of spheres a and b at w
                double ca[3], cb[3];
                scene::sphereCentre(s, poses, a, ca);
                scene::sphereCentre(s, poses, b, cb);
                const double dx = ca[0] - cb[0], dy = ca[1] - cb[1], dz = ca[2] - cb[2];
                return s.spheres[a].radius + s.spheres[b].radius - sqrt(dx * dx + dy * dy + dz * dz);
            };
            // Single pairs first, the penetrating ones kept for the game; the pairs apart at w
            // join it only if no single pair covers the piece (few pieces: their reach costs
            // more than the single tests).
            bool collides = false;
            for (int k = 0; k < s.sphereCount; ++k)
            {
                double c[3];
                scene::sphereCentre(s, poses, k, c);
                const double r = s.spheres[k].radius;
                double moves = -1.0;  // computed on the first penetration
                double moved[kMaxSurfacePoints<N>][3];
                double rest = -1.0;  // computed on the first pair the speeds leave uncovered
                for (int ob = 0; ob < s.obstacleCount; ++ob)
                {
                    if (scene::sphereBeyond(s.obstacles[ob], c, r, 0.0))
                        continue;  // apart at w, as the margin below would say
                    const double depth = -scene::sphereMargin(s.obstacles[ob], c, r);
                    if (depth < 0.0)
                        continue;
                    collides = true;
                    if (moves < 0.0)
                        moves = reach(k);
                    if (depth > moves + o.slack)
                        return true;
                    if (!o.firstOrder)
                        continue;
                    if (rest < 0.0)
                        rest = linearised(k, c, moved);
                    // The signed distance is convex and 1-Lipschitz: over the linearly moved
                    // piece it peaks at a vertex, and the rest moves it by at most rest.
                    Candidate<N> pair{k, ob, false, depth, true, {}};
                    double worst = -HUGE_VAL;
                    for (int v = 0; v < count; ++v)
                    {
                        const double margin = scene::sphereMargin(s.obstacles[ob], moved[v], r);
                        worst = larger(worst, margin);
                        pair.bound[v] = -margin - rest;  // as penetrationAtVertices has it
                    }
                    if (worst + rest + o.slack < 0.0)
                        return true;
                    consider(pair, 0.0);
                }
            }
            for (int p = 0; p < s.selfPairCount; ++p)
            {
                const int a = s.selfPairs[2 * p], b = s.selfPairs[2 * p + 1];
                const double depth = selfDepth(a, b);
                if (depth < 0.0)
                    continue;
                collides = true;
                if (depth > reach(a) + reach(b) + o.slack)
                    return true;
                if (!o.firstOrder)
                    continue;
                Candidate<N> pair{a, b, true, depth, true, {}};
                penetrationAtVertices(pair, pair.bound);
                double least = pair.bound[0];
                for (int v = 1; v < count; ++v)
                    least = smaller(least, pair.bound[v]);
                if (least > o.slack)
                    return true;
                consider(pair, 0.0);
            }
            if (collides && o.firstOrder && o.multiPair)
            {
                for (int k = 0; k < s.sphereCount; ++k)
                {
                    double c[3];
                    scene::sphereCentre(s, poses, k, c);
                    const double r = s.spheres[k].radius;
                    const double nearby = globalReach(k);
                    for (int ob = 0; ob < s.obstacleCount; ++ob)
                    {
                        // Farther than the sphere can move on the piece: consider would drop it.
                        if (scene::sphereBeyond(s.obstacles[ob], c, r, nearby))
                            continue;
                        const double depth = -scene::sphereMargin(s.obstacles[ob], c, r);
                        if (depth >= 0.0)
                            continue;
                        consider(Candidate<N>{k, ob, false, depth, false, {}}, nearby);
                    }
                }
                for (int p = 0; p < s.selfPairCount; ++p)
                {
                    const int a = s.selfPairs[2 * p], b = s.selfPairs[2 * p + 1];
                    const double depth = selfDepth(a, b);
                    if (depth < 0.0)
                        consider(Candidate<N>{a, b, true, depth, false, {}}, globalReach(a) + globalReach(b));
                }
                if (candidateCount >= 2)
                {
                    // Several pairs at once: their penetration bounds are concave on the piece,
                    // so any weighted mean of them is too and is smallest at a vertex. If one
                    // mean is positive at every vertex, some pair penetrates at every point.
                    for (int p = 0; p < candidateCount; ++p)
                        if (!candidates[p].bounded)
                            penetrationAtVertices(candidates[p], candidates[p].bound);
                    double game[kMaxSurfacePoints<N> * kMaxGamePairs];
                    for (int v = 0; v < count; ++v)
                        for (int p = 0; p < candidateCount; ++p)
                            game[v * candidateCount + p] = candidates[p].bound[v];
                    double weights[kMaxGamePairs];
                    // maximinWeights returns min_v of the weighted sum, evaluated with the weights
                    // it proposes: the certificate, whatever the solver's own rounding.
                    if (maximinWeights<kMaxSurfacePoints<N>, kMaxGamePairs>(game, count, candidateCount, weights) >
                        o.slack)
                        return true;
                }
            }
            bool inside = true;
            for (int i = 0; i < N; ++i)
                inside = inside && q[i] >= g.lower[i] && q[i] <= g.upper[i];
            freeSeen = inside && !collides;
            return false;
        }
    }  // namespace detail

    /// \brief Examines one piece: certified (the surface misses it, or a witness covers it),
    /// beyond a joint limit, free (a valid configuration on it, written to \e where in unit
    /// coordinates), to be split (when \e mayBisect), or uncertified (its centre in \e where).
    template <int N>
    OMPL_INFEAS_HD inline PieceVerdict examinePiece(const PieceGeometry<N> &g, const PieceSettings &o,
                                                    const Piece<N> &piece, bool mayBisect, double *where)
    {
        double points[kMaxSurfacePoints<N>][N];
        const int count = surfacePoints<N>(piece, points);
        if (count == 0)
            return PieceVerdict::Certified;  // the surface misses this piece
        // Beyond one joint limit at every point, so everywhere on the (convex) piece.
        for (int i = 0; i < N; ++i)
        {
            bool below = true, above = true;
            for (int v = 0; v < count; ++v)
            {
                const double q = g.proofLower[i] + points[v][i] * g.proofWidth[i];
                below = below && q < g.lower[i];
                above = above && q > g.upper[i];
            }
            if (below || above)
                return PieceVerdict::OutsideLimits;
        }
        double centroid[N] = {};
        for (int v = 0; v < count; ++v)
            for (int i = 0; i < N; ++i)
                centroid[i] += points[v][i] / count;
        // The centroid is nearest the piece's far points. Its vertices are tried only where the
        // piece may not be bisected: as witnesses they almost never succeed where the centroid
        // failed (1,446 of 6 million tries on the UR5 key's proof), and bisection reaches any
        // free point the piece has anyway.
        auto keep = [&](const double *u) {
            for (int i = 0; i < N; ++i)
                where[i] = u[i];
        };
        bool freeSeen = false;
        if (detail::witnessed(g, o, centroid, points, count, freeSeen))
            return PieceVerdict::Certified;
        if (freeSeen)
        {
            keep(centroid);
            return PieceVerdict::Free;
        }
        if (mayBisect && !o.vertexWitnessesFirst)
            return PieceVerdict::Split;
        for (int v = 0; v < count; ++v)
        {
            if (detail::witnessed(g, o, points[v], points, count, freeSeen))
                return PieceVerdict::Certified;
            if (freeSeen)
            {
                keep(points[v]);
                return PieceVerdict::Free;
            }
        }
        if (mayBisect)
            return PieceVerdict::Split;
        keep(centroid);
        return PieceVerdict::Uncertified;
    }

    /// \brief Longest-edge bisection; the interpolant is linear, so the midpoint's value is the
    /// mean and the children carry the same surface. \e first replaces the edge's first end.
    template <int N>
    OMPL_INFEAS_HD inline void splitPiece(const Piece<N> &p, Piece<N> &first, Piece<N> &second)
    {
        int ea = 0, eb = 1;
        double longest = -1.0;
        for (int a = 0; a <= N; ++a)
            for (int b = a + 1; b <= N; ++b)
            {
                double d = 0.0;
                for (int i = 0; i < N; ++i)
                    d += (p.x[a][i] - p.x[b][i]) * (p.x[a][i] - p.x[b][i]);
                if (d > longest)
                {
                    longest = d;
                    ea = a;
                    eb = b;
                }
            }
        double mid[N];
        for (int i = 0; i < N; ++i)
            mid[i] = 0.5 * (p.x[ea][i] + p.x[eb][i]);
        const double fm = 0.5 * (p.f[ea] + p.f[eb]);
        first = p;
        second = p;
        for (int i = 0; i < N; ++i)
        {
            first.x[ea][i] = mid[i];
            second.x[eb][i] = mid[i];
        }
        first.f[ea] = fm;
        second.f[eb] = fm;
        first.depth = second.depth = p.depth + 1;
    }

    /// \brief A stack of pieces of fixed capacity, for the device (push fails when full).
    template <int N, int Capacity>
    struct FixedPieceStack
    {
        Piece<N> items[Capacity];
        int top{0};
        OMPL_INFEAS_HD bool push(const Piece<N> &p)
        {
            if (top == Capacity)
                return false;
            items[top++] = p;
            return true;
        }
        OMPL_INFEAS_HD Piece<N> pop()
        {
            return items[--top];
        }
        OMPL_INFEAS_HD bool empty() const
        {
            return top == 0;
        }
        OMPL_INFEAS_HD unsigned long long size() const
        {
            return static_cast<unsigned long long>(top);
        }
    };

    /// \brief Walks a facet's pieces depth first (the last pushed first; a split pushes the
    /// piece that replaced the edge's first end, then the other) until every piece is
    /// certified or beyond a limit, or one is free or uncertified. A facet gets a budget of
    /// pieces as well as of depth, because bisection doubles them at each level. \e stack is
    /// empty on entry: a std::vector's adapter on the CPU, a FixedPieceStack on the device.
    template <int N, class Stack>
    OMPL_INFEAS_HD inline void walkFacet(const PieceGeometry<N> &g, const PieceSettings &o,
                                         const SimplexValues<N> &simplex, Stack &stack, FacetOutcome<N> &out)
    {
        out.pieces = 0;
        out.outside = 0;
        out.deepest = 0;
        Piece<N> whole;
        static_cast<SimplexValues<N> &>(whole) = simplex;
        whole.depth = 0;
        if (!stack.push(whole))
        {
            out.verdict = FacetVerdict::Overflow;
            return;
        }
        unsigned long long examined = 0;
        while (!stack.empty())
        {
            const Piece<N> piece = stack.pop();
            ++out.pieces;
            out.deepest = piece.depth > out.deepest ? piece.depth : out.deepest;
            const bool mayBisect = piece.depth < o.maxDepth && ++examined + stack.size() < o.maxPiecesPerFacet;
            switch (examinePiece(g, o, piece, mayBisect, out.where))
            {
                case PieceVerdict::Certified:
                    break;
                case PieceVerdict::OutsideLimits:
                    ++out.outside;
                    break;
                case PieceVerdict::Free:
                    out.verdict = FacetVerdict::Free;
                    return;
                case PieceVerdict::Uncertified:
                    out.verdict = FacetVerdict::Uncertified;
                    return;
                case PieceVerdict::Split:
                {
                    Piece<N> first, second;
                    splitPiece(piece, first, second);
                    if (!stack.push(first) || !stack.push(second))
                    {
                        out.verdict = FacetVerdict::Overflow;
                        return;
                    }
                    break;
                }
            }
        }
        out.verdict = FacetVerdict::Certified;
    }

    /// \brief Batch examination of one facet: the walk on a fixed stack of kPrecheckStackDepth
    /// pieces, so deeper facets are not certified here. The CUDA kernels run it per facet or per
    /// edge; proof::hostFacetExaminer and hostEdgeExaminer run it on the CPU, their reference.
    template <int N>
    OMPL_INFEAS_HD inline FacetPrecheck precheckSimplex(const PieceGeometry<N> &g, const PieceSettings &o,
                                                        const SimplexValues<N> &simplex)
    {
        FixedPieceStack<N, kPrecheckStackDepth> stack;
        FacetOutcome<N> outcome;
        walkFacet(g, o, simplex, stack, outcome);
        FacetPrecheck result{};
        if (outcome.verdict == FacetVerdict::Certified)
        {
            result.certified = 1;
            result.pieces = outcome.pieces;
            result.outside = outcome.outside;
            result.deepest = outcome.deepest;
        }
        return result;
    }

    /// \brief precheckSimplex of a facet laid out as SimplexValues<N> at \e in.
    template <int N>
    OMPL_INFEAS_HD inline FacetPrecheck precheckFacet(const PieceGeometry<N> &g, const PieceSettings &o, const double *in)
    {
        SimplexValues<N> simplex;
        for (int v = 0; v <= N; ++v)
            for (int j = 0; j < N; ++j)
                simplex.x[v][j] = in[v * N + j];
        for (int v = 0; v <= N; ++v)
            simplex.f[v] = in[(N + 1) * N + v];
        return precheckSimplex(g, o, simplex);
    }
}  // namespace ompl_infeas::proof

#endif
