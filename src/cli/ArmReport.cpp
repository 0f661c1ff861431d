#include "ArmReport.h"

#include <vector>

#include "ProofBound.h"
#include "RunJson.h"

namespace sensorplan::cli {

namespace {

std::vector<double> values(const Eigen::VectorXd& q) {
    return std::vector<double>(q.data(), q.data() + q.size());
}

nlohmann::ordered_json trajectoryJson(const std::vector<Eigen::VectorXd>& states) {
    nlohmann::ordered_json trajectory = nlohmann::ordered_json::array();
    for (const Eigen::VectorXd& q : states) trajectory.push_back(values(q));
    return trajectory;
}

/// The fields before the trajectory that every arm run's document ends with: which joint each
/// trajectory column is, and where the arm really started.
void addJointFields(nlohmann::ordered_json& j, const Scene& scene) {
    j["joint_names"] = scene.jointNames();
    j["start_configuration"] = values(scene.start());
}

}  // namespace

nlohmann::ordered_json agentRunJson(const ArmRunRecord& report, const Scene& scene) {
    const bool find = report.spec.kind == ProblemKind::FindGoal;
    const SearchResult& r = report.result;
    nlohmann::ordered_json j;
    j["scene"] = scene.path();
    j["name"] = scene.name();
    j["planner"] = report.spec.planner.name();
    j["problem"] = toString(report.spec.kind);
    j["marking"] = toString(report.spec.marking);
    j["arm"] = toString(scene.armType());
    j["graph"] = toString(scene.graphType());
    j["vertices"] = scene.vertexCount();
    j["start_vertex"] = r.trajectory.empty() ? scene.startVertex() : r.trajectory.front();
    // unreachable: the agent proves it (goal vertices all in collision, or by searching).
    addOutcomeFields(j, r, find);
    addMoveFields(j, r);
    j["state_checks"] = report.stateChecks;
    j["motion_checks"] = report.motionChecks;
    j["plan_seconds"] = r.planSeconds;
    j["wall_seconds"] = report.wallSeconds;
    j["visited_vertices"] = r.covered;
    if (!find) {
        j["covered_cells"] = report.coveredCells;
        if (report.reachableCells)
            j["reachable_cells"] = *report.reachableCells;
        else
            j["reachable_cells"] = nullptr;
        j["mapped_cells"] = scene.mappedCellCount();
        // `unreachable` (as in grid's cover-* documents): the run ended having proved that the goal
        // groups left, i.e. the mapped cells it did not cover or give up, cannot be reached. This is how many.
        if (r.stopped)
            j["unreachable_cells"] = nullptr;
        else
            j["unreachable_cells"] = scene.mappedCellCount() - report.coveredCells - report.unprovedCells;
        addCleaningFields(j, r);
        j["prove_unreachable"] = proveUnreachableText(report.spec.provingBudget);
        j["unproved_cells"] = report.unprovedCells;
    }
    addJointFields(j, scene);
    std::vector<Eigen::VectorXd> states;
    states.reserve(r.trajectory.size());
    for (VertexId v : r.trajectory) states.push_back(scene.configuration(v));
    j["trajectory"] = trajectoryJson(states);
    return j;
}

nlohmann::ordered_json omplRunJson(const ArmRunRecord& report, const Scene& scene) {
    nlohmann::ordered_json j;
    j["scene"] = scene.path();
    j["name"] = scene.name();
    j["planner"] = report.spec.planner.name();
    j["problem"] = toString(report.spec.kind);
    j["reached"] = report.exact;
    j["approximate"] = report.approximate;
    j["unreachable"] = false;
    j["stopped"] = !report.exact;
    j["seed"] = report.seed;
    j["state_checks"] = report.stateChecks;
    j["motion_checks"] = report.motionChecks;
    j["plan_seconds"] = report.planSeconds;
    j["path_length"] = report.pathLength;
    addJointFields(j, scene);
    j["trajectory"] = trajectoryJson(report.path);
    return j;
}

nlohmann::ordered_json armRunJson(const ArmRunRecord& record, const Scene& scene) {
    return record.sensorBased() ? agentRunJson(record, scene) : omplRunJson(record, scene);
}

}  // namespace sensorplan::cli
