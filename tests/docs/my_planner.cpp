// The `my_planner.cpp` of docs/using_the_plugin.md's build examples: it lists the planners the installed package
// offers, so a build that links the wrong library, or none, fails when it runs.

#include <iostream>

#include "nbv_ompl/PlannerRegistry.hpp"

int main()
{
    for (const nbv_ompl::PlannerEntry &entry : nbv_ompl::plannerRegistry())
        std::cout << entry.name << "\n";
    return nbv_ompl::plannerRegistry().empty() ? 1 : 0;
}
