// point2d_maze: OMPL's Point2DPlanning demo (/usr/share/ompl/demos/Point2DPlanning.cpp) on a maze,
// with sensorplan's planners beside RRTConnect. Debian does not ship the demo's floor.ppm, so the
// program first writes a PPM from a Moving AI map (each cell k x k pixels, free cells white) and then
// plans as the demo does: ompl::PPM loads the image, a RealVector(2) space spans the pixel
// coordinates [0, width] x [0, height], a state is valid when its pixel is light, and the validity
// checking resolution is one pixel (1 / maximum extent). Start and goal: the centres of the free
// cells in opposite corners.
//
// Acceptance criterion: OSP's path length (default `solution`, before simplification) within 1.5x
// of RRTConnect's median, with the lattice chosen as the README says (spacing about half the
// narrowest passage: corridors of 2 cells = 2k px, so spacing k px, 128/4 + 1 = 33 values per axis);
// PDFS is reported beside it, and OSP/PDFS at the default 16 steps (spacing 8.5 px: wider than the
// corridors, so "no path on this lattice" is the expected answer) and at 65 and 129 steps as
// information. Exit code 1 when the criterion fails or any planner returns an invalid path.
//
// Usage: point2d_maze [map|- (the installed maze-32-32-2.map)] [k=4] [ppm=maze.ppm] [rrt_runs=9]
#include <chrono>
#include <fstream>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/PPM.h>
#include <ompl/util/RandomNumbers.h>

#include <sensorplan/planners/OSP.h>
#include <sensorplan/planners/PDFS.h>

#include "common.h"

#ifndef SP_MAZE_MAP
#define SP_MAZE_MAP "maze-32-32-2.map"
#endif

using namespace ompl_user;

namespace {

struct Grid {
    int width = 0, height = 0;
    std::vector<std::string> rows;  // '.' free; Moving AI: . G S free, @ O T W blocked
    bool free(int col, int row) const {
        const char c = rows.at(static_cast<std::size_t>(row)).at(static_cast<std::size_t>(col));
        return c == '.' || c == 'G' || c == 'S';
    }
};

Grid readMovingAi(const std::string& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot open " + file);
    Grid g;
    std::string word;
    while (in >> word && word != "map") {
        if (word == "height")
            in >> g.height;
        else if (word == "width")
            in >> g.width;
        else if (word == "type")
            in >> word;
    }
    std::string line;
    std::getline(in, line);
    while (static_cast<int>(g.rows.size()) < g.height && std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (static_cast<int>(line.size()) < g.width) throw std::runtime_error("short map row in " + file);
        g.rows.push_back(line);
    }
    if (g.width <= 0 || static_cast<int>(g.rows.size()) != g.height) throw std::runtime_error("bad map " + file);
    return g;
}

/// Binary PPM (P6), each cell k x k pixels: free white, blocked black.
void writePpm(const Grid& g, int k, const std::string& file) {
    std::ofstream out(file, std::ios::binary);
    out << "P6\n" << g.width * k << " " << g.height * k << "\n255\n";
    for (int y = 0; y < g.height * k; ++y)
        for (int x = 0; x < g.width * k; ++x) {
            const char v = g.free(x / k, y / k) ? static_cast<char>(255) : 0;
            out.put(v).put(v).put(v);
        }
    if (!out) throw std::runtime_error("cannot write " + file);
}

/// The demo's Plane2DEnvironment, reduced to what this program needs.
class Plane2DEnvironment {
  public:
    explicit Plane2DEnvironment(const std::string& ppmFile) {
        ppm_.loadFile(ppmFile.c_str());
        auto space = std::make_shared<ob::RealVectorStateSpace>();
        space->addDimension(0.0, ppm_.getWidth());
        space->addDimension(0.0, ppm_.getHeight());
        maxWidth_ = static_cast<int>(ppm_.getWidth()) - 1;
        maxHeight_ = static_cast<int>(ppm_.getHeight()) - 1;
        ss_ = std::make_shared<og::SimpleSetup>(space);
        ss_->setStateValidityChecker([this](const ob::State* s) { return isStateValid(s); });
        space->setup();
        ss_->getSpaceInformation()->setStateValidityCheckingResolution(1.0 / space->getMaximumExtent());
    }
    og::SimpleSetup& setup() { return *ss_; }
    unsigned width() const { return ppm_.getWidth(); }
    unsigned height() const { return ppm_.getHeight(); }

  private:
    bool isStateValid(const ob::State* state) const {
        const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
        if (v[0] < 0.0 || v[1] < 0.0) return false;
        const int w = std::min(static_cast<int>(v[0]), maxWidth_);
        const int h = std::min(static_cast<int>(v[1]), maxHeight_);
        const ompl::PPM::Color& c = ppm_.getPixel(h, w);
        return c.red > 127 && c.green > 127 && c.blue > 127;
    }
    og::SimpleSetupPtr ss_;
    int maxWidth_ = 0, maxHeight_ = 0;
    ompl::PPM ppm_;
};

}  // namespace

int main(int argc, char** argv) {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string mapFile = argc > 1 && std::string(argv[1]) != "-" ? argv[1] : SP_MAZE_MAP;
    const int k = argc > 2 ? std::atoi(argv[2]) : 4;
    const std::string ppmFile = argc > 3 ? argv[3] : "maze.ppm";
    const int rrtRuns = argc > 4 ? std::atoi(argv[4]) : 9;
    ompl::RNG::setSeed(20240601);

    const Grid grid = readMovingAi(mapFile);
    writePpm(grid, k, ppmFile);
    Plane2DEnvironment env(ppmFile);
    og::SimpleSetup& ss = env.setup();
    auto si = ss.getSpaceInformation();

    // Start and goal: the free cells nearest to two opposite corners, at their pixel centres.
    auto cornerCell = [&](int c0, int r0, int dc, int dr) {
        for (int d = 0; d < grid.width + grid.height; ++d)
            for (int i = 0; i <= d; ++i) {
                const int c = c0 + dc * i, r = r0 + dr * (d - i);
                if (c >= 0 && c < grid.width && r >= 0 && r < grid.height && grid.free(c, r))
                    return std::make_pair(c, r);
            }
        throw std::runtime_error("no free cell");
    };
    const auto sc = cornerCell(0, 0, 1, 1);
    const auto gc = cornerCell(grid.width - 1, grid.height - 1, -1, -1);
    ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
    start[0] = (sc.first + 0.5) * k;
    start[1] = (sc.second + 0.5) * k;
    goal[0] = (gc.first + 0.5) * k;
    goal[1] = (gc.second + 0.5) * k;
    ss.setStartAndGoalStates(start, goal);
    ss.setup();
    std::cout << "map " << mapFile << " (" << grid.width << "x" << grid.height << " cells) -> " << ppmFile << " ("
              << env.width() << "x" << env.height() << " px, " << k << " px per cell); start (" << start[0] << ", "
              << start[1] << ") valid " << yesno(si->isValid(start.get())) << ", goal (" << goal[0] << ", " << goal[1]
              << ") valid " << yesno(si->isValid(goal.get())) << "\n";
    std::cout << "straight-line start-goal distance " << fmt(si->distance(start.get(), goal.get())) << " px\n\n";

    struct Row {
        std::string planner, setting;
        ob::PlannerStatus status;
        double secs;
        PathReport path;
        long long checks;
    };
    std::vector<Row> rows;
    auto run = [&](const ob::PlannerPtr& planner, const std::string& setting, double limit) {
        ss.setPlanner(planner);
        ss.getProblemDefinition()->clearSolutionPaths();
        ss.setup();
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = ss.solve(limit);
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        Row r{planner->getName(), setting, status, secs, {}, -1};
        if (status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
            r.path = checkPath(si, ss.getProblemDefinition());
        if (auto* sp = dynamic_cast<sensorplan::SensorBasedPlanner*>(planner.get()))
            r.checks = static_cast<long long>(sp->motionChecks());
        rows.push_back(r);
        return rows.back();
    };

    std::vector<double> rrtLengths;
    for (int i = 0; i < rrtRuns; ++i) {
        const Row& r = run(std::make_shared<og::RRTConnect>(si), "run " + std::to_string(i + 1), 10.0);
        if (r.status == ob::PlannerStatus::EXACT_SOLUTION) rrtLengths.push_back(r.path.length);
    }
    // The README's rule: lattice spacing about half the narrowest passage (corridors are 2 cells).
    const int ruleSteps = static_cast<int>(std::lround(std::max(env.width(), env.height()) / double(k))) + 1;
    auto withSteps = [](std::shared_ptr<sensorplan::SensorBasedPlanner> p, int steps) {
        p->setStepsPerJoint(steps);
        return p;
    };
    const Row osp = run(withSteps(std::make_shared<sensorplan::OSP>(si), ruleSteps),
                        "steps_per_joint " + std::to_string(ruleSteps) + " (README rule)", 30.0);
    const Row pdfs = run(withSteps(std::make_shared<sensorplan::PDFS>(si), ruleSteps),
                         "steps_per_joint " + std::to_string(ruleSteps) + " (README rule)", 30.0);
    run(std::make_shared<sensorplan::OSP>(si), "default (16)", 30.0);
    run(std::make_shared<sensorplan::PDFS>(si), "default (16)", 30.0);
    for (int steps : {65, 129}) {  // lattices on corners + centres (65), every k/4 px (129)
        for (int which = 0; which < 2; ++which) {
            std::shared_ptr<sensorplan::SensorBasedPlanner> p;
            if (which == 0)
                p = std::make_shared<sensorplan::OSP>(si);
            else
                p = std::make_shared<sensorplan::PDFS>(si);
            p->setStepsPerJoint(steps);
            run(p, "steps_per_joint " + std::to_string(steps), 30.0);
        }
    }

    bool invalid = false;
    Table t({"planner", "setting", "status", "time (s)", "path states", "path length (px)", "valid", "motion checks",
             "length / RRTConnect median"});
    const double rrtMedian = median(rrtLengths);
    for (const Row& r : rows) {
        const bool claimed = r.path.present;
        const bool ok = claimed && r.path.checkOk && r.path.badSegments == 0 && r.path.startOk && r.path.goalOk;
        if (claimed && !ok) invalid = true;
        t.add({r.planner, r.setting, statusName(r.status), fmt(r.secs, 3),
               claimed ? std::to_string(r.path.states) : "-", claimed ? fmt(r.path.length, 1) : "-",
               claimed ? (ok ? "yes" : "NO (INVALID)") : "-", r.checks < 0 ? "-" : std::to_string(r.checks),
               claimed && !std::isnan(rrtMedian) ? fmt(r.path.length / rrtMedian, 2) : "-"});
    }
    t.print();
    std::cout << "\nRRTConnect median path length " << fmt(rrtMedian, 1) << " px over " << rrtLengths.size() << " of "
              << rrtRuns << " runs solved (before simplification).\n";
    const bool ospSolved = osp.status == ob::PlannerStatus::EXACT_SOLUTION && osp.path.present;
    const double ratio = ospSolved ? osp.path.length / rrtMedian : std::nan("");
    const bool criterion = ospSolved && !std::isnan(rrtMedian) && ratio <= 1.5;
    std::cout << "criterion: OSP (README rule steps, default solution) length <= 1.5 x RRTConnect median: "
              << (ospSolved ? fmt(osp.path.length, 1) + " px = " + fmt(ratio, 2) + "x"
                            : std::string("OSP ") + statusName(osp.status))
              << " -> " << (criterion ? "MET" : "NOT MET") << "; PDFS "
              << (pdfs.path.present ? fmt(pdfs.path.length / rrtMedian, 2) + "x" : statusName(pdfs.status)) << "\n";
    if (invalid) std::cout << "FAILED: a planner returned an INVALID path\n";
    return criterion && !invalid ? 0 : 1;
}
