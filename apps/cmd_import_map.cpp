// gaplan import-map: how gaplan reads a ROS map (size, resolution, free share) and a
// picture of it, to check a map before a scenario names it.

#include <algorithm>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gaplan/io/map_io.hpp"

namespace gaplan::cli {

void addImportMap(CLI::App& app, Action& action) {
  struct Opts {
    std::string file;
    std::string png;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand(
      "import-map", "Check a ROS map_server map (YAML + PGM/PNG): size, free share, picture");
  sub->add_option("file", o->file, "The map's YAML file")->required();
  sub->add_option(
      "--png", o->png,
      "Write a picture of the map as gaplan reads it: free white, occupied black, unknown grey "
      "(occupied to the planners)");
  sub->callback([o, &action] {
    action = namingInput(o->file, [o] {
      if (!o->png.empty()) refuseClashes({{"file", o->file}}, {{"--png", o->png}});
      std::unique_ptr<AtomicFile> out;
      if (!o->png.empty()) out = std::make_unique<AtomicFile>(o->png);
      const LoadedMap m = loadRosMap(o->file, !o->png.empty());
      if (!m.grid) throw InputError(m.error);
      const OccupancyGrid& g = *m.grid;
      const RosMapHeader& h = m.header;
      const double cells = static_cast<double>(g.width) * g.height;
      const char* mode = h.mode == MapMode::kTrinary ? "trinary"
                         : h.mode == MapMode::kScale ? "scale"
                                                     : "raw";
      std::string text;
      text += fmt::format(
          "map: {} (image {}, mode {}, negate {}, free_thresh {}, occupied_thresh {})\n", o->file,
          h.image, mode, h.negate ? 1 : 0, h.free_thresh, h.occupied_thresh);
      text += fmt::format("size: {} x {} cells, {:.6g} x {:.6g} m, resolution {} m\n", g.width,
                          g.height, g.width * g.resolution, g.height * g.resolution, g.resolution);
      text +=
          fmt::format("extent: [{:.6g}, {:.6g}] to [{:.6g}, {:.6g}]\n", g.origin.x, g.origin.y,
                      g.origin.x + g.width * g.resolution, g.origin.y + g.height * g.resolution);
      text += fmt::format(
          "cells: free {} ({:.1f} %), occupied {} ({:.1f} %), unknown {} ({:.1f} %; occupied to "
          "the "
          "planners)\n",
          m.free, 100.0 * m.free / cells, m.occupied, 100.0 * m.occupied / cells, m.unknown,
          100.0 * m.unknown / cells);
      if (out) {
        // Small maps drawn larger, so that a cell stays visible: about 800 pixels a side.
        const int scale = std::clamp(800 / std::max(g.width, g.height), 1, 16);
        out->write(mapPicturePng(m, scale));
        out->commit();
        text += fmt::format("picture: {} ({} pixel{} a cell side)\n", o->png, scale,
                            scale == 1 ? "" : "s");
      }
      fmt::print("{}", text);
      return 0;
    });
  });
}

}  // namespace gaplan::cli
