// StackBucketQueue (the focused marker's queue on lattices) against a plain reference: a list of
// (slot, order pushed, item) triples, the lowest slot first and the last pushed first inside a slot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <random>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "sensorplan/search/detail/StackBucketQueue.h"

namespace sensorplan {
namespace {

struct Ref {
    std::uint32_t slot = 0;
    std::uint64_t pushed = 0;  // when it was pushed: larger is nearer the slot's top
    StackBucketQueue::Item item;
};

bool before(const Ref& a, const Ref& b) {
    return a.slot != b.slot ? a.slot < b.slot : a.pushed > b.pushed;
}

TEST(StackBucketQueue, AgreesWithAReferenceThroughPushesPopsAndCompactions) {
    std::mt19937_64 rng(7);
    for (int round = 0; round < 20; ++round) {
        StackBucketQueue q;
        std::vector<Ref> ref;
        std::uint64_t clock = 0;
        // Slots near each other (ties, stacks of several blocks) in some rounds, spread over 2^20
        // (far apart bitmap words) in others.
        const std::uint32_t spread = round % 2 == 0 ? 6 : (1u << 20);
        std::uniform_int_distribution<std::uint32_t> slotOf(0, spread);
        for (int op = 0; op < 4000; ++op) {
            const unsigned kind = rng() % 20;
            if (ref.empty() || kind < 10) {
                const std::uint32_t s = slotOf(rng);
                const StackBucketQueue::Item item{static_cast<VertexId>(op), static_cast<std::uint32_t>(rng()), op};
                q.push(s, item);
                ref.push_back({s, ++clock, item});
            } else if (kind < 19) {  // pop the top, or re-push it higher (the marker's re-key)
                const auto best = std::min_element(ref.begin(), ref.end(), before);
                ASSERT_EQ(q.top().vertex, best->item.vertex);
                const StackBucketQueue::Item item = q.top();
                q.pop();
                if (kind < 15) {
                    ref.erase(best);
                } else {
                    best->slot += 1 + static_cast<std::uint32_t>(rng() % 5000);
                    best->pushed = ++clock;
                    q.push(best->slot, item);
                }
            } else {  // drop a random third, the others keep their order
                const std::uint64_t salt = rng();
                auto keep = [salt](const StackBucketQueue::Item& item) { return (item.vertex * 31 + salt) % 3 != 0; };
                q.compact(keep);
                ref.erase(std::remove_if(ref.begin(), ref.end(), [&](const Ref& r) { return !keep(r.item); }),
                          ref.end());
            }
            ASSERT_EQ(q.size(), ref.size());
            ASSERT_EQ(q.empty(), ref.empty());
            if (ref.empty()) continue;
            const auto best = std::min_element(ref.begin(), ref.end(), before);
            ASSERT_EQ(q.topSlot(), best->slot) << "round " << round << " op " << op;
            ASSERT_EQ(q.top().vertex, best->item.vertex) << "round " << round << " op " << op;
            ASSERT_EQ(q.top().tag, best->item.tag);
            ASSERT_EQ(q.top().stamp, best->item.stamp);
        }
        std::size_t seen = 0;
        q.forEach([&](std::uint32_t slot, const StackBucketQueue::Item& item) {
            ++seen;
            const auto it = std::find_if(ref.begin(), ref.end(), [&](const Ref& r) {
                return r.item.vertex == item.vertex && r.item.stamp == item.stamp;
            });
            ASSERT_NE(it, ref.end());
            EXPECT_EQ(it->slot, slot);
        });
        EXPECT_EQ(seen, ref.size());
        q.clear();
        EXPECT_TRUE(q.empty());
        EXPECT_EQ(q.size(), 0u);
        q.push(3, {1, 0, 0});  // usable after clear
        EXPECT_EQ(q.top().vertex, 1u);
        EXPECT_EQ(q.topSlot(), 3u);
    }
}

/// popRekeyed()'s contract, item by item with top(), pop() and push().
bool rekeyByHand(StackBucketQueue& q, const std::function<std::uint32_t(StackBucketQueue::Item&)>& rekey,
                 StackBucketQueue::Item& out, std::size_t most) {
    const std::uint32_t s = q.topSlot();
    for (std::size_t moved = 0;;) {
        StackBucketQueue::Item item = q.top();
        const std::uint32_t to = rekey(item);
        q.pop();
        if (to <= s) {
            out = item;
            return true;
        }
        q.push(to, item);
        if (++moved >= most || q.topSlot() != s) return false;
    }
}

std::vector<std::tuple<std::uint32_t, VertexId, std::int32_t, std::uint32_t>> contents(const StackBucketQueue& q) {
    std::vector<std::tuple<std::uint32_t, VertexId, std::int32_t, std::uint32_t>> all;
    q.forEach([&](std::uint32_t slot, const StackBucketQueue::Item& item) {
        all.emplace_back(slot, item.vertex, item.stamp, item.tag);
    });
    std::sort(all.begin(), all.end());
    return all;
}

TEST(StackBucketQueue, PopRekeyedDoesWhatPopAndPushWouldItemByItem) {
    std::mt19937_64 rng(3);
    for (int round = 0; round < 30; ++round) {
        StackBucketQueue fast, slow;
        int calls = 0;
        // Most items move up 1-600 slots, one in five stays (is popped); tags hold their slots.
        const auto rekey = [&](StackBucketQueue::Item& item) -> std::uint32_t {
            if (++calls == 500) throw std::runtime_error("interrupted");  // (the marker's poll())
            const std::uint32_t slot = item.tag;
            if (item.vertex % 5 == 0) return slot;
            const std::uint32_t to = slot + 1 + static_cast<std::uint32_t>(item.vertex * 7919 % 600);
            item.tag = to;
            item.vertex = item.vertex * 3 + 1;
            return to;
        };
        for (int op = 0; op < 3000; ++op) {
            if (fast.empty() || rng() % 3 == 0) {
                const std::uint32_t s = static_cast<std::uint32_t>(rng() % (round % 2 ? 8 : 300));
                const StackBucketQueue::Item item{static_cast<VertexId>(rng() % 100000), s, op};
                fast.push(s, item);
                slow.push(s, item);
                continue;
            }
            const std::size_t most = rng() % 4 == 0 ? 1 + rng() % 3 : ~std::size_t{0};
            StackBucketQueue::Item a{}, b{};
            bool gotA = false, gotB = false, threwA = false, threwB = false;
            const int before = calls;
            try {
                gotA = fast.popRekeyed(rekey, a, most);
            } catch (const std::runtime_error&) {
                threwA = true;
            }
            const int callsA = calls - before;
            calls = before;
            try {
                gotB = rekeyByHand(slow, rekey, b, most);
            } catch (const std::runtime_error&) {
                threwB = true;
            }
            ASSERT_EQ(calls - before, callsA) << "round " << round << " op " << op;
            ASSERT_EQ(threwA, threwB);
            ASSERT_EQ(gotA, gotB) << "round " << round << " op " << op;
            if (gotA) {
                ASSERT_EQ(a.vertex, b.vertex);
                ASSERT_EQ(a.stamp, b.stamp);
            }
            ASSERT_EQ(fast.size(), slow.size());
            if (!fast.empty()) {
                ASSERT_EQ(fast.topSlot(), slow.topSlot());
                ASSERT_EQ(fast.top().stamp, slow.top().stamp);
            }
        }
        ASSERT_EQ(contents(fast), contents(slow)) << "round " << round;
        while (!fast.empty()) {  // the same LIFO order inside every slot
            ASSERT_EQ(fast.topSlot(), slow.topSlot());
            ASSERT_EQ(fast.top().stamp, slow.top().stamp);
            fast.pop();
            slow.pop();
        }
        EXPECT_TRUE(slow.empty());
    }
}

TEST(StackBucketQueue, StacksSpanBlocksAndFarSlots) {
    StackBucketQueue q;
    q.push(5, {10, 0, 1});
    q.push(5, {11, 0, 2});
    EXPECT_EQ(q.top().vertex, 11u);  // LIFO inside a slot
    q.pop();
    EXPECT_EQ(q.top().vertex, 10u);
    q.push(100000, {12, 7, 3});  // far above: another bitmap word and summary word
    q.pop();
    EXPECT_EQ(q.topSlot(), 100000u);
    EXPECT_EQ(q.top().tag, 7u);
    q.pop();
    EXPECT_TRUE(q.empty());
    // One slot holding many blocks' worth, popped back in reverse order, twice (blocks reused).
    for (int pass = 0; pass < 2; ++pass) {
        for (std::uint32_t i = 0; i < 1000; ++i) q.push(9, {i, 0, static_cast<std::int32_t>(i)});
        q.push(8, {5000, 0, 0});
        EXPECT_EQ(q.size(), 1001u);
        EXPECT_EQ(q.top().vertex, 5000u);
        q.pop();
        q.compact([](const StackBucketQueue::Item& item) { return item.vertex % 2 == 0; });
        EXPECT_EQ(q.size(), 500u);
        for (std::uint32_t i = 1000; i-- > 0;) {
            if (i % 2 != 0) continue;
            ASSERT_EQ(q.topSlot(), 9u);
            ASSERT_EQ(q.top().vertex, i);
            q.pop();
        }
        EXPECT_TRUE(q.empty());
    }
    EXPECT_THROW(q.push(std::uint32_t{1} << 31, {14, 0, 5}), std::length_error);
}

}  // namespace
}  // namespace sensorplan

namespace sensorplan {
namespace {

/// The lanes (the focused marker's key generations): separate queues over one pool, merged by
/// splicing, popRekeyed() bounded above the lowest slot and re-queueing into another lane; checked
/// against a reference per lane through pushes, pops, re-keys, merges and compactions.
TEST(StackBucketQueue, LanesAreSeparateQueuesThatMergeAndRekeyIntoEachOther) {
    std::mt19937_64 rng(11);
    constexpr std::size_t kLanes = 4;
    for (int round = 0; round < 12; ++round) {
        StackBucketQueue q;
        q.setLanes(kLanes);
        ASSERT_EQ(q.lanes(), kLanes);
        std::vector<std::vector<Ref>> ref(kLanes);
        std::uint64_t clock = 0;
        const std::uint32_t spread = round % 2 == 0 ? 5 : 3000;
        for (int op = 0; op < 3000; ++op) {
            const std::size_t lane = rng() % kLanes;
            const unsigned kind = rng() % 20;
            if (ref[lane].empty() || kind < 9) {
                const auto s = static_cast<std::uint32_t>(rng() % (spread + 1));
                const StackBucketQueue::Item item{static_cast<VertexId>(op), 0, op};
                q.push(s, item, lane);
                ref[lane].push_back({s, ++clock, item});
            } else if (kind < 12) {
                const auto best = std::min_element(ref[lane].begin(), ref[lane].end(), before);
                ASSERT_EQ(q.top(lane).vertex, best->item.vertex);
                q.pop(lane);
                ref[lane].erase(best);
            } else if (kind < 18) {  // the marker's re-key from a lane bounded at slot + offset into another
                const std::size_t into = rng() % kLanes;
                const std::uint32_t s = q.topSlot(lane), bound = s + 2 * static_cast<std::uint32_t>(rng() % 3);
                const auto rekey = [&](StackBucketQueue::Item& item) -> std::uint32_t {
                    return item.vertex % 4 == 0 ? bound : bound + 1 + static_cast<std::uint32_t>(item.vertex % 7);
                };
                StackBucketQueue::Item out{};
                const bool got = q.popRekeyed(rekey, out, ~std::size_t{0}, lane, bound, into);
                // By hand: the lowest slot's items from the top; moved ones into `into`.
                bool gotRef = false;
                StackBucketQueue::Item outRef{};
                while (!ref[lane].empty()) {
                    const auto best = std::min_element(ref[lane].begin(), ref[lane].end(), before);
                    if (best->slot != s) break;
                    StackBucketQueue::Item item = best->item;
                    const std::uint32_t to = rekey(item);
                    ref[lane].erase(best);
                    if (to <= bound) {
                        gotRef = true;
                        outRef = item;
                        break;
                    }
                    ref[into].push_back({to, ++clock, item});
                }
                ASSERT_EQ(got, gotRef) << "round " << round << " op " << op;
                if (got) {
                    ASSERT_EQ(out.vertex, outRef.vertex);
                }
            } else if (kind < 19) {  // merge: the spliced lane's items come first inside each slot
                const std::size_t into = rng() % kLanes;
                q.mergeLane(lane, into);
                if (into != lane) {
                    std::vector<Ref> moved = ref[lane];
                    ref[lane].clear();
                    std::sort(moved.begin(), moved.end(),
                              [](const Ref& a, const Ref& b) { return a.pushed < b.pushed; });
                    for (Ref& r : moved) r.pushed = ++clock;  // (above every item there, in their order)
                    ref[into].insert(ref[into].end(), moved.begin(), moved.end());
                }
            } else {
                const std::uint64_t salt = rng();
                auto keep = [salt](const StackBucketQueue::Item& item) { return (item.vertex * 31 + salt) % 3 != 0; };
                q.compact(keep);
                for (auto& r : ref)
                    r.erase(std::remove_if(r.begin(), r.end(), [&](const Ref& x) { return !keep(x.item); }), r.end());
            }
            std::size_t total = 0;
            for (std::size_t l = 0; l < kLanes; ++l) {
                total += ref[l].size();
                ASSERT_EQ(q.laneSize(l), ref[l].size()) << "round " << round << " op " << op << " lane " << l;
                if (ref[l].empty()) continue;
                const auto best = std::min_element(ref[l].begin(), ref[l].end(), before);
                ASSERT_EQ(q.topSlot(l), best->slot) << "round " << round << " op " << op << " lane " << l;
                ASSERT_EQ(q.top(l).vertex, best->item.vertex) << "round " << round << " op " << op << " lane " << l;
            }
            ASSERT_EQ(q.size(), total);
        }
        std::size_t seen = 0;
        q.forEachInLanes([&](std::size_t lane, std::uint32_t slot, const StackBucketQueue::Item& item) {
            ++seen;
            const auto it = std::find_if(ref[lane].begin(), ref[lane].end(),
                                         [&](const Ref& r) { return r.item.stamp == item.stamp; });
            ASSERT_NE(it, ref[lane].end());
            EXPECT_EQ(it->slot, slot);
        });
        EXPECT_EQ(seen, q.size());
        q.clear();
        EXPECT_TRUE(q.empty());
        for (std::size_t l = 0; l < kLanes; ++l) EXPECT_EQ(q.laneSize(l), 0u);
    }
}

}  // namespace
}  // namespace sensorplan
