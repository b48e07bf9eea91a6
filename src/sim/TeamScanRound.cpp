#include "TeamScanRound.hpp"

namespace nbv
{
TeamScanRound::TeamScanRound(std::vector<Agent> &agents, const World &world,
                             const std::vector<std::vector<Teammate>> &teammates)
  : promises_(agents.size() - 1)
{
    for (std::promise<LaserScan> &promise : promises_)
        scans_.push_back(promise.get_future());
    caster_ = std::async(std::launch::async,
                         [this, &agents, &world, &teammates]
                         {
                             for (std::size_t robot = 1; robot < agents.size(); ++robot)
                             {
                                 std::promise<LaserScan> &promise = promises_[robot - 1];
                                 try
                                 {
                                     promise.set_value(agents[robot].scan(world, teammates[robot]));
                                 }
                                 catch (...)
                                 {
                                     promise.set_exception(std::current_exception());
                                     return;
                                 }
                             }
                         });
    first_ = agents.front().scan(world, teammates.front());
}

LaserScan TeamScanRound::take(std::size_t robot)
{
    return robot == 0 ? std::move(first_) : scans_[robot - 1].get();
}

}  // namespace nbv
