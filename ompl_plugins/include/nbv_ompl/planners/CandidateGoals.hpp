#pragma once

#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include "nbv_ompl/base/StatePosition.hpp"

namespace nbv_ompl
{
/// The goals a frontier planner weighed in one query, one of them chosen: owns their states, exports them as
/// planner data (tagged).
class CandidateGoals
{
public:
    /// An empty set of candidates, states allocated from `si`.
    explicit CandidateGoals(const ompl::base::SpaceInformationPtr &si);
    ~CandidateGoals();
    CandidateGoals(const CandidateGoals &) = delete;
    CandidateGoals &operator=(const CandidateGoals &) = delete;

    /// Adds a candidate at `position_m`, heading away from `from_m`, with a tag for getPlannerData; returns its index.
    std::size_t add(const nbv::Position &position_m, const nbv::Position &from_m, int tag);
    /// Makes candidate `index` the chosen goal.
    void choose(std::size_t index) { chosen_ = static_cast<int>(index); }
    /// True once a candidate was chosen.
    bool hasChoice() const { return chosen_ >= 0; }
    /// Drops every candidate and the choice.
    void clear();

    /// Start vertex the problem's start, goal vertex the chosen candidate, other vertices the other candidates.
    void exportTo(ompl::base::PlannerData &data, const ompl::base::ProblemDefinitionPtr &pdef) const;

private:
    ompl::base::SpaceInformationPtr si_;
    StatePosition position_;
    std::vector<ompl::base::State *> states_;
    std::vector<int> tags_;
    int chosen_{-1};
};

}  // namespace nbv_ompl
