#include "DirectedSearch.h"

#include <cmath>

#include <ompl/base/goals/GoalState.h>

#include "sensorplan/core/Angles.h"

namespace sensorplan {

void headingOfGoal(const ompl::base::ProblemDefinitionPtr& pdef, const JointSpaceMapping& mapping,
                   Eigen::VectorXd& anchor) {
    double heading = 0;
    const auto* goal = pdef ? dynamic_cast<const ompl::base::GoalState*>(pdef->getGoal().get()) : nullptr;
    if (goal != nullptr && goal->getState() != nullptr) {
        const Eigen::VectorXd q = mapping.toVector(goal->getState());
        const double off = q.size() == anchor.size() ? std::remainder(q[q.size() - 1], kPi / 2) : 0;
        if (std::isfinite(off) && std::abs(off) <= kGoalHeadingSnap) heading = off;
    }
    anchor[anchor.size() - 1] = heading;
}

SearchResult restartAtDeadEnds(SearchResult first, Problem problem, VertexId& startVertex,
                               const std::function<std::vector<VertexId>()>& startVertices,
                               const std::function<SearchResult(Problem)>& search) {
    SearchResult result = std::move(first);
    problem.start = startVertex;
    std::vector<VertexId> starts;
    std::size_t nextStart = 1;  // starts[0] is the first run's
    while (result.unreachable && !result.stopped) {
        if (result.provedFrom == startVertex) {
            if (starts.empty()) starts = startVertices();
            while (nextStart < starts.size() && starts[nextStart] == startVertex) ++nextStart;
            if (nextStart >= starts.size()) break;
            startVertex = problem.start = starts[nextStart++];
        }
        SearchResult next = search(problem);
        next.moves += result.moves;
        next.failedMoves += result.failedMoves;
        next.marks += result.marks;
        next.planSeconds += result.planSeconds;
        next.attempts.insert(next.attempts.begin(), result.attempts.begin(), result.attempts.end());
        result = std::move(next);
    }
    return result;
}

}  // namespace sensorplan
