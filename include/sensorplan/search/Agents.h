#pragma once
/// @file The sensor-based search agents of ch. 5: OSP, P-DFS and DFS without pruning.
#include <string>

#include "sensorplan/graph/Graph.h"
#include "sensorplan/search/Problem.h"
#include "sensorplan/search/SearchResult.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan {

enum class Algorithm {
    Osp,         ///< optimistic shortest path (ch. 5.4)
    Pdfs,        ///< pruned depth-first search (ch. 5.5)
    Dfs,         ///< depth-first search without pruning (the ch. 7.3 baseline)
    PdfsForget,  ///< P-DFS that forgets its tree whenever a goal is found (ch. 7.4.5, fig. 7-21)
    DStarLite,   ///< D* Lite (Koenig & Likhachev 2002), the incremental-search baseline of OSP (DStarLite.h)
};

/// OSP (ch. 5.4): move to the lowest marked neighbour, marks through all vertices; stop when no
/// neighbour is marked. Every edge it does not know is assumed open.
SearchResult runOsp(const Graph& graph, Sensor& sensor, Problem problem, const SearchOptions& options = {});

/// P-DFS (ch. 5.5): marks through unvisited vertices only; move to the lowest marked neighbour,
/// else back-step chronologically along the trunk to the first vertex with a marked neighbour,
/// else stop. Unmarked unvisited neighbours are pruned. The variant that forgets its visited tree
/// each time a goal is reached (fig. 7-21) is runSearch(Algorithm::PdfsForget, ...).
SearchResult runPdfs(const Graph& graph, Sensor& sensor, Problem problem, const SearchOptions& options = {});

/// DFS without pruning (ch. 7.3 baseline). Same heuristic as P-DFS: among unvisited neighbours
/// over live edges it tries the lowest marked first; unmarked unvisited neighbours (the branches
/// P-DFS prunes) are then tried in graph order. It backs up only when the current vertex has no
/// unvisited neighbour over a live edge, and stops when the root has none.
SearchResult runDfs(const Graph& graph, Sensor& sensor, Problem problem, const SearchOptions& options = {});

SearchResult runSearch(Algorithm algorithm, const Graph& graph, Sensor& sensor, Problem problem,
                       const SearchOptions& options = {});

const char* toString(Algorithm algorithm);

}  // namespace sensorplan
