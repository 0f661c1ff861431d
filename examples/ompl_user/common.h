#pragma once
// Shared helpers of the ompl_user programs: what an OMPL user checks after a solve(), and a
// small table printer. Nothing here knows sensorplan beyond the public planner headers.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <sensorplan/planners/SensorBasedPlanner.h>

namespace ompl_user {

namespace ob = ompl::base;

/// The median of @p v (NaN when empty).
inline double median(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
namespace og = ompl::geometric;

/// A fixed-width text table: header, rows, printed with columns as wide as their widest cell.
class Table {
  public:
    explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
    void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
    void print(std::ostream& os = std::cout) const {
        std::vector<std::size_t> w(header_.size(), 0);
        auto widen = [&](const std::vector<std::string>& r) {
            for (std::size_t i = 0; i < r.size() && i < w.size(); ++i) w[i] = std::max(w[i], r[i].size());
        };
        widen(header_);
        for (const auto& r : rows_) widen(r);
        auto line = [&](const std::vector<std::string>& r) {
            os << "|";
            for (std::size_t i = 0; i < w.size(); ++i)
                os << " " << std::setw(static_cast<int>(w[i])) << std::left << (i < r.size() ? r[i] : "") << " |";
            os << "\n";
        };
        line(header_);
        os << "|";
        for (std::size_t x : w) os << std::string(x + 2, '-') << "|";
        os << "\n";
        for (const auto& r : rows_) line(r);
        os.flush();
    }

  private:
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
};

inline std::string fmt(double v, int precision = 2) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (std::isnan(v)) return "-";
    std::ostringstream s;
    s << std::fixed << std::setprecision(precision) << v;
    return s.str();
}
inline std::string yesno(bool b) {
    return b ? "yes" : "NO";
}

/// PlannerStatus::asString(), except ABORT, which OMPL 1.5's asString() prints as "Unknown status".
inline std::string statusName(const ob::PlannerStatus& s) {
    if (s == ob::PlannerStatus::ABORT) return "ABORT";
    return s.asString();
}

/// Motion checks a planner reports: sensorplan's planners through motionChecks(), any planner
/// through the "motion_checks INTEGER" planner-data property when it has one; else -1.
inline long long motionChecksOf(const ob::Planner& planner) {
    if (auto* sp = dynamic_cast<const sensorplan::SensorBasedPlanner*>(&planner))
        return static_cast<long long>(sp->motionChecks());
    ob::PlannerData pd(planner.getSpaceInformation());
    planner.getPlannerData(pd);
    auto it = pd.properties.find("motion_checks INTEGER");
    return it == pd.properties.end() ? -1 : std::stoll(it->second);
}

/// Checks of a returned solution path, each counted.
struct PathReport {
    bool present = false;
    bool checkOk = false;  // PathGeometric::check()
    std::size_t states = 0;
    double length = 0.0;  // PathGeometric::length(), before any simplification
    std::size_t segments = 0;
    std::size_t badSegments = 0;  // consecutive (a, b) failing si->checkMotion(a, b)
    std::size_t badReverse = 0;   // ... whose reverse (b, a) passes: direction matters (Dubins)
    bool startOk = false;         // first state equals the start state
    bool goalOk = false;          // last state satisfies the goal
    bool ok() const { return present && checkOk && badSegments == 0 && startOk && goalOk; }
};

inline PathReport checkPath(const ob::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef) {
    PathReport r;
    auto base = pdef->getSolutionPath();
    if (!base) return r;
    auto* path = base->as<og::PathGeometric>();
    r.present = true;
    r.states = path->getStateCount();
    r.length = path->length();
    r.checkOk = path->check();
    for (std::size_t i = 0; i + 1 < r.states; ++i) {
        ++r.segments;
        if (!si->checkMotion(path->getState(i), path->getState(i + 1))) {
            ++r.badSegments;
            if (si->checkMotion(path->getState(i + 1), path->getState(i))) ++r.badReverse;
        }
    }
    if (r.states > 0 && pdef->getStartStateCount() > 0)
        r.startOk = si->getStateSpace()->equalStates(path->getState(0), pdef->getStartState(0));
    if (r.states > 0) r.goalOk = pdef->getGoal()->isSatisfied(path->getState(r.states - 1));
    return r;
}

/// Checks of the planner data an OMPL user would visualise or reuse.
struct DataReport {
    std::size_t vertices = 0, invalidVertices = 0, taggedVisited = 0;
    std::size_t edges = 0, badEdges = 0;  // edge (u, v) failing si->checkMotion(u, v)
    std::size_t infEdges = 0;             // edges the planner weighted +inf (before computeEdgeWeights)
    std::size_t badFiniteEdges = 0;       // failing edges that had a finite weight
    bool haveStartGoal = false;           // a start and a goal vertex are marked
    bool shortestFound = false;           // Dijkstra over computeEdgeWeights() weights reached the goal
    std::size_t shortestEdges = 0, shortestBad = 0;
    double shortestLength = 0.0;
    bool ok() const {
        return invalidVertices == 0 && badEdges == 0 && haveStartGoal && shortestFound && shortestBad == 0;
    }
};

inline DataReport checkPlannerData(const ob::SpaceInformationPtr& si, const ob::Planner& planner) {
    DataReport r;
    ob::PlannerData pd(si);
    planner.getPlannerData(pd);
    r.vertices = pd.numVertices();
    for (unsigned i = 0; i < pd.numVertices(); ++i) {
        if (!si->isValid(pd.getVertex(i).getState())) ++r.invalidVertices;
        if (pd.getVertex(i).getTag() == 1) ++r.taggedVisited;
    }
    auto forEachEdge = [&](auto&& f) {
        for (unsigned i = 0; i < pd.numVertices(); ++i) {
            std::vector<unsigned> out;
            pd.getEdges(i, out);
            for (unsigned j : out) f(i, j);
        }
    };
    forEachEdge([&](unsigned u, unsigned v) {
        ++r.edges;
        ob::Cost w;
        pd.getEdgeWeight(u, v, &w);
        const bool inf = std::isinf(w.value());
        if (inf) ++r.infEdges;
        if (!si->checkMotion(pd.getVertex(u).getState(), pd.getVertex(v).getState())) {
            ++r.badEdges;
            if (!inf) ++r.badFiniteEdges;
        }
    });
    // OMPL's own flow: weights from the default (path length) objective, then a shortest path.
    if (pd.numStartVertices() == 0 || pd.numGoalVertices() == 0) return r;
    r.haveStartGoal = true;
    pd.computeEdgeWeights();
    const unsigned s = pd.getStartIndex(0), g = pd.getGoalIndex(0);
    std::vector<double> dist(pd.numVertices(), std::numeric_limits<double>::infinity());
    std::vector<unsigned> pred(pd.numVertices(), ob::PlannerData::INVALID_INDEX);
    using QE = std::pair<double, unsigned>;
    std::priority_queue<QE, std::vector<QE>, std::greater<QE>> q;
    dist[s] = 0.0;
    q.push({0.0, s});
    while (!q.empty()) {
        auto [d, u] = q.top();
        q.pop();
        if (d > dist[u]) continue;
        std::vector<unsigned> out;
        pd.getEdges(u, out);
        for (unsigned v : out) {
            ob::Cost w;
            pd.getEdgeWeight(u, v, &w);
            if (d + w.value() < dist[v]) {
                dist[v] = d + w.value();
                pred[v] = u;
                q.push({dist[v], v});
            }
        }
    }
    if (std::isinf(dist[g])) return r;
    r.shortestFound = true;
    r.shortestLength = dist[g];
    for (unsigned v = g; v != s; v = pred[v]) {
        ++r.shortestEdges;
        if (!si->checkMotion(pd.getVertex(pred[v]).getState(), pd.getVertex(v).getState())) ++r.shortestBad;
    }
    return r;
}

/// Sets a declared parameter when the planner has it (prints when it does not).
inline bool setParamIfPresent(ob::Planner& planner, const std::string& name, const std::string& value) {
    if (!planner.params().hasParam(name)) {
        std::cout << "  (" << planner.getName() << " has no parameter '" << name << "')\n";
        return false;
    }
    return planner.params().setParam(name, value);
}

}  // namespace ompl_user
