#include "sensorplan/planners/SensorBasedPlanner.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <stdexcept>
#include <thread>
#include <unordered_set>

#include <unistd.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalLazySamples.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/util/Exception.h>

#include "sensorplan/core/Angles.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/cspace/ConfigurationGraph.h"
#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/cspace/SheetGraph.h"
#include "sensorplan/graph/ShuffledGraph.h"
#include "sensorplan/planners/Goals.h"
#include "sensorplan/search/Knowledge.h"

namespace sensorplan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// The arm's force sensor, simulated: a trial motion is an OMPL motion check between the states
/// of two vertices. Where the space's interpolation is not symmetric the motion must be valid
/// both ways, so that the undirected edge the agents learn is true in either direction.
class MotionSensor : public Sensor {
  public:
    MotionSensor(std::function<ob::State*(VertexId)> stateOf, const ob::SpaceInformationPtr& si, bool symmetric,
                 std::atomic<std::uint64_t>& checks)
        : stateOf_(std::move(stateOf)), si_(si), symmetric_(symmetric), checks_(checks) {}
    bool tryMove(VertexId from, VertexId to) override {
        ob::State* a = stateOf_(from);
        ob::State* b = stateOf_(to);
        ++checks_;
        if (!si_->checkMotion(a, b)) return false;
        if (symmetric_) return true;
        ++checks_;
        return si_->checkMotion(b, a);
    }

  private:
    std::function<ob::State*(VertexId)> stateOf_;
    ob::SpaceInformationPtr si_;
    bool symmetric_;
    std::atomic<std::uint64_t>& checks_;
};

/// True when the space and every subspace interpolate the same way in both directions.
bool symmetricInterpolation(const ob::StateSpace* space) {
    if (!space->hasSymmetricInterpolate()) return false;
    if (space->isCompound()) {
        const auto* compound = space->as<ob::CompoundStateSpace>();
        for (unsigned i = 0; i < compound->getSubspaceCount(); ++i)
            if (!symmetricInterpolation(compound->getSubspace(i).get())) return false;
    }
    return true;
}

std::string trimmed(const std::string& text) {
    const auto b = text.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    return text.substr(b, text.find_last_not_of(" \t\r\n") - b + 1);
}

/// A whole integer in [lo, hi]. @throws std::invalid_argument saying what was expected.
long long parseInteger(const std::string& text, long long lo, long long hi) {
    const std::string t = trimmed(text);
    long long v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size() || v < lo || v > hi)
        throw std::invalid_argument("'" + text + "' is not a whole number in " + std::to_string(lo) + ".." +
                                    std::to_string(hi));
    return v;
}

/// Bytes of the process resident in memory (Linux's /proc/self/statm), or nothing where it cannot
/// be read. Resident memory, not the allocator's own count: it is what the machine runs out of, and
/// it is read the same way under any allocator (glibc's mallinfo2 reads zero under AddressSanitizer,
/// whose allocator replaces glibc's).
std::optional<std::uint64_t> residentBytes() {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    if (f == nullptr) return std::nullopt;
    unsigned long long size = 0, resident = 0;
    const int read = std::fscanf(f, "%llu %llu", &size, &resident);
    std::fclose(f);
    const long page = ::sysconf(_SC_PAGESIZE);
    if (read != 2 || page <= 0) return std::nullopt;
    return static_cast<std::uint64_t>(resident) * static_cast<std::uint64_t>(page);
}

bool parseBool(const std::string& text) {
    const std::string t = toLower(trimmed(text));
    if (t == "1" || t == "true" || t == "yes" || t == "on") return true;
    if (t == "0" || t == "false" || t == "no" || t == "off") return false;
    throw std::invalid_argument("'" + text + "' is not a boolean (true/false/1/0)");
}

/// The graph searched, in the space's joints (a GraphAccess), as a ConfigurationGraph: the cover goals
/// are grouped by the one implementation, ConfigurationGraph::taskGroups.
class SearchedGraph final : public ConfigurationGraph {
  public:
    template <typename Access>
    SearchedGraph(const Graph& graph, const Access& access, std::vector<JointLimits> limits)
        : graph_(graph), configuration_(access.configuration), nearest_(access.nearest), limits_(std::move(limits)) {}

    int dof() const override { return static_cast<int>(limits_.size()); }
    const std::vector<JointLimits>& limits() const override { return limits_; }
    Eigen::VectorXd configuration(VertexId v) const override { return configuration_(v); }
    VertexId nearest(const Eigen::VectorXd& q) const override { return nearest_(q); }
    void neighbors(VertexId v, std::vector<VertexId>& out) const override { graph_.neighbors(v, out); }
    std::uint64_t idBound() const override { return graph_.idBound(); }
    std::optional<std::uint64_t> vertexCount() const override { return graph_.vertexCount(); }
    bool isVertex(VertexId v) const override { return graph_.isVertex(v); }
    void vertices(std::vector<VertexId>& out) const override { graph_.vertices(out); }
    std::string describe(VertexId v) const override { return graph_.describe(v); }

  private:
    const Graph& graph_;
    const std::function<Eigen::VectorXd(VertexId)>& configuration_;
    const std::function<VertexId(const Eigen::VectorXd&)>& nearest_;
    std::vector<JointLimits> limits_;
};

}  // namespace

SensorBasedPlanner::SensorBasedPlanner(const ob::SpaceInformationPtr& si, Algorithm algorithm, const std::string& name)
    : ob::Planner(si, name), algorithm_(algorithm) {
    specs_.recognizedGoal = ob::GOAL_ANY;  // checked in solve(): states, sampleable regions, coverage
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = false;
    specs_.directed = false;
    specs_.provingSolutionNonExistence = true;
    specs_.canReportIntermediateSolutions = false;
    specs_.multithreaded = false;
    declareParams();

    addPlannerProgressProperty("moves INTEGER", [this] { return std::to_string(progress_.moves.load()); });
    addPlannerProgressProperty("failed_moves INTEGER", [this] { return std::to_string(progress_.failedMoves.load()); });
    addPlannerProgressProperty("marks INTEGER", [this] { return std::to_string(progress_.marks.load()); });
    addPlannerProgressProperty("motion_checks INTEGER", [this] { return std::to_string(motionChecks_.load()); });
}

void SensorBasedPlanner::declareParams() {
    // OMPL's setParam() returns false when a setter throws std::invalid_argument; the setters
    // below say why with OMPL_ERROR first, and never let another exception escape.
    auto declare = [this](const std::string& key, std::function<void(const std::string&)> set,
                          std::function<std::string()> get, const std::string& range) {
        auto guarded = [this, key, set](const std::string& value) {
            try {
                set(value);
            } catch (const std::exception& e) {
                OMPL_ERROR("%s: parameter %s = '%s' rejected: %s", getName().c_str(), key.c_str(), value.c_str(),
                           e.what());
                throw std::invalid_argument(e.what());
            }
        };
        params_.declareParam<std::string>(key, guarded, get);
        if (!range.empty()) params_[key].setRangeSuggestion(range);
    };
    declare(
        "steps_per_joint",
        [this](const std::string& v) {
            setStepsPerJoint(static_cast<int>(parseInteger(v, kStepsFromSpace, kMaxSteps)));
        },
        [this] { return std::to_string(steps_); }, std::to_string(kStepsFromSpace) + ":1:" + std::to_string(kMaxSteps));
    declare(
        "memory_budget",
        [this](const std::string& v) {
            setMemoryBudget(static_cast<int>(parseInteger(v, kMinMemoryBudgetMiB, kMaxMemoryBudgetMiB)));
        },
        [this] { return std::to_string(memoryBudgetMiB_); },
        std::to_string(kMinMemoryBudgetMiB) + ":1:" + std::to_string(kMaxMemoryBudgetMiB));
    declare(
        "anchor_lattice", [this](const std::string& v) { setAnchorLattice(parseBool(v)); },
        [this] { return std::string(anchor_ ? "1" : "0"); }, "0,1");
    declare(
        "marking", [this](const std::string& v) { setMarking(trimmed(v)); }, [this] { return getMarking(); },
        "incremental,scratch,focused");
    declare(
        "preference", [this](const std::string& v) { setPreference(trimmed(v)); }, [this] { return getPreference(); },
        "graph,random");
    declare(
        "seed",
        [this](const std::string& v) {
            setSeed(static_cast<unsigned>(parseInteger(v, 0, std::numeric_limits<unsigned>::max())));
        },
        [this] { return std::to_string(seed_); }, "");
    declare(
        "goal_samples", [this](const std::string& v) { setGoalSamples(static_cast<int>(parseInteger(v, 1, 100000))); },
        [this] { return std::to_string(goalSamples_); }, "1:1:100000");
    declare(
        "connect_candidates",
        [this](const std::string& v) { setConnectCandidates(static_cast<int>(parseInteger(v, 1, 100000))); },
        [this] { return std::to_string(connectCandidates_); }, "1:1:100000");
    declare(
        "solution", [this](const std::string& v) { setSolution(trimmed(v)); }, [this] { return getSolution(); },
        "known_shortest,executed");
}

SensorBasedPlanner::~SensorBasedPlanner() {
    forgetQuery();
    freeStates();
}

void SensorBasedPlanner::setStepsPerJoint(int steps) {
    if (steps != kStepsFromSpace && (steps < kMinSteps || steps > kMaxSteps))
        throw ompl::Exception(getName() + ": steps_per_joint must be " + std::to_string(kStepsFromSpace) +
                              " (from the space) or in " + std::to_string(kMinSteps) + ".." +
                              std::to_string(kMaxSteps) + ", got " + std::to_string(steps));
    if (steps != steps_) setup_ = false;
    steps_ = steps;
}

void SensorBasedPlanner::setMemoryBudget(int mebibytes) {
    if (mebibytes < kMinMemoryBudgetMiB || mebibytes > kMaxMemoryBudgetMiB)
        throw ompl::Exception(getName() + ": memory_budget must be in " + std::to_string(kMinMemoryBudgetMiB) + ".." +
                              std::to_string(kMaxMemoryBudgetMiB) + " MiB, got " + std::to_string(mebibytes));
    memoryBudgetMiB_ = mebibytes;
}

void SensorBasedPlanner::setAnchorLattice(bool anchor) {
    if (anchor != anchor_) setup_ = false;
    anchor_ = anchor;
}

void SensorBasedPlanner::setMarking(const std::string& marking) {
    try {
        marking_ = parseMarkingKind(marking);
    } catch (const std::invalid_argument& e) {
        throw ompl::Exception(getName() + ": " + e.what());
    }
}

void SensorBasedPlanner::setPreference(const std::string& preference) {
    if (preference != "graph" && preference != "random")
        throw ompl::Exception(getName() + ": unknown preference '" + preference + "' (expected graph or random)");
    randomOrder_ = preference == "random";
    setup_ = false;
}

void SensorBasedPlanner::setSeed(unsigned seed) {
    seed_ = seed;
    setup_ = false;
}

void SensorBasedPlanner::setGoalSamples(int samples) {
    if (samples < 1 || samples > 100000)
        throw ompl::Exception(getName() + ": goal_samples must be in 1..100000, got " + std::to_string(samples));
    goalSamples_ = samples;
}

void SensorBasedPlanner::setConnectCandidates(int candidates) {
    if (candidates < 1 || candidates > 100000)
        throw ompl::Exception(getName() + ": connect_candidates must be in 1..100000, got " +
                              std::to_string(candidates));
    connectCandidates_ = candidates;
}

void SensorBasedPlanner::setSolution(const std::string& solution) {
    if (solution == "known_shortest")
        solution_ = SolutionKind::KnownShortest;
    else if (solution == "executed")
        solution_ = SolutionKind::Executed;
    else
        throw ompl::Exception(getName() + ": unknown solution '" + solution +
                              "' (expected known_shortest or executed)");
}

std::string SensorBasedPlanner::getSolution() const {
    return solution_ == SolutionKind::KnownShortest ? "known_shortest" : "executed";
}

void SensorBasedPlanner::setGraph(std::shared_ptr<const JointLattice> lattice) {
    if (!lattice) throw ompl::Exception(getName() + ": setGraph(nullptr)");
    userGraph_ = GraphAccess{lattice, [lattice](VertexId v) { return lattice->configuration(v); },
                             [lattice](const Eigen::VectorXd& q) { return lattice->nearest(q); }, lattice->dof()};
    setup_ = false;
}

void SensorBasedPlanner::setGraph(std::shared_ptr<const SheetGraph> sheets) {
    if (!sheets) throw ompl::Exception(getName() + ": setGraph(nullptr)");
    userGraph_ = GraphAccess{sheets, [sheets](VertexId v) { return sheets->configuration(v); },
                             [sheets](const Eigen::VectorXd& q) { return sheets->nearest(q); }, sheets->arm().dof()};
    setup_ = false;
}

void SensorBasedPlanner::setGraph(std::shared_ptr<const Graph> graph,
                                  std::function<Eigen::VectorXd(VertexId)> configuration,
                                  std::function<VertexId(const Eigen::VectorXd&)> nearest, int dof) {
    if (!graph || !configuration || !nearest)
        throw ompl::Exception(getName() + ": setGraph needs a graph and both maps");
    userGraph_ = GraphAccess{std::move(graph), std::move(configuration), std::move(nearest), dof};
    setup_ = false;
}

std::vector<int> SensorBasedPlanner::latticeSteps() const {
    if (!mapping_) throw ompl::Exception(getName() + ": latticeSteps() needs setup() first");
    const std::vector<JointLimits>& limits = mapping_->limits();
    if (steps_ != kStepsFromSpace) return std::vector<int>(limits.size(), steps_);
    const ob::StateSpacePtr& space = si_->getStateSpace();
    const double segment = space->getLongestValidSegmentLength();
    Eigen::VectorXd q(static_cast<Eigen::Index>(limits.size()));
    for (std::size_t j = 0; j < limits.size(); ++j)
        q[static_cast<Eigen::Index>(j)] = limits[j].continuous ? 0.0 : 0.5 * (limits[j].lo + limits[j].hi);
    if (pdef_ && pdef_->getStartStateCount() > 0) {
        const Eigen::VectorXd s = mapping_->toVector(pdef_->getStartState(0));
        if (s.allFinite()) q = s;
    }
    ob::ScopedState<> a(si_), b(si_);  // freed on every way out
    mapping_->fromVector(q, a.get());
    std::vector<int> steps(limits.size(), kMinStepsFromSpace);
    for (std::size_t j = 0; j < limits.size(); ++j) {
        const JointLimits& l = limits[j];
        const double range = l.continuous ? kTwoPi : l.hi - l.lo;
        if (!(range > 0) || !std::isfinite(range)) continue;
        // Distance per unit of this joint, measured with a small move from q.
        const Eigen::Index k = static_cast<Eigen::Index>(j);
        Eigen::VectorXd moved = q;
        const double delta = 1e-3 * range;
        moved[k] = (l.continuous || q[k] + delta <= l.hi) ? q[k] + delta : q[k] - delta;
        mapping_->fromVector(moved, b.get());
        const double perUnit = space->distance(a.get(), b.get()) / delta;
        if (!(perUnit > 0) || !std::isfinite(perUnit) || !(segment > 0)) continue;
        const double spacing = edgeSegments(limits.size()) * segment / perUnit;
        const double values = l.continuous ? std::ceil(range / spacing) : std::ceil(range / spacing) + 1;
        steps[j] = static_cast<int>(std::clamp(values, double(kMinStepsFromSpace), double(kMaxSteps)));
    }
    // Ids must fit the lattice: thin every joint alike until they do.
    for (;;) {
        long double ids = 1;
        for (int s : steps) ids *= s;
        const bool thinnest = std::all_of(steps.begin(), steps.end(), [](int s) { return s <= kMinSteps; });
        if (ids < static_cast<long double>(JointLattice::kIdLimit) || thinnest)
            break;  // JointLattice refuses the latter
        for (int& s : steps) s = std::max(kMinSteps, s * 3 / 4);
    }
    return steps;
}

std::shared_ptr<const JointLattice> SensorBasedPlanner::buildLattice() const {
    std::vector<JointLimits> limits = mapping_->limits();
    std::vector<int> steps = latticeSteps();
    // Anchor the lattice at the first start state: continuous joints start their circle of values
    // there; a bounded joint's values keep their spacing but are shifted so one falls on the start
    // (the ones outside the bounds dropped), as long as two or more values remain.
    if (anchor_ && pdef_ && pdef_->getStartStateCount() > 0) {
        const Eigen::VectorXd q = mapping_->toVector(pdef_->getStartState(0));
        for (std::size_t j = 0; j < limits.size(); ++j) {
            JointLimits& l = limits[j];
            const double s = q[static_cast<Eigen::Index>(j)];
            if (!std::isfinite(s)) continue;
            if (l.continuous) {
                l = JointLimits::unlimited(s);
                continue;
            }
            if (s < l.lo || s > l.hi || !(l.hi > l.lo)) continue;
            const double h = (l.hi - l.lo) / (steps[j] - 1);
            const double below = std::floor((s - l.lo) / h + 1e-9);
            const double above = std::floor((l.hi - s) / h + 1e-9);
            const int count = static_cast<int>(below + above) + 1;
            if (count < 2) continue;
            const double lo = std::max(l.lo, s - below * h), hi = std::min(l.hi, s + above * h);
            l = JointLimits::bounded(lo, hi);
            steps[j] = count;
        }
    }
    return std::make_shared<JointLattice>(limits, steps);
}

void SensorBasedPlanner::setup() {
    ob::Planner::setup();
    latticeError_.clear();
    forgetQuery();
    knowledge_.reset();
    freeStates();
    mapping_ = std::make_unique<JointSpaceMapping>(si_->getStateSpace());
    symmetric_ = symmetricInterpolation(si_->getStateSpace().get());
    if (userGraph_) {
        if (userGraph_->dof != mapping_->dof())
            throw ompl::Exception(getName() + ": the graph has " + std::to_string(userGraph_->dof) +
                                  " joints but the state space has " + std::to_string(mapping_->dof()));
        access_ = *userGraph_;
        // One configuration read before any solve: a map giving vectors of another length than the
        // space's joints is refused here, naming both (every later read is checked by fromVector).
        if (access_.graph->isVertex(0)) {
            const Eigen::VectorXd q = access_.configuration(0);
            if (q.size() != mapping_->dof())
                throw ompl::Exception(getName() + ": the graph's configuration of vertex 0 has " +
                                      std::to_string(q.size()) + " values, the state space has " +
                                      std::to_string(mapping_->dof()) + " joints");
        }
    } else {
        // Ids must fit the lattice's numbering: steps_per_joint on every joint multiplies up. Not
        // thrown here (SimpleSetup::solve() calls setup()): solve() returns ABORT with the reason.
        const std::vector<int> steps = latticeSteps();
        long double ids = 1;
        for (int st : steps) ids *= st;
        if (ids >= static_cast<long double>(JointLattice::kIdLimit)) {
            latticeError_ = "steps_per_joint = " + std::to_string(steps_) + " on " + std::to_string(steps.size()) +
                            " joints gives " + formatNumber(static_cast<double>(ids), 3) +
                            " lattice vertices, more than the 2^62 a lattice can number (their knowledge alone, " +
                            std::to_string(sizeof(std::uint32_t) * 3) + " bytes a vertex, would take " +
                            formatNumber(static_cast<double>(ids) * 12 / (1u << 30), 3) +
                            " GiB); use fewer steps_per_joint";
            OMPL_ERROR("%s: %s", getName().c_str(), latticeError_.c_str());
            graph_.reset();
            access_ = GraphAccess{};
            return;
        }
        std::shared_ptr<const JointLattice> lattice;
        try {
            lattice = buildLattice();
        } catch (const std::invalid_argument& e) {
            throw ompl::Exception(getName() + ": cannot build the joint lattice: " + e.what());
        }
        access_ = GraphAccess{lattice, [lattice](VertexId v) { return lattice->configuration(v); },
                              [lattice](const Eigen::VectorXd& q) { return lattice->nearest(q); }, lattice->dof()};
    }
    graph_ = randomOrder_ ? std::make_shared<ShuffledGraph>(access_.graph, seed_) : access_.graph;
}

ob::State* SensorBasedPlanner::stateOf(VertexId v) {
    auto it = states_.find(v);
    if (it != states_.end()) return it->second;
    ob::State* s = si_->allocState();
    mapping_->fromVector(access_.configuration(v), s);
    states_.emplace(v, s);
    return s;
}

void SensorBasedPlanner::freeStates() {
    for (auto& kv : states_) si_->freeState(kv.second);
    states_.clear();
    failedFrom_.clear();
}

void SensorBasedPlanner::forgetQuery() {
    result_ = SearchResult{};
    progress_.moves = 0;
    progress_.failedMoves = 0;
    progress_.marks = 0;
    motionChecks_ = 0;
    coveredCells_ = 0;
    overBudget_ = false;
    cover_ = false;
    startVertex_ = kNoVertex;
    goalVertex_ = kNoVertex;
    if (startState_) si_->freeState(startState_);
    if (goalState_) si_->freeState(goalState_);
    startState_ = goalState_ = nullptr;
    executed_.reset();
}

void SensorBasedPlanner::clear() {
    ob::Planner::clear();
    forgetQuery();
    knowledge_.reset();
    freeStates();
}

void SensorBasedPlanner::clearQuery() {
    ob::Planner::clear();  // the input states only (OMPL's clearQuery() would call our clear())
    forgetQuery();
}

std::uint64_t SensorBasedPlanner::knownEdges() const {
    return knowledge_ ? knowledge_->knownEdgeCount() : 0;
}

VertexId SensorBasedPlanner::connect(const ob::State* state, Connect direction) {
    VertexId nearest = kNoVertex;
    try {
        nearest = access_.nearest(mapping_->toVector(state));
    } catch (const std::exception& e) {
        OMPL_ERROR("%s: no graph vertex near a %s state: %s", getName().c_str(),
                   direction == Connect::FromState ? "start" : "goal", e.what());
        return kNoVertex;
    }
    if (nearest == kNoVertex || !graph_->isVertex(nearest)) return kNoVertex;
    // Candidates: the nearest vertex and the graph around it, breadth-first, tried nearest first.
    const std::size_t limit = static_cast<std::size_t>(connectCandidates_);
    std::vector<VertexId> candidates{nearest};
    std::unordered_set<VertexId> seen{nearest};
    std::vector<VertexId> nbrs;
    for (std::size_t i = 0; i < candidates.size() && candidates.size() < limit; ++i) {
        graph_->neighbors(candidates[i], nbrs);
        for (VertexId w : nbrs)
            if (candidates.size() < limit && seen.insert(w).second) candidates.push_back(w);
    }
    std::vector<std::pair<double, VertexId>> order;
    order.reserve(candidates.size());
    for (VertexId v : candidates) {
        ob::State* vs = stateOf(v);
        order.emplace_back(direction == Connect::FromState ? si_->distance(state, vs) : si_->distance(vs, state), v);
    }
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [d, v] : order) {
        ob::State* vs = stateOf(v);
        if (!si_->isValid(vs)) continue;
        if (si_->equalStates(state, vs)) return v;
        if (direction == Connect::FromState ? si_->checkMotion(state, vs) : si_->checkMotion(vs, state)) return v;
    }
    return kNoVertex;
}

/// The goals of one query, posed on the graph: the agent's problem, the exact goal state behind each
/// goal vertex, and the region samples drawn (freed with the pose).
struct SensorBasedPlanner::GoalPose {
    explicit GoalPose(ob::SpaceInformationPtr space) : si(std::move(space)) {}
    ~GoalPose() {
        for (ob::State* s : sampled) si->freeState(s);
    }
    GoalPose(const GoalPose&) = delete;
    GoalPose& operator=(const GoalPose&) = delete;

    ob::SpaceInformationPtr si;
    Problem problem;
    std::unordered_map<VertexId, const ob::State*> states;
    std::vector<ob::State*> sampled;
};

ob::PlannerStatus SensorBasedPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
    checkValidity();
    forgetQuery();
    if (!latticeError_.empty()) {
        OMPL_ERROR("%s: %s", getName().c_str(), latticeError_.c_str());
        return ob::PlannerStatus::ABORT;
    }
    if (pdef_->getSpaceInformation() != si_) {
        OMPL_ERROR("%s: the problem definition was made for another SpaceInformation than the planner's",
                   getName().c_str());
        return ob::PlannerStatus::ABORT;
    }
    try {
        pis_.restart();  // a repeated solve() on the same problem definition sees its start again
        if (const auto refused = connectStart(pis_.nextStart())) return *refused;
        GoalPose pose(si_);
        if (const auto ended = poseGoals(ptc, pose)) {
            // Stopped while the goals were being built: the arm stands on its start vertex and the
            // search never ran, so the result says stopped (it proved nothing).
            if (*ended == ob::PlannerStatus::TIMEOUT) {
                result_.stopped = true;
                result_.trajectory = {startVertex_};
            }
            return *ended;
        }
        runAgent(ptc, std::move(pose.problem));
        return finishQuery(pose);
    } catch (const ompl::Exception& e) {
        // A user's graph whose configuration function gives vectors of another length than the
        // space's (JointSpaceMapping::fromVector refuses them): bad input, not a crash.
        OMPL_ERROR("%s: %s", getName().c_str(), e.what());
        forgetQuery();
        return ob::PlannerStatus::ABORT;
    }
}

/// Why @p state cannot be a start or a goal before any collision check: a value that is not
/// finite, or outside the space's bounds; empty when it can.
std::string SensorBasedPlanner::unusable(const ob::State* state) const {
    if (state == nullptr) return "no state";
    if (!mapping_->toVector(state).allFinite()) return "a joint value is not finite";
    if (!si_->satisfiesBounds(state)) return "it is outside the state space's bounds";
    return "";
}

std::optional<ob::PlannerStatus> SensorBasedPlanner::connectStart(const ob::State* start) {
    if (const std::string why = unusable(start); !why.empty()) {
        OMPL_ERROR("%s: the start state is invalid: %s", getName().c_str(), why.c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    if (!si_->isValid(start)) {
        OMPL_ERROR("%s: the start state is invalid (in collision)", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    if (!knowledge_) knowledge_ = std::make_unique<Knowledge>(*graph_);
    startVertex_ = connect(start, Connect::FromState);
    if (startVertex_ == kNoVertex) {
        OMPL_ERROR(
            "%s: the start state connects to none of the %d graph vertices nearest to it (each is invalid or the "
            "motion to it is not); try more steps_per_joint or connect_candidates",
            getName().c_str(), connectCandidates_);
        return ob::PlannerStatus::INVALID_START;
    }
    startState_ = si_->cloneState(start);
    return std::nullopt;
}

std::optional<ob::PlannerStatus> SensorBasedPlanner::poseGoals(const ob::PlannerTerminationCondition& ptc,
                                                               GoalPose& pose) {
    const ob::Goal* goal = pdef_->getGoal().get();
    if (auto* cover = dynamic_cast<const CoverageGoal*>(goal)) {
        if (!graph_->vertexCount()) {
            OMPL_ERROR(
                "%s: the cover-goal problem needs a graph whose vertices can be enumerated; this one has %llu "
                "ids: use fewer steps_per_joint",
                getName().c_str(), static_cast<unsigned long long>(graph_->idBound()));
            return ob::PlannerStatus::ABORT;
        }
        // FK over every vertex: the termination condition is polled as it goes.
        const SearchedGraph searched(*graph_, access_, mapping_->limits());
        const std::optional<TaskGroups> groups =
            searched.taskGroups(cover->taskMap(), cover->cellCount(), [&ptc] { return ptc(); });
        if (!groups) return ob::PlannerStatus::TIMEOUT;
        pose.problem = Problem::coverGoal(startVertex_, GoalSet::fromGroups(groups->groups()));
        cover_ = true;
        return std::nullopt;
    }

    std::vector<VertexId> group;
    std::size_t seen = 0, invalid = 0, unusableGoals = 0;
    std::string whyUnusable;
    bool complete = false;  // every goal state is known (not samples of a region)
    auto add = [&](const ob::State* g) {
        ++seen;
        if (const std::string why = unusable(g); !why.empty()) {
            // Not a goal the arm could be at: no claim either way about reaching it.
            ++unusableGoals;
            whyUnusable = why;
            return;
        }
        if (!si_->isValid(g)) {
            ++invalid;
            return;
        }
        const VertexId v = connect(g, Connect::ToState);
        if (v == kNoVertex || pose.states.count(v)) return;
        pose.states.emplace(v, g);
        group.push_back(v);
    };
    if (auto* states = dynamic_cast<const ob::GoalStates*>(goal)) {
        auto* lazy = dynamic_cast<const ob::GoalLazySamples*>(goal);
        while (lazy && lazy->getStateCount() == 0 && lazy->isSampling() && !ptc())
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        complete = lazy == nullptr;
        // Each goal state costs up to connect_candidates motion checks: the termination condition
        // is polled between them.
        for (std::size_t i = 0; i < states->getStateCount(); ++i) {
            if (ptc()) return ob::PlannerStatus::TIMEOUT;
            add(states->getState(i));
        }
    } else if (auto* one = dynamic_cast<const ob::GoalState*>(goal)) {
        complete = true;
        add(one->getState());
    } else if (auto* region = dynamic_cast<const ob::GoalSampleableRegion*>(goal)) {
        for (int i = 0; i < goalSamples_ && region->canSample() && !ptc(); ++i) {
            pose.sampled.push_back(si_->allocState());
            region->sampleGoal(pose.sampled.back());
            add(pose.sampled.back());
        }
    } else {
        OMPL_ERROR(
            "%s: unrecognized goal type (use GoalState, GoalStates, a GoalSampleableRegion, TaskSpaceGoal or "
            "CoverageGoal)",
            getName().c_str());
        return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    }
    if (group.empty()) {
        if (unusableGoals > 0 && unusableGoals + invalid == seen) {
            OMPL_ERROR("%s: %zu of the %zu goal states are invalid: %s", getName().c_str(), unusableGoals, seen,
                       whyUnusable.c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        if (complete && seen > 0 && invalid == seen) {
            // Every goal state is itself in collision (or out of bounds): no path can end there.
            OMPL_INFORM("%s: every goal state (%zu) is invalid: the goal is unreachable", getName().c_str(), seen);
            result_.unreachable = true;
            result_.trajectory.push_back(startVertex_);
            return ob::PlannerStatus::INVALID_GOAL;
        }
        OMPL_ERROR(
            "%s: no goal state is valid and connected to one of the %d graph vertices nearest to it by a valid "
            "motion",
            getName().c_str(), connectCandidates_);
        return ptc() ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::INVALID_GOAL;
    }
    GoalSet goals;
    goals.addGroup(group);
    pose.problem = Problem::findGoal(startVertex_, std::move(goals));
    return std::nullopt;
}

void SensorBasedPlanner::runAgent(const ob::PlannerTerminationCondition& ptc, Problem problem) {
    // The search goes on from what earlier queries learnt.
    MotionSensor sensor([this](VertexId v) { return stateOf(v); }, si_, symmetric_, motionChecks_);
    SearchOptions options;
    options.marking = marking_;
    options.logAttempts = true;  // pictures and the failed-attempt tags of getPlannerData()
    options.progress = &progress_;
    // The memory budget: the resident memory's growth since the search began, looked at every
    // 64th poll (reading /proc/self/statm takes microseconds).
    const std::optional<std::uint64_t> heapAtStart = residentBytes();
    const std::uint64_t budget = static_cast<std::uint64_t>(memoryBudgetMiB_) << 20;
    std::uint64_t polls = 0, grown = 0;
    options.shouldStop = [&] {
        if (ptc()) return true;
        if (!heapAtStart || overBudget_ || (++polls & 63u) != 0) return overBudget_;
        const std::uint64_t now = residentBytes().value_or(*heapAtStart);
        grown = now > *heapAtStart ? now - *heapAtStart : 0;
        overBudget_ = grown > budget;
        return overBudget_;
    };
    options.knowledge = knowledge_.get();
    result_ = runSearch(algorithm_, *graph_, sensor, std::move(problem), options);
    if (overBudget_)
        OMPL_ERROR(
            "%s: the search outgrew memory_budget = %d MiB (the heap grew by %llu MiB over %llu moves on a graph of "
            "%llu ids); use fewer steps_per_joint or a larger memory_budget",
            getName().c_str(), memoryBudgetMiB_, static_cast<unsigned long long>(grown >> 20),
            static_cast<unsigned long long>(result_.moves), static_cast<unsigned long long>(graph_->idBound()));
    for (const Attempt& a : result_.attempts)
        if (!a.ok) ++failedFrom_[a.from];
    OMPL_INFORM("%s: %llu moves, %llu failed moves, %llu marks, %llu motion checks", getName().c_str(),
                static_cast<unsigned long long>(result_.moves), static_cast<unsigned long long>(result_.failedMoves),
                static_cast<unsigned long long>(result_.marks), static_cast<unsigned long long>(motionChecks_.load()));
}

ob::PlannerStatus SensorBasedPlanner::finishQuery(const GoalPose& pose) {
    auto appendDistinct = [this](og::PathGeometric& path, const ob::State* s) {
        if (path.getStateCount() == 0 || !si_->equalStates(path.getStates().back(), s)) path.append(s);
    };
    executed_ = std::make_shared<og::PathGeometric>(si_);
    executed_->append(startState_);
    for (VertexId v : result_.trajectory) appendDistinct(*executed_, stateOf(v));
    if (result_.reached) {
        goalVertex_ = result_.trajectory.back();
        goalState_ = si_->cloneState(pose.states.at(goalVertex_));
        appendDistinct(*executed_, goalState_);
    }
    if (cover_) {
        auto* cover = static_cast<const CoverageGoal*>(pdef_->getGoal().get());
        std::set<std::size_t> cells;
        for (VertexId v : result_.trajectory)
            if (auto c = cover->taskMap()(access_.configuration(v))) cells.insert(*c);
        coveredCells_ = cells.size();
    }
    if (!result_.stopped && (result_.reached || cover_)) {
        og::PathGeometricPtr path = executed_;
        if (result_.reached && solution_ == SolutionKind::KnownShortest) {
            path = std::make_shared<og::PathGeometric>(si_);
            path->append(startState_);
            for (VertexId v : knowledge_->shortestOpenPath(startVertex_, goalVertex_))
                appendDistinct(*path, stateOf(v));
            appendDistinct(*path, goalState_);
        }
        pdef_->addSolutionPath(path, false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
    }
    if (overBudget_) return ob::PlannerStatus::ABORT;
    if (provedUnreachable()) {
        OMPL_INFORM(
            "%s: no path on this graph: every path to the goal through its %s is blocked (proved by the search; "
            "a finer lattice or a sampling planner may still find one in the continuous space)",
            getName().c_str(), userGraph_ ? "vertices" : "lattice");
        return kUnreachableStatus;
    }
    return ob::PlannerStatus::TIMEOUT;
}

void SensorBasedPlanner::exportProperties(ob::PlannerData& data) const {
    data.properties["moves INTEGER"] = std::to_string(result_.moves);
    data.properties["failed_moves INTEGER"] = std::to_string(result_.failedMoves);
    data.properties["marks INTEGER"] = std::to_string(result_.marks);
    data.properties["motion_checks INTEGER"] = std::to_string(motionChecks_.load());
    data.properties["goal_unreachable BOOLEAN"] = provedUnreachable() ? "1" : "0";
    data.properties["covered_vertices INTEGER"] = std::to_string(result_.covered);
    data.properties["executed_length REAL"] = std::to_string(executed_ ? executed_->length() : 0.0);
    std::uint64_t failed = 0;
    for (const auto& kv : failedFrom_) failed += kv.second;
    data.properties["failed_attempts INTEGER"] = std::to_string(failed);
    data.properties["known_edges INTEGER"] = std::to_string(knownEdges());
    if (cover_) data.properties["covered_cells INTEGER"] = std::to_string(coveredCells_);
}

void SensorBasedPlanner::getPlannerData(ob::PlannerData& data) const {
    ob::Planner::getPlannerData(data);
    exportProperties(data);
    if (!knowledge_) return;
    std::unordered_map<VertexId, unsigned> index;
    auto vertex = [&](VertexId v) {
        auto it = index.find(v);
        if (it != index.end()) return it->second;
        auto f = failedFrom_.find(v);
        const int tag = 1 + static_cast<int>(f == failedFrom_.end() ? 0 : f->second);
        const unsigned i = data.addVertex(ob::PlannerDataVertex(states_.at(v), tag));
        index.emplace(v, i);
        return i;
    };
    const ob::PlannerDataEdge edge;
    const ob::Cost one(1.0);
    knowledge_->forEachKnownEdge([&](VertexId u, VertexId v, EdgeStatus status) {
        if (status != EdgeStatus::Open) return;
        const unsigned i = vertex(u), j = vertex(v);
        data.addEdge(i, j, edge, one);
        data.addEdge(j, i, edge, one);
    });
    // The connections to the exact start and goal states were checked in the direction travelled.
    if (startState_ && startVertex_ != kNoVertex) {
        const unsigned s = data.addStartVertex(ob::PlannerDataVertex(startState_, 0));
        const unsigned v = vertex(startVertex_);
        data.addEdge(s, v, edge, one);
        if (symmetric_) data.addEdge(v, s, edge, one);
    }
    if (goalState_ && goalVertex_ != kNoVertex) {
        const unsigned g = data.addGoalVertex(ob::PlannerDataVertex(goalState_, 0));
        const unsigned v = vertex(goalVertex_);
        data.addEdge(v, g, edge, one);
        if (symmetric_) data.addEdge(g, v, edge, one);
    }
}

}  // namespace sensorplan
