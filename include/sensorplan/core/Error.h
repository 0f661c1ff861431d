#pragma once
/// @file The exception for mistakes a user can make in what they hand us (files, fields, values).
#include <stdexcept>
#include <string>

namespace sensorplan {

/// Bad input: a malformed map or scene, a missing mesh, a value out of range. The message names
/// the file, the line or field, and the offending value. The CLI turns it into exit code 2.
class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace sensorplan
