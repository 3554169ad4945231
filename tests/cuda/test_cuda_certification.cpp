// Facet certification's kernel against the host's examination of the same facets (the CPU
// reference, proof::hostFacetExaminer): the same verdict and counts for every facet, bit for bit,
// and certifyFacets with the device examiner gives the CPU's certification. On the point robot's
// saved proof and on a proof of the UR5 5-DoF ball made with the CUDA backend.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/cuda/facet_certifier.h"
#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/proof/surface_facets.h"
#include "ompl_infeas/scene/ompl_setup.h"
#include "same_certification.h"
#include "scene_file.h"

using namespace ompl_infeas;
using test_support::sceneFile;

namespace
{
    // The facets owned by every stride-th traced edge, as SimplexValues lays them out.
    std::vector<double> gatherFacets(const proof::InfeasibilityProof &p, std::size_t stride)
    {
        std::vector<double> out;
        coxeter::dispatchDimension(p.dimension, [&](auto n) {
            constexpr int N = decltype(n)::value;
            const manifold::RbfFunction f = p.function();
            const coxeter::LatticeMap<N> map = p.triangulation().latticeMap<N>();
            proof::SurfaceFacets<N> walk(p, f, map);
            for (std::size_t e = 0; e < p.edges.size(); e += stride)
                walk.forEachOwned(e, [&](const proof::SimplexValues<N> &s) {
                    const double *v = &s.x[0][0];
                    out.insert(out.end(), v, v + (N + 1) * (N + 1));
                });
            return 0;
        });
        return out;
    }

    void deviceMatchesHost(const proof::InfeasibilityProof &p, const scene::Scene &s, std::size_t stride)
    {
        const proof::CertificationModel model = proof::certificationModel(s);
        const proof::CertificationTables tables = proof::certificationTables(p, model, {});
        const std::vector<double> facets = gatherFacets(p, stride);
        const std::size_t values = static_cast<std::size_t>((p.dimension + 1) * (p.dimension + 1));
        const std::size_t count = facets.size() / values;
        REQUIRE(count > 100);
        std::vector<proof::FacetPrecheck> host(count), device(count);
        for (proof::FacetPrecheck &d : device)
            d = proof::FacetPrecheck{99, 99, 99, 7};  // poisoned: every entry must be written
        proof::hostFacetExaminer(tables, 0)(facets.data(), count, host.data());
        cuda::DeviceFacetCertifier certifier(tables);
        certifier.examine(facets.data(), count, device.data());
        std::size_t certified = 0, mismatches = 0;
        for (std::size_t i = 0; i < count; ++i)
        {
            certified += host[i].certified;
            if (host[i].certified != device[i].certified || host[i].pieces != device[i].pieces ||
                host[i].outside != device[i].outside || host[i].deepest != device[i].deepest)
                ++mismatches;
        }
        INFO(s.name << ": " << count << " facets, " << certified << " certified by the host's examination");
        CHECK(mismatches == 0);
        CHECK(certified > 0);
        CHECK(certifier.kernelMilliseconds() > 0.0);

        // Whole edges: the device's own enumeration of each edge's facets, against the host's.
        const manifold::RbfFunction function = p.function();
        const proof::SurfaceTables surface = proof::surfaceTables(p, function);
        const std::size_t edges = std::min<std::size_t>(p.edges.size(), 200003);
        std::vector<proof::EdgePrecheck> hostEdges(edges), deviceEdges(edges);
        proof::hostEdgeExaminer(tables, surface, 0)(0, edges, stride, hostEdges.data());
        certifier.attachSurface(surface);
        certifier.examineEdges(0, edges, stride, deviceEdges.data());
        std::size_t edgeMismatches = 0, edgesCertified = 0;
        for (std::size_t e = 0; e < edges; ++e)
        {
            edgesCertified += hostEdges[e].certified;
            const proof::EdgePrecheck &a = hostEdges[e], &b = deviceEdges[e];
            if (a.certified != b.certified || a.facets != b.facets || a.pieces != b.pieces || a.outside != b.outside ||
                a.deepest != b.deepest)
                ++edgeMismatches;
        }
        INFO(edges << " edges, " << edgesCertified << " certified whole by the host's examination");
        CHECK(edgeMismatches == 0);
        CHECK(edgesCertified > 0);

        proof::CertificationOptions cpu, gpu, gpuEdges;
        cpu.edgeStride = gpu.edgeStride = gpuEdges.edgeStride = stride;
        gpu.batchExaminer = cuda::deviceFacetExaminer(0);
        gpu.batchFacets = 4099;  // several batches, not a multiple of the block
        gpuEdges.batchExaminer = gpu.batchExaminer;
        gpuEdges.edgeExaminer = cuda::deviceEdgeExaminer(0);
        gpuEdges.batchEdges = 1009;
        // The CPU's certification once: on the UR5 proof it is most of this case's time.
        const proof::FacetCertification onCpu = proof::certifyFacets(p, model, cpu);
        test_support::requireSameCertification(proof::certifyFacets(p, model, gpuEdges), onCpu, false);
        test_support::requireSameCertification(proof::certifyFacets(p, model, gpu), onCpu, false);
    }
}  // namespace

TEST_CASE("the facet kernel certifies what the host's examination certifies, with the same counts",
          "[cuda][certify]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    SECTION("the point robot's saved proof: free, certified and bisected facets")
    {
        const proof::InfeasibilityProof saved = proof::loadProof(sceneFile("../tests/data/point2d_enclosed_goal.proof"));
        const scene::Scene s = scene::loadScene(sceneFile("point2d_enclosed_goal.yaml"));
        deviceMatchesHost(saved, s, 1);
    }
    SECTION("a UR5 5-DoF ball proof made with the CUDA backend: sphere chains, several pairs")
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(1);
        auto setup = scene::makeSimpleSetup(sceneFile("ur5_5dof_ball.yaml"));
        auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
        planner->setBackend("cuda");
        REQUIRE(planner->params().setParam("inner_samples", "500"));
        setup->setPlanner(planner);
        REQUIRE(setup->solve(300.0) == ompl::base::PlannerStatus::INFEASIBLE);
        const auto proof = planner->getProof();
        REQUIRE(proof);
        const scene::Scene s = scene::loadScene(sceneFile("ur5_5dof_ball.yaml"));
        deviceMatchesHost(*proof, s, 7);
    }
}
