// The one name table of problem kinds: every output that names a problem (the JSON's "problem"
// fields, the summaries, the viewer's titles, the demo's tables) spells it through toString.
#include <gtest/gtest.h>

#include <string>

#include "sensorplan/search/Problem.h"

namespace sensorplan {
namespace {

// Setup: both kinds, and the problems the factories make. Expect the thesis's names, distinct,
// and each factory's problem of the kind its name says.
TEST(ProblemKind, NamesAreTheThesissOnes) {
    EXPECT_STREQ(toString(ProblemKind::FindGoal), "find-goal");
    EXPECT_STREQ(toString(ProblemKind::CoverGoal), "cover-goal");
    GoalSet goals;
    goals.addGoal(3);
    EXPECT_STREQ(toString(Problem::findGoal(0, goals).kind), "find-goal");
    EXPECT_STREQ(toString(Problem::coverGoal(0, goals).kind), "cover-goal");
}

}  // namespace
}  // namespace sensorplan
