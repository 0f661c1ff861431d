#include "YamlField.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/kinematics/JointLimits.h"

namespace sensorplan::scene_detail {

namespace {

int lineOf(const YAML::Node& node) {
    if (!node.IsDefined()) return 0;
    const YAML::Mark mark = node.Mark();
    return mark.is_null() ? 0 : mark.line + 1;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

constexpr const char* kCoreTag = "tag:yaml.org,2002:";

/// The YAML tag of @p node as written: "" for none ("?", the plain scalar), "str" for a quoted
/// scalar ("!") or !!str, the core tag's name (int, float, bool, null, map, seq, ...) for !!NAME, and
/// the whole tag for any other (a local tag such as !foo).
std::string tagOf(const YAML::Node& node) {
    if (!node.IsDefined()) return "";
    const std::string& tag = node.Tag();
    if (tag.empty() || tag == "?") return "";
    if (tag == "!") return "str";
    if (tag.rfind(kCoreTag, 0) == 0) return tag.substr(std::string(kCoreTag).size());
    return tag;
}

/// A string, by quotes or by !!str: never read as a number or a boolean.
bool quoted(const YAML::Node& node) {
    return node.IsScalar() && tagOf(node) == "str";
}

/// Whether @p node's tag lets it be read as one of @p kinds (a plain scalar always may).
bool taggedAs(const YAML::Node& node, std::initializer_list<const char*> kinds) {
    const std::string tag = tagOf(node);
    if (tag.empty()) return true;
    for (const char* k : kinds)
        if (tag == k) return true;
    return false;
}

}  // namespace

std::string Where::prefix() const {
    std::string out = file;
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
    if (!field.empty()) out += field + ": ";
    return out;
}

void Where::fail(const std::string& problem) const {
    throw InputError(prefix() + problem);
}

Field::Field(YAML::Node node, Where where) : node_(std::move(node)), where_(std::move(where)) {
    const int line = lineOf(node_);
    if (line > 0) where_.line = line;
    // Tags are honoured (!!str is a string, !!int and !!float numbers, !!bool a boolean), a tag no
    // reader knows is refused rather than ignored.
    const std::string tag = tagOf(node_);
    if (!tag.empty() && node_.Tag().rfind(kCoreTag, 0) != 0 && node_.Tag() != "!")
        fail("unsupported YAML tag \"" + quotedPrefix(tag, 60) +
             "\" (scene files take plain values, or the core tags !!str, !!int, !!float, !!bool)");
}

void Field::expectMap(const std::vector<std::string>& allowed) const {
    if (!node_.IsMap()) fail("expected a map with keys " + joined(allowed) + ", got " + valueText());
    std::set<std::string> seen;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
        if (!it->first.IsScalar()) fail("keys must be plain names, got " + Field(it->first, where_).valueText());
        const std::string key = it->first.Scalar();
        Where at = where_;
        at.line = lineOf(it->first) > 0 ? lineOf(it->first) : where_.line;
        if (!seen.insert(key).second) at.fail("key \"" + key + "\" appears twice");
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
        std::string suggestion;
        std::size_t best = 3;  // suggest only close names
        for (const std::string& a : allowed) {
            const std::size_t d = editDistance(key, a);
            if (d < best && d < std::max<std::size_t>(a.size(), 2)) {
                best = d;
                suggestion = a;
            }
        }
        at.fail("unknown key \"" + key + "\"" + (suggestion.empty() ? "" : " (did you mean \"" + suggestion + "\"?)") +
                "; allowed keys: " + joined(allowed));
    }
}

Field Field::child(const std::string& key) const {
    Where w = where_;
    w.field = where_.field.empty() ? key : where_.field + "." + key;
    if (!node_.IsMap()) return Field(YAML::Node(YAML::NodeType::Undefined), w);
    const YAML::Node& self = node_;
    return Field(self[key], w);
}

Field Field::require(const std::string& key) const {
    Field f = child(key);
    if (!f.defined()) {
        Where w = where_;
        w.field = f.path();
        w.fail("missing required field");
    }
    return f;
}

std::size_t Field::expectSequence(std::size_t count) const {
    if (!node_.IsSequence())
        fail(std::string("expected a list") + (count ? " of " + std::to_string(count) + " entries" : "") + ", got " +
             valueText());
    if (node_.size() == 0) fail("the list is empty");
    if (count > 0 && node_.size() != count)
        fail("expected " + std::to_string(count) + " entries, got " + std::to_string(node_.size()) + ": " +
             valueText());
    return node_.size();
}

Field Field::at(std::size_t i) const {
    Where w = where_;
    w.field += "[" + std::to_string(i) + "]";
    return Field(node_[i], w);
}

double Field::rawNumber() const {
    if (!defined()) fail("missing required field");
    if (!node_.IsScalar()) fail("expected a number, got " + valueText());
    if (quoted(node_)) fail("expected a number, got the string " + valueText());
    if (!taggedAs(node_, {"int", "float"})) fail("expected a number, got !!" + tagOf(node_) + " " + valueText());
    const std::string s = toLower(node_.Scalar());
    if (s == "nan" || s == ".nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf" || s == ".inf" || s == "+inf" || s == "+.inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf" || s == "-.inf") return -std::numeric_limits<double>::infinity();
    double value = 0.0;
    if (!YAML::convert<double>::decode(node_, value)) fail("expected a number, got " + valueText());
    return value;
}

double Field::number() const {
    const double v = rawNumber();
    if (!std::isfinite(v)) fail("must be a finite number, got " + formatNumber(v));
    return v;
}

double Field::positive() const {
    const double v = rawNumber();
    if (!std::isfinite(v) || v <= 0.0) fail("must be a positive number, got " + formatNumber(v));
    return v;
}

double Field::positiveAtMost(double most, const std::string& unit) const {
    const double v = rawNumber();
    if (!std::isfinite(v) || v <= 0.0 || v > most)
        fail("must be a positive number of at most " + formatNumber(most) + unit + ", got " + formatNumber(v));
    return v;
}

double Field::between(double lo, double hi, const std::string& unit) const {
    const double v = rawNumber();
    if (!std::isfinite(v) || v < lo || v > hi)
        fail("must be between " + formatNumber(lo) + " and " + formatNumber(hi) + unit + ", got " + formatNumber(v));
    return v;
}

double Field::nonNegative() const {
    const double v = rawNumber();
    if (!std::isfinite(v) || v < 0.0) fail("must be a number >= 0, got " + formatNumber(v));
    return v;
}

long long Field::integer(long long lo, long long hi) const {
    if (!defined()) fail("missing required field");
    if (!node_.IsScalar() || !taggedAs(node_, {"int"})) fail("expected a whole number, got " + valueText());
    long long value = 0;
    if (!YAML::convert<long long>::decode(node_, value)) fail("expected a whole number, got " + valueText());
    if (value < lo || value > hi)
        fail("must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + std::to_string(value));
    return value;
}

bool Field::boolean() const {
    if (!defined()) fail("missing required field");
    bool value = false;
    if (!node_.IsScalar() || !taggedAs(node_, {"bool"}) || !YAML::convert<bool>::decode(node_, value))
        fail("expected true or false, got " + valueText());
    return value;
}

std::string Field::text() const {
    if (!defined()) fail("missing required field");
    if (!node_.IsScalar()) fail("expected a text value, got " + valueText());
    return node_.Scalar();
}

std::vector<double> Field::numbers(std::size_t count) const {
    const std::size_t n = expectSequence(count);
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(at(i).number());
    return out;
}

Eigen::Vector2d Field::vector2() const {
    const std::vector<double> v = numbers(2);
    return Eigen::Vector2d(v[0], v[1]);
}

Eigen::Vector3d Field::vector3() const {
    const std::vector<double> v = numbers(3);
    for (std::size_t i = 0; i < 3; ++i)
        if (std::abs(v[i]) > kMaxCoordinate)
            at(i).fail("must be of magnitude at most " + formatNumber(kMaxCoordinate) + ", got " + formatNumber(v[i]));
    return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::string Field::valueText() const {
    if (!node_.IsDefined() || node_.IsNull()) return "nothing";
    if (node_.IsScalar()) {
        // At most a bounded prefix of the user's value (a 100 kB scalar is not echoed whole).
        std::string v;
        for (unsigned char c : node_.Scalar().substr(0, 77)) {
            // Bytes that are no printable ASCII (a binary file read as YAML) as \xNN.
            if (c >= 0x20 && c < 0x7f) {
                v += static_cast<char>(c);
            } else {
                static const char* hex = "0123456789abcdef";
                v += std::string("\\x") + hex[c >> 4] + hex[c & 15];
            }
        }
        if (node_.Scalar().size() > 77) v += "... (" + std::to_string(node_.Scalar().size()) + " characters)";
        return quoted(node_) ? "\"" + v + "\"" : v;
    }
    YAML::Emitter out;
    out << YAML::Flow << node_;
    std::string s = out.c_str();
    if (s.size() > 60) s = s.substr(0, 57) + "...";
    return (node_.IsMap() ? "a map " : "a list ") + s;
}

namespace {

/// The first node of each document of a stream, from yaml-cpp's parser events.
class DocumentStarts : public YAML::EventHandler {
  public:
    struct Start {
        YAML::Mark mark;
        bool loneNull = false;  ///< the document is one null node (an empty document)
        int nodes = 0;
    };
    std::vector<Start> documents;

    void OnDocumentStart(const YAML::Mark&) override { documents.emplace_back(); }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, true); }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, false); }
    void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
        node(mark, false);
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {
        node(mark, false);
    }
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
        node(mark, false);
    }
    void OnMapEnd() override {}

  private:
    void node(const YAML::Mark& mark, bool null) {
        if (documents.empty()) documents.emplace_back();
        Start& d = documents.back();
        if (d.nodes++ == 0) {
            d.mark = mark;
            d.loneNull = null;
        } else {
            d.loneNull = false;
        }
    }
};

}  // namespace

Field parseDocument(const std::string& text, const std::string& file) {
    YAML::Node root;
    try {
        // Every document, so that a second one is refused rather than silently ignored. Counted with
        // the parser, not YAML::LoadAll: yaml-cpp 0.7 cannot get past a ',' where a document's node
        // should start, and LoadAll then adds one empty document after another at the same place
        // forever (a 2-byte scene ",\n" hung the CLI, its memory growing; yaml-cpp issue #1040,
        // fixed upstream after 0.8.0; found by tests/fuzz/fuzz_scene).
        std::istringstream in(text);
        YAML::Parser parser(in);
        DocumentStarts starts;
        while (parser.HandleNextDocument(starts)) {
            const auto& d = starts.documents;
            if (d.size() >= 2 && d.back().loneNull && d[d.size() - 2].loneNull &&
                d.back().mark.pos == d[d.size() - 2].mark.pos) {
                const YAML::Mark& m = d.back().mark;
                const unsigned char c = m.pos >= 0 && static_cast<std::size_t>(m.pos) < text.size()
                                            ? static_cast<unsigned char>(text[static_cast<std::size_t>(m.pos)])
                                            : 0;
                static const char* hex = "0123456789abcdef";
                const std::string shown = std::isprint(c) ? std::string(1, static_cast<char>(c))
                                                          : std::string("\\x") + hex[c >> 4] + hex[c & 15];
                Where w{file, m.line + 1, ""};
                w.fail("not valid YAML: unexpected '" + shown + "' at column " + std::to_string(m.column + 1) +
                       ", where a node should start");
            }
        }
        if (starts.documents.size() > 1) {
            Where w{file, starts.documents[1].mark.line + 1, ""};
            w.fail("the file holds " + std::to_string(starts.documents.size()) +
                   " YAML documents (a second one starts here); a scene is one document");
        }
        if (!starts.documents.empty()) root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        Where w{file, e.mark.is_null() ? 0 : e.mark.line + 1, ""};
        w.fail("not valid YAML: " + e.msg);
    }
    Where w{file, 0, ""};
    if (!root.IsDefined() || root.IsNull()) w.fail("the scene file is empty");
    return Field(root, w);
}

std::string listText(const std::vector<double>& values) {
    std::string out = "[";
    for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + formatNumber(values[i]);
    return out + "]";
}

}  // namespace sensorplan::scene_detail
