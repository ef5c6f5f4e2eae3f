#include "svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace gaplan::svg {

std::string num(double v, int decimals) {
  if (!std::isfinite(v)) return "0";
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        // Control characters are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') out += c;
    }
  }
  return out;
}

namespace {

struct Rgb {
  double r, g, b;
};

std::string lerpStops(const Rgb* stops, int n, double s) {
  s = std::clamp(std::isfinite(s) ? s : 0.0, 0.0, 1.0);
  const double x = s * (n - 1);
  const int i = std::min(static_cast<int>(x), n - 2);
  const double f = x - i;
  const Rgb a = stops[i], b = stops[i + 1];
  auto c = [f](double u, double v) {
    return static_cast<int>(std::lround(255.0 * (u + (v - u) * f)));
  };
  return fmt::format("#{:02x}{:02x}{:02x}", c(a.r, b.r), c(a.g, b.g), c(a.b, b.b));
}

}  // namespace

std::string viridis(double s) {
  static constexpr std::array<Rgb, 6> kStops{{{0.267, 0.005, 0.329},
                                              {0.254, 0.265, 0.530},
                                              {0.164, 0.471, 0.558},
                                              {0.135, 0.659, 0.518},
                                              {0.478, 0.821, 0.318},
                                              {0.993, 0.906, 0.144}}};
  return lerpStops(kStops.data(), static_cast<int>(kStops.size()), s);
}

std::string heat(double s) {
  static constexpr std::array<Rgb, 5> kStops{{{1.0, 1.0, 1.0},
                                              {1.0, 0.93, 0.55},
                                              {0.99, 0.55, 0.24},
                                              {0.80, 0.10, 0.10},
                                              {0.25, 0.0, 0.05}}};
  return lerpStops(kStops.data(), static_cast<int>(kStops.size()), s);
}

std::string series(int i) {
  static constexpr std::array<const char*, 8> kColours{"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                                       "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  return kColours[static_cast<std::size_t>(i) % kColours.size()];
}

std::string header(double width, double height, std::string_view title) {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\" "
      "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">\n"
      "<title>{2}</title>\n<rect width=\"{0}\" height=\"{1}\" fill=\"#ffffff\"/>\n",
      num(width), num(height), escape(title));
}

std::string footer() { return "</svg>\n"; }

std::vector<double> ticks(double lo, double hi, int count) {
  std::vector<double> out;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  const double raw = (hi - lo) / std::max(1, count);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    out.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return out;
}

std::string tickLabel(double v) {
  const double a = std::abs(v);
  if (a != 0.0 && (a >= 1e6 || a < 1e-3)) return fmt::format("{:.2g}", v);
  return num(v, a >= 100 ? 0 : 3);
}

std::string Frame::axes(std::string_view x_title, std::string_view y_title, bool x_ticks) const {
  std::string s = "<g class=\"axes\" stroke-width=\"1\">\n";
  for (const double y : ticks(y0, y1)) {
    s += fmt::format(
        "<line x1=\"{0}\" x2=\"{1}\" y1=\"{2}\" y2=\"{2}\" stroke=\"#e0e0e0\"/>"
        "<text x=\"{3}\" y=\"{4}\" text-anchor=\"end\" fill=\"#333\">{5}</text>\n",
        num(left), num(left + width), num(py(y)), num(left - 6), num(py(y) + 4), tickLabel(y));
  }
  if (x_ticks) {
    for (const double x : ticks(x0, x1)) {
      s += fmt::format(
          "<line x1=\"{0}\" x2=\"{0}\" y1=\"{1}\" y2=\"{2}\" stroke=\"#333\"/>"
          "<text x=\"{0}\" y=\"{3}\" text-anchor=\"middle\" fill=\"#333\">{4}</text>\n",
          num(px(x)), num(top + height), num(top + height + 5), num(top + height + 18),
          tickLabel(x));
    }
  }
  s += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#333\"/>\n",
      num(left), num(top), num(width), num(height));
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" fill=\"#000\">{}</text>\n",
                   num(left + width / 2), num(top + height + 36), escape(x_title));
  s += fmt::format(
      "<text transform=\"translate({} {}) rotate(-90)\" text-anchor=\"middle\" "
      "fill=\"#000\">{}</text>\n",
      num(left - 44), num(top + height / 2), escape(y_title));
  s += "</g>\n";
  return s;
}

}  // namespace gaplan::svg
