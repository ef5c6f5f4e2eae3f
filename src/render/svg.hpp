#pragma once
// Private helpers of the render module: number formatting, escaping, colour maps
// and a plain chart frame with axes.

#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace gaplan::svg {

// Short fixed-point text for coordinates (no exponent, trailing zeros dropped).
std::string num(double v, int decimals = 2);
// Escapes text for element content and attribute values.
std::string escape(std::string_view text);
// Viridis-like colour for s in [0, 1] as "#rrggbb".
std::string viridis(double s);
// Heat colour (white-yellow-red-black) for s in [0, 1].
std::string heat(double s);
// A qualitative colour for series i.
std::string series(int i);

std::string header(double width, double height, std::string_view title);
std::string footer();

// "Nice" axis ticks covering [lo, hi], about `count` of them.
std::vector<double> ticks(double lo, double hi, int count = 5);
std::string tickLabel(double v);

// A chart area: data [x0, x1] x [y0, y1] mapped into the pixel box.
struct Frame {
  double left, top, width, height;  // px
  double x0, x1, y0, y1;            // data
  double px(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double py(double y) const { return top + height - (y - y0) / (y1 - y0) * height; }
  // Axes, grid lines, tick labels and axis titles.
  std::string axes(std::string_view x_title, std::string_view y_title, bool x_ticks = true) const;
};

}  // namespace gaplan::svg
