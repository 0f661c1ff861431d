// GoalSet's flat group storage: groups keep their members and order, retire hands back the
// group, and a refused group leaves the set exactly as it was.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "sensorplan/search/GoalSet.h"

namespace sensorplan {
namespace {

std::vector<VertexId> active(const GoalSet& goals) {
    std::vector<VertexId> out;
    goals.forEachActiveGoal([&out](VertexId v) { out.push_back(v); });
    return out;
}

TEST(GoalSet, GroupsKeepTheirMembersThroughRetirement) {
    GoalSet goals;
    goals.reserveGoals(3);
    EXPECT_EQ(goals.addGoal(7), 0u);
    EXPECT_EQ(goals.addGroup({3, 9, 4}), 1u);
    EXPECT_EQ(goals.addGoal(1), 2u);
    EXPECT_EQ(goals.groupCount(), 3u);
    EXPECT_EQ(active(goals), (std::vector<VertexId>{7, 3, 9, 4, 1}));
    EXPECT_EQ(goals.activeGoals(), active(goals));
    EXPECT_EQ(goals.groupOf(9), 1u);
    EXPECT_EQ(goals.retire(4), (std::vector<VertexId>{3, 9, 4}));
    EXPECT_TRUE(goals.retire(3).empty());  // already retired
    EXPECT_FALSE(goals.isGoal(9));
    EXPECT_TRUE(goals.isGoal(7));
    EXPECT_EQ(active(goals), (std::vector<VertexId>{7, 1}));
    EXPECT_EQ(goals.activeGroupCount(), 2u);
}

TEST(GoalSet, ARefusedGroupLeavesTheSetAsItWas) {
    GoalSet goals;
    goals.addGoal(5);
    // 8 and 6 are new, 5 is taken: nothing of the group may stay behind.
    EXPECT_THROW(goals.addGroup({8, 6, 5}), std::invalid_argument);
    EXPECT_THROW(goals.addGroup({2, 2}), std::invalid_argument);  // a vertex twice in one group
    EXPECT_THROW(goals.addGoal(5), std::invalid_argument);
    EXPECT_EQ(goals.groupCount(), 1u);
    EXPECT_EQ(goals.groupOf(8), GoalSet::npos);
    EXPECT_EQ(goals.groupOf(6), GoalSet::npos);
    EXPECT_EQ(goals.groupOf(2), GoalSet::npos);
    EXPECT_EQ(goals.addGroup({8, 6}), 1u);  // now accepted, as the next group
    EXPECT_EQ(active(goals), (std::vector<VertexId>{5, 8, 6}));
}

}  // namespace
}  // namespace sensorplan
