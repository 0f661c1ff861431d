#include "sensorplan/core/Text.h"

#include <cctype>
#include <cstdio>
#include <sstream>

namespace sensorplan {

std::string formatNumber(double value, int significantDigits) {
    std::ostringstream s;
    s.precision(significantDigits);
    s << value;
    return s.str();
}

std::string formatFixed(double value, int decimals) {
    char buffer[512];  // fits any double in %f with up to 100 decimals
    if (decimals < 0) decimals = 0;
    if (decimals > 100) decimals = 100;
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

std::string quotedPrefix(const std::string& value, std::size_t most) {
    if (value.size() <= most) return value;
    return value.substr(0, most) + "... (" + std::to_string(value.size()) + " characters)";
}

std::string toLower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

}  // namespace sensorplan
