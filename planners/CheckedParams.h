#pragma once
/// @file Typed planner parameters that take only whole values of their type.
#include <string>

#include <ompl/base/Planner.h>

namespace sensorplan {

/// Makes every parameter of @p planner (declared with Planner::declareParam<T>, T = int, unsigned,
/// bool or std::string) refuse what OMPL's own text conversion lets through: SpecificParam reads
/// "12abc" as 12 and any text but "0"/"false" as true, lets std::out_of_range ("99999999999999999999")
/// and a setter's ompl::Exception escape setParam(). Each parameter is replaced by one that reads
/// the text strictly (surrounding blanks allowed; a bool is 1/true/yes/on or 0/false/no/off), then
/// hands the value to the declared setter; setParam() returns false, with an OMPL_ERROR naming
/// the planner, the parameter, the text and why, when either refuses it. Names, values read back
/// and range suggestions are the declared ones. @pre @p planner outlives its parameters
void checkParams(ompl::base::Planner& planner);

/// The `marking` parameter's range suggestion: every name of the one marking name table
/// (kMarkingKinds), comma-separated as OMPL's suggestions are.
std::string markingRangeSuggestion();

}  // namespace sensorplan
