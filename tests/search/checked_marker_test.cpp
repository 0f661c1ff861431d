// CheckedMarker, the oracle of every incremental mark read (tests/search/oracle_test.cpp): it
// catches a wrong answer when it checks every read, and also when it checks only a sample.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/detail/IncrementalMarker.h"

namespace sensorplan {
namespace {

/// A correct marker that, from its @p firstWrong-th read on, answers one too high on every
/// @p period-th read.
class WrongNowAndThen : public ScratchMarker {
  public:
    WrongNowAndThen(const Knowledge& k, const GoalSet& g, std::uint64_t firstWrong, std::uint64_t period)
        : ScratchMarker(k, g, MarkPolicy::AllVertices), firstWrong_(firstWrong), period_(period) {}
    std::optional<MarkedNeighbor> lowestNeighbor(VertexId v) override {
        auto n = ScratchMarker::lowestNeighbor(v);
        const std::uint64_t read = reads_++;
        if (n && read >= firstWrong_ && (read - firstWrong_) % period_ == 0) ++n->mark;
        return n;
    }

  private:
    std::uint64_t firstWrong_, period_, reads_ = 0;
};

struct Fixture {
    GridGraph grid{12, 12};
    Knowledge knowledge{grid};
    GoalSet goals;
    Fixture() { goals.addGoal(grid.id(11, 11)); }
};

/// Reads the lowest neighbour of vertex (@p i mod 144) @p reads times; the number of the read that
/// threw, or -1.
long long readUntilThrown(CheckedMarker& m, std::uint64_t reads) {
    for (std::uint64_t i = 0; i < reads; ++i) {
        try {
            m.lowestNeighbor(static_cast<VertexId>(i % 144));
        } catch (const std::logic_error&) {
            return static_cast<long long>(i);
        }
    }
    return -1;
}

TEST(CheckedMarker, EveryReadCheckedCatchesTheFirstWrongAnswer) {
    Fixture f;
    CheckedMarker m(std::make_unique<WrongNowAndThen>(f.knowledge, f.goals, 37, 1000));
    EXPECT_EQ(readUntilThrown(m, 1000), 37);
    EXPECT_EQ(m.checks(), 38u);
}

TEST(CheckedMarker, CorrectMarksPassAndTheSampleIsAboutOneReadInK) {
    Fixture f;
    CheckedMarker all(std::make_unique<ScratchMarker>(f.knowledge, f.goals, MarkPolicy::AllVertices));
    EXPECT_EQ(readUntilThrown(all, 2000), -1);
    EXPECT_EQ(all.checks(), 2000u);
    CheckedMarker some(std::make_unique<ScratchMarker>(f.knowledge, f.goals, MarkPolicy::AllVertices), 9);
    EXPECT_EQ(readUntilThrown(some, 9000), -1);
    EXPECT_EQ(some.reads(), 9000u);
    EXPECT_GT(some.checks(), 800u);
    EXPECT_LT(some.checks(), 1200u);
}

TEST(CheckedMarker, ASampleCatchesAWrongAnswerThatKeepsComingBack) {
    // Wrong on every 3rd read from read 100 on (a stride a check of every 3rd read could miss):
    // sampled one in 9, it is caught, and on the same read every time.
    Fixture f;
    CheckedMarker a(std::make_unique<WrongNowAndThen>(f.knowledge, f.goals, 100, 3), 9);
    const long long caught = readUntilThrown(a, 2000);
    EXPECT_GE(caught, 100);
    EXPECT_LT(caught, 400);
    CheckedMarker b(std::make_unique<WrongNowAndThen>(f.knowledge, f.goals, 100, 3), 9);
    EXPECT_EQ(readUntilThrown(b, 2000), caught);
}

}  // namespace
}  // namespace sensorplan
