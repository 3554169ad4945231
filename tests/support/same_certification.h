#ifndef OMPL_INFEAS_TESTS_SAME_CERTIFICATION_H
#define OMPL_INFEAS_TESTS_SAME_CERTIFICATION_H

#include <cstddef>

#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/proof/facet_certification.h"

namespace test_support
{
    /// Every count of two certifications, and with examplesToo their examples (the runs' and the
    /// retry's tallies are merged in edge order, so they are equal whatever the threads).
    inline void requireSameCertification(const ompl_infeas::proof::FacetCertification &a,
                                         const ompl_infeas::proof::FacetCertification &b, bool examplesToo)
    {
        CHECK(a.facets == b.facets);
        CHECK(a.certified == b.certified);
        CHECK(a.freeFacets == b.freeFacets);
        CHECK(a.uncertified == b.uncertified);
        CHECK(a.pieces == b.pieces);
        CHECK(a.piecesOutsideLimits == b.piecesOutsideLimits);
        CHECK(a.deepest == b.deepest);
        CHECK(a.stopped == b.stopped);
        CHECK(a.sampled == b.sampled);
        if (!examplesToo)
            return;
        REQUIRE(a.freeExamples.size() == b.freeExamples.size());
        for (std::size_t i = 0; i < a.freeExamples.size(); ++i)
            CHECK(a.freeExamples[i] == b.freeExamples[i]);
        REQUIRE(a.uncertifiedExamples.size() == b.uncertifiedExamples.size());
        for (std::size_t i = 0; i < a.uncertifiedExamples.size(); ++i)
            CHECK(a.uncertifiedExamples[i] == b.uncertifiedExamples[i]);
    }
}  // namespace test_support

#endif
