#include "sensorplan/eval/Shards.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "sensorplan/core/Error.h"

#ifndef SENSORPLAN_VERSION
#define SENSORPLAN_VERSION "unknown"
#endif

namespace sensorplan::eval {

namespace {

constexpr const char* kFormat = "sensorplan reproduce shard";

std::string hex(const unsigned char* bytes, std::size_t n) {
    static const char* digits = "0123456789abcdef";
    std::string out(2 * n, '0');
    for (std::size_t i = 0; i < n; ++i) {
        out[2 * i] = digits[bytes[i] >> 4];
        out[2 * i + 1] = digits[bytes[i] & 15];
    }
    return out;
}

int nibble(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

std::string joined(const std::vector<std::size_t>& values) {
    std::string out;
    for (std::size_t v : values) out += (out.empty() ? "" : ", ") + std::to_string(v);
    return out;
}

/// One shard document, checked field by field.
struct ShardDocument {
    std::string file;
    SweepSpec sweep;
    Shard shard;
    std::vector<TrialLedger::Set> sets;  // this shard's trials only
};

[[noreturn]] void bad(const std::string& file, const std::string& what) {
    throw InputError("--merge \"" + file + "\": " + what);
}

const nlohmann::json& field(const nlohmann::json& j, const std::string& file, const char* name) {
    if (!j.is_object() || !j.contains(name)) bad(file, std::string("no field '") + name + "' (not a shard document)");
    return j.at(name);
}

std::size_t count(const nlohmann::json& j, const std::string& file, const char* name) {
    const nlohmann::json& v = field(j, file, name);
    if (!v.is_number_unsigned()) bad(file, std::string("field '") + name + "' is " + v.dump() + ", not a count");
    return v.get<std::size_t>();
}

ShardDocument readShard(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) bad(file, "cannot be read (missing or not a file)");
    nlohmann::json j;
    try {
        in >> j;
    } catch (const nlohmann::json::exception&) {
        bad(file, "is not a whole JSON document (a shard that did not finish?)");
    }
    ShardDocument d;
    d.file = file;
    const nlohmann::json& format = field(j, file, "format");
    if (format != kFormat) bad(file, "field 'format' is " + format.dump() + ", not \"" + kFormat + "\"");
    const nlohmann::json& version = field(j, file, "version");
    if (version != SENSORPLAN_VERSION)
        bad(file, "written by sensorplan " + version.dump() + ", this is " + SENSORPLAN_VERSION +
                      " (outcomes are merged only between runs of one version)");
    d.shard.index = count(j, file, "shard");
    d.shard.count = count(j, file, "shards");
    if (d.shard.count < 1 || d.shard.count > kMaxShards || d.shard.index >= d.shard.count)
        bad(file, "shard " + std::to_string(d.shard.index) + " of " + std::to_string(d.shard.count) +
                      " is not a shard K/N with 0 <= K < N <= " + std::to_string(kMaxShards));
    const nlohmann::json& seed = field(j, file, "seed");
    if (!seed.is_number_unsigned()) bad(file, "field 'seed' is " + seed.dump() + ", not a seed");
    d.sweep.seed = seed.get<std::uint64_t>();
    const nlohmann::json& trials = field(j, file, "trials");
    if (!trials.is_null()) d.sweep.trials = count(j, file, "trials");
    const nlohmann::json& figures = field(j, file, "figures");
    if (!figures.is_array()) bad(file, "field 'figures' is not an array");
    for (const nlohmann::json& f : figures) {
        if (!f.is_string()) bad(file, "field 'figures' holds " + f.dump() + ", not a figure id");
        d.sweep.figures.push_back(f.get<std::string>());
    }
    const nlohmann::json& sets = field(j, file, "sets");
    if (!sets.is_array()) bad(file, "field 'sets' is not an array");
    for (std::size_t k = 0; k < sets.size(); ++k) {
        const nlohmann::json& s = sets[k];
        const std::string where = "sets[" + std::to_string(k) + "]";
        TrialLedger::Set set;
        const nlohmann::json& label = field(s, file, "label");
        if (!label.is_string()) bad(file, where + ".label is not a string");
        set.label = label.get<std::string>();
        set.trials = count(s, file, "trials");
        set.bytes = count(s, file, "bytes");
        const nlohmann::json& outcomes = field(s, file, "outcomes");
        if (!outcomes.is_string()) bad(file, where + ".outcomes is not a string");
        const std::string& text = outcomes.get_ref<const std::string&>();
        const std::size_t mine = d.shard.share(set.trials);
        if (set.bytes == 0 || set.bytes > 4096 || text.size() != 2 * mine * set.bytes)
            bad(file, where + ".outcomes holds " + std::to_string(text.size() / 2) + " bytes, not " +
                          std::to_string(mine) + " outcomes of " + std::to_string(set.bytes));
        set.data.resize(mine * set.bytes);
        for (std::size_t b = 0; b < set.data.size(); ++b) {
            const int hi = nibble(text[2 * b]), lo = nibble(text[2 * b + 1]);
            if (hi < 0 || lo < 0) bad(file, where + ".outcomes is not hexadecimal");
            set.data[b] = static_cast<unsigned char>(hi * 16 + lo);
        }
        d.sets.push_back(std::move(set));
    }
    return d;
}

}  // namespace

void TrialLedger::record(const std::string& label, std::size_t trials, std::size_t bytes, const Shard& shard,
                         const void* outcomes) {
    if (replaying_) throw std::logic_error("TrialLedger::record on a ledger that replays");
    Set set{label, trials, bytes, {}, std::vector<bool>(trials, false)};
    set.data.reserve(shard.share(trials) * bytes);
    const auto* from = static_cast<const unsigned char*>(outcomes);
    for (std::size_t i = shard.index; i < trials; i += shard.count) {
        set.data.insert(set.data.end(), from + i * bytes, from + (i + 1) * bytes);
        set.have[i] = true;
    }
    sets_.push_back(std::move(set));
}

void TrialLedger::replay(const std::string& label, std::size_t trials, std::size_t bytes, void* outcomes) {
    if (!replaying_) throw std::logic_error("TrialLedger::replay on a ledger that records");
    if (next_ >= sets_.size())
        throw std::logic_error("TrialLedger::replay: the experiments drew more problem sets than the shards hold");
    const Set& set = sets_[next_++];
    if (set.label != label || set.trials != trials || set.bytes != bytes)
        throw std::logic_error("TrialLedger::replay: set " + std::to_string(next_ - 1) + " is " + set.label + " (" +
                               std::to_string(set.trials) + " x " + std::to_string(set.bytes) +
                               " bytes), the run drew " + label + " (" + std::to_string(trials) + " x " +
                               std::to_string(bytes) + ")");
    std::memcpy(outcomes, set.data.data(), set.data.size());
}

TrialLedger TrialLedger::forReplay(std::vector<Set> sets) {
    TrialLedger ledger;
    ledger.replaying_ = true;
    ledger.sets_ = std::move(sets);
    return ledger;
}

void writeShard(std::ostream& out, const SweepSpec& sweep, const Shard& shard, const TrialLedger& ledger) {
    nlohmann::json j;
    j["format"] = kFormat;
    j["version"] = SENSORPLAN_VERSION;
    j["shard"] = shard.index;
    j["shards"] = shard.count;
    j["seed"] = sweep.seed;
    j["trials"] = sweep.trials ? nlohmann::json(*sweep.trials) : nlohmann::json(nullptr);
    j["figures"] = sweep.figures;
    nlohmann::json sets = nlohmann::json::array();
    for (const TrialLedger::Set& s : ledger.sets())
        sets.push_back({{"label", s.label},
                        {"trials", s.trials},
                        {"bytes", s.bytes},
                        {"outcomes", hex(s.data.data(), s.data.size())}});
    j["sets"] = std::move(sets);
    out << j.dump() << '\n';
}

MergedShards mergeShards(const std::vector<std::string>& files) {
    if (files.empty()) throw InputError("--merge: no shard files given");
    std::vector<ShardDocument> docs;
    for (const std::string& f : files) docs.push_back(readShard(f));
    const ShardDocument& first = docs.front();
    std::vector<const ShardDocument*> byIndex(first.shard.count, nullptr);
    for (const ShardDocument& d : docs) {
        const auto other = [&](const std::string& what) {
            bad(d.file, what + " differs from \"" + first.file + "\"'s: the shards of another sweep");
        };
        if (d.shard.count != first.shard.count) other("the shard count " + std::to_string(d.shard.count));
        if (d.sweep.seed != first.sweep.seed) other("the seed " + std::to_string(d.sweep.seed));
        if (d.sweep.trials != first.sweep.trials) other("the trial count");
        if (d.sweep.figures != first.sweep.figures) other("the figures");
        if (d.sets.size() != first.sets.size()) other("the number of problem sets");
        for (std::size_t k = 0; k < d.sets.size(); ++k)
            if (d.sets[k].label != first.sets[k].label || d.sets[k].trials != first.sets[k].trials ||
                d.sets[k].bytes != first.sets[k].bytes)
                other("problem set " + std::to_string(k) + " (" + d.sets[k].label + ")");
        if (byIndex[d.shard.index] != nullptr)
            bad(d.file, "shard " + std::to_string(d.shard.index) + " is given twice (also \"" +
                            byIndex[d.shard.index]->file + "\")");
        byIndex[d.shard.index] = &d;
    }
    std::vector<std::size_t> missing;
    for (std::size_t k = 0; k < byIndex.size(); ++k)
        if (byIndex[k] == nullptr) missing.push_back(k);
    if (!missing.empty())
        throw InputError("--merge: missing shard" + std::string(missing.size() > 1 ? "s " : " ") + joined(missing) +
                         " of " + std::to_string(first.shard.count) + " (run them with --shard K/" +
                         std::to_string(first.shard.count) + "); nothing merged");

    std::vector<TrialLedger::Set> sets;
    for (std::size_t k = 0; k < first.sets.size(); ++k) {
        TrialLedger::Set whole{first.sets[k].label, first.sets[k].trials, first.sets[k].bytes, {}, {}};
        whole.data.resize(whole.trials * whole.bytes);
        whole.have.assign(whole.trials, true);
        for (const ShardDocument* d : byIndex) {
            const std::vector<unsigned char>& part = d->sets[k].data;
            std::size_t at = 0;
            for (std::size_t i = d->shard.index; i < whole.trials; i += d->shard.count, at += whole.bytes)
                std::memcpy(whole.data.data() + i * whole.bytes, part.data() + at, whole.bytes);
        }
        sets.push_back(std::move(whole));
    }
    MergedShards merged;
    merged.sweep = first.sweep;
    merged.shards = first.shard.count;
    merged.ledger = TrialLedger::forReplay(std::move(sets));
    return merged;
}

}  // namespace sensorplan::eval
