#include "ompl_infeas/proof/facet_certification.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ompl_infeas/core/parallel_for.h"
#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/proof/matrix_game.h"
#include "ompl_infeas/proof/surface_facets.h"
#include "ompl_infeas/scene/sphere_jacobian.h"
#include "ompl_infeas/scene/sphere_local_speed.h"
#include "ompl_infeas/scene/sphere_speed.h"

namespace ompl_infeas::proof
{
    namespace
    {
        /// A piece of a facet: a simplex (unit coordinates) and M's interpolant at its vertices.
        template <int N>
        struct Piece : SimplexValues<N>
        {
            int depth;
        };

        /// A facet's fine simplex as the first piece of its bisection.
        template <int N>
        Piece<N> wholeFacet(const SimplexValues<N> &simplex)
        {
            Piece<N> piece{};
            static_cast<SimplexValues<N> &>(piece) = simplex;
            piece.depth = 0;
            return piece;
        }

        enum class PieceVerdict
        {
            Certified,
            OutsideLimits,
            Free,
            Split,
            Uncertified
        };

        /// What one worker found; merged in slice order.
        struct Tally
        {
            std::size_t certified{0}, freeFacets{0}, uncertified{0}, pieces{0}, outside{0};
            int deepest{0};
            std::vector<Eigen::VectorXd> freeExamples, uncertifiedExamples;
        };

        template <int N>
        class Certifier
        {
        public:
            Certifier(const InfeasibilityProof &proof, const CertificationModel &model,
                      const CertificationOptions &options)
              : proof_(proof), model_(model), options_(options)
            {
                const scene::SceneView<double> &view = model.view;
                // Prismatic travel: the limits, widened by a cube width (pieces reach a little
                // beyond the cube), so the bound holds wherever a piece can be.
                double travel[N];
                for (int i = 0; i < N; ++i)
                    travel[i] = std::max(std::abs(model.lower(i)), std::abs(model.upper(i))) + std::abs(proof.width(i));
                std::copy(travel, travel + N, travel_);
                unitSpeed_.assign(static_cast<std::size_t>(view.sphereCount) * N, 0.0);
                curvature_.assign(static_cast<std::size_t>(view.sphereCount) * N * N, 0.0);
                for (int k = 0; k < view.sphereCount; ++k)
                {
                    double speed[N];
                    scene::sphereSpeedBounds(view, k, travel, N, speed);
                    for (int i = 0; i < N; ++i)
                        unitSpeed_[static_cast<std::size_t>(k) * N + i] = speed[i] * std::abs(proof.width(i));
                    scene::sphereCurvatureBounds(view, k, travel, N, curvature_.data() + static_cast<std::size_t>(k) * N * N);
                }
            }

            /// Certifies one facet (the surface inside one fine simplex); false when it is not.
            bool facet(const Piece<N> &simplex, Tally &tally) const
            {
                std::vector<Piece<N>> stack{simplex};
                std::size_t examined = 0;
                while (!stack.empty())
                {
                    const Piece<N> piece = stack.back();
                    stack.pop_back();
                    ++tally.pieces;
                    tally.deepest = std::max(tally.deepest, piece.depth);
                    Eigen::VectorXd where;
                    // Bisection doubles the pieces at each level, so a facet gets a budget too.
                    const bool mayBisect =
                        piece.depth < options_.maxDepth && ++examined + stack.size() < options_.maxPiecesPerFacet;
                    switch (examine(piece, mayBisect, where))
                    {
                        case PieceVerdict::Certified:
                            break;
                        case PieceVerdict::OutsideLimits:
                            ++tally.outside;
                            break;
                        case PieceVerdict::Free:
                            ++tally.freeFacets;
                            if (tally.freeExamples.size() < options_.examples)
                                tally.freeExamples.push_back(where);
                            return false;
                        case PieceVerdict::Uncertified:
                            ++tally.uncertified;
                            if (tally.uncertifiedExamples.size() < options_.examples)
                                tally.uncertifiedExamples.push_back(where);
                            return false;
                        case PieceVerdict::Split:
                            split(piece, stack);
                            break;
                    }
                }
                ++tally.certified;
                return true;
            }

        private:
            PieceVerdict examine(const Piece<N> &piece, bool mayBisect, Eigen::VectorXd &where) const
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
                        const double q = proof_.lower(i) + points[v][i] * proof_.width(i);
                        below = below && q < model_.lower(i);
                        above = above && q > model_.upper(i);
                    }
                    if (below || above)
                        return PieceVerdict::OutsideLimits;
                }
                double centroid[N] = {};
                for (int v = 0; v < count; ++v)
                    for (int i = 0; i < N; ++i)
                        centroid[i] += points[v][i] / count;
                // The centroid is nearest the piece's far points. Its vertices are tried only where
                // the piece may not be bisected: as witnesses they almost never succeed where the
                // centroid failed (1,446 of 6 million tries on the UR5 key's proof), and bisection
                // reaches any free point the piece has anyway.
                bool freeSeen = false;
                if (witnessed(centroid, points, count, freeSeen))
                    return PieceVerdict::Certified;
                if (freeSeen)
                {
                    where = proof_.toConfiguration(centroid);
                    return PieceVerdict::Free;
                }
                if (mayBisect && !options_.vertexWitnessesFirst)
                    return PieceVerdict::Split;
                for (int v = 0; v < count; ++v)
                {
                    if (witnessed(points[v], points, count, freeSeen))
                        return PieceVerdict::Certified;
                    if (freeSeen)
                    {
                        where = proof_.toConfiguration(points[v]);
                        return PieceVerdict::Free;
                    }
                }
                if (mayBisect)
                    return PieceVerdict::Split;
                where = proof_.toConfiguration(centroid);
                return PieceVerdict::Uncertified;
            }

            // A pair that may penetrate somewhere on the piece: a column of the game below.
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
            static constexpr int kMaxGamePairs = 12;

            // Is the piece in collision everywhere? Certified by one pair whose penetration at w
            // exceeds how far its spheres can move to any point of the piece, or whose
            // penetration stays positive to first order at the piece's vertices; failing that,
            // by several pairs at once (docs/soundness.md, step 7). Sets freeSeen when w is a
            // valid configuration.
            bool witnessed(const double *w, const double (*points)[N], int count, bool &freeSeen) const
            {
                const scene::SceneView<double> &s = model_.view;
                const Eigen::VectorXd q = proof_.toConfiguration(w);
                scene::RigidTransform<double> poses[scene::kMaxLinks];
                scene::forwardKinematics(s, q.data(), poses);
                // Each vertex's distance from w per joint (unit cube), and the piece's extent from w
                // in each joint, in joint units (|q_i - w_i| is convex, so its maximum over the
                // piece is at a vertex). Shared by every sphere's bound below.
                double apart[kMaxSurfacePoints<N>][N];
                double extent[N] = {};
                for (int v = 0; v < count; ++v)
                    for (int i = 0; i < N; ++i)
                    {
                        apart[v][i] = std::abs(points[v][i] - w[i]);
                        extent[i] = std::max(extent[i], apart[v][i] * std::abs(proof_.width(i)));
                    }
                // The most sphere k's centre can move within the piece, by the
                // configuration-independent speeds.
                auto globalReach = [&](int k) {
                    const double *speed = unitSpeed_.data() + static_cast<std::size_t>(k) * N;
                    double most = 0.0;
                    for (int v = 0; v < count; ++v)
                    {
                        double d = 0.0;
                        for (int i = 0; i < N; ++i)
                            d += speed[i] * apart[v][i];
                        most = std::max(most, d);
                    }
                    return most;
                };
                auto reach = [&](int k) {  // the smaller of that and the speeds at w
                    const double most = globalReach(k);
                    if (!options_.localBounds)
                        return most;
                    // The first-order part is convex in the piece's point, so it peaks at a
                    // vertex; the second-order part is bounded by the extents.
                    double first[N], second[N * N];
                    scene::sphereLocalSpeeds(s, poses, k, travel_, N, first, second);
                    double local = 0.0;
                    for (int v = 0; v < count; ++v)
                    {
                        double dl = 0.0;
                        for (int i = 0; i < N; ++i)
                            dl += first[i] * apart[v][i] * std::abs(proof_.width(i));
                        local = std::max(local, dl);
                    }
                    for (int i = 0; i < N; ++i)
                        for (int j = 0; j < N; ++j)
                            local += 0.5 * second[i * N + j] * extent[i] * extent[j];
                    return std::min(most, local);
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
                                moved[v][r] += J[3 * i + r] * (points[v][i] - w[i]) * proof_.width(i);
                        }
                    const double *K = curvature_.data() + static_cast<std::size_t>(k) * N * N;
                    double rest = 0.0;
                    for (int i = 0; i < N; ++i)
                        for (int j = 0; j < N; ++j)
                            rest += 0.5 * K[i * N + j] * extent[i] * extent[j];
                    return rest;
                };
                // A lower bound on the pair's penetration at each vertex, to first order (below
                // it at every vertex, and concave over the piece: the signed distance, and
                // |ca - cb|, are convex in the linearly moved centres).
                auto penetrationAtVertices = [&](const Candidate &pair, double *out) {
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
                        out[v] = touching - std::sqrt(dx * dx + dy * dy + dz * dz) - rest;
                    }
                };
                Candidate candidates[kMaxGamePairs];
                int candidateCount = 0;
                // Keeps the deepest kMaxGamePairs pairs that can reach each other on the piece.
                auto consider = [&](const Candidate &pair, double reachable) {
                    if (!options_.multiPair || pair.depth + reachable < 0.0)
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
                    return s.spheres[a].radius + s.spheres[b].radius - std::sqrt(dx * dx + dy * dy + dz * dz);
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
                    for (int o = 0; o < s.obstacleCount; ++o)
                    {
                        const double depth = -scene::sphereMargin(s.obstacles[o], c, r);
                        if (depth < 0.0)
                            continue;
                        collides = true;
                        if (moves < 0.0)
                            moves = reach(k);
                        if (depth > moves + options_.slack)
                            return true;
                        if (!options_.firstOrder)
                            continue;
                        if (rest < 0.0)
                            rest = linearised(k, c, moved);
                        // The signed distance is convex and 1-Lipschitz: over the linearly moved
                        // piece it peaks at a vertex, and the rest moves it by at most rest.
                        Candidate pair{k, o, false, depth, true, {}};
                        double worst = -std::numeric_limits<double>::infinity();
                        for (int v = 0; v < count; ++v)
                        {
                            const double margin = scene::sphereMargin(s.obstacles[o], moved[v], r);
                            worst = std::max(worst, margin);
                            pair.bound[v] = -margin - rest;  // as penetrationAtVertices has it
                        }
                        if (worst + rest + options_.slack < 0.0)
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
                    if (depth > reach(a) + reach(b) + options_.slack)
                        return true;
                    if (!options_.firstOrder)
                        continue;
                    Candidate pair{a, b, true, depth, true, {}};
                    penetrationAtVertices(pair, pair.bound);
                    if (*std::min_element(pair.bound, pair.bound + count) > options_.slack)
                        return true;
                    consider(pair, 0.0);
                }
                if (collides && options_.firstOrder && options_.multiPair)
                {
                    for (int k = 0; k < s.sphereCount; ++k)
                    {
                        double c[3];
                        scene::sphereCentre(s, poses, k, c);
                        const double r = s.spheres[k].radius;
                        double nearby = -1.0;  // globalReach(k), on the first pair apart
                        for (int o = 0; o < s.obstacleCount; ++o)
                        {
                            const double depth = -scene::sphereMargin(s.obstacles[o], c, r);
                            if (depth >= 0.0)
                                continue;
                            if (nearby < 0.0)
                                nearby = globalReach(k);
                            consider(Candidate{k, o, false, depth, false, {}}, nearby);
                        }
                    }
                    for (int p = 0; p < s.selfPairCount; ++p)
                    {
                        const int a = s.selfPairs[2 * p], b = s.selfPairs[2 * p + 1];
                        const double depth = selfDepth(a, b);
                        if (depth < 0.0)
                            consider(Candidate{a, b, true, depth, false, {}}, globalReach(a) + globalReach(b));
                    }
                    if (candidateCount >= 2 && gameCovers(candidates, candidateCount, count, penetrationAtVertices))
                        return true;
                }
                bool inside = true;
                for (int i = 0; i < N; ++i)
                    inside = inside && q(i) >= model_.lower(i) && q(i) <= model_.upper(i);
                freeSeen = inside && !collides;
                return false;
            }

            // Several pairs at once: their penetration bounds are concave on the piece, so any
            // weighted mean of them is too and is smallest at a vertex. If one mean is positive
            // at every vertex, some pair penetrates at every point of the piece.
            template <class Bound>
            bool gameCovers(Candidate *candidates, int pairs, int count, const Bound &penetrationAtVertices) const
            {
                for (int p = 0; p < pairs; ++p)
                    if (!candidates[p].bounded)
                        penetrationAtVertices(candidates[p], candidates[p].bound);
                double game[kMaxSurfacePoints<N> * kMaxGamePairs];
                for (int v = 0; v < count; ++v)
                    for (int p = 0; p < pairs; ++p)
                        game[v * pairs + p] = candidates[p].bound[v];
                double weights[kMaxGamePairs];
                // maximinWeights returns min_v of the weighted sum, evaluated with the weights it
                // proposes: the certificate, whatever the solver's own rounding.
                return maximinWeights<kMaxSurfacePoints<N>, kMaxGamePairs>(game, count, pairs, weights) > options_.slack;
            }

            // Longest-edge bisection; the interpolant is linear, so the midpoint's value is the
            // mean and the children carry the same surface.
            static void split(const Piece<N> &p, std::vector<Piece<N>> &stack)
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
                for (const int replaced : {ea, eb})
                {
                    Piece<N> child = p;
                    std::copy(mid, mid + N, child.x[replaced]);
                    child.f[replaced] = fm;
                    child.depth = p.depth + 1;
                    stack.push_back(child);
                }
            }

            const InfeasibilityProof &proof_;
            const CertificationModel &model_;
            const CertificationOptions &options_;
            std::vector<double> unitSpeed_;  // per sphere, per joint: centre speed per unit-cube step
            std::vector<double> curvature_;  // per sphere, N x N: sphereCurvatureBounds in joint units
            double travel_[N];  // prismatic travel bounds, as for unitSpeed_
        };

        // Every uncertified facet of a complete first pass (all of them are kept when there are
        // at most retryFacets), examined again with the larger budget, in order.
        template <int N>
        void retryUncertified(const InfeasibilityProof &proof, const CertificationModel &model,
                              const CertificationOptions &options,
                              const std::vector<std::vector<SimplexValues<N>>> &uncertified, FacetCertification &out)
        {
            CertificationOptions patient = options;
            patient.maxPiecesPerFacet = std::max(options.retryPiecesPerFacet, options.maxPiecesPerFacet);
            const Certifier<N> certifier(proof, model, patient);
            Tally retry;
            for (const auto &slice : uncertified)
                for (const SimplexValues<N> &simplex : slice)
                {
                    const std::size_t freeBefore = retry.freeFacets;
                    if (certifier.facet(wholeFacet(simplex), retry))
                    {
                        --out.uncertified;
                        ++out.certified;
                        if (options.onFacet)
                            options.onFacet(&simplex.x[0][0], simplex.f, N, true);
                    }
                    else if (retry.freeFacets > freeBefore)
                    {
                        --out.uncertified;
                        ++out.freeFacets;
                    }
                }
            out.pieces += retry.pieces;
            out.piecesOutsideLimits += retry.outside;
            out.deepest = std::max(out.deepest, retry.deepest);
            out.freeExamples = std::move(retry.freeExamples);
            out.uncertifiedExamples = std::move(retry.uncertifiedExamples);
        }

        template <int N>
        FacetCertification certify(const InfeasibilityProof &proof, const CertificationModel &model,
                                   const CertificationOptions &options)
        {
            const manifold::RbfFunction f = proof.function();
            const coxeter::LatticeMap<N> map = proof.triangulation().latticeMap<N>();
            const Certifier<N> certifier(proof, model, options);
            const unsigned threads = resolveThreadCount(options.threads);
            std::vector<Tally> tallies(threads);
            std::vector<std::size_t> facets(threads, 0);
            std::vector<std::vector<SimplexValues<N>>> uncertified(threads);  // kept for the retry
            std::atomic<bool> stopped{false};
            std::atomic<std::size_t> failures{0};
            const std::size_t stride = std::max<std::size_t>(1, options.edgeStride);
            // Each facet once (SurfaceFacets), the edges split among the threads.
            parallelFor(
                proof.edges.size(), threads,
                [&](std::size_t begin, std::size_t end, std::size_t slice) {
                    SurfaceFacets<N> facetsOf(proof, f, map);
                    for (std::size_t e = begin; e < end; ++e)
                    {
                        // The termination condition is polled by one thread only.
                        if (slice == 0 && (e - begin) % 256 == 0 && options.shouldStop && options.shouldStop())
                            stopped = true;
                        if (stopped)
                            return;
                        if (e % stride != 0)
                            continue;
                        facetsOf.forEachOwned(e, [&](const SimplexValues<N> &simplex) {
                            ++facets[slice];
                            const std::size_t freeBefore = tallies[slice].freeFacets;
                            const bool certified = certifier.facet(wholeFacet(simplex), tallies[slice]);
                            if (!certified && tallies[slice].freeFacets == freeBefore &&
                                uncertified[slice].size() < options.retryFacets)
                                uncertified[slice].push_back(simplex);
                            if (options.onFacet)
                                options.onFacet(&simplex.x[0][0], simplex.f, N, certified);
                            if (!certified && options.maxFailures > 0 && ++failures >= options.maxFailures)
                                stopped = true;  // the proof cannot reach certified: enough said
                        });
                    }
                },
                64);
            FacetCertification out;
            out.stopped = stopped;
            out.sampled = stride > 1;
            for (std::size_t slice = 0; slice < threads; ++slice)
            {
                Tally &t = tallies[slice];
                out.facets += facets[slice];
                out.certified += t.certified;
                out.freeFacets += t.freeFacets;
                out.uncertified += t.uncertified;
                out.pieces += t.pieces;
                out.piecesOutsideLimits += t.outside;
                out.deepest = std::max(out.deepest, t.deepest);
                for (Eigen::VectorXd &q : t.freeExamples)
                    if (out.freeExamples.size() < options.examples)
                        out.freeExamples.push_back(std::move(q));
                for (Eigen::VectorXd &q : t.uncertifiedExamples)
                    if (out.uncertifiedExamples.size() < options.examples)
                        out.uncertifiedExamples.push_back(std::move(q));
            }
            if (!out.stopped && out.freeFacets == 0 && out.uncertified > 0 && out.uncertified <= options.retryFacets)
                retryUncertified(proof, model, options, uncertified, out);
            return out;
        }
    }  // namespace

    CertificationModel certificationModel(const scene::Scene &scene)
    {
        CertificationModel model;
        model.view = scene.view();
        const auto n = static_cast<Eigen::Index>(scene.dimension());
        model.lower = Eigen::Map<const Eigen::VectorXd>(scene.robot.lower.data(), n);
        model.upper = Eigen::Map<const Eigen::VectorXd>(scene.robot.upper.data(), n);
        model.sphereSlack = scene.heldSphereSlack;
        return model;
    }

    FacetCertification certifyFacets(const InfeasibilityProof &proof, const CertificationModel &model,
                                     const CertificationOptions &options)
    {
        if (model.lower.size() != proof.dimension || model.upper.size() != proof.dimension)
            throw std::invalid_argument("certifyFacets: the model's joint limits (" +
                                        std::to_string(model.lower.size()) + ") and the proof (" +
                                        std::to_string(proof.dimension) + ") disagree in dimension");
        CertificationOptions covering = options;
        covering.slack += model.sphereSlack;
        return coxeter::dispatchDimension(proof.dimension,
                                          [&](auto n) { return certify<decltype(n)::value>(proof, model, covering); });
    }

    bool fewerFailures(const FacetCertification &a, const FacetCertification &b)
    {
        if (a.stopped != b.stopped)
            return !a.stopped;
        const double failedA = static_cast<double>(a.freeFacets + a.uncertified);
        const double failedB = static_cast<double>(b.freeFacets + b.uncertified);
        if (!a.stopped)
            return failedA < failedB;
        // Cross-multiplied shares: one that examined no facet is neither more nor less than another.
        return failedA * static_cast<double>(b.facets) < failedB * static_cast<double>(a.facets);
    }

    std::string describe(const FacetCertification &c)
    {
        std::ostringstream s;
        s << c.certified << " of " << c.facets << " facets certified";
        if (c.freeFacets > 0)
            s << ", " << c.freeFacets << " with a collision-free point";
        if (c.uncertified > 0)
            s << ", " << c.uncertified << " without a witness";
        if (c.stopped)
            s << ", stopped before the rest";
        if (c.sampled)
            s << ", a sample of the facets";
        s << " (" << c.pieces << " pieces, " << c.piecesOutsideLimits << " beyond the joint limits, bisection depth "
          << c.deepest << ")";
        return s.str();
    }
}  // namespace ompl_infeas::proof
