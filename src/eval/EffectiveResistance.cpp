#include "sensorplan/eval/EffectiveResistance.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <limits>
#include <stdexcept>
#include <string>

namespace sensorplan::eval {

double effectiveResistance(const ResistorNetwork& network, std::size_t source, const std::vector<std::size_t>& grounds,
                           ResistanceSolver solver) {
    const std::size_t n = network.nodeCount;
    const auto check = [n](std::size_t v, const char* what) {
        if (v >= n)
            throw std::invalid_argument(std::string("effectiveResistance: ") + what + " " + std::to_string(v) +
                                        " is not a node (the network has " + std::to_string(n) + ")");
    };
    check(source, "source");
    if (grounds.empty()) throw std::invalid_argument("effectiveResistance: no grounded node");
    std::vector<char> grounded(n, 0);
    for (std::size_t g : grounds) {
        check(g, "ground");
        grounded[g] = 1;
    }
    for (const auto& [a, b] : network.resistors) {
        check(a, "resistor end");
        check(b, "resistor end");
    }
    if (grounded[source]) return 0.0;

    std::vector<std::vector<std::size_t>> adjacency(n);
    for (const auto& [a, b] : network.resistors)
        if (a != b) {
            adjacency[a].push_back(b);
            adjacency[b].push_back(a);
        }

    // The source's component, walking through ungrounded nodes only: the unknown voltages. A
    // grounded node ends the walk (everything behind it is at 0 V or carries no current).
    constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    std::vector<std::size_t> index(n, kNone), unknowns{source};
    index[source] = 0;
    bool reachesGround = false;
    for (std::size_t i = 0; i < unknowns.size(); ++i)
        for (std::size_t w : adjacency[unknowns[i]]) {
            if (grounded[w]) {
                reachesGround = true;
            } else if (index[w] == kNone) {
                index[w] = unknowns.size();
                unknowns.push_back(w);
            }
        }
    if (!reachesGround) return std::numeric_limits<double>::infinity();

    const auto m = static_cast<Eigen::Index>(unknowns.size());
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(unknowns.size() * 5);
    for (std::size_t i = 0; i < unknowns.size(); ++i) {
        const auto row = static_cast<Eigen::Index>(i);
        double degree = 0.0;
        for (std::size_t w : adjacency[unknowns[i]]) {
            degree += 1.0;
            if (!grounded[w]) entries.emplace_back(row, static_cast<Eigen::Index>(index[w]), -1.0);
        }
        entries.emplace_back(row, row, degree);
    }
    Eigen::SparseMatrix<double> laplacian(m, m);
    laplacian.setFromTriplets(entries.begin(), entries.end());  // duplicates (parallel resistors) add up
    Eigen::VectorXd current = Eigen::VectorXd::Zero(m);
    current(0) = 1.0;

    Eigen::VectorXd voltage;
    if (solver == ResistanceSolver::SimplicialLDLT) {
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(laplacian);
        if (ldlt.info() != Eigen::Success)
            throw std::invalid_argument("effectiveResistance: LDLT factorisation failed");
        voltage = ldlt.solve(current);
    } else {
        Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
        cg.setTolerance(1e-12);
        cg.setMaxIterations(std::max<Eigen::Index>(10 * m, 1000));
        cg.compute(laplacian);
        voltage = cg.solve(current);
        if (cg.info() != Eigen::Success)
            throw std::invalid_argument("effectiveResistance: conjugate gradient did not converge");
    }
    return voltage(0);
}

ResistorNetwork gridNetwork(const GridGraph& grid, GridEdges edges) {
    const bool actual = edges == GridEdges::Actual;
    ResistorNetwork network;
    network.nodeCount = static_cast<std::size_t>(grid.idBound());
    for (int y = 0; y < grid.height(); ++y)
        for (int x = 0; x < grid.width(); ++x) {
            const VertexId v = grid.id(x, y);
            if (x + 1 < grid.width() && (!actual || grid.passable(v, grid.id(x + 1, y))))
                network.resistors.emplace_back(v, grid.id(x + 1, y));
            if (y + 1 < grid.height() && (!actual || grid.passable(v, grid.id(x, y + 1))))
                network.resistors.emplace_back(v, grid.id(x, y + 1));
        }
    return network;
}

double feasiblePathDensity(const GridGraph& grid, VertexId start, const std::vector<VertexId>& goals,
                           ResistanceSolver solver) {
    const std::vector<std::size_t> grounds(goals.begin(), goals.end());
    const double optimistic = effectiveResistance(gridNetwork(grid, GridEdges::Assumed), start, grounds, solver);
    const double actual = effectiveResistance(gridNetwork(grid, GridEdges::Actual), start, grounds, solver);
    if (actual == std::numeric_limits<double>::infinity()) return 0.0;
    return actual > 0.0 ? optimistic / actual : 1.0;
}

}  // namespace sensorplan::eval
