// Random feasible problems with a narrow passage, with a plain OMPL validity checker: a wall
// across the unit box at x_0 in [0.45, 0.55] with one slit (a box in the other coordinates).
#ifndef OMPL_INFEAS_TESTS_NARROW_PASSAGE_H
#define OMPL_INFEAS_TESTS_NARROW_PASSAGE_H

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

inline ompl::geometric::SimpleSetupPtr narrowPassage(int n, std::mt19937 &rng)
{
    namespace ob = ompl::base;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> slit(n);
    for (int i = 1; i < n; ++i)
        slit[i] = 0.2 + 0.6 * u(rng);
    const double halfWidth = 0.02 + 0.04 * u(rng);
    auto space = std::make_shared<ob::RealVectorStateSpace>(n);
    space->setBounds(0.0, 1.0);
    auto setup = std::make_shared<ompl::geometric::SimpleSetup>(space);
    setup->setStateValidityChecker([slit, halfWidth, n](const ob::State *s) {
        const double *q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        if (q[0] < 0.45 || q[0] > 0.55)
            return true;
        for (int i = 1; i < n; ++i)
            if (std::abs(q[i] - slit[i]) > halfWidth)
                return false;
        return true;
    });
    ob::ScopedState<> start(space), goal(space);
    for (int i = 0; i < n; ++i)
    {
        start[i] = i == 0 ? 0.1 : u(rng);
        goal[i] = i == 0 ? 0.9 : u(rng);
    }
    setup->setStartAndGoalStates(start, goal);
    return setup;
}

#endif
