#pragma once
// Private to sensorplan_eval: the colours of the figures' plots, and a plot as a figure's picture.
#include <string>
#include <utility>

#include "sensorplan/eval/Experiments.h"
#include "sensorplan/viz/Plot.h"

namespace sensorplan::eval::detail {

inline const viz::Color kBlue{0.12, 0.38, 0.70, 0.45};  ///< translucent: scatter dots
inline const viz::Color kBlueSolid{0.12, 0.38, 0.70, 1.0};
inline const viz::Color kOrangeSolid{0.85, 0.37, 0.05, 1.0};
inline const viz::Color kGrey{0.3, 0.3, 0.3, 1.0};  ///< the thesis's reference values

/// A picture named @p name that draws @p spec.
inline FigurePicture plotPicture(const std::string& name, viz::PlotSpec spec) {
    return {name, [spec = std::move(spec)](const std::string& path) { viz::drawPlot(spec, path); }};
}

}  // namespace sensorplan::eval::detail
