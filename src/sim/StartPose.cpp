#include "nbv/sim/StartPose.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "nbv/common/FloodFill.hpp"
#include "nbv/common/GridNeighbours.hpp"

namespace nbv
{
namespace
{
/// The cells of the largest 4-connected region among `eligible`, as linear indices.
std::vector<std::size_t> largestRegion(const GridGeometry &grid, const std::vector<std::uint8_t> &eligible)
{
    std::vector<std::uint8_t> marks(eligible.size(), kUnvisited);
    std::vector<std::size_t> best, region;
    for (std::size_t seed_cell = 0; seed_cell < eligible.size(); ++seed_cell)
    {
        if (!eligible[seed_cell] || marks[seed_cell] != kUnvisited)
            continue;
        region.clear();
        floodFill(
            grid, grid.indexOfLinear(seed_cell), kFourNeighbours, marks,
            [&](const Index &cell) { return eligible[grid.linear(cell)] != 0; },
            [&](const Index &cell)
            {
                region.push_back(grid.linear(cell));
                return true;
            });
        if (region.size() > best.size())
            best.swap(region);
    }
    return best;
}

}  // namespace

Pose2 chooseStartPose(const World &world, double clearance_m, unsigned seed)
{
    const GridGeometry &grid = world.geometry();
    std::vector<std::uint8_t> eligible(grid.cellCount(), 0);
    for (std::size_t cell = 0; cell < eligible.size(); ++cell)
        eligible[cell] = world.diskCollides(grid.centerOf(grid.indexOfLinear(cell)), clearance_m) ? 0 : 1;
    std::vector<std::size_t> region = largestRegion(grid, eligible);
    if (region.empty())
    {
        std::ostringstream message;
        message << "no free cell of the map is " << clearance_m << " m from every wall: no room for the robot to start";
        throw std::invalid_argument(message.str());
    }
    std::sort(region.begin(), region.end());  // the draw must not depend on the flood fill's order
    // mt19937's output sequence is fixed by the standard; the distributions' are not, so map it by hand.
    std::mt19937 random(seed);
    const std::size_t cell = region[random() % region.size()];
    const double yaw = -kPi + 2.0 * kPi * (static_cast<double>(random()) / 4294967296.0);
    const Position position = grid.centerOf(grid.indexOfLinear(cell));
    return Pose2{position.x(), position.y(), wrapYaw(yaw)};  // the draw lies in [-pi, pi) already: kept exactly
}

std::vector<Pose2> teammateStartPoses(const World &world, const Pose2 &first, std::size_t count, double clearance_m,
                                      double spacing_m, const std::vector<Position> &taken_before)
{
    const GridGeometry &grid = world.geometry();
    const Index seed = grid.indexOf(first.position());
    std::vector<Pose2> starts;
    if (count == 0)
        return starts;
    std::vector<Position> taken = taken_before;
    taken.push_back(first.position());
    std::vector<std::uint8_t> marks(grid.cellCount(), kUnvisited);
    const auto has_room = [&](const Index &cell) { return !world.diskCollides(grid.centerOf(cell), clearance_m); };
    if (grid.contains(seed))
        floodFill(
            grid, seed, kFourNeighbours, marks, has_room,
            [&](const Index &cell)
            {
                const Position centre = grid.centerOf(cell);
                const bool apart =
                    std::all_of(taken.begin(), taken.end(),
                                [&](const Position &other) { return (other - centre).norm() >= spacing_m; });
                if (apart && has_room(cell))
                {
                    taken.push_back(centre);
                    starts.push_back(Pose2{centre.x(), centre.y(), first.yaw_rad});
                }
                return starts.size() < count;
            },
            FillOrder::BreadthFirst);
    if (starts.size() < count)
    {
        std::ostringstream message;
        message << "no room for " << count << " more robot" << (count == 1 ? " " : "s ") << spacing_m
                << " m apart in the free region of the start (" << first.x_m << ", " << first.y_m
                << "): " << starts.size() << " found";
        throw std::invalid_argument(message.str());
    }
    return starts;
}

}  // namespace nbv
