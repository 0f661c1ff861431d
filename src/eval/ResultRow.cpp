#include "sensorplan/eval/ResultRow.h"

#include <cstdio>

namespace sensorplan::eval {

const char* toString(RowRole role) {
    switch (role) {
        case RowRole::Headline:
            return "headline";
        case RowRole::Alternative:
            return "alternative";
        case RowRole::Sensitivity:
            return "sensitivity";
        case RowRole::Detail:
            return "detail";
    }
    return "?";
}

std::string formatMeasured(const ResultRow& row) {
    char buf[64];
    if (row.unit == "%")
        std::snprintf(buf, sizeof buf, "%+.2f%%", row.measured);
    else if (row.unit == "x")
        std::snprintf(buf, sizeof buf, "%.1fx", row.measured);
    else if (row.unit == "+/-%")
        std::snprintf(buf, sizeof buf, "+/-%.2f%%", row.measured);
    else if (row.unit == "% of problems")
        std::snprintf(buf, sizeof buf, "%.1f%%", row.measured);
    else if (row.unit == "problems" || row.unit == "runs" || row.unit == "draws")
        std::snprintf(buf, sizeof buf, "%.0f", row.measured);
    else if (row.unit.empty())
        std::snprintf(buf, sizeof buf, "%.3f", row.measured);
    else
        std::snprintf(buf, sizeof buf, "%.1f", row.measured);
    return buf;
}

std::string formatStandardError(const ResultRow& row) {
    if (!row.standardError) return "";
    char buf[64];
    if (row.unit == "%" || row.unit == "+/-%")
        std::snprintf(buf, sizeof buf, "%.2f", *row.standardError);
    else if (row.unit == "x")
        std::snprintf(buf, sizeof buf, "%.2f", *row.standardError);
    else
        std::snprintf(buf, sizeof buf, "%.3g", *row.standardError);
    return buf;
}

}  // namespace sensorplan::eval
