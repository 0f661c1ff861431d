#include "sensorplan/core/Text.h"

#include <cctype>
#include <sstream>

namespace sensorplan {

std::string formatNumber(double value, int significantDigits) {
    std::ostringstream s;
    s.precision(significantDigits);
    s << value;
    return s.str();
}

std::string toLower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

}  // namespace sensorplan
