#pragma once

#include <cstddef>
#include <future>
#include <vector>

#include "nbv/sim/Agent.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// The scans of one round of a team, cast on two threads: robot 0's on the calling thread, the others' in order on
/// a second one, each handed over as soon as it is ready, so that the map takes robot k's scan while robot k + 1's
/// is cast. Casting is a third of a team episode's work and needs nothing the map's update changes.
///
/// Every scan is the one a single thread would cast: each laser draws from its own random stream, the scans see
/// the robots where they stand for the whole round, and the caller integrates them in team order. While the round
/// runs the caller may change an agent's map, navigation and localization, not its body or its laser.
class TeamScanRound
{
public:
    /// Starts casting the scans of `agents` in `world`; `teammates[k]` is what robot k's laser may meet. `agents`,
    /// `world` and `teammates` must outlive the round.
    TeamScanRound(std::vector<Agent> &agents, const World &world, const std::vector<std::vector<Teammate>> &teammates);

    /// Robot `robot`'s scan, once it is cast; each robot's is taken once, in team order.
    LaserScan take(std::size_t robot);

private:
    LaserScan first_;
    std::vector<std::promise<LaserScan>> promises_;  // robots 1, 2, ...
    std::vector<std::future<LaserScan>> scans_;
    std::future<void> caster_;  // last: destroyed first, so the caster ends before the promises go
};

}  // namespace nbv
