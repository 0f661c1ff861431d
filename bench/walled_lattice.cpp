// A goal walled in on a 6-joint lattice: every algorithm must prove it unreachable. The lattice
// has 16 steps per joint (16^6 = 16.8 M vertices, held implicitly); the goal sits at indices
// (10, ..., 10) inside a blocked shell (every vertex at L-infinity distance 1 from it, 3^6 - 1 =
// 728 vertices), the start at (0, ..., 0). Under the freespace assumption the agent must close
// every edge into the shell by trying it. Prints per algorithm and marking: the verdict, moves,
// failed moves, marks, plan seconds (the run's own clock, sensor excluded), the bytes the
// knowledge holds and the process's peak RSS growth.
//
//   build/bin/walled_lattice [steps=16] [algorithms=osp,pdfs,dstar-lite] [markings=focused,incremental]
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/MarkingKind.h"
#include "sensorplan/search/Sensor.h"

namespace {

using namespace sensorplan;

constexpr int kJoints = 6;
constexpr int kGoalIndex = 10;

/// The true world: a vertex is blocked when it lies on the shell around the goal.
class ShellSensor : public Sensor {
  public:
    explicit ShellSensor(const JointLattice& lattice) : lattice_(lattice) {}
    bool tryMove(VertexId, VertexId to) override { return !onShell(to); }
    bool onShell(VertexId v) const {
        int far = 0;
        for (int i : lattice_.indices(v)) {
            const int d = std::abs(i - kGoalIndex);
            if (d > 1) return false;
            far = std::max(far, d);
        }
        return far == 1;
    }

  private:
    const JointLattice& lattice_;
};

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, ',');) out.push_back(item);
    return out;
}

Algorithm algorithmNamed(const std::string& name) {
    for (Algorithm a : {Algorithm::Osp, Algorithm::Pdfs, Algorithm::Dfs, Algorithm::DStarLite})
        if (name == toString(a)) return a;
    std::fprintf(stderr, "walled_lattice: unknown algorithm '%s' (osp, pdfs, dfs, dstar-lite)\n", name.c_str());
    std::exit(2);
}

MarkingKind markingNamed(const std::string& name) {
    const Parsed<MarkingKind> kind = parseMarkingKind(name);
    if (kind) return *kind.value;
    std::fprintf(stderr, "walled_lattice: %s\n", kind.reason.c_str());
    std::exit(2);
}

long peakRssKb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

}  // namespace

int main(int argc, char** argv) {
    const int steps = argc > 1 ? std::atoi(argv[1]) : 16;
    const auto algorithms = split(argc > 2 ? argv[2] : "osp,pdfs,dstar-lite");
    const auto markings = split(argc > 3 ? argv[3] : "focused,incremental");
    if (steps < kGoalIndex + 2) {
        std::fprintf(stderr, "walled_lattice: steps must be at least %d (got %d)\n", kGoalIndex + 2, steps);
        return 2;
    }
    const JointLattice lattice(std::vector<JointLimits>(kJoints, JointLimits::bounded(-3.0, 3.0)), steps);
    const VertexId start = lattice.id(std::vector<int>(kJoints, 0));
    const VertexId goal = lattice.id(std::vector<int>(kJoints, kGoalIndex));
    std::printf("6-joint lattice, %d steps per joint (%llu vertices), goal %s walled in by 728 vertices\n\n", steps,
                static_cast<unsigned long long>(lattice.idBound()), lattice.describe(goal).c_str());
    std::printf(
        "| algorithm | marking | verdict | moves | failed moves | marks | plan s | knowledge MB | "
        "peak RSS growth MB |\n|---|---|---|---|---|---|---|---|---|\n");
    int status = 0;
    for (const std::string& name : algorithms) {
        const Algorithm alg = algorithmNamed(name);
        const bool marks = alg != Algorithm::DStarLite;
        for (const std::string& marking : marks ? markings : std::vector<std::string>{"-"}) {
            const long before = peakRssKb();
            ShellSensor sensor(lattice);
            GoalSet goals;
            goals.addGoal(goal);
            Knowledge knowledge(lattice);
            SearchOptions o;
            if (marks) o.marking = markingNamed(marking);
            o.knowledge = &knowledge;
            const SearchResult r = runSearch(alg, lattice, sensor, Problem::findGoal(start, goals), o);
            const char* verdict = r.reached ? "REACHED (wrong)" : r.unreachable ? "proved unreachable" : "undecided";
            if (!r.unreachable || r.reached) status = 1;
            std::printf("| %s | %s | %s | %llu | %llu | %llu | %.3f | %.1f | %.1f |\n", toString(alg), marking.c_str(),
                        verdict, static_cast<unsigned long long>(r.moves),
                        static_cast<unsigned long long>(r.failedMoves), static_cast<unsigned long long>(r.marks),
                        r.planSeconds, static_cast<double>(knowledge.bytes()) / 1e6,
                        static_cast<double>(peakRssKb() - before) / 1024.0);
            std::fflush(stdout);
        }
    }
    std::printf(
        "\n(peak RSS growth: how far the process's peak rose during the run; runs after the first reuse"
        " memory freed by earlier ones, so read the first row of a kind as its cost)\n");
    return status;
}
