#include <iostream>

#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>
#include <ompl_infeas/core/version.h>

int main()
{
    // Both libraries' headers and ompl_infeas' symbols must come through find_package.
    const ompl::base::PlannerStatus infeasible(ompl::base::PlannerStatus::INFEASIBLE);
    const ompl::base::PlannerStatus::StatusType status = infeasible;
    std::cout << "ompl_infeas " << ompl_infeas::version() << " with OMPL " << OMPL_VERSION << ", status "
              << static_cast<int>(status) << "\n";
    return status == 9 ? 0 : 1;
}
