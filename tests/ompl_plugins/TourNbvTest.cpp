#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "TestMaps.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/planners/TourNbv.hpp"

namespace ob = ompl::base;
using nbv::Position;

namespace
{
/// A 10 m x 3 m corridor at 0.1 m cells from x = 1 m to 11 m, open at both ends to 1 m of unknown space, with
/// tour_nbv's robot at x = 4 m.
struct OpenCorridor
{
    std::shared_ptr<const nbv::OccupancyMap> map;
    ob::SpaceInformationPtr si;
    std::shared_ptr<nbv_ompl::TourNbv> planner;

    OpenCorridor()
    {
        std::vector<std::string> rows(30, std::string(10, '?') + std::string(100, '.') + std::string(10, '?'));
        rows.front() = rows.back() = std::string(120, '#');
        map = std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows, 0.1));
        si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
        planner = std::make_shared<nbv_ompl::TourNbv>(si, map);
    }

    /// Plans from x = 4 m; returns the x of every cluster of the tour, in its order.
    std::vector<double> tour()
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<ob::SE2StateSpace> start(si);
        start->setXY(4.0, 1.5);
        start->setYaw(0.0);
        pdef->addStartState(start);
        planner->setProblemDefinition(pdef);
        EXPECT_EQ(planner->solve(ob::timedPlannerTerminationCondition(2.0)), ob::PlannerStatus::EXACT_SOLUTION);
        ob::PlannerData data(si);
        planner->getPlannerData(data);
        std::vector<std::pair<unsigned int, double>> stops;  // (place in the tour, x)
        for (unsigned int i = 0; i < data.numVertices(); ++i)
            if (!data.isStartVertex(i) && !data.isGoalVertex(i))
                stops.emplace_back(data.getVertex(i).getTag(),
                                   data.getVertex(i).getState()->as<ob::SE2StateSpace::StateType>()->getX());
        std::sort(stops.begin(), stops.end());
        std::vector<double> xs;
        for (const auto &stop : stops)
            xs.push_back(stop.second);
        return xs;
    }
};

bool anyBelow(const std::vector<double> &xs, double x)
{
    return std::any_of(xs.begin(), xs.end(), [x](double value) { return value < x; });
}
}  // namespace

TEST(TourNbv, LeavesATeammateTheClustersNearerToItsGoalThanToTheRobot)
{
    OpenCorridor corridor;
    const std::vector<double> alone = corridor.tour();
    EXPECT_TRUE(anyBelow(alone, 2.0));  // both ends are on its tour, the nearer first
    EXPECT_LT(alone.front(), 2.0);
    // A teammate heads for the left end, nearer to it than the robot: the tour leaves it out and goes right.
    corridor.planner->setTeammateGoals({Position(1.5, 1.5)}, 8.0);
    const std::vector<double> split = corridor.tour();
    ASSERT_FALSE(split.empty());
    EXPECT_FALSE(anyBelow(split, 2.0));
    EXPECT_GT(split.front(), 10.0);
}

TEST(TourNbv, KeepsTheWholeTourWhenTeammatesAreNearerToAllOfIt)
{
    OpenCorridor corridor;
    corridor.planner->setTeammateGoals({Position(1.5, 1.5), Position(10.5, 1.5)}, 8.0);
    const std::vector<double> tour = corridor.tour();  // nothing is its own: it still explores, not gives up
    EXPECT_TRUE(anyBelow(tour, 2.0));
    EXPECT_GT(*std::max_element(tour.begin(), tour.end()), 10.0);
}
