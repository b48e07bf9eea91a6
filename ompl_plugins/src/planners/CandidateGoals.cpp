#include "nbv_ompl/planners/CandidateGoals.hpp"

#include <cmath>

namespace ob = ompl::base;

namespace nbv_ompl
{
CandidateGoals::CandidateGoals(const ob::SpaceInformationPtr &si) : si_(si), position_(si->getStateSpace()) {}

CandidateGoals::~CandidateGoals()
{
    clear();
}

std::size_t CandidateGoals::add(const nbv::Position &position_m, const nbv::Position &from_m, int tag)
{
    ob::State *state = si_->allocState();
    const nbv::Position heading = position_m - from_m;
    position_.set(state, position_m, std::atan2(heading.y(), heading.x()));
    states_.push_back(state);
    tags_.push_back(tag);
    return states_.size() - 1;
}

void CandidateGoals::clear()
{
    for (ob::State *state : states_)
        si_->freeState(state);
    states_.clear();
    tags_.clear();
    chosen_ = -1;
}

void CandidateGoals::exportTo(ob::PlannerData &data, const ob::ProblemDefinitionPtr &pdef) const
{
    if (pdef && pdef->getStartStateCount() > 0)
        data.addStartVertex(ob::PlannerDataVertex(pdef->getStartState(0)));
    for (std::size_t i = 0; i < states_.size(); ++i)
    {
        const ob::PlannerDataVertex vertex(states_[i], tags_[i]);
        if (static_cast<int>(i) == chosen_)
            data.addGoalVertex(vertex);
        else
            data.addVertex(vertex);
    }
}

}  // namespace nbv_ompl
