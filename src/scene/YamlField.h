#pragma once
/// @file A YAML node that knows where it sits (file, line, field path) so every complaint can say so.
/// Internal to src/scene: yaml-cpp is a private dependency of sensorplan_arm.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace sensorplan::scene_detail {

/// Where a value came from: the scene file, the 1-based line (0 when unknown) and the field path in
/// YAML notation ("arm.links[1].length"). Kept after parsing for errors found while building.
struct Where {
    std::string file;
    int line = 0;
    std::string field;

    /// "FILE:LINE: FIELD: " (LINE and FIELD left out when unknown).
    std::string prefix() const;
    /// Throws InputError(prefix() + problem).
    [[noreturn]] void fail(const std::string& problem) const;
};

/// A node of the scene document with its Where. Accessors check the type and range and throw
/// InputError naming the file, line, field and the offending value. A Field may be undefined (an
/// absent optional key); only defined() and the optional helpers may be used on it then.
class Field {
  public:
    Field(YAML::Node node, Where where);

    bool defined() const { return node_.IsDefined() && !node_.IsNull(); }
    const Where& where() const { return where_; }
    const std::string& path() const { return where_.field; }
    [[noreturn]] void fail(const std::string& problem) const { where_.fail(problem); }

    bool isMap() const { return node_.IsMap(); }
    bool isSequence() const { return node_.IsSequence(); }
    bool isScalar() const { return node_.IsScalar(); }

    /// Requires a map whose keys are all in @p allowed (no duplicates); an unknown key fails listing
    /// the allowed ones and suggesting the nearest for a misspelling.
    void expectMap(const std::vector<std::string>& allowed) const;
    /// The value of @p key (possibly undefined).
    Field child(const std::string& key) const;
    /// The value of @p key; fails "missing required field" when absent.
    Field require(const std::string& key) const;
    bool has(const std::string& key) const { return child(key).defined(); }

    /// Requires a sequence (of @p count entries when count > 0). @return its size.
    std::size_t expectSequence(std::size_t count = 0) const;
    Field at(std::size_t i) const;

    /// A finite number. @p what describes the expectation for messages ("a length in m").
    double number() const;
    double positive() const;  ///< finite and > 0
    /// Finite and in (0, @p most]: a size, radius, length or scale the collision checker can serve
    /// (FCL's boxes of 1e308 m contain the arm without a contact). @p unit ends the message.
    double positiveAtMost(double most, const std::string& unit) const;
    /// Finite and in [@p lo, @p hi].
    double between(double lo, double hi, const std::string& unit) const;
    double nonNegative() const;  ///< finite and >= 0
    /// A whole number in [lo, hi].
    long long integer(long long lo, long long hi) const;
    bool boolean() const;
    /// A plain string (a scalar that is not a number is fine; a map or list is not).
    std::string text() const;
    /// A list of exactly @p count finite numbers (count 0: any length >= 1).
    std::vector<double> numbers(std::size_t count = 0) const;
    Eigen::Vector2d vector2() const;
    /// Three finite numbers, each of magnitude at most kMaxCoordinate.
    Eigen::Vector3d vector3() const;
    /// The largest magnitude of a coordinate, angle or axis component (vector3()).
    static constexpr double kMaxCoordinate = 1e6;

    /// The node as written, short ("-5", "\"five\"", "[1, 2]", "a map"), for messages.
    std::string valueText() const;

  private:
    /// Reads a scalar as a double, NaN and infinities included; fails for non-numbers.
    double rawNumber() const;

    YAML::Node node_;
    Where where_;
};

/// Parses @p text (the contents of @p file) and returns the root field.
/// @throws InputError naming the file and line for a YAML syntax error or an empty document.
Field parseDocument(const std::string& text, const std::string& file);

/// Formats a number list for messages: "[1, -2, 0.5]".
std::string listText(const std::vector<double>& values);

}  // namespace sensorplan::scene_detail
