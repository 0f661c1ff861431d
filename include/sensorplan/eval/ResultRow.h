#pragma once
/// @file One line of the `sensorplan reproduce` results: the thesis's value beside ours.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace sensorplan::eval {

/// What a row is to its figure (docs/RESULTS.md, "What the rows are").
enum class RowRole {
    Detail,       ///< a supporting number (means, shares, checks, standard-error rows)
    Headline,     ///< the figure's number, measured with the statistic the thesis reports
    Alternative,  ///< the same problems under another statistic or normalisation
    Sensitivity,  ///< the headline statistic with one guessed setting changed
};

/// "headline", "alternative", "sensitivity", "detail".
const char* toString(RowRole role);

/// One line of the results table: the thesis's value beside ours.
struct ResultRow {
    std::string figure;      ///< "7-11"
    std::string quantity;    ///< what is measured, e.g. "moves (PDFS - OSP) / OSP"
    std::string thesis;      ///< the thesis's value as it states it ("5.23%", "~20x"); empty when it gives none
    double measured = 0.0;   ///< in `unit`
    std::string unit;        ///< "%", "x", "moves", "marks", "problems", "" (a plain number)
    std::size_t trials = 0;  ///< problems behind the number
    std::string definition;  ///< how the number is computed, which problems count, what a move is
    /// Standard error of `measured`, in `unit` (percentage points for "%"); none when the row is a
    /// count or a check.
    std::optional<double> standardError;
    RowRole role = RowRole::Detail;

    ResultRow() = default;
    ResultRow(std::string figure_, std::string quantity_, std::string thesis_, double measured_, std::string unit_,
              std::size_t trials_, std::string definition_, std::optional<double> standardError_ = std::nullopt,
              RowRole role_ = RowRole::Detail)
        : figure(std::move(figure_)),
          quantity(std::move(quantity_)),
          thesis(std::move(thesis_)),
          measured(measured_),
          unit(std::move(unit_)),
          trials(trials_),
          definition(std::move(definition_)),
          standardError(standardError_),
          role(role_) {}
};

/// "5.12%", "23.4x", "123.4".
std::string formatMeasured(const ResultRow& row);
/// The standard error in the row's unit ("2.15%" as "2.15", "3.1x" as "3.1"); "" when it has none.
std::string formatStandardError(const ResultRow& row);

}  // namespace sensorplan::eval
