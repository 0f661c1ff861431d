/// @file `sensorplan reproduce`: runs the ch. 7 experiments (sensorplan::eval) and prints the
/// results table, JSON or CSV, and optionally writes the figures' plots.
#include "ReproduceCommand.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "sensorplan/core/Error.h"
#include "sensorplan/core/Shard.h"
#include "sensorplan/eval/Experiments.h"
#include "sensorplan/eval/Report.h"
#include "sensorplan/eval/Shards.h"

#include "OptionValue.h"
#include "Output.h"

namespace sensorplan::cli {

namespace {

/// A one-line progress bar on stderr, redrawn at most every 100 ms and on completion.
class ProgressBar {
  public:
    void update(const std::string& figure, std::size_t done, std::size_t total) {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto now = std::chrono::steady_clock::now();
        if (done != total && figure == figure_ && now - last_ < std::chrono::milliseconds(100)) return;
        last_ = now;
        figure_ = figure;
        constexpr int kWidth = 30;
        const int filled = total ? static_cast<int>(kWidth * done / total) : kWidth;
        std::fprintf(stderr, "\r%-9s [%s%s] %zu/%zu ", figure.c_str(), std::string(filled, '#').c_str(),
                     std::string(kWidth - filled, '.').c_str(), done, total);
        if (done == total) std::fprintf(stderr, "\n");
        std::fflush(stderr);
    }

  private:
    std::mutex mutex_;
    std::string figure_;
    std::chrono::steady_clock::time_point last_{};
};

class ReproduceCommand : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        std::string figures;
        for (const eval::FigureInfo& f : eval::figureCatalogue())
            figures += "  " + f.id + std::string(6 - f.id.size(), ' ') + f.title + " (" + std::to_string(f.trials) +
                       " trials)\n";
        sub_ = app.add_subcommand("reproduce",
                                  "The thesis's chapter 7 experiments (OSP, P-DFS, DFS; grids and the 2-link arm), "
                                  "thesis value beside measured value");
        sub_->add_option("--figure", figures_, "A figure to reproduce, e.g. 7-11; repeat for several (default: all)");
        trialsOption_ = sub_->add_option("--trials", trials_,
                                         "Trials per problem set for every figure, 1..1000000 (default: the thesis's "
                                         "750 or 1000)");
        sub_->add_option("--seed", seed_,
                         "Seed of the random problems, 0..2^64-1 (default 1); same seed, same numbers");
        sub_->add_option("--threads", threads_, "Worker threads, 0 = one per core (default 0)");
        sub_->add_flag("--json", json_, "Print the rows as one JSON array instead of the table");
        sub_->add_flag("--markdown", markdown_, "Print the table as Markdown (for docs/RESULTS.md)");
        csvOption_ = sub_->add_option("--csv", csv_, "Write the rows to this CSV file instead of printing the table")
                         ->check(nonEmptyPath());
        sub_->add_option("--plots", plots_, "Write each figure's plots as PNG and SVG into this directory")
            ->check(nonEmptyPath());
        shardOption_ = sub_->add_option("--shard", shard_,
                                        "Run only shard K of N (K/N, 0 <= K < N): trials K, K+N, K+2N, ... of every "
                                        "problem set; with --json prints a shard document for --merge");
        mergeOption_ = sub_->add_option("--merge", merge_,
                                        "Merge these shard documents (all N shards of one sweep) into the output one "
                                        "unsharded run gives: the same table, JSON, CSV and plots")
                           ->expected(1, -1);
        sub_->footer(
            "Figures:\n" + figures +
            "\nRow fields: figure, quantity, thesis (the thesis's value, null when it gives none), measured\n"
            "(a number in unit), unit, trials, definition (how the number is computed and which problems\n"
            "count), standard_error (in unit, null for counts and checks), role (headline: the thesis's\n"
            "statistic; alternative: another statistic on the same problems; sensitivity: one guessed\n"
            "setting changed; detail). A progress bar is drawn on stderr when stderr is a terminal.\n"
            "Sweeps past one machine (docs/CLUSTERS.md): `reproduce ... --shard K/N --json > shard-K.json` on\n"
            "each machine or Slurm array task, then `reproduce --merge shard-*.json` (with --json, --csv,\n"
            "--markdown, --plots as wanted); a merge with a shard missing names it and writes nothing.\n"
            "Errors (unknown figure, bad --trials, --seed, --shard, unwritable --csv or --plots, a bad or\n"
            "missing shard) exit with code 2.");
        return sub_;
    }

    int run() override {
        eval::RunConfig config;
        if (trialsOption_->count() > 0) config.trials = optionValue("--trials", trials_, eval::parseTrials(trials_));
        config.seed = optionValue("--seed", seed_, eval::parseSeed(seed_));
        config.threads = optionValue("--threads", threads_, eval::parseThreads(threads_));
        const bool sharded = shardOption_->count() > 0, merging = mergeOption_->count() > 0;
        if (sharded) {
            const Shard shard = optionValue("--shard", shard_, shardNamed(shard_));
            if (!json_)
                throw InputError("--shard " + shard_ + ": add --json (a shard prints a shard document for --merge)");
            if (markdown_ || csvOption_->count() > 0 || !plots_.empty())
                throw InputError("--shard " + shard_ + ": --markdown, --csv and --plots belong to the --merge");
            if (merging) throw InputError("--shard and --merge: run the shards first, then merge them");
            config.shard = shard;
        }
        std::optional<eval::MergedShards> merged;
        if (merging) {
            for (const char* option : {"--figure", "--trials", "--seed"})
                if (sub_->count(option) > 0)
                    throw InputError(std::string("--merge and ") + option +
                                     ": a merge takes the figures, trials and seed of its shards");
            merged = eval::mergeShards(merge_);  // InputError naming a bad or missing shard; nothing written
            figures_ = merged->sweep.figures;
            config.trials = merged->sweep.trials;
            config.seed = merged->sweep.seed;
            config.ledger = &merged->ledger;
        }
        if (json_ && csvOption_->count() > 0)
            throw InputError("--json and --csv \"" + csv_ + "\": choose one output (the JSON goes to stdout)");
        if (markdown_ && (json_ || csvOption_->count() > 0))
            throw InputError(std::string("--markdown and ") + (json_ ? "--json" : "--csv \"" + csv_ + "\"") +
                             ": choose one output");
        ProgressBar bar;
        if (isatty(STDERR_FILENO))
            config.progress = [&bar](const std::string& f, std::size_t d, std::size_t t) { bar.update(f, d, t); };

        // Outputs that cannot be written are refused before the run, not after it.
        if (csvOption_->count() > 0) checkOutputPath("--csv", csv_);
        if (!plots_.empty()) {
            std::error_code ec;
            std::filesystem::create_directories(plots_, ec);
            if (ec || !std::filesystem::is_directory(plots_, ec))
                throw InputError("--plots \"" + plots_ + "\": cannot create the directory" +
                                 (ec ? " (" + ec.message() + ")" : std::string(" (a file of that name exists)")));
        }
        for (const std::string& id : figures_)
            if (eval::findFigure(id) == nullptr) {
                std::string known;
                for (const eval::FigureInfo& f : eval::figureCatalogue()) known += (known.empty() ? "" : ", ") + f.id;
                throw InputError("--figure \"" + id + "\": unknown figure; known figures: " + known);
            }
        eval::TrialLedger recorded;
        if (sharded) config.ledger = &recorded;
        const std::vector<eval::FigureResult> results = eval::runFigures(figures_, config);
        if (sharded) {
            eval::writeShard(std::cout, {figures_, config.trials, config.seed}, config.shard, recorded);
            std::cout.flush();
            return std::cout ? 0 : 1;
        }
        if (merged && !merged->ledger.replayedAll())
            throw std::logic_error("reproduce --merge: the experiments drew fewer problem sets than the shards hold");
        const std::vector<eval::ResultRow> rows = eval::allRows(results);
        if (!plots_.empty()) {
            const std::vector<std::string> written = eval::writePictures(results, plots_);
            if (!json_) std::cerr << "wrote " << written.size() << " files into " << plots_ << '\n';
        }
        if (json_) {
            eval::writeJson(std::cout, rows);
        } else if (markdown_) {
            eval::printMarkdown(std::cout, results);
        } else if (csvOption_->count() > 0) {
            writeOutputFile("--csv", csv_, [&rows](std::ostream& out) { eval::writeCsv(out, rows); });
        } else {
            eval::printTable(std::cout, results);
        }
        std::cout.flush();
        return std::cout ? 0 : 1;
    }

  private:
    CLI::App* sub_ = nullptr;
    CLI::Option* trialsOption_ = nullptr;
    CLI::Option* csvOption_ = nullptr;
    CLI::Option* shardOption_ = nullptr;
    CLI::Option* mergeOption_ = nullptr;
    std::string shard_;
    std::vector<std::string> merge_;
    std::vector<std::string> figures_;
    std::string trials_;
    std::string seed_ = "1";
    std::string threads_ = "0";
    bool json_ = false;
    bool markdown_ = false;
    std::string csv_;
    std::string plots_;
};

}  // namespace

std::unique_ptr<Command> makeReproduceCommand() {
    return std::make_unique<ReproduceCommand>();
}

}  // namespace sensorplan::cli
