#pragma once
/// @file The JSON a CLI run printed, for tests: one parser that reports what it could not read.
#include <gtest/gtest.h>

#include <exception>

#include <nlohmann/json.hpp>

#include "common/CliRunner.h"

namespace sensorplan::test {

/// The JSON document on @p r's stdout; a non-JSON output fails the test (showing stdout and
/// stderr) and gives an empty document.
inline nlohmann::json jsonOutput(const CliRun& r) {
    try {
        return nlohmann::json::parse(r.out);
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not JSON: " << e.what() << "\n" << r.out << "\n" << r.err;
        return {};
    }
}

/// jsonOutput() of a run that must have exited 0 (a non-zero exit fails the test, showing stderr).
inline nlohmann::json jsonOfSuccess(const CliRun& r) {
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return jsonOutput(r);
}

}  // namespace sensorplan::test
