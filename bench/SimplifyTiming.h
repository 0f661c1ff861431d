#pragma once
// What bench/maze_simplify and bench/chain_simplify share: the returned path with a state at every
// lattice vertex again (what the planners returned before straight runs were merged), and a
// simplifier run timed in a child process under a cap.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <functional>
#include <string>

#include <ompl/geometric/PathGeometric.h>

#include "sensorplan/core/Angles.h"
#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/planners/JointSpaceMapping.h"

namespace bench {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

inline double seconds(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// @p path with each segment cut into pieces of @p lattice's spacing (the short way round on
/// continuous joints, as SO2 interpolates): a state at every lattice vertex it passes.
inline og::PathGeometric dense(const og::PathGeometric& path, const sensorplan::JointLattice& lattice) {
    const auto si = path.getSpaceInformation();
    const sensorplan::JointSpaceMapping mapping(si->getStateSpace());
    og::PathGeometric out(si);
    out.append(path.getState(0));
    ob::State* s = si->allocState();
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
        const Eigen::VectorXd a = mapping.toVector(path.getState(i)), b = mapping.toVector(path.getState(i + 1));
        double pieces = 1.0;
        for (int j = 0; j < mapping.dof(); ++j) {
            double d = std::abs(b[j] - a[j]);
            if (mapping.limits()[static_cast<std::size_t>(j)].continuous) d = std::min(d, sensorplan::kTwoPi - d);
            pieces = std::max(pieces, std::round(d / lattice.spacing(j)));
        }
        for (int k = 1; k < static_cast<int>(pieces); ++k) {
            si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), k / pieces, s);
            out.append(s);
        }
        out.append(path.getState(i + 1));
    }
    si->freeState(s);
    return out;
}

struct Timing {
    std::string seconds;  // or "> cap"
    std::size_t states = 0;
    bool valid = false;
};

/// Runs @p simplify on a copy of @p path in a child process, waiting at most @p cap seconds.
inline Timing timed(const og::PathGeometric& path, const std::function<void(og::PathGeometric&)>& simplify,
                    double cap) {
    int pipefd[2];
    if (pipe(pipefd) != 0) return {"pipe failed"};
    const pid_t child = fork();
    if (child == 0) {
        close(pipefd[0]);
        og::PathGeometric copy(path);
        const auto t0 = Clock::now();
        simplify(copy);
        char line[128];
        const int n =
            std::snprintf(line, sizeof line, "%.3f %zu %d", seconds(t0), copy.getStateCount(), copy.check() ? 1 : 0);
        if (write(pipefd[1], line, static_cast<std::size_t>(n)) < 0) _exit(2);
        _exit(0);
    }
    close(pipefd[1]);
    const auto t0 = Clock::now();
    int status = 0;
    while (waitpid(child, &status, WNOHANG) == 0) {
        if (seconds(t0) > cap) {
            kill(child, SIGKILL);
            waitpid(child, &status, 0);
            close(pipefd[0]);
            char capText[32];
            std::snprintf(capText, sizeof capText, "> %.0f", cap);
            return {capText};
        }
        usleep(10000);
    }
    char buf[128] = {0};
    const ssize_t n = read(pipefd[0], buf, sizeof buf - 1);
    close(pipefd[0]);
    if (n <= 0) return {"child failed"};
    double secs = 0;
    int valid = 0;
    Timing t;
    std::sscanf(buf, "%lf %zu %d", &secs, &t.states, &valid);
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", secs);
    t.seconds = text;
    t.valid = valid == 1;
    return t;
}

/// A timing as a table cell: seconds and whether the simplified path passed check(), or "> cap".
inline std::string cell(const Timing& t) {
    return t.states ? t.seconds + (t.valid ? " ok" : " BAD") : t.seconds;
}

}  // namespace bench
