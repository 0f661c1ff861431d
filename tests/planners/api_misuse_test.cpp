// The planners used the way an OMPL user may misuse them (issue 24 item 3, issue 30 items 3 and 6): a
// space setup() refuses, then a second solve; a start in collision; user graphs whose neighbour ids
// leave the id bound or whose configurations are NaN or short; two threads solving on one planner.
// Each ends in a clear exception or PlannerStatus naming what was wrong, never a crash, a leak or a
// path of NaN states.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalLazySamples.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// Collects OMPL's messages of warning level and above while it lives.
class CapturedLog : public ompl::msg::OutputHandler {
  public:
    CapturedLog() : level_(ompl::msg::getLogLevel()) {
        ompl::msg::useOutputHandler(this);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    }
    ~CapturedLog() override {
        ompl::msg::restorePreviousOutputHandler();
        ompl::msg::setLogLevel(level_);
    }
    void log(const std::string& text, ompl::msg::LogLevel, const char*, int) override { text_ += text + "\n"; }
    const std::string& text() const { return text_; }
    bool has(const std::string& part) const { return text_.find(part) != std::string::npos; }

  private:
    ompl::msg::LogLevel level_;
    std::string text_;
};

/// An empty square [-1, 1]^2, start (-0.8, 0), goal (0.8, 0); @p valid is the validity checker.
std::shared_ptr<og::SimpleSetup> square(ob::StateValidityCheckerFn valid = [](const ob::State*) { return true; }) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-1.0, 1.0);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker(std::move(valid));
    ob::ScopedState<> start(space), goal(space);
    start[0] = -0.8;
    start[1] = 0.0;
    goal[0] = 0.8;
    goal[1] = 0.0;
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

// Setup: SimpleSetup over SE3 (bounds set) and over SO3, with OSP; solve twice. Expect both solves to
// throw an ompl::Exception naming the space's part that is not a joint, isSetup() false after each,
// and no crash on the second (it used to find the planner "set up" with no graph and segfault).
TEST(RefusedSpace, SetupThatThrowsLeavesThePlannerNotSetUpAndASecondSolveRefusesAgain) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    auto se3 = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds bounds(3);
    bounds.setLow(-1.0);
    bounds.setHigh(1.0);
    se3->setBounds(bounds);
    for (const ob::StateSpacePtr& space :
         {ob::StateSpacePtr(se3), ob::StateSpacePtr(std::make_shared<ob::SO3StateSpace>())}) {
        og::SimpleSetup ss(space);
        ss.setStateValidityChecker([](const ob::State*) { return true; });
        ob::ScopedState<> start(space), goal(space);
        start.random();
        goal.random();
        ss.setStartAndGoalStates(start, goal);
        auto p = std::make_shared<OSP>(ss.getSpaceInformation());
        ss.setPlanner(p);
        for (int attempt = 0; attempt < 2; ++attempt) {
            std::string what;
            try {
                ss.solve(1.0);
            } catch (const ompl::Exception& e) {
                what = e.what();
            }
            EXPECT_NE(what.find("SO3"), std::string::npos)
                << space->getName() << " attempt " << attempt << ": " << what;
            EXPECT_FALSE(p->isSetup()) << space->getName() << " attempt " << attempt;
        }
        EXPECT_THROW(p->solve(1.0), ompl::Exception);  // straight to the planner: setup() again, refused again
        EXPECT_FALSE(p->isSetup());
    }
}

// Setup: a start state inside an obstacle (x < -0.7 is blocked), OSP and PDFS. Expect INVALID_START
// logged as OMPL's planners log it ("There are no valid initial states") and saying why: "the start
// state is invalid (in collision)", never "no state" (what PlannerInputStates::nextStart() leaves).
TEST(InvalidStart, AStartInCollisionIsReportedAsInCollision) {
    for (int which = 0; which < 2; ++which) {
        auto ss =
            square([](const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values[0] > -0.7; });
        ob::PlannerPtr p = which == 0 ? ob::PlannerPtr(std::make_shared<OSP>(ss->getSpaceInformation()))
                                      : ob::PlannerPtr(std::make_shared<PDFS>(ss->getSpaceInformation()));
        ss->setPlanner(p);
        const CapturedLog log;
        EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::INVALID_START) << p->getName();
        EXPECT_TRUE(log.has("There are no valid initial states")) << log.text();
        EXPECT_TRUE(log.has("the start state is invalid (in collision)")) << log.text();
        EXPECT_FALSE(log.has("no state")) << log.text();
    }
}

// Setup: the empty square, a validity checker that counts its calls on the start (-0.8, 0), OSP and
// PDFS. Expect the start checked once per solve (PlannerInputStates::nextStart()'s check; the
// planner used to check it again) and the goal reached.
TEST(ValidStart, TheStartIsCheckedOnce) {
    for (int which = 0; which < 2; ++which) {
        int startChecks = 0;
        auto ss = square([&startChecks](const ob::State* s) {
            const double* q = s->as<ob::RealVectorStateSpace::StateType>()->values;
            if (q[0] == -0.8 && q[1] == 0.0) ++startChecks;
            return true;
        });
        ob::PlannerPtr p = which == 0 ? ob::PlannerPtr(std::make_shared<OSP>(ss->getSpaceInformation()))
                                      : ob::PlannerPtr(std::make_shared<PDFS>(ss->getSpaceInformation()));
        ss->setPlanner(p);
        ss->setup();
        startChecks = 0;  // (setup() may look at the start; the count is the solve's)
        EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION) << p->getName();
        EXPECT_EQ(startChecks, 1) << p->getName();
    }
}

/// The 9 x 9 lattice over [-1, 1]^2 as a user's graph, with one fault: vertex @p at lists @p badId as
/// its last neighbour.
class FaultyGraph final : public Graph {
  public:
    FaultyGraph(std::shared_ptr<const JointLattice> lattice, VertexId at, VertexId badId)
        : lattice_(std::move(lattice)), at_(at), badId_(badId) {}
    void neighbors(VertexId v, std::vector<VertexId>& out) const override {
        lattice_->neighbors(v, out);
        if (v == at_) out.push_back(badId_);
    }
    std::uint64_t idBound() const override { return lattice_->idBound(); }
    std::optional<std::uint64_t> vertexCount() const override { return lattice_->vertexCount(); }
    bool isVertex(VertexId v) const override { return lattice_->isVertex(v); }
    void vertices(std::vector<VertexId>& out) const override { lattice_->vertices(out); }

  private:
    std::shared_ptr<const JointLattice> lattice_;
    VertexId at_, badId_;
};

std::shared_ptr<const JointLattice> lattice9() {
    return std::make_shared<JointLattice>(
        std::vector<JointLimits>{JointLimits::bounded(-1, 1), JointLimits::bounded(-1, 1)}, 9);
}

/// The middle vertex (0, 0) of lattice9(), on the straight way from the start to the goal.
constexpr VertexId kMiddle = 4 + 9 * 4;

// Setup: the 81-vertex lattice as a user graph whose vertex at (the start's vertex, met by connect(),
// or the middle, met only by the search) has neighbour 2^40, or idBound + 1000. Expect ABORT with an error naming the
// vertex and the id, no crash (2^40 segfaulted in the focused marker), no table grown to the id, and
// the next query on a sound graph solved.
TEST(UserGraph, ANeighbourIdOutsideTheIdBoundIsAbortNamingTheVertex) {
    auto lattice = lattice9();
    const VertexId startVertex = lattice->nearest(Eigen::Vector2d(-0.8, 0.0));
    for (const VertexId at : {startVertex, kMiddle})
        for (const VertexId bad : {VertexId{1} << 40, lattice->idBound() + 1000}) {
            for (const char* marking : {"focused", "incremental"}) {
                auto ss = square();
                auto p = std::make_shared<OSP>(ss->getSpaceInformation());
                p->setGraph(
                    std::make_shared<FaultyGraph>(lattice, at, bad),
                    [lattice](VertexId v) { return lattice->configuration(v); },
                    [lattice](const Eigen::VectorXd& q) { return lattice->nearest(q); }, 2);
                ASSERT_TRUE(p->params().setParam("marking", marking));
                // One connect candidate: the middle vertex is then met by the search, not by connect().
                if (at == kMiddle) p->setConnectCandidates(1);
                ss->setPlanner(p);
                const CapturedLog log;
                ob::PlannerStatus status;
                EXPECT_NO_THROW(status = ss->solve(5.0));
                EXPECT_EQ(status, ob::PlannerStatus::ABORT) << at << " " << bad << " " << marking;
                EXPECT_FALSE(ss->haveSolutionPath());
                EXPECT_TRUE(log.has("vertex " + std::to_string(at) + " has neighbour id " + std::to_string(bad)))
                    << log.text();
                EXPECT_TRUE(log.has("id bound " + std::to_string(lattice->idBound()))) << log.text();
                p->setGraph(lattice);
                EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION) << "after the faulty graph";
            }
        }
}

// Setup: the lattice as a user graph whose configuration map gives (NaN, 0) for the middle vertex,
// then (0) (one value for two joints) for it: vertices met only once the search runs. Expect ABORT
// with an error naming vertex kMiddle, never EXACT_SOLUTION with a NaN state in the path, and no leak
// of the state being made (LeakSanitizer in the sanitizer build).
TEST(UserGraph, ANaNOrShortConfigurationIsAbortNamingTheVertex) {
    auto lattice = lattice9();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<std::pair<Eigen::VectorXd, std::string>> faults = {
        {Eigen::Vector2d(nan, 0.0), "not a finite value"}, {Eigen::VectorXd::Zero(1), "has 1 values"}};
    for (const auto& [fault, message] : faults)
        for (int which = 0; which < 2; ++which) {
            auto ss = square();
            std::shared_ptr<SensorBasedPlanner> p;
            if (which == 0)
                p = std::make_shared<OSP>(ss->getSpaceInformation());
            else
                p = std::make_shared<PDFS>(ss->getSpaceInformation());
            const Eigen::VectorXd bad = fault;
            p->setGraph(
                lattice, [lattice, bad](VertexId v) { return v == kMiddle ? bad : lattice->configuration(v); },
                [lattice](const Eigen::VectorXd& q) { return lattice->nearest(q); }, 2);
            p->setConnectCandidates(1);  // the middle vertex is then met by the search, not by connect()
            ss->setPlanner(p);
            const CapturedLog log;
            ob::PlannerStatus status;
            EXPECT_NO_THROW(status = ss->solve(5.0));
            EXPECT_EQ(status, ob::PlannerStatus::ABORT) << p->getName() << " " << message;
            if (ss->haveSolutionPath()) {
                for (const ob::State* s : ss->getSolutionPath().getStates())
                    EXPECT_TRUE(std::isfinite(s->as<ob::RealVectorStateSpace::StateType>()->values[0]));
            }
            EXPECT_TRUE(log.has("configuration of vertex " + std::to_string(kMiddle))) << log.text();
            EXPECT_TRUE(log.has(message)) << log.text();
        }
}

// Setup: one OSP planner, set up; thread A solves and is held inside solve() (its first validity
// check waits) while the main thread calls solve() on the same planner. Expect the second call to
// return ABORT at once with an error saying a solve is running, thread A to finish with
// EXACT_SOLUTION as if alone, and a later solve to work (no use-after-free, no double free).
TEST(ConcurrentSolve, ASecondSolveWhileOneRunsIsRefused) {
    std::promise<void> insideA, secondDone;
    std::shared_future<void> secondReturned = secondDone.get_future().share();
    std::atomic<bool> first{true};
    auto ss = square([&](const ob::State*) {
        if (first.exchange(false)) {
            insideA.set_value();
            secondReturned.wait_for(std::chrono::seconds(120));  // a guard against a hang, not a timing
        }
        return true;
    });
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    p->setStepsPerJoint(11);
    ss->setPlanner(p);
    ss->setup();
    ob::PlannerStatus statusA = ob::PlannerStatus::UNKNOWN, statusB = ob::PlannerStatus::UNKNOWN;
    std::string logB;
    std::thread a([&] { statusA = p->solve(30.0); });
    insideA.get_future().wait();
    {
        const CapturedLog log;
        statusB = p->solve(30.0);
        logB = log.text();
    }
    secondDone.set_value();
    a.join();
    EXPECT_EQ(statusB, ob::PlannerStatus::ABORT);
    EXPECT_NE(logB.find("already running"), std::string::npos) << logB;
    EXPECT_EQ(statusA, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss->haveSolutionPath());
    EXPECT_EQ(p->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
}

// Setup: steps_per_joint 4096 on 6 joints (4.7e21 ids: more than a lattice can number), solved
// through SimpleSetup, which calls setup() and then solve(). Expect ABORT and the reason said once
// per solve(), not once by setup() and again by solve() (an outside user's run printed it twice).
TEST(Misuse, ALatticeTooLargeIsSaidOncePerSolve) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(6);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State*) { return true; });
    ob::ScopedState<> start(space), goal(space);
    for (unsigned i = 0; i < 6; ++i) {
        start[i] = 0.0;
        goal[i] = 1.0;
    }
    ss.setStartAndGoalStates(start, goal);
    auto p = std::make_shared<OSP>(ss.getSpaceInformation());
    p->setStepsPerJoint(SensorBasedPlanner::kMaxSteps);
    ss.setPlanner(p);
    for (int solve = 1; solve <= 2; ++solve) {
        CapturedLog log;
        EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::ABORT);
        const std::string& text = log.text();
        const std::string what = "more than the 2^62 a lattice can number";
        const std::size_t first = text.find(what);
        ASSERT_NE(first, std::string::npos) << text;
        EXPECT_EQ(text.find(what, first + 1), std::string::npos) << "said more than once:\n" << text;
    }
}

// Setup: a fresh OSP. Expect the parameters to read back as they always have (what OMPL's Benchmark
// writes into its logs): names, values and range suggestions.
TEST(Parameters, ReadBackAsDeclared) {
    auto ss = square();
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    std::map<std::string, std::string> values;
    p->params().getParams(values);
    const std::map<std::string, std::string> expected = {
        {"anchor_lattice", "1"},   {"connect_candidates", "64"}, {"goal_samples", "16"}, {"marking", "adaptive"},
        {"memory_budget", "2048"}, {"preference", "graph"},      {"seed", "1"},          {"solution", "known_shortest"},
        {"steps_per_joint", "0"},  {"tie_order", "auto"}};
    EXPECT_EQ(values, expected);
    EXPECT_EQ(p->params().getParam("anchor_lattice")->getRangeSuggestion(), "0,1");
    EXPECT_EQ(p->params().getParam("memory_budget")->getRangeSuggestion(), "1:1:1048576");
    EXPECT_EQ(p->params().getParam("seed")->getRangeSuggestion(), "");
    // The marking's names come from the one name table (kMarkingKinds).
    EXPECT_EQ(p->params().getParam("marking")->getRangeSuggestion(), "incremental,scratch,focused,adaptive");
    EXPECT_TRUE(p->params().setParam("anchor_lattice", " Yes "));
    EXPECT_TRUE(p->getAnchorLattice());
    EXPECT_TRUE(p->params().setParam("seed", "4294967295"));
    EXPECT_EQ(p->getSeed(), 4294967295u);
    EXPECT_FALSE(p->params().setParam("goal_samples", "3000000000"));  // beyond int: refused, not wrapped
    EXPECT_EQ(p->getGoalSamples(), 16);
    EXPECT_TRUE(p->params().setParam("marking", " incremental "));
    EXPECT_EQ(p->getMarking(), "incremental");
}

// Setup: the square with a path-length objective and a cost threshold (OMPL's OptimalPlanning demo);
// OSP solves it twice, then a fresh OSP without an objective. Expect both solved, and at LOG_WARN one
// warning saying the objective (named) is not optimized, once per planner, none without an objective:
// an outside user's objective was ignored without a word (optimizingPaths is false, but nothing said).
TEST(Objective, AnObjectiveIsSaidNotToBeOptimizedOncePerPlanner) {
    auto ss = square();
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(ss->getSpaceInformation());
    objective->setCostThreshold(ob::Cost(1.0));
    ss->setOptimizationObjective(objective);
    auto osp = std::make_shared<OSP>(ss->getSpaceInformation());
    osp->setStepsPerJoint(11);
    ss->setPlanner(osp);
    auto count = [](const std::string& text, const std::string& part) {
        std::size_t n = 0;
        for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
        return n;
    };
    const std::string said = "OSP: the problem's optimization objective (Path Length) is not optimized";
    {
        const CapturedLog log;
        EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
        ss->getProblemDefinition()->clearSolutionPaths();
        EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(count(log.text(), said), 1u) << log.text();
    }
    auto plain = square();
    auto other = std::make_shared<OSP>(plain->getSpaceInformation());
    other->setStepsPerJoint(11);
    plain->setPlanner(other);
    const CapturedLog log;
    EXPECT_EQ(plain->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(log.has("optimization objective")) << log.text();
}

// Setup: the square whose goal state (0.8, 0) sits in a small block (0.05 around it) and a goal
// threshold of 0.1 (OMPL's GoalState::setThreshold), so free states lie within the goal region. Expect
// INVALID_GOAL (these planners reach goal states, not their threshold regions) with a warning saying
// the region was not searched, and no proof of unreachability: it said "the goal is unreachable" and
// provedUnreachable() was true. With threshold 0 the proof stands.
TEST(GoalThreshold, AnInvalidGoalStateWithAThresholdIsNoProof) {
    for (const double threshold : {0.1, 0.0}) {
        auto ss = square([](const ob::State* s) {
            const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
            return !(std::abs(v->values[0] - 0.8) < 0.05 && std::abs(v->values[1]) < 0.05);
        });
        ss->getGoal()->as<ob::GoalRegion>()->setThreshold(threshold);
        auto osp = std::make_shared<OSP>(ss->getSpaceInformation());
        osp->setStepsPerJoint(11);
        ss->setPlanner(osp);
        const CapturedLog log;
        EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::INVALID_GOAL);
        EXPECT_EQ(osp->provedUnreachable(), threshold == 0.0) << threshold;
        EXPECT_TRUE(log.has("every goal state (1) is invalid")) << log.text();
        EXPECT_EQ(log.has("threshold 0.1"), threshold > 0.0) << log.text();
        EXPECT_EQ(log.has("the goal is unreachable"), threshold == 0.0) << log.text();
    }
}

// Setup: the square with a GoalLazySamples whose sampler gives up at once (OMPL's IK demo when its
// genetic search finds nothing), and with an empty GoalStates. Expect INVALID_GOAL with an error
// saying the goal has no states: it said no goal state was "valid and connected" to the graph.
TEST(GoalThreshold, AGoalWithoutStatesIsSaidToHaveNone) {
    auto ss = square();
    auto osp = std::make_shared<OSP>(ss->getSpaceInformation());
    osp->setStepsPerJoint(11);
    ss->setPlanner(osp);
    auto lazy = std::make_shared<ob::GoalLazySamples>(ss->getSpaceInformation(),
                                                      [](const ob::GoalLazySamples*, ob::State*) { return false; });
    ss->setGoal(lazy);
    {
        const CapturedLog log;
        EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::INVALID_GOAL);
        EXPECT_TRUE(log.has("OSP: the goal has no states")) << log.text();
    }
    lazy->stopSampling();
    ss->setGoal(std::make_shared<ob::GoalStates>(ss->getSpaceInformation()));
    const CapturedLog log;
    EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::INVALID_GOAL);
    EXPECT_TRUE(log.has("OSP: the goal has no states")) << log.text();
}

}  // namespace
}  // namespace sensorplan
