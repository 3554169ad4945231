// Time budgets of the tests that wait for a proof, scaled by OMPL_INFEAS_TEST_TIME_SCALE
// (default 1): the sanitizer build (scripts/sanitize) runs the planner 2-5 times slower, and a
// proof that needs 20 s here needs a minute there. The budgets bound how long a test may take;
// what it checks does not depend on them.
#ifndef OMPL_INFEAS_TESTS_SUPPORT_TEST_TIME_H
#define OMPL_INFEAS_TESTS_SUPPORT_TEST_TIME_H

#include <cstdlib>

namespace test_support
{
    inline double proofSeconds(double seconds)
    {
        const char *scale = std::getenv("OMPL_INFEAS_TEST_TIME_SCALE");
        const double k = scale != nullptr ? std::atof(scale) : 1.0;
        return k > 0.0 ? seconds * k : seconds;
    }
}  // namespace test_support

#endif
