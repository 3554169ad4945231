// A proof's own function traced again on a finer lattice (proof::traceOnFinerLattice): the
// lattice it records, the surface it traces, and the room's chord proof certified by it.
#include <memory>
#include <stdexcept>
#include <string>

#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/level_retrace.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/scene/scene_checker.h"

using namespace ompl_infeas;

namespace
{
    const std::string kScenes = OMPL_INFEAS_SCENE_DIR;

    proof::ProofVerdict verifyOn(const proof::InfeasibilityProof &p, const std::string &scene)
    {
        const auto s = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/" + scene));
        const scene::SceneChecker checker(s);
        return proof::verifyProof(
            p, [&checker](const double *q) { return !checker.collides(q); }, proof::certificationModel(*s), {});
    }
}  // namespace

TEST_CASE("a finer lattice keeps the function and divides the lattice", "[proof][finer]")
{
    const proof::InfeasibilityProof saved = proof::loadProof(OMPL_INFEAS_CHORD_PROOF);
    const proof::InfeasibilityProof same = proof::traceOnFinerLattice(saved, 1.0);
    // Divisor 1 is the proof's own lattice: the retrace finds the same surface.
    CHECK(same.edges == saved.edges);
    CHECK(same.lambda == saved.lambda);

    const proof::InfeasibilityProof finer = proof::traceOnFinerLattice(saved, 3.0);
    CHECK(finer.lambda == saved.lambda / 3.0);
    CHECK(finer.matrix.isApprox(saved.matrix / 3.0, 1e-15));
    CHECK(finer.offset.isApprox(saved.offset / 3.0, 1e-15));
    CHECK(finer.bias == saved.bias);
    CHECK(finer.supportVectors == saved.supportVectors);
    CHECK(finer.level == "vertices");
    // A curve in 2-D: about three times the intersection points.
    CHECK(finer.edges.size() > 2 * saved.edges.size());
    CHECK(finer.edges.size() < 4 * saved.edges.size());

    CHECK_THROWS_AS(proof::traceOnFinerLattice(saved, 0.5), std::invalid_argument);
    CHECK_THROWS_AS(proof::traceOnFinerLattice(saved, std::nan("")), std::invalid_argument);
}

TEST_CASE("the room's chord proof, traced three times finer, is certified, and refused on the open twin",
          "[proof][finer][certified]")
{
    // Its one failing facet is a chord across a corner of the room; a chord's depth falls with
    // the square of the lattice step, and at a third of it the chord stays inside the wall.
    const proof::InfeasibilityProof saved = proof::loadProof(OMPL_INFEAS_CHORD_PROOF);
    const auto room = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/point2d_enclosed_goal.yaml"));
    const proof::CertificationModel model = proof::certificationModel(*room);
    REQUIRE_FALSE(proof::certifyFacets(saved, model).complete());

    proof::InfeasibilityProof finer = proof::traceOnFinerLattice(saved, 3.0);
    const proof::FacetCertification c = proof::certifyFacets(finer, model);
    CHECK(c.complete());
    finer.level = "certified";
    const proof::ProofVerdict v = verifyOn(finer, "point2d_enclosed_goal.yaml");
    CHECK(v.valid);
    CHECK(v.level == "certified");
    CHECK_FALSE(verifyOn(finer, "point2d_open_goal.yaml").valid);
}
