#pragma once
/// @file Per-vertex storage that costs nothing for vertices never touched on huge implicit graphs.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>
#include <vector>

#include "sensorplan/core/Types.h"
#include "sensorplan/graph/Graph.h"
#include "sensorplan/search/HugePageAllocator.h"
#include "sensorplan/search/PrefaultPages.h"

namespace sensorplan {

/// How the hashed form of a VertexMap grows.
enum class HashGrowth {
    /// Into a second table of twice the size, kMigrateSlots old slots a set(): no pause, but both
    /// tables are held until the move ends (the default: its forEach order feeds PlannerData).
    Migrating,
    /// In place: one array of slots (key and value side by side) remapped to twice its size
    /// (growZeroedHugePageArray: its pages move, none is copied) and rehashed there in one pass,
    /// so no second table is ever held, at the price of a pause proportional to the table (a
    /// streaming pass: 4-5 ms per million slots of the new table here, 16 ms for 2^22; the
    /// 15-link horn's last growth, to 2^19, is 1% of OSP's run). Each get() reads one slot array,
    /// not a key array and then a value array.
    InPlace,
};

/// How a VertexMap may store its values.
enum class VertexStorage {
    DenseWhenSmall,  ///< dense up to kDenseLimit ids, hashed above
    Hashed,          ///< hashed whatever the id bound
    Dense,           ///< dense whatever the id bound (ids known to be dense: a grid's)
};

/// Maps vertices to values with a default for untouched vertices. Dense (an array by id) when
/// the id bound is small, hashed otherwise, so a 6-DOF lattice with 32 steps per joint (2^30 ids)
/// stores only what the search touched.
///
/// Both forms live in flat arrays from allocateZeroedHugePageArray: memory that reads as zero
/// until written, so allocating even a large array takes no time proportional to its size and
/// untouched pages cost no memory. Zero therefore has to mean "default": the dense form stores an
/// integral value XOR the default (a non-integral T whose default is not all zero bytes is filled
/// once at construction), and the hashed form stores key v + 1, 0 marking a free slot.
///
/// The hashed form is an open-addressing table (linear probing, Fibonacci hashing, load factor at
/// most 3/4, no erasure: entries are only set or all cleared). By default (HashGrowth::Migrating)
/// it grows without a pause: when full it allocates a table twice the size and from then on every
/// set() moves the entries of the next kMigrateSlots slots of the old table, so no operation does
/// more than a bounded amount of work (the old table is gone long before the new one fills; get()
/// looks in both meanwhile). A rehash-everything growth took 1.6 s on a planner with a time limit
/// of 8 s. HashGrowth::InPlace trades that for holding one table only (see there).
template <class T, HashGrowth Growth = HashGrowth::Migrating>
class VertexMap {
    static_assert(std::is_trivially_copyable<T>::value, "VertexMap stores plain values");

  public:
    /// Id bounds up to this many entries are stored densely.
    static constexpr std::uint64_t kDenseLimit = std::uint64_t{1} << 24;
    /// Old-table slots a set() migrates while the hashed form grows (any value >= 2 keeps the new
    /// table from filling before the old one is empty).
    static constexpr std::size_t kMigrateSlots = 8;
    /// Hash tables below this many bytes (keys and values) are populated when allocated (prefaultPages).
    static constexpr std::size_t kPrefaultBelow = std::size_t{4} << 20;
    /// The dense form's array, when its default is not all zero bytes (filled whole at construction,
    /// so every page is written anyway), gets huge pages from this many bytes on. Why: on this
    /// project's virtual machines a 4 KiB page fault costs about 10 us, a 2 MiB one about 150: the
    /// 888 KiB FocusedMarker table of an SE2 lattice of 55,488 ids took 2.2 ms of a 6 ms OSP solve.
    /// (A table whose default is zero is written where the search goes only: rounded up to 2 MiB it
    /// would cost resident memory for pages never touched.)
    static constexpr std::size_t kFilledHugeFrom = std::size_t{64} << 10;

    /// A table for every id of @p graph, hashed when its ids are scattered (Graph::scatteredIds()).
    /// A grid (Graph::gridGeometry(), at most 2^26 ids, every one a cell a coverage run visits) is
    /// dense whatever its size: hashed, an 8192^2 grid cost 40 bytes per cell for the knowledge's
    /// records and 24 for the marks (keys, load factor, doubling), dense 12 and 4.
    VertexMap(const Graph& graph, T defaultValue)
        : VertexMap(graph.idBound(), defaultValue,
                    graph.gridGeometry() != nullptr ? VertexStorage::Dense
                    : graph.scatteredIds()          ? VertexStorage::Hashed
                                                    : VertexStorage::DenseWhenSmall) {}
    VertexMap(std::uint64_t idBound, T defaultValue, VertexStorage storage = VertexStorage::DenseWhenSmall)
        : dense_(storage == VertexStorage::Dense ||
                 (storage == VertexStorage::DenseWhenSmall && idBound <= kDenseLimit)),
          default_(defaultValue) {
        if (!dense_) return;
        const bool fill = !zeroMeansDefault();
        dense_values_ = Array<T>(static_cast<std::size_t>(idBound), fill ? kFilledHugeFrom : kHugePageBytes);
        if (fill) std::fill(dense_values_.data, dense_values_.data + dense_values_.size, default_);
    }

    T get(VertexId v) const {
        if (dense_) return decode(dense_values_.data[static_cast<std::size_t>(v)]);
        const VertexId key = v + 1;
        if constexpr (Growth == HashGrowth::InPlace) {
            const std::size_t i = slots_.find(key);
            return i != npos ? slots_.slot(i).value : default_;
        }
        std::size_t i = cur_.find(key);
        if (i != npos) return cur_.values.data[i];
        if (old_.capacity() != 0 && (i = old_.find(key)) != npos) return old_.values.data[i];
        return default_;
    }

    void set(VertexId v, T value) {
        if (dense_) {
            dense_values_.data[static_cast<std::size_t>(v)] = encode(value);
            return;
        }
        setHashed(v, value);
    }

    /// Resets every vertex to the default value (the hashed form gives its tables back).
    void clear() {
        if (dense_) {
            if (zeroMeansDefault())
                dense_values_.zero();
            else
                std::fill(dense_values_.data, dense_values_.data + dense_values_.size, default_);
        } else {
            slots_ = SlotTable();
            cur_ = Table();
            old_ = Table();
            size_ = 0;
            migrated_ = 0;
        }
    }

    /// Calls @p fn(v, value) for every vertex the map stores: in the dense form every id whose
    /// value is not the default, in id order; in the hashed form every vertex ever set since the
    /// last clear() (set back to the default or not), in table order. Each vertex once.
    template <class Fn>
    void forEach(Fn&& fn) const {
        if (dense_) {
            for (std::size_t i = 0; i < dense_values_.size; ++i) {
                const T value = decode(dense_values_.data[i]);
                if (!sameBytes(value, default_)) fn(static_cast<VertexId>(i), value);
            }
            return;
        }
        for (std::size_t i = 0; i < slots_.capacity(); ++i)
            if (slots_.keyAt(i) != 0) fn(slots_.keyAt(i) - 1, slots_.slot(i).value);
        for (std::size_t i = 0; i < cur_.capacity(); ++i)
            if (cur_.keys.data[i] != 0) fn(cur_.keys.data[i] - 1, cur_.values.data[i]);
        for (std::size_t i = migrated_; i < old_.capacity(); ++i)
            if (old_.keys.data[i] != 0 && cur_.find(old_.keys.data[i]) == npos)
                fn(old_.keys.data[i] - 1, old_.values.data[i]);
    }

    /// Applies @p fn(T&) to the value of every vertex forEach() would visit, and, in the dense
    /// form, to no other (a whole-map update without a set() per vertex).
    template <class Fn>
    void updateEach(Fn&& fn) {
        if (dense_) {
            for (std::size_t i = 0; i < dense_values_.size; ++i) {
                T value = decode(dense_values_.data[i]);
                if (sameBytes(value, default_)) continue;
                fn(value);
                dense_values_.data[i] = encode(value);
            }
            return;
        }
        for (std::size_t i = 0; i < slots_.capacity(); ++i)
            if (slots_.keyAt(i) != 0) fn(slots_.slot(i).value);
        for (std::size_t i = 0; i < cur_.capacity(); ++i)
            if (cur_.keys.data[i] != 0) fn(cur_.values.data[i]);
        for (std::size_t i = migrated_; i < old_.capacity(); ++i)
            if (old_.keys.data[i] != 0) fn(old_.values.data[i]);  // a copy in cur_ (if any) was updated above
    }

    bool dense() const { return dense_; }
    /// Vertices stored by the hashed form (0 for the dense form).
    std::size_t storedCount() const { return Growth == HashGrowth::InPlace ? slots_.count : size_; }
    /// True while the hashed form is moving entries into a larger table.
    bool growing() const { return old_.capacity() != 0; }
    /// Bytes of the arrays the map holds (allocated; pages never written are not resident).
    std::size_t bytes() const {
        if (dense_) return dense_values_.size * sizeof(T);
        return (cur_.capacity() + old_.capacity()) * (sizeof(VertexId) + sizeof(T)) + slots_.capacity() * sizeof(Slot);
    }

  private:
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);

    /// A zero-initialised array (allocateZeroedHugePageArray, huge pages from @p hugeFrom bytes);
    /// moves, copies deeply.
    template <class U>
    struct Array {
        U* data = nullptr;
        std::size_t size = 0;
        std::size_t hugeFrom = kHugePageBytes;
        Array() = default;
        explicit Array(std::size_t n, std::size_t huge = kHugePageBytes)
            : data(n ? static_cast<U*>(allocateZeroedHugePageArray(n * sizeof(U), huge)) : nullptr),
              size(n),
              hugeFrom(huge) {}
        Array(const Array& o) : Array(o.size, o.hugeFrom) {
            if (size) std::memcpy(static_cast<void*>(data), o.data, size * sizeof(U));
        }
        Array(Array&& o) noexcept
            : data(std::exchange(o.data, nullptr)), size(std::exchange(o.size, 0)), hugeFrom(o.hugeFrom) {}
        Array& operator=(Array o) noexcept {
            std::swap(data, o.data);
            std::swap(size, o.size);
            std::swap(hugeFrom, o.hugeFrom);
            return *this;
        }
        ~Array() { freeZeroedHugePageArray(data, size * sizeof(U), hugeFrom); }
        void zero() { zeroHugePageArray(data, size * sizeof(U), hugeFrom); }
    };

    struct Table {
        Array<VertexId> keys;  // v + 1; 0 = free
        Array<T> values;
        std::size_t count = 0;
        std::size_t mask = 0;
        unsigned shift = 64;  // 64 - log2(capacity)

        Table() = default;
        explicit Table(std::size_t capacity) : keys(capacity), values(capacity), mask(capacity - 1) {
            for (std::size_t c = capacity; c > 1; c >>= 1) --shift;
            // Every page is written soon (entries spread over the whole table): small-page arrays
            // are populated at once. (From 2 MiB up the arrays get huge pages, a fault per 2 MiB,
            // and populating them would be the pause proportional to the size that growing by
            // steps avoids.)
            if (capacity * (sizeof(VertexId) + sizeof(T)) < kPrefaultBelow) {
                prefaultPages(keys.data, capacity * sizeof(VertexId));
                prefaultPages(values.data, capacity * sizeof(T));
            }
        }
        std::size_t capacity() const { return keys.size; }
        /// The slot holding @p key or the free slot where it would go; npos for an empty table.
        std::size_t probe(VertexId key) const {
            if (keys.size == 0) return npos;
            // Fibonacci hashing: the high bits of the product spread lattice ids (regular strides) evenly.
            std::size_t i = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift);
            while (keys.data[i] != key && keys.data[i] != 0) i = (i + 1) & mask;
            return i;
        }
        std::size_t find(VertexId key) const {
            const std::size_t i = probe(key);
            return i != npos && keys.data[i] == key ? i : npos;
        }
    };

    /// HashGrowth::InPlace's slot: key v + 1 (0 = free) in two halves, so that a value of 4-byte
    /// alignment follows it unpadded (a 12-byte value: 20-byte slots, not 24).
    struct Slot {
        std::uint32_t keyLow, keyHigh;
        T value;
    };

    /// HashGrowth::InPlace's table: one array of slots, linear probing from the high bits of a
    /// Fibonacci hash. Doubling adds one bit to the home of every key, h -> 2h or 2h + 1, so the
    /// order of homes is kept, and rehashing from the top slot down puts every entry into the part
    /// already passed (above it) except the few whose home is at most their old slot: the first
    /// cluster (which may hold entries wrapped from the end), entries displaced by as much as their
    /// home, and entries whose probe would wrap. Those wait in spill, then go in as plain inserts.
    struct SlotTable {
        Slot* slots = nullptr;
        std::size_t count = 0;
        std::size_t mask = 0;
        unsigned shift = 64;  // 64 - log2(capacity)
        std::vector<Slot> spill;

        SlotTable() = default;
        SlotTable(const SlotTable& o) : count(o.count), mask(o.mask), shift(o.shift) {
            if (o.slots == nullptr) return;
            slots = static_cast<Slot*>(allocateZeroedHugePageArray(o.capacity() * sizeof(Slot)));
            std::memcpy(static_cast<void*>(slots), o.slots, o.capacity() * sizeof(Slot));
        }
        SlotTable(SlotTable&& o) noexcept { swap(o); }
        SlotTable& operator=(SlotTable o) noexcept {
            swap(o);
            return *this;
        }
        ~SlotTable() { freeZeroedHugePageArray(slots, capacity() * sizeof(Slot)); }
        void swap(SlotTable& o) noexcept {
            std::swap(slots, o.slots);
            std::swap(count, o.count);
            std::swap(mask, o.mask);
            std::swap(shift, o.shift);
        }

        std::size_t capacity() const { return slots == nullptr ? 0 : mask + 1; }
        Slot& slot(std::size_t i) const { return slots[i]; }
        VertexId keyAt(std::size_t i) const { return VertexId{slots[i].keyHigh} << 32 | slots[i].keyLow; }
        void setKey(std::size_t i, VertexId key) {
            slots[i].keyLow = static_cast<std::uint32_t>(key);
            slots[i].keyHigh = static_cast<std::uint32_t>(key >> 32);
        }
        std::size_t home(VertexId key) const {
            return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift);
        }
        /// The slot holding @p key or the free slot where it would go; npos for an empty table.
        std::size_t probe(VertexId key) const {
            if (slots == nullptr) return npos;
            std::size_t i = home(key);
            for (VertexId k; (k = keyAt(i)) != key && k != 0;) i = (i + 1) & mask;
            return i;
        }
        std::size_t find(VertexId key) const {
            const std::size_t i = probe(key);
            return i != npos && keyAt(i) == key ? i : npos;
        }

        /// Doubles the table (16 slots when empty) and rehashes it in place.
        void grow() {
            const std::size_t old = capacity(), capacity = std::max<std::size_t>(16, 2 * old);
            slots = static_cast<Slot*>(growZeroedHugePageArray(slots, old * sizeof(Slot), capacity * sizeof(Slot)));
            if (capacity * sizeof(Slot) < kPrefaultBelow) prefaultPages(slots + old, (capacity - old) * sizeof(Slot));
            mask = capacity - 1;
            shift = 64;
            for (std::size_t c = capacity; c > 1; c >>= 1) --shift;
            if (old == 0) return;
            spill.clear();
            std::size_t first = 0;  // the first cluster: [0, first)
            for (; keyAt(first) != 0; ++first) spill.push_back(take(first));
            for (std::size_t p = old; p-- > first;) {
                if (keyAt(p) == 0) continue;
                const Slot e = take(p);
                std::size_t i = home(keyAt(e));
                if (i > p)
                    while (i < capacity && keyAt(i) != 0) ++i;
                if (i <= p || i == capacity) {
                    spill.push_back(e);
                } else {
                    slots[i] = e;
                }
            }
            for (const Slot& e : spill) slots[probe(keyAt(e))] = e;
        }
        static VertexId keyAt(const Slot& e) { return VertexId{e.keyHigh} << 32 | e.keyLow; }
        /// Empties slot @p i, returning what it held.
        Slot take(std::size_t i) {
            const Slot e = slots[i];
            setKey(i, 0);
            return e;
        }
    };

    static bool sameBytes(const T& a, const T& b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }
    bool zeroMeansDefault() const {
        if (std::is_integral<T>::value) return true;
        T zero;
        std::memset(static_cast<void*>(&zero), 0, sizeof(T));
        return sameBytes(zero, default_);
    }
    T encode(T value) const {
        if constexpr (std::is_integral<T>::value)
            return static_cast<T>(value ^ default_);
        else
            return value;
    }
    T decode(T stored) const { return encode(stored); }

    /// set() on the hashed form; kept out of line so that set() on the dense form, one store,
    /// inlines into the markers' loops (with this body inlined into it, set() was a call).
    [[gnu::noinline]] void setHashed(VertexId v, T value) {
        if constexpr (Growth == HashGrowth::InPlace) {
            const VertexId key = v + 1;
            std::size_t i = slots_.probe(key);
            if (i == npos || slots_.keyAt(i) == 0) {  // a vertex new to the table
                if (4 * (slots_.count + 1) > 3 * slots_.capacity()) {
                    slots_.grow();
                    i = slots_.probe(key);
                }
                slots_.setKey(i, key);
                ++slots_.count;
            }
            slots_.slot(i).value = value;
            return;
        }
        if (old_.capacity() != 0) migrateStep();
        const VertexId key = v + 1;
        std::size_t i = cur_.probe(key);
        if (i == npos || cur_.keys.data[i] == 0) {  // a vertex new to the current table
            if (4 * (cur_.count + 1) > 3 * cur_.capacity()) {
                startGrowth();
                i = cur_.probe(key);
            }
            if (old_.capacity() == 0 || old_.find(key) == npos) ++size_;
            cur_.keys.data[i] = key;
            ++cur_.count;
        }
        cur_.values.data[i] = value;
    }

    void startGrowth() {
        if (old_.capacity() != 0)  // cannot happen with kMigrateSlots >= 2; kept as a guarantee
            while (old_.capacity() != 0) migrateStep();
        const std::size_t capacity = std::max<std::size_t>(16, 2 * cur_.capacity());
        old_ = std::move(cur_);
        cur_ = Table(capacity);
        migrated_ = 0;
        if (old_.count == 0) old_ = Table();
    }

    void migrateStep() {
        const std::size_t end = std::min(old_.capacity(), migrated_ + kMigrateSlots);
        for (; migrated_ < end; ++migrated_) {
            const VertexId key = old_.keys.data[migrated_];
            if (key == 0) continue;
            const std::size_t i = cur_.probe(key);
            if (cur_.keys.data[i] == key) continue;  // set since the growth began: the newer value
            cur_.keys.data[i] = key;
            cur_.values.data[i] = old_.values.data[migrated_];
            ++cur_.count;
        }
        if (migrated_ == old_.capacity()) {
            old_ = Table();
            migrated_ = 0;
        }
    }

    bool dense_;
    T default_;
    Array<T> dense_values_;     // dense only: encode(value) by id
    SlotTable slots_;           // hashed, HashGrowth::InPlace only
    Table cur_;                 // hashed only: where sets go
    Table old_;                 // hashed only, while growing: the table being emptied into cur_
    std::size_t migrated_ = 0;  // old_ slots below this have been moved
    std::size_t size_ = 0;      // distinct vertices stored (hashed)
};

}  // namespace sensorplan
