#include "CheckedParams.h"

#include <charconv>
#include <limits>
#include <memory>
#include <optional>

#include <ompl/util/Console.h>

#include "sensorplan/core/Text.h"
#include "sensorplan/search/MarkingKind.h"

namespace sensorplan {

namespace ob = ompl::base;

namespace {

enum class Kind { Int, Unsigned, Bool, Text };

std::string trimmed(const std::string& text) {
    const auto b = text.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    return text.substr(b, text.find_last_not_of(" \t\r\n") - b + 1);
}

/// A whole number in [lo, hi] as text, or nothing.
std::optional<std::string> whole(const std::string& t, long long lo, long long hi) {
    long long v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size() || v < lo || v > hi) return std::nullopt;
    return std::to_string(v);
}

/// The text the declared parameter of @p kind reads as meant, or the reason it is none.
std::optional<std::string> canonical(Kind kind, const std::string& text, std::string& why) {
    const std::string t = trimmed(text);
    std::optional<std::string> out;
    switch (kind) {
        case Kind::Int:
            out = whole(t, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
            why = "not a whole number";
            break;
        case Kind::Unsigned:
            out = whole(t, 0, std::numeric_limits<unsigned>::max());
            why = "not a whole number in 0.." + std::to_string(std::numeric_limits<unsigned>::max());
            break;
        case Kind::Bool: {
            const std::string b = toLower(t);
            if (b == "1" || b == "true" || b == "yes" || b == "on") out = "1";
            if (b == "0" || b == "false" || b == "no" || b == "off") out = "0";
            why = "not a boolean (true/false/1/0)";
            break;
        }
        case Kind::Text:
            out = t;
            break;
    }
    return out;
}

class CheckedParam final : public ob::GenericParam {
  public:
    CheckedParam(ob::GenericParamPtr declared, Kind kind, const ob::Planner& owner)
        : ob::GenericParam(declared->getName()), declared_(std::move(declared)), kind_(kind), owner_(owner) {
        setRangeSuggestion(declared_->getRangeSuggestion());
    }
    bool setValue(const std::string& text) override {
        std::string why;
        const std::optional<std::string> value = canonical(kind_, text, why);
        if (!value) return refuse(text, why);
        try {
            // The declared SpecificParam converts the canonical text back and calls the setter; it
            // returns false itself only on a conversion it cannot make.
            if (!declared_->setValue(*value)) return refuse(text, "not a value of the parameter's type");
        } catch (const std::exception& e) {
            return refuse(text, e.what());
        }
        return true;
    }
    std::string getValue() const override { return declared_->getValue(); }

  private:
    bool refuse(const std::string& text, const std::string& why) const {
        OMPL_ERROR("%s: parameter %s = '%s' rejected: %s", owner_.getName().c_str(), name_.c_str(), text.c_str(),
                   why.c_str());
        return false;
    }

    ob::GenericParamPtr declared_;
    Kind kind_;
    const ob::Planner& owner_;
};

std::optional<Kind> kindOf(const ob::GenericParamPtr& p) {
    if (std::dynamic_pointer_cast<ob::SpecificParam<int>>(p)) return Kind::Int;
    if (std::dynamic_pointer_cast<ob::SpecificParam<unsigned>>(p)) return Kind::Unsigned;
    if (std::dynamic_pointer_cast<ob::SpecificParam<bool>>(p)) return Kind::Bool;
    if (std::dynamic_pointer_cast<ob::SpecificParam<std::string>>(p)) return Kind::Text;
    return std::nullopt;
}

}  // namespace

void checkParams(ob::Planner& planner) {
    const std::map<std::string, ob::GenericParamPtr> declared = planner.params().getParams();
    for (const auto& [name, param] : declared)
        if (const std::optional<Kind> kind = kindOf(param))
            planner.params().add(std::make_shared<CheckedParam>(param, *kind, planner));
}

std::string markingRangeSuggestion() {
    std::string names;
    for (MarkingKind kind : kMarkingKinds) names += (names.empty() ? "" : ",") + std::string(toString(kind));
    return names;
}

}  // namespace sensorplan
