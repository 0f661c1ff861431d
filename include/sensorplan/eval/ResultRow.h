#pragma once
/// @file One line of the `sensorplan reproduce` results: the thesis's value beside ours.
#include <cstddef>
#include <string>

namespace sensorplan::eval {

/// One line of the results table: the thesis's value beside ours.
struct ResultRow {
    std::string figure;      ///< "7-11"
    std::string quantity;    ///< what is measured, e.g. "moves (PDFS - OSP) / OSP"
    std::string thesis;      ///< the thesis's value as it states it ("5.23%", "~20x"); empty when it gives none
    double measured = 0.0;   ///< in `unit`
    std::string unit;        ///< "%", "x", "moves", "marks", "problems", "" (a plain number)
    std::size_t trials = 0;  ///< problems behind the number
    std::string definition;  ///< how the number is computed, which problems count, what a move is
};

/// "5.12%", "23.4x", "123.4".
std::string formatMeasured(const ResultRow& row);

}  // namespace sensorplan::eval
