#pragma once
// Private to sensorplan_eval: the sentences that say, in each result row's definition, which
// problems were drawn and what was counted.
#include <string>

#include "sensorplan/core/Text.h"
#include "sensorplan/eval/DiscWorld.h"
#include "sensorplan/eval/GridWorlds.h"

namespace sensorplan::eval::detail {

extern const char* const kMoveDefinition;     ///< what a move is
extern const char* const kAttemptDefinition;  ///< what an attempt is

/// "20x20".
std::string gridText(int side);
/// The grid world of @p spec; @p size replaces "WxW" when given.
std::string worldText(const GridWorldSpec& spec, const std::string& size = "");
/// Find-goal problems on @p spec's worlds.
std::string findText(const GridWorldSpec& spec, const std::string& size = "");
/// Cover-goal problems on @p spec's worlds.
std::string coverText(const GridWorldSpec& spec);
/// The 2-link arm world of @p s on the sheet graph @p g.
std::string armText(const ArmWorldSpec& s, const SheetGraph& g);

}  // namespace sensorplan::eval::detail
