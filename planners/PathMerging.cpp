#include "sensorplan/planners/PathMerging.h"

#include <cmath>
#include <typeinfo>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include "sensorplan/core/Angles.h"

namespace sensorplan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// Two unit directions closer than this are one direction.
constexpr double kDirectionTolerance = 1e-9;
/// How near (relative to the run's length) the merged segment must pass each state it replaces.
constexpr double kVisitTolerance = 1e-9;
/// A run's turn on an SO2 joint stays this far under pi, so that its one segment goes the same way round.
constexpr double kHalfTurnMargin = 1e-6;

/// From @p a to @p b in joint coordinates: b - a, the short way round on continuous (SO2) joints,
/// as SO2StateSpace::interpolate goes.
Eigen::VectorXd step(const JointSpaceMapping& mapping, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    Eigen::VectorXd d = b - a;
    for (int i = 0; i < mapping.dof(); ++i)
        if (mapping.limits()[static_cast<std::size_t>(i)].continuous) {
            if (d[i] > kPi) d[i] -= kTwoPi;
            if (d[i] < -kPi) d[i] += kTwoPi;
        }
    return d;
}

/// Builds the merged path: runs of one direction, each checked as one segment.
class RunMerger {
  public:
    RunMerger(const ob::SpaceInformationPtr& si, const JointSpaceMapping& mapping,
              const std::vector<const ob::State*>& states, og::PathGeometric& out)
        : si_(si), mapping_(mapping), states_(states), out_(out), between_(si->allocState()) {}
    ~RunMerger() { si_->freeState(between_); }
    RunMerger(const RunMerger&) = delete;
    RunMerger& operator=(const RunMerger&) = delete;

    /// Appends the states after @p first up to @p last (indices into the path), as one segment
    /// when it passes through the states between and its motion is valid, else as two halves,
    /// recursively.
    void appendRun(std::size_t first, std::size_t last) {
        if (last - first > 1 &&
            !(visitsEveryState(first, last) && (++checks_, si_->checkMotion(states_[first], states_[last])))) {
            const std::size_t middle = first + (last - first) / 2;
            appendRun(first, middle);
            appendRun(middle, last);
            return;
        }
        out_.append(states_[last]);
    }

  private:
    /// True when the space's interpolation from @p first to @p last meets each state between at
    /// its fraction of the way in joint coordinates (what the straight run promises; checked, not assumed).
    bool visitsEveryState(std::size_t first, std::size_t last) {
        const Eigen::VectorXd a = mapping_.toVector(states_[first]);
        const double whole = step(mapping_, a, mapping_.toVector(states_[last])).norm();
        for (std::size_t i = first + 1; i < last; ++i) {
            const Eigen::VectorXd q = mapping_.toVector(states_[i]);
            si_->getStateSpace()->interpolate(states_[first], states_[last], step(mapping_, a, q).norm() / whole,
                                              between_);
            if (step(mapping_, q, mapping_.toVector(between_)).norm() > kVisitTolerance * whole) return false;
        }
        return true;
    }

    const ob::SpaceInformationPtr& si_;
    const JointSpaceMapping& mapping_;
    const std::vector<const ob::State*>& states_;
    og::PathGeometric& out_;
    ob::State* between_;

  public:
    std::uint64_t checks_ = 0;  // checkMotion() calls
};

}  // namespace

bool straightInterpolation(const ob::StateSpace* space) {
    const std::type_info& type = typeid(*space);
    if (type == typeid(ob::RealVectorStateSpace) || type == typeid(ob::SO2StateSpace)) return true;
    if (type != typeid(ob::CompoundStateSpace) && type != typeid(ob::SE2StateSpace)) return false;
    const auto* compound = space->as<ob::CompoundStateSpace>();
    for (unsigned i = 0; i < compound->getSubspaceCount(); ++i)
        if (!straightInterpolation(compound->getSubspace(i).get())) return false;
    return true;
}

og::PathGeometricPtr mergeStraightRuns(const ob::SpaceInformationPtr& si, const JointSpaceMapping& mapping,
                                       const og::PathGeometric& path, std::uint64_t* motionChecks) {
    std::vector<const ob::State*> states;
    for (std::size_t i = 0; i < path.getStateCount(); ++i) states.push_back(path.getState(static_cast<unsigned>(i)));
    if (states.size() < 3 || !straightInterpolation(si->getStateSpace().get()))
        return std::make_shared<og::PathGeometric>(path);
    std::vector<bool> continuous;
    for (const JointLimits& l : mapping.limits()) continuous.push_back(l.continuous);
    auto merged = std::make_shared<og::PathGeometric>(si);
    merged->append(states.front());
    RunMerger merger(si, mapping, states, *merged);
    std::size_t first = 0;  // the run's first state
    Eigen::VectorXd direction, turn;
    Eigen::VectorXd previous = mapping.toVector(states.front());
    for (std::size_t i = 1; i < states.size(); ++i) {
        const Eigen::VectorXd q = mapping.toVector(states[i]);
        const Eigen::VectorXd d = step(mapping, previous, q);
        previous = q;
        const double norm = d.norm();
        const Eigen::VectorXd unit = norm > 0.0 ? Eigen::VectorXd(d / norm) : d;
        bool extends = i > first + 1 && norm > 0.0 && (unit - direction).norm() <= kDirectionTolerance;
        if (extends)
            for (std::size_t j = 0; j < continuous.size(); ++j)
                if (continuous[j] && std::abs(turn[static_cast<Eigen::Index>(j)] + d[static_cast<Eigen::Index>(j)]) >=
                                         kPi - kHalfTurnMargin)
                    extends = false;
        if (!extends && i > first + 1) {  // the run first..i-1 ends; a new one starts at i-1
            merger.appendRun(first, i - 1);
            first = i - 1;
        }
        if (i == first + 1) {
            direction = unit;
            turn = d;
        } else {
            turn += d;
        }
    }
    merger.appendRun(first, states.size() - 1);
    if (motionChecks) *motionChecks += merger.checks_;
    return merged;
}

double offOmplWrap(double value, double anchor) {
    if (value == -kPi) return value;  // symmetric to itself only; kept exactly, as checkers' folded-back cases
    const double t = value + kPi, ta = anchor + kPi;  // from the wrap, in [0, 2 pi)
    if (ta >= kPi) return t < ta ? value + kWrapNudge * (ta - t) / ta : value;
    return t > ta ? value - kWrapNudge * (t - ta) / (kTwoPi - ta) : value;
}

}  // namespace sensorplan
