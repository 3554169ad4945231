// The highest dimension a dimension sweep runs: 7 unless OMPL_INFEAS_TEST_MAX_DIM says fewer,
// so that a slow tool (compute-sanitizer runs kernels 10-100x slower) can run every case's
// code paths on the small dimensions without the big surfaces.
#pragma once

#include <algorithm>
#include <cstdlib>

namespace test_support
{
    inline int maxTestDimension(int full = 7)
    {
        const char *text = std::getenv("OMPL_INFEAS_TEST_MAX_DIM");
        if (text == nullptr)
            return full;
        const int asked = std::atoi(text);
        return asked >= 2 ? std::min(asked, full) : full;
    }
}  // namespace test_support
