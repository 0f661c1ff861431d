#pragma once
/// @file What every picture and plot shares: colours and the output format chosen by the file name.
#include <string>

namespace sensorplan::viz {

/// An RGBA colour, each channel in [0, 1].
struct Color {
    double r = 0.0, g = 0.0, b = 0.0, a = 1.0;
};

/// Output formats; both are written with cairo (image surface + PNG writer, SVG surface).
enum class ImageFormat { Png, Svg };

/// The format named by @p path's extension (".png" or ".svg", any letter case).
/// @throws sensorplan::InputError naming the path for any other extension.
ImageFormat imageFormatOf(const std::string& path);

}  // namespace sensorplan::viz
