#pragma once
/// @file `sensorplan reproduce`: the thesis's chapter 7 experiments, thesis value beside measured value.
#include <memory>

#include "Command.h"

namespace sensorplan::cli {

/// `sensorplan reproduce [--figure ID]... [--trials N] [--seed S] [--threads T] [--json | --markdown | --csv FILE]
/// [--plots DIR]`.
std::unique_ptr<Command> makeReproduceCommand();

}  // namespace sensorplan::cli
