// The pieces of a sharded sweep (issue 29): K/N parsing, how shards split trials and runs, and the
// ledger that records a shard's outcomes and replays a merge's. The commands end to end are
// tests/cli/Shards_test.cpp's.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "sensorplan/core/Shard.h"
#include "sensorplan/eval/Shards.h"

namespace {

using sensorplan::Shard;
using sensorplan::shardNamed;
using sensorplan::eval::TrialLedger;

GTEST_TEST(ShardNames, KOfNIsReadAndEverythingElseIsAReason) {
    const auto s = shardNamed("3/8");
    ASSERT_TRUE(s.value.has_value());
    EXPECT_EQ(s.value->index, 3u);
    EXPECT_EQ(s.value->count, 8u);
    EXPECT_TRUE(s.reason.empty());
    ASSERT_TRUE(shardNamed("0/1").value.has_value());
    ASSERT_TRUE(shardNamed("99999/100000").value.has_value());
    for (const char* bad : {"", "3", "/", "3/", "/8", "8/8", "9/8", "1/0", "-1/4", "1/-4", "a/b", "1.0/4", " 1/4",
                            "1/4 ", "1//4", "0/100001", "0/99999999999999999999"}) {
        SCOPED_TRACE(bad);
        const auto refused = shardNamed(bad);
        EXPECT_FALSE(refused.value.has_value());
        EXPECT_NE(refused.reason.find("expected K/N"), std::string::npos);
    }
}

GTEST_TEST(ShardSplits, EveryItemBelongsToExactlyOneShard) {
    for (std::size_t n : {0u, 1u, 5u, 31u, 200u, 1001u})
        for (std::size_t count : {1u, 2u, 3u, 4u, 7u, 16u}) {
            std::vector<int> owners(n, 0), blocks(n, 0);
            std::size_t shares = 0;
            for (std::size_t k = 0; k < count; ++k) {
                const Shard s{k, count};
                for (std::size_t i = 0; i < n; ++i) owners[i] += s.owns(i);
                shares += s.share(n);
                std::size_t owned = 0;
                for (std::size_t i = 0; i < n; ++i) owned += s.owns(i);
                EXPECT_EQ(s.share(n), owned) << n << " " << k << "/" << count;
                for (std::size_t i = s.blockBegin(n); i < s.blockEnd(n); ++i) ++blocks[i];
                EXPECT_LE(s.blockEnd(n) - s.blockBegin(n), n / count + 1);
                EXPECT_GE(s.blockEnd(n) - s.blockBegin(n), n / count);
            }
            EXPECT_EQ(shares, n);
            for (std::size_t i = 0; i < n; ++i) {
                EXPECT_EQ(owners[i], 1) << "trial " << i << " of " << n << " over " << count;
                EXPECT_EQ(blocks[i], 1) << "run " << i << " of " << n << " over " << count;
            }
        }
}

struct Outcome {
    double moves;
    bool reached;
};

GTEST_TEST(TrialLedgers, AShardRecordsItsTrialsOnlyAndAReplayChecksWhatItReplays) {
    std::vector<Outcome> all(7);
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = {10.0 * static_cast<double>(i) + 0.25, i % 2 == 0};
    TrialLedger ledger;
    ledger.record("7-10", all.size(), sizeof(Outcome), Shard{1, 3}, all.data());
    ASSERT_EQ(ledger.sets().size(), 1u);
    const TrialLedger::Set& set = ledger.sets()[0];
    EXPECT_EQ(set.data.size(), 2 * sizeof(Outcome));  // trials 1 and 4
    EXPECT_EQ(set.have, (std::vector<bool>{false, true, false, false, true, false, false}));
    EXPECT_THROW(ledger.replay("7-10", 7, sizeof(Outcome), all.data()), std::logic_error);  // it records

    TrialLedger::Set whole{"7-10", all.size(), sizeof(Outcome), {}, std::vector<bool>(all.size(), true)};
    const auto* bytes = reinterpret_cast<const unsigned char*>(all.data());
    whole.data.assign(bytes, bytes + all.size() * sizeof(Outcome));
    TrialLedger replay = TrialLedger::forReplay({whole, whole});
    std::vector<Outcome> back(all.size());
    replay.replay("7-10", all.size(), sizeof(Outcome), back.data());
    for (std::size_t i = 0; i < all.size(); ++i) {
        EXPECT_EQ(back[i].moves, all[i].moves);
        EXPECT_EQ(back[i].reached, all[i].reached);
    }
    EXPECT_FALSE(replay.replayedAll());
    EXPECT_THROW(replay.replay("7-11", all.size(), sizeof(Outcome), back.data()), std::logic_error);
    EXPECT_TRUE(replay.replayedAll());
    EXPECT_THROW(replay.replay("7-10", all.size(), sizeof(Outcome), back.data()), std::logic_error);  // no more sets
}

}  // namespace
