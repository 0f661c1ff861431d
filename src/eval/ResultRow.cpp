#include "sensorplan/eval/ResultRow.h"

#include <cstdio>

namespace sensorplan::eval {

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

}  // namespace sensorplan::eval
