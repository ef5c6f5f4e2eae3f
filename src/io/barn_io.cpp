#include "gaplan/io/barn_io.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gaplan/suite/clutter.hpp"
#include "read_regular_file.hpp"

namespace gaplan {
namespace {

// The BARN set numbers its worlds 0 to 299.
constexpr int kMaxIndex = 299;

// "" when the string is a plain decimal index in [0, kMaxIndex], the index in `out`.
bool parseIndex(const std::string& key, int& out) {
  if (key.empty() || key.size() > 3) return false;
  if (!std::all_of(key.begin(), key.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  if (key.size() > 1 && key[0] == '0') return false;
  out = std::stoi(key);
  return out <= kMaxIndex;
}

// The key as a message may show it: at most 12 printable ASCII characters.
std::string printable(const std::string& key) {
  std::string out;
  for (const char c : key.substr(0, 12)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return key.size() > 12 ? out + "..." : out;
}

// Whether the disc of `radius` about (x, y) touches the cell (col, row).
bool discTouchesCell(double x, double y, double radius, int col, int row) {
  using L = BarnLayout;
  const double x0 = L::kOriginX + col * L::kCell, y0 = row * L::kCell;
  const double dx = std::max({x0 - x, 0.0, x - (x0 + L::kCell)});
  const double dy = std::max({y0 - y, 0.0, y - (y0 + L::kCell)});
  return dx * dx + dy * dy < radius * radius;
}

}  // namespace

LoadedBarn parseBarnWorlds(std::string_view text, std::string_view name) {
  using L = BarnLayout;
  LoadedBarn out;
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    out.error = fmt::format("{}: not JSON: {}", name, e.what());
    return out;
  }
  const auto fail = [&](const std::string& what) {
    out.worlds.clear();
    out.error = fmt::format("{}: {}", name, what);
    return out;
  };
  if (!doc.is_object() || !doc.contains("worlds") || !doc["worlds"].is_object())
    return fail("worlds: expected an object from BARN index to cells");
  if (doc["worlds"].empty()) return fail("worlds: no world");
  for (const auto& [key, cells] : doc["worlds"].items()) {
    BarnWorld w;
    if (!parseIndex(key, w.index))
      return fail(
          fmt::format("worlds: key \"{}\" is not a BARN index 0-{}", printable(key), kMaxIndex));
    if (!cells.is_array()) return fail(fmt::format("worlds.{}: expected an array of cells", key));
    w.cells.reserve(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const auto& c = cells[i];
      if (!c.is_array() || c.size() != 2 || !c[0].is_number_integer() || !c[1].is_number_integer())
        return fail(fmt::format("worlds.{}[{}]: expected [col, row], two integers", key, i));
      const auto col = c[0].get<long long>(), row = c[1].get<long long>();
      if (col < 0 || col >= L::kCols || row < 0 || row >= L::kRows)
        return fail(fmt::format("worlds.{}[{}]: [{}, {}] is off the grid (col 0-{}, row 0-{})", key,
                                i, col, row, L::kCols - 1, L::kRows - 1));
      for (const auto& [x, y, what] :
           {std::tuple{L::kStartX, L::kStartY, "start"}, std::tuple{L::kGoalX, L::kGoalY, "goal"}})
        if (discTouchesCell(x, y, ClutterLayout::kRobotRadius, static_cast<int>(col),
                            static_cast<int>(row)))
          return fail(
              fmt::format("worlds.{}[{}]: [{}, {}] covers the robot's {}", key, i, col, row, what));
      w.cells.emplace_back(static_cast<int>(col), static_cast<int>(row));
    }
    out.worlds.push_back(std::move(w));
  }
  std::sort(out.worlds.begin(), out.worlds.end(),
            [](const BarnWorld& a, const BarnWorld& b) { return a.index < b.index; });
  return out;
}

LoadedBarn loadBarnWorlds(const std::string& path) {
  std::string text;
  if (auto e = io_detail::readRegularFile(path, std::size_t{64} << 20, text); !e.empty()) {
    LoadedBarn out;
    out.error = e;
    return out;
  }
  return parseBarnWorlds(text, path);
}

}  // namespace gaplan
