// Proof files that leave their intersection points out (format version 5, "points computed"):
// the points computed on reading are the tracer's, the proof verifies as before, and damage is
// named.
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <string>

#include <catch2/catch_test_macros.hpp>
#include <catch2/generators/catch_generators.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/intersection_points.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/scene/scene_checker.h"
#include "temporary_file.h"

using namespace ompl_infeas;

namespace
{
    const std::string kScenes = OMPL_INFEAS_SCENE_DIR;

    std::string bytesOf(const std::string &file)
    {
        std::ifstream in(file, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }

    std::string headerOf(const std::string &file)
    {
        const std::string bytes = bytesOf(file);
        return bytes.substr(0, bytes.find("end_header\n"));
    }

    std::size_t payloadSize(const std::string &file)
    {
        return bytesOf(file).size() - headerOf(file).size() - std::string("end_header\n").size();
    }

    proof::ProofVerdict verifyOnRoom(const proof::InfeasibilityProof &p)
    {
        const auto room = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/point2d_enclosed_goal.yaml"));
        const scene::SceneChecker checker(room);
        return proof::verifyProof(
            p, [&checker](const double *q) { return !checker.collides(q); }, proof::certificationModel(*room), {});
    }

    // Everything a proof file holds but its points.
    void checkSameButPoints(const proof::InfeasibilityProof &a, const proof::InfeasibilityProof &b)
    {
        CHECK(a.dimension == b.dimension);
        CHECK(a.edges == b.edges);
        CHECK(a.supportVectors == b.supportVectors);
        CHECK(a.coefficients == b.coefficients);
        CHECK(a.gamma == b.gamma);
        CHECK(a.bias == b.bias);
        CHECK(a.lambda == b.lambda);
        CHECK(a.k == b.k);
        CHECK(a.matrix == b.matrix);
        CHECK(a.offset == b.offset);
        CHECK(a.lower == b.lower);
        CHECK(a.width == b.width);
        CHECK(a.start == b.start);
        CHECK(a.goal == b.goal);
        CHECK(a.level == b.level);
        CHECK(a.crossings == b.crossings);
        CHECK(a.innerSide == b.innerSide);
        CHECK(a.patchCentres == b.patchCentres);
        CHECK(a.patchCoefficients == b.patchCoefficients);
        CHECK(a.patchGamma == b.patchGamma);
        CHECK(a.patchShape == b.patchShape);
    }
}  // namespace

TEST_CASE("the chord proof's points are computed again bit for bit, and a file without them reads the same proof",
          "[proof][points]")
{
    const proof::InfeasibilityProof saved = proof::loadProof(OMPL_INFEAS_CHORD_PROOF);
    // The tracer's rule (tracing/crossing.h) at values computed as verify computes them.
    const proof::PointsAgreement agreement = proof::comparePoints(saved, proof::intersectionPoints(saved));
    CHECK(agreement.identical == saved.edges.size());
    CHECK(agreement.beyondTolerance == 0);
    CHECK(agreement.largest == 0.0);
    // One thread or several: the same points.
    CHECK(proof::intersectionPoints(saved, 1) == proof::intersectionPoints(saved, 4));

    const std::string compact = test_support::temporaryFile("points_computed.proof");
    const std::string stored = test_support::temporaryFile("points_stored.proof");
    proof::saveProof(saved, compact, proof::ProofPoints::Computed);
    proof::saveProof(saved, stored);
    const std::string header = headerOf(compact);
    CHECK_THAT(header, Catch::Matchers::ContainsSubstring("version 5\n"));
    CHECK_THAT(header, Catch::Matchers::ContainsSubstring("points computed\n"));
    CHECK_THAT(header, !Catch::Matchers::ContainsSubstring("patches"));
    // Without its points: 16 bytes per edge where there were 16 + 8 n.
    CHECK(payloadSize(stored) - payloadSize(compact) == saved.edges.size() * 2 * sizeof(double));
    // Stored points are still written as before: version 2, and no points line.
    CHECK_THAT(headerOf(stored), Catch::Matchers::ContainsSubstring("version 2\n"));
    CHECK_THAT(headerOf(stored), !Catch::Matchers::ContainsSubstring("points"));

    proof::ProofPoints held = proof::ProofPoints::Stored;
    const proof::InfeasibilityProof loaded = proof::loadProof(compact, &held);
    CHECK(held == proof::ProofPoints::Computed);
    proof::loadProof(stored, &held);
    CHECK(held == proof::ProofPoints::Stored);
    checkSameButPoints(loaded, saved);
    CHECK(loaded.points == saved.points);
    // Written again with its points, it is the stored file byte for byte.
    const std::string again = test_support::temporaryFile("points_again.proof");
    proof::saveProof(loaded, again);
    CHECK(bytesOf(again) == bytesOf(stored));
    // And verify reaches the same verdict on it: level vertices, one facet through free space.
    const proof::ProofVerdict before = verifyOnRoom(saved), after = verifyOnRoom(loaded);
    CHECK(before.valid);
    CHECK(after.valid == before.valid);
    CHECK(after.level == before.level);
    CHECK(after.pointsInvalid == before.pointsInvalid);
    CHECK(after.notes == before.notes);
}

TEST_CASE("patched proofs without their points keep their patches and shape, Gaussian ones named", "[proof][points]")
{
    const manifold::PatchShape shape = GENERATE(manifold::PatchShape::Gaussian, manifold::PatchShape::Wendland);
    proof::InfeasibilityProof patched = proof::loadProof(OMPL_INFEAS_CHORD_PROOF);
    patched.patchCentres = Eigen::MatrixXd(2, 2);
    patched.patchCentres << 0.25, 0.55, 0.7, 0.3;
    patched.patchCoefficients = Eigen::Vector2d(0.4, -0.1);
    patched.patchGamma = 900.0;
    patched.patchShape = shape;
    // The patched function's own crossings on the proof's edges (not a proof of anything: the
    // file's job is to carry it).
    patched.points = proof::intersectionPoints(patched);
    const std::string file = test_support::temporaryFile("points_patched.proof");
    proof::saveProof(patched, file, proof::ProofPoints::Computed);
    const std::string header = headerOf(file);
    CHECK_THAT(header, Catch::Matchers::ContainsSubstring("version 5\n"));
    CHECK_THAT(header, Catch::Matchers::ContainsSubstring("patches 2\n"));
    CHECK_THAT(header, Catch::Matchers::ContainsSubstring(
                           shape == manifold::PatchShape::Gaussian ? "patch_shape gaussian\n" : "patch_shape wendland\n"));
    const proof::InfeasibilityProof loaded = proof::loadProof(file);
    checkSameButPoints(loaded, patched);
    CHECK(loaded.points == patched.points);
}

TEST_CASE("a point that is not where its edge and the function put it is counted; damaged files are named",
          "[proof][points]")
{
    proof::InfeasibilityProof p = proof::loadProof(OMPL_INFEAS_CHORD_PROOF);
    const std::vector<double> computed = proof::intersectionPoints(p);
    p.points[3] += 1e-12;  // within verify's tolerance: not identical, not beyond
    p.points[10] += 1e-6;
    p.points[21] = std::numeric_limits<double>::quiet_NaN();
    const proof::PointsAgreement agreement = proof::comparePoints(p, computed);
    CHECK(agreement.identical == p.edges.size() - 3);
    CHECK(agreement.beyondTolerance == 2);
    CHECK(std::isinf(agreement.largest));
    CHECK_THROWS(proof::comparePoints(p, std::vector<double>(3)));

    // An edge at the key's limits (the largest key, so the edges stay sorted) gets no point:
    // verify refuses it by name before it looks at one.
    proof::InfeasibilityProof far = proof::loadProof(OMPL_INFEAS_CHORD_PROOF);
    const auto most = static_cast<std::int32_t>(coxeter::edgeKeyMaxCoordinate<2>());
    REQUIRE(coxeter::packEdgeKey<2>(coxeter::Edge<2>{coxeter::Vertex<2>{{most, most}}, 1}, far.edges.back()));
    const std::vector<double> farPoints = proof::intersectionPoints(far);
    CHECK(std::isnan(farPoints[farPoints.size() - 1]));
    CHECK(std::isnan(farPoints[farPoints.size() - 2]));
    CHECK_FALSE(std::isnan(farPoints[farPoints.size() - 3]));

    const std::string file = test_support::temporaryFile("points_damaged.proof");
    proof::saveProof(proof::loadProof(OMPL_INFEAS_CHORD_PROOF), file, proof::ProofPoints::Computed);
    const std::string bytes = bytesOf(file);
    auto loadEdited = [&](const std::string &from, const std::string &to) {
        std::string edited = bytes;
        const std::size_t at = edited.find(from);
        REQUIRE(at != std::string::npos);
        edited.replace(at, from.size(), to);
        const std::string out = file + ".edited";
        std::ofstream(out, std::ios::binary) << edited;
        return proof::loadProof(out);
    };
    CHECK_THROWS_WITH(loadEdited("points computed\n", "points maybe\n"),
                      Catch::Matchers::ContainsSubstring("header field 'points' is 'maybe'; expected stored or computed"));
    CHECK_THROWS_WITH(loadEdited("points computed\n", ""),
                      Catch::Matchers::ContainsSubstring("header field 'points' is missing"));
    // Said to store its points, the payload is too short for them.
    CHECK_THROWS_WITH(loadEdited("points computed\n", "points stored\n"),
                      Catch::Matchers::ContainsSubstring("payload_bytes is"));
    CHECK_THROWS_WITH(loadEdited("version 5\n", "version 6\n"),
                      Catch::Matchers::ContainsSubstring("format version 6 is not supported (expected 1 to 5)"));
}
