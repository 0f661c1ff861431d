#pragma once
/// @file Sweeps past one machine: `reproduce --shard K/N` runs the K-th of N disjoint slices of every
/// problem set's trials and records their outcomes; `reproduce --merge` replays the recorded outcomes
/// through the same experiments, so that the merged tables, standard errors and plots are those of
/// one unsharded run, to the byte (docs/CLUSTERS.md).
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "sensorplan/core/Shard.h"

namespace sensorplan::eval {

using sensorplan::Shard;

/// The outcomes of a run's trials, problem set by problem set in the order the experiments draw
/// them (the order is fixed by the figures, the trial count and the code, never by the threads).
/// Recording: every set's outcomes of the configured shard. Replaying: every set whole, read back
/// from the shards, in place of running the trials.
class TrialLedger {
  public:
    struct Set {
        std::string label;                ///< the experiment's label ("7-10", "7-1/7-2")
        std::size_t trials = 0;           ///< the set's trial count
        std::size_t bytes = 0;            ///< sizeof one outcome
        std::vector<unsigned char> data;  ///< trials * bytes, the outcomes in trial order
        std::vector<bool> have;           ///< which trials data holds
    };

    bool replaying() const { return replaying_; }
    const std::vector<Set>& sets() const { return sets_; }

    /// Recording: keeps the outcomes of @p shard's trials among @p trials outcomes of @p bytes each.
    void record(const std::string& label, std::size_t trials, std::size_t bytes, const Shard& shard,
                const void* outcomes);
    /// Replaying: copies the next set's outcomes into @p outcomes.
    /// @throws std::logic_error when the set's label, count or size differ from what the shards
    /// recorded (checked when merging, so this is a bug).
    void replay(const std::string& label, std::size_t trials, std::size_t bytes, void* outcomes);
    /// Replaying: every recorded set was replayed.
    bool replayedAll() const { return next_ == sets_.size(); }

    /// A ledger to replay @p sets (whole: every trial present).
    static TrialLedger forReplay(std::vector<Set> sets);

  private:
    bool replaying_ = false;
    std::vector<Set> sets_;
    std::size_t next_ = 0;
};

/// What a sweep is: the figures asked for (empty: all), the trial override, the seed.
struct SweepSpec {
    std::vector<std::string> figures;
    std::optional<std::size_t> trials;
    std::uint64_t seed = 1;
};

/// Writes a shard document (one JSON object, then a newline): the sweep, the shard, the
/// sensorplan version, and every set of @p ledger with this shard's outcomes as hexadecimal bytes.
void writeShard(std::ostream& out, const SweepSpec& sweep, const Shard& shard, const TrialLedger& ledger);

/// The merge of shard documents: the sweep they share and a ledger that replays every set whole.
struct MergedShards {
    SweepSpec sweep;
    std::size_t shards = 0;
    TrialLedger ledger;
};

/// Reads the shard documents @p files (one per shard, any order) and checks that they are the N
/// shards of one sweep by this version of sensorplan.
/// @throws sensorplan::InputError naming the file and field of a document that does not parse or
/// belongs to another sweep, a shard given twice, or the shards that are missing ("--merge: missing
/// shards 1, 3 of 4"); nothing is merged then.
MergedShards mergeShards(const std::vector<std::string>& files);

}  // namespace sensorplan::eval
