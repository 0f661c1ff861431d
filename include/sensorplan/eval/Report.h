#pragma once
/// @file Output of `sensorplan reproduce`: the aligned table, CSV, the figures' pictures, option parsing.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "sensorplan/core/Parsed.h"
#include "sensorplan/eval/Experiments.h"

namespace sensorplan::eval {

/// Every row of @p results, in order.
std::vector<ResultRow> allRows(const std::vector<FigureResult>& results);

/// An aligned table (figure, quantity, thesis, measured, its standard error, trials, the row's role
/// when it is not a detail, a definition key), then each
/// distinct definition once under its key, then the time each figure took.
void printTable(std::ostream& out, const std::vector<FigureResult>& results);

/// The same as a Markdown table (figure | quantity | thesis | measured | s.e. | trials | role | def), then the
/// definitions as a list (for docs/RESULTS.md).
void printMarkdown(std::ostream& out, const std::vector<FigureResult>& results);

/// One JSON array (indented by 2), an object per row with the fields figure, quantity, thesis (null
/// when the thesis gives none), measured, unit, trials, definition, standard_error (in unit; null when
/// the row has none), role ("headline", "alternative", "sensitivity", "detail"); then a newline.
void writeJson(std::ostream& out, const std::vector<ResultRow>& rows);

/// CSV (RFC 4180 quoting) with the header
/// figure,quantity,thesis,measured,unit,trials,definition,standard_error,role (the JSON's fields in its
/// order; standard_error empty when the row has none).
void writeCsv(std::ostream& out, const std::vector<ResultRow>& rows);
/// @throws sensorplan::InputError "--csv PATH: ..." when the file cannot be written.
void saveCsv(const std::string& path, const std::vector<ResultRow>& rows);

/// Writes every picture of @p results as DIR/NAME.png and DIR/NAME.svg, creating @p dir.
/// @return the files written. @throws sensorplan::InputError "--plots DIR: ..." when @p dir cannot
/// be created or written.
std::vector<std::string> writePictures(const std::vector<FigureResult>& results, const std::string& dir);

// The reproduce command's numbers, read from its options' text; never throw. The reasons follow
// `OPTION "TEXT": ` (the CLI's InputError).
/// --trials: a decimal integer in [1, 1000000].
Parsed<std::size_t> parseTrials(const std::string& text);
/// --seed: a decimal integer in [0, 2^64 - 1].
Parsed<std::uint64_t> parseSeed(const std::string& text);
/// --threads: a decimal integer in [0, 256] (0 = one per core).
Parsed<unsigned> parseThreads(const std::string& text);

}  // namespace sensorplan::eval
