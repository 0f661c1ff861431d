// The figure catalogue: every figure of ch. 7 that `sensorplan reproduce` makes, with the values
// the thesis reports for it. The experiments read their thesis values from here, nowhere else.
#include "sensorplan/eval/Experiments.h"

namespace sensorplan::eval {

const std::string& FigureInfo::thesisValue(const std::string& quantity) const {
    static const std::string none;
    for (const ThesisValue& v : thesis)
        if (v.quantity == quantity) return v.text;
    return none;
}

const std::vector<FigureInfo>& figureCatalogue() {
    static const std::vector<FigureInfo> all = {
        {"7-1",
         "marking reduction, incremental vs from scratch",
         1000,
         "1000 find-goal problems on each of 10x10, 20x20, 30x30, 40x40, 60x60 grids; OSP and P-DFS; the "
         "\"on-average factor\" = the mean of per-search factors scratch / incremental marks",
         {{"100 vertices", "~20x", std::array<double, 2>{100, 20}},
          {"3600 vertices", "~200x", std::array<double, 2>{3600, 200}}}},
        {"7-2",
         "marks, OSP vs P-DFS (incremental marking)",
         1000,
         "the problems of fig. 7-1",
         {{"", "~1 (about the same)", {}}}},
        {"7-3",
         "P-DFS vs DFS without pruning",
         750,
         "750 find-goal problems, 20x20, random cut edges; \"X% better\" normalised by the better algorithm, "
         "as in 7-10 .. 7-23",
         {{"", "~40%", {}}}},
        {"7-4", "OSP vs DFS without pruning", 750, "the problems of fig. 7-3", {{"", "~45%", {}}}},
        {"7-6", "an efficient OSP exploration", 1000, "first 10x10 problem where OSP beats P-DFS clearly", {}},
        {"7-7", "an inefficient P-DFS exploration", 1000, "the problem of fig. 7-6", {}},
        {"7-8", "an efficient P-DFS exploration", 1000, "first 10x10 problem where P-DFS beats OSP clearly", {}},
        {"7-9", "an inefficient OSP exploration", 1000, "the problem of fig. 7-8", {}},
        {"7-10",
         "OSP vs P-DFS, 10x10 grid",
         1000,
         "1000 find-goal problems, 10x10, random cut edges",
         {{"", "3.97%", {}}}},
        {"7-11",
         "OSP vs P-DFS, 20x20 grid",
         1000,
         "1000 find-goal problems, 20x20, small obstacles (each cuts one edge; ch. 7.4.2 names no obstacle model, "
         "7.4.3 calls its small-obstacle results consistent with these): the generator of fig. 7-15",
         {{"", "5.23%", {}}}},
        {"7-12",
         "OSP vs P-DFS, 30x30 grid",
         1000,
         "1000 find-goal problems, 30x30, random cut edges",
         {{"", "5.66%", {}}}},
        {"7-15",
         "OSP vs P-DFS, small obstacles",
         1000,
         "1000 find-goal problems, 20x20, small obstacles, each cuts one edge (fig. 7-13): the generator of fig. "
         "7-11 (the same experiment in the thesis's text), an independent sample",
         {{"", "5.01%", {}}}},
        {"7-16",
         "OSP vs P-DFS, big obstacles",
         1000,
         "1000 find-goal problems, 20x20, blocked rectangles",
         {{"", "5.77%", {}}}},
        {"7-17",
         "OSP vs P-DFS against the density of feasible paths",
         1000,
         "1000 find-goal problems, 20x20, random cut edges; density = R_opt / R_act",
         {{"", "4.89%", {}}, {"slope", "> 0 (P-DFS gains at low density)", {}}}},
        {"7-18",
         "coverage, OSP vs P-DFS, 10x10",
         1000,
         "1000 cover-goal problems, 10x10, random cut edges",
         {{"", "12.40%", {}}}},
        {"7-19",
         "coverage, OSP vs P-DFS, 20x20",
         1000,
         "1000 cover-goal problems, 20x20, random cut edges",
         {{"", "15.49%", {}}}},
        {"7-20",
         "coverage, OSP vs P-DFS, 30x30",
         1000,
         "1000 cover-goal problems, 30x30, random cut edges",
         {{"", "16.31%", {}}}},
        {"7-21",
         "coverage, OSP vs P-DFS forgetting its tree at each goal",
         1000,
         "1000 cover-goal problems, 20x20, random cut edges",
         {{"", "1.78%", {}}}},
        {"7-22",
         "2-link arm find-goal, OSP vs P-DFS",
         1000,
         "1000 find-goal problems on the 2-link arm's sheet graph, random disc obstacles",
         {{"", "5.87%", {}}}},
        {"7-23",
         "2-link arm coverage, OSP vs P-DFS",
         1000,
         "1000 cover-goal problems on the 2-link arm's sheet graph, random disc obstacles; thesis value 14.3%: "
         "ch. 7.4.6 says \"14.3% for Fig 7-19, while it was 15.49% for Fig. 7-23\", but 15.49% is 7-19's value "
         "in ch. 7.4.5, so the sentence swapped the figures and 14.3% is 7-23's",
         {{"", "14.3%", {}}}},
    };
    return all;
}

const FigureInfo* findFigure(const std::string& id) {
    for (const FigureInfo& f : figureCatalogue())
        if (f.id == id) return &f;
    return nullptr;
}

}  // namespace sensorplan::eval
