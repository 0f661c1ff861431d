#pragma once
// OMPL's KinematicChainBenchmark horn (/usr/share/ompl/demos/KinematicChainBenchmark.cpp) as an OMPL
// user rebuilds it (Debian ships no KinematicChain.h): the chain's space, validity and a motion
// validator that counts checks. Shared by examples/ompl_user/kinematic_chain.cpp and the project's
// bench/chain_table.cpp; see kinematic_chain.cpp for the model's description.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

namespace horn_chain {

namespace ob = ompl::base;

struct Segment {
    double x0, y0, x1, y1;
};

inline double cross(double ax, double ay, double bx, double by) {
    return ax * by - ay * bx;
}

/// Proper or touching intersection of two segments (collinear overlaps count).
inline bool intersects(const Segment& a, const Segment& b) {
    const double d1 = cross(a.x1 - a.x0, a.y1 - a.y0, b.x0 - a.x0, b.y0 - a.y0);
    const double d2 = cross(a.x1 - a.x0, a.y1 - a.y0, b.x1 - a.x0, b.y1 - a.y0);
    const double d3 = cross(b.x1 - b.x0, b.y1 - b.y0, a.x0 - b.x0, a.y0 - b.y0);
    const double d4 = cross(b.x1 - b.x0, b.y1 - b.y0, a.x1 - b.x0, a.y1 - b.y0);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
    auto onSeg = [](double px, double py, double qx, double qy, double rx, double ry) {
        return std::min(px, qx) <= rx && rx <= std::max(px, qx) && std::min(py, qy) <= ry && ry <= std::max(py, qy);
    };
    if (d1 == 0 && onSeg(a.x0, a.y0, a.x1, a.y1, b.x0, b.y0)) return true;
    if (d2 == 0 && onSeg(a.x0, a.y0, a.x1, a.y1, b.x1, b.y1)) return true;
    if (d3 == 0 && onSeg(b.x0, b.y0, b.x1, b.y1, a.x0, a.y0)) return true;
    if (d4 == 0 && onSeg(b.x0, b.y0, b.x1, b.y1, a.x1, a.y1)) return true;
    return false;
}

/// The horn: an outer wall (offset -eps, segments scaled up) and an inner wall (offset +eps,
/// scaled down) following the curled chain from beside its first joint, turning pi/n per segment.
inline std::vector<Segment> hornEnvironment(unsigned n, double eps) {
    std::vector<Segment> env;
    const double w = 1.0 / n;
    for (int side : {-1, +1}) {
        double x = w, y = side * eps, theta = 0.0;
        const double scale = w * (1.0 - side * M_PI * eps);
        for (unsigned i = 0; i + 1 < n; ++i) {
            theta += M_PI / n;
            const double xn = x + std::cos(theta) * scale, yn = y + std::sin(theta) * scale;
            env.push_back({x, y, xn, yn});
            x = xn;
            y = yn;
        }
    }
    return env;
}

/// n SO2 joints; distance as the demo's: the summed displacement of the joint positions.
class ChainSpace : public ob::CompoundStateSpace {
  public:
    ChainSpace(unsigned n, std::vector<Segment> env) : n_(n), link_(1.0 / n), env_(std::move(env)) {
        for (unsigned i = 0; i < n; ++i) addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
        lock();
        setName("KinematicChain" + std::to_string(n));
    }
    double distance(const ob::State* a, const ob::State* b) const override {
        const auto* ca = a->as<ob::CompoundState>();
        const auto* cb = b->as<ob::CompoundState>();
        double t1 = 0, t2 = 0, dx = 0, dy = 0, d = 0;
        for (unsigned i = 0; i < n_; ++i) {
            t1 += ca->as<ob::SO2StateSpace::StateType>(i)->value;
            t2 += cb->as<ob::SO2StateSpace::StateType>(i)->value;
            dx += std::cos(t1) - std::cos(t2);
            dy += std::sin(t1) - std::sin(t2);
            d += std::sqrt(dx * dx + dy * dy);
        }
        return d * link_;
    }
    unsigned links() const { return n_; }
    double linkLength() const { return link_; }
    const std::vector<Segment>& environment() const { return env_; }

  private:
    unsigned n_;
    double link_;
    std::vector<Segment> env_;
};

inline bool chainValid(const ChainSpace& space, const ob::State* s) {
    const auto* c = s->as<ob::CompoundState>();
    std::vector<Segment> links;
    double theta = 0, x = 0, y = 0;
    for (unsigned i = 0; i < space.links(); ++i) {
        theta += c->as<ob::SO2StateSpace::StateType>(i)->value;
        const double xn = x + std::cos(theta) * space.linkLength(), yn = y + std::sin(theta) * space.linkLength();
        links.push_back({x, y, xn, yn});
        x = xn;
        y = yn;
    }
    links.push_back({x, y, x + std::cos(theta) * 0.001, y + std::sin(theta) * 0.001});  // the tip, as the demo
    for (std::size_t i = 0; i < links.size(); ++i)
        for (std::size_t j = i + 2; j < links.size(); ++j)
            if (intersects(links[i], links[j])) return false;
    for (const Segment& l : links)
        for (const Segment& e : space.environment())
            if (intersects(l, e)) return false;
    return true;
}

/// Counts si->checkMotion() calls (OMPL's discrete validator otherwise).
class CountingMotionValidator : public ob::DiscreteMotionValidator {
  public:
    using ob::DiscreteMotionValidator::DiscreteMotionValidator;
    bool checkMotion(const ob::State* a, const ob::State* b) const override {
        ++count;
        return ob::DiscreteMotionValidator::checkMotion(a, b);
    }
    bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
        ++count;
        return ob::DiscreteMotionValidator::checkMotion(a, b, last);
    }
    mutable std::uint64_t count = 0;
};

/// The demo's query on @p ss's n-link chain: from the chain curled evenly (first joint 0, the others
/// pi / n) to the chain stretched out and turned almost half a turn (first joint pi - 0.001, the
/// others 0). Sets the space up first, as copyFromReals needs. Returns the start and the goal.
inline std::pair<ob::ScopedState<>, ob::ScopedState<>> setHornQuery(ompl::geometric::SimpleSetup& ss, unsigned n) {
    const ob::StateSpacePtr& space = ss.getStateSpace();
    ob::ScopedState<> start(space), goal(space);
    std::vector<double> sv(n, M_PI / n), gv(n, 0.0);
    sv[0] = 0.0;
    gv[0] = M_PI - 0.001;
    space->setup();
    space->copyFromReals(start.get(), sv);
    space->copyFromReals(goal.get(), gv);
    ss.setStartAndGoalStates(start, goal);
    return {start, goal};
}

}  // namespace horn_chain
