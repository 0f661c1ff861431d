// BucketQueue (the focused marker's queue) against a plain reference: a list of (slot, vertex,
// order linked) triples, the lowest slot first and the last linked first inside a slot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <stdexcept>
#include <vector>

#include "sensorplan/search/detail/BucketQueue.h"

namespace sensorplan {
namespace {

struct Ref {
    std::uint32_t slot = 0;
    std::uint64_t linked = 0;  // when it was last linked: larger is nearer the slot's front
};

TEST(BucketQueue, AgreesWithAReferenceThroughRandomInsertMoveAndErase) {
    std::mt19937_64 rng(7);
    for (int round = 0; round < 20; ++round) {
        BucketQueue q;
        std::map<BucketQueue::Handle, Ref> ref;
        std::uint64_t clock = 0;
        // Slots near each other (ties) in some rounds, spread over 2^20 (far apart words) in others.
        const std::uint32_t spread = round % 2 == 0 ? 40 : (1u << 20);
        std::uniform_int_distribution<std::uint32_t> slotOf(0, spread);
        for (int op = 0; op < 4000; ++op) {
            const unsigned kind = rng() % 10;
            if (ref.empty() || kind < 4) {
                const std::uint32_t s = slotOf(rng);
                const BucketQueue::Handle h = q.insert(static_cast<VertexId>(op), s);
                ASSERT_EQ(ref.count(h), 0u) << "handle " << h << " handed out twice";
                ref[h] = {s, ++clock};
                ASSERT_EQ(q.vertex(h), static_cast<VertexId>(op));
            } else {
                auto it = ref.begin();
                std::advance(it, static_cast<long>(rng() % ref.size()));
                if (kind < 7) {
                    const std::uint32_t s = slotOf(rng);
                    q.move(it->first, s);
                    it->second = {s, ++clock};
                } else if (kind < 9) {
                    q.erase(it->first);
                    ref.erase(it);
                } else {  // pop the top
                    const BucketQueue::Handle top = q.top();
                    q.erase(top);
                    ref.erase(top);
                }
            }
            ASSERT_EQ(q.size(), ref.size());
            ASSERT_EQ(q.empty(), ref.empty());
            if (ref.empty()) continue;
            const auto best = std::min_element(ref.begin(), ref.end(), [](const auto& a, const auto& b) {
                return a.second.slot != b.second.slot ? a.second.slot < b.second.slot
                                                      : a.second.linked > b.second.linked;
            });
            ASSERT_EQ(q.topSlot(), best->second.slot) << "round " << round << " op " << op;
            ASSERT_EQ(q.top(), best->first) << "round " << round << " op " << op;
            ASSERT_EQ(q.slot(best->first), best->second.slot);
        }
        std::size_t seen = 0;
        q.forEach([&](BucketQueue::Handle h) {
            ++seen;
            ASSERT_EQ(ref.count(h), 1u);
            ASSERT_EQ(q.slot(h), ref[h].slot);
        });
        EXPECT_EQ(seen, ref.size());
        q.clear();
        EXPECT_TRUE(q.empty());
        EXPECT_EQ(q.size(), 0u);
        const BucketQueue::Handle h = q.insert(1, 3);  // usable after clear
        EXPECT_EQ(q.top(), h);
        EXPECT_EQ(q.topSlot(), 3u);
    }
}

TEST(BucketQueue, OrdersTheLowestSlotBySubThenLastLinked) {
    // Random slots and subs (the focused marker's key and heuristic) against a model of the rule:
    // the top is an entry of the lowest slot; when that slot is the refined one, the lowest sub,
    // the last linked among equals; the lowest slot becomes the refined one when the refined one
    // is empty; a lower slot arriving while the refined one still holds entries is served LIFO.
    std::mt19937_64 rng(11);
    struct SubRef {
        std::uint32_t slot = 0, sub = 0;
        std::uint64_t linked = 0;
    };
    for (int round = 0; round < 20; ++round) {
        BucketQueue q;
        std::map<BucketQueue::Handle, SubRef> ref;
        std::uint64_t clock = 0;
        std::uniform_int_distribution<std::uint32_t> slotOf(0, round % 2 == 0 ? 6 : 300);
        std::uniform_int_distribution<std::uint32_t> subOf(0, round % 3 == 0 ? 3 : 100000);  // (clamped to kMaxSub)
        auto clamp = [](std::uint32_t sub) { return std::min(sub, BucketQueue::kMaxSub); };
        std::int64_t refined = -1;  // the model's refined slot
        int servedLifo = 0, servedBySub = 0;
        for (int op = 0; op < 3000; ++op) {
            const unsigned kind = rng() % 10;
            if (ref.empty() || kind < 4) {
                const std::uint32_t slot = slotOf(rng), sub = subOf(rng);
                const BucketQueue::Handle h = q.insert(static_cast<VertexId>(op), slot, 0, sub);
                ref[h] = {slot, clamp(sub), ++clock};
            } else {
                auto it = ref.begin();
                std::advance(it, static_cast<long>(rng() % ref.size()));
                if (kind < 6) {
                    const std::uint32_t slot = slotOf(rng), sub = subOf(rng);
                    q.move(it->first, slot, sub);
                    it->second = {slot, clamp(sub), ++clock};
                } else if (kind < 7) {  // keeps its sub
                    const std::uint32_t slot = slotOf(rng);
                    q.move(it->first, slot);
                    it->second.slot = slot;
                    it->second.linked = ++clock;
                } else if (kind < 8) {
                    q.erase(it->first);
                    ref.erase(it);
                } else {
                    const BucketQueue::Handle top = q.top();
                    q.erase(top);
                    ref.erase(top);
                }
            }
            ASSERT_EQ(q.size(), ref.size());
            if (ref.empty()) continue;
            std::uint32_t lowest = UINT32_MAX;
            bool refinedHolds = false;
            for (const auto& [h, r] : ref) {
                lowest = std::min(lowest, r.slot);
                refinedHolds = refinedHolds || static_cast<std::int64_t>(r.slot) == refined;
            }
            if (static_cast<std::int64_t>(lowest) != refined && !refinedHolds) refined = lowest;
            const bool bySub = static_cast<std::int64_t>(lowest) == refined;
            (bySub ? servedBySub : servedLifo) += 1;
            const auto best = std::min_element(ref.begin(), ref.end(), [bySub](const auto& a, const auto& b) {
                if (a.second.slot != b.second.slot) return a.second.slot < b.second.slot;
                if (bySub && a.second.sub != b.second.sub) return a.second.sub < b.second.sub;
                return a.second.linked > b.second.linked;
            });
            ASSERT_EQ(q.topSlot(), best->second.slot) << "round " << round << " op " << op;
            ASSERT_EQ(q.top(), best->first) << "round " << round << " op " << op;
            ASSERT_EQ(q.sub(best->first), best->second.sub);
        }
        std::size_t seen = 0;
        q.forEach([&](BucketQueue::Handle h) {
            ++seen;
            ASSERT_EQ(q.slot(h), ref.at(h).slot);
        });
        EXPECT_EQ(seen, ref.size());
        EXPECT_GT(servedBySub, 10) << "round " << round;
        EXPECT_GT(servedLifo, 0) << "round " << round;  // both paths taken
    }
}

TEST(BucketQueue, ALowestSlotTooLargeToRefineIsServedLastLinkedFirst) {
    // kRefineLimit + 1 entries in one slot with falling subs: refining would put the last sub
    // (the lowest) first; a slot that large is served LIFO instead, and a small one by sub again.
    BucketQueue q;
    const std::size_t n = BucketQueue::kRefineLimit + 1;
    for (std::size_t i = 0; i < n; ++i) q.insert(static_cast<VertexId>(i), 5, 0, static_cast<std::uint32_t>(n - i));
    const BucketQueue::Handle last = q.insert(999999, 5, 0, 60000);  // linked last, a high sub
    EXPECT_EQ(q.top(), last);
    q.erase(last);
    EXPECT_EQ(q.vertex(q.top()), n - 1);  // still LIFO: the last of the others
    const BucketQueue::Handle a = q.insert(7, 3, 0, 9), b = q.insert(8, 3, 0, 2);
    q.insert(9, 3, 0, 4);
    EXPECT_EQ(q.top(), b);  // slot 3, small: by sub
    q.erase(b);
    EXPECT_EQ(q.vertex(q.top()), 9u);
    (void)a;
}

TEST(BucketQueue, FreedEntriesAreReused) {
    BucketQueue q;
    const BucketQueue::Handle a = q.insert(10, 5);
    const BucketQueue::Handle b = q.insert(11, 5);
    EXPECT_EQ(q.top(), b);  // LIFO inside a slot
    q.erase(b);
    EXPECT_EQ(q.top(), a);
    EXPECT_EQ(q.insert(12, 9), b);  // the freed entry, not a new one
    q.move(a, 100000);
    EXPECT_EQ(q.topSlot(), 9u);
    q.erase(b);
    EXPECT_EQ(q.topSlot(), 100000u);
    EXPECT_EQ(q.vertex(q.top()), 10u);
    const BucketQueue::Handle c = q.insert(13, 7, 42);  // the caller's tag travels with the entry
    EXPECT_EQ(q.tag(c), 42u);
    q.move(c, 8);
    EXPECT_EQ(q.tag(c), 42u);
    q.setTag(c, 43);
    EXPECT_EQ(q.tag(c), 43u);
    EXPECT_EQ(q.slot(c), 8u);
}

}  // namespace
}  // namespace sensorplan
