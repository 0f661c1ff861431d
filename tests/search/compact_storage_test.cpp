// The compact storage of issue 25's "a few bytes per cell": IdVector (4-byte ids in blocks, 8 from
// the first id past 32 bits) reads like the std::vector it replaces, and GoalSet's compact form
// (groups of one vertex in rising id order, kept as bits) answers every query as the general form
// does, also after a group that does not fit it moves the set to the general form.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "sensorplan/search/GoalSet.h"
#include "sensorplan/search/IdVector.h"

namespace sensorplan {
namespace {

TEST(IdVector, ReadsLikeAVectorAcrossBlocksAndWidening) {
    IdVector ids;
    std::vector<VertexId> ref;
    std::mt19937_64 rng(5);
    for (std::size_t i = 0; i < 3 * IdVector::kBlock + 17; ++i) {
        const VertexId v = rng() % 1000000;
        ids.push_back(v);
        ref.push_back(v);
    }
    EXPECT_EQ(ids, ref);
    for (int i = 0; i < 1000; ++i) {  // pops across a block boundary, then pushes again
        ids.pop_back();
        ref.pop_back();
    }
    ids.push_back(42);
    ref.push_back(42);
    EXPECT_EQ(ids, ref);
    EXPECT_EQ(ids.back(), 42u);
    ids.push_back(std::uint64_t{1} << 40);  // past 32 bits: every entry moves to 64 bits
    ref.push_back(std::uint64_t{1} << 40);
    EXPECT_EQ(ids, ref);
    EXPECT_EQ(std::vector<VertexId>(ids), ref);
    EXPECT_EQ(ids.at(3), ref.at(3));
    EXPECT_THROW(ids.at(ids.size()), std::out_of_range);
    ids.set(1, 7);
    ids.truncate(2);
    EXPECT_EQ(ids, (std::vector<VertexId>{ref[0], 7}));
    ids.clear();
    EXPECT_TRUE(ids.empty());
    EXPECT_EQ(ids.bytes(), 0u);
}

TEST(GoalSet, TheCompactFormAnswersAsTheGeneralOne) {
    // compact: single goals in rising order; general: the same goals, forced there by a first
    // group of two that is retired at once (it takes group 0 in both, as the compact set's
    // move to the general form keeps the groups' numbers).
    std::mt19937 rng(3);
    GoalSet compact, general;
    std::vector<VertexId> goals;
    for (VertexId v = 0; v < 5000; ++v)
        if (rng() % 3 != 0) goals.push_back(v);
    for (VertexId v : goals) compact.addGoal(v);
    general.addGroup({goals[0], goals[1]});
    general.retire(goals[0]);
    for (std::size_t i = 2; i < goals.size(); ++i) general.addGoal(goals[i]);
    // Align the compact one: retire its first two singles (group 0, 1) against general's group 0.
    compact.retire(goals[0]);
    compact.retire(goals[1]);
    ASSERT_EQ(compact.activeGoals(), general.activeGoals());
    for (int k = 0; k < 2000; ++k) {
        const VertexId v = rng() % 5000;
        const bool was = compact.isGoal(v);
        ASSERT_EQ(was, general.isGoal(v)) << v;
        const std::vector<VertexId> gone = compact.retire(v);
        ASSERT_EQ(gone, general.retire(v)) << v;
        ASSERT_EQ(gone.empty(), !was);
    }
    ASSERT_EQ(compact.activeGroupCount(), general.activeGroupCount());
    ASSERT_EQ(compact.activeGoals(), general.activeGoals());

    // A group that does not fit (two vertices) moves the compact set to the general form with
    // nothing lost: the same goals, groups, numbers and order.
    GoalSet moved;
    for (VertexId v : goals) moved.addGoal(v);
    moved.retire(goals[10]);
    const std::size_t g = moved.addGroup({6001, 6000});
    EXPECT_EQ(g, goals.size());
    std::vector<VertexId> want;
    for (std::size_t i = 0; i < goals.size(); ++i) {
        ASSERT_EQ(moved.groupOf(goals[i]), i);
        ASSERT_EQ(moved.isGoal(goals[i]), i != 10);
        if (i != 10) want.push_back(goals[i]);
    }
    want.push_back(6001);
    want.push_back(6000);
    EXPECT_EQ(moved.activeGoals(), want);
    EXPECT_EQ(moved.groupCount(), goals.size() + 1);
    EXPECT_EQ(moved.activeGroupCount(), goals.size());
    EXPECT_FALSE(moved.isGoal(goals[10] + 1 == goals[11] ? 5000 : goals[10] + 1));
    EXPECT_THROW(moved.addGoal(goals[5]), std::invalid_argument);  // a duplicate is still refused
    EXPECT_EQ(moved.retire(6000), (std::vector<VertexId>{6001, 6000}));
    EXPECT_EQ(moved.activeGroupCount(), goals.size() - 1);
}

TEST(GoalSet, SparseIdsUseTheGeneralForm) {
    // One goal far out (a lattice's id): the compact form would need a bit per id below it.
    GoalSet goals;
    goals.addGoal(std::uint64_t{1} << 40);
    goals.addGoal((std::uint64_t{1} << 40) + 3);
    EXPECT_TRUE(goals.isGoal(std::uint64_t{1} << 40));
    EXPECT_EQ(goals.groupOf((std::uint64_t{1} << 40) + 3), 1u);
    EXPECT_FALSE(goals.isGoal(3));
}

}  // namespace
}  // namespace sensorplan
