#include "map_data.hpp"

#include <filesystem>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "gaplan/io/map_io.hpp"

namespace gaplan::cli {

namespace fs = std::filesystem;

RoomsMap loadRoomsMap(const std::string& given) {
  std::string path;
  std::error_code ec;
  if (!given.empty()) {
    if (!fs::is_directory(given, ec))
      throw InputError(fmt::format("--maps {}: not a folder", given));
    path = (fs::path(given) / "rooms.yaml").string();
  } else {
    std::vector<fs::path> starts;
    if (auto cwd = fs::current_path(ec); !ec) starts.push_back(cwd);
    if (auto exe = fs::read_symlink("/proc/self/exe", ec); !ec) starts.push_back(exe.parent_path());
    for (auto p : starts) {
      p = fs::weakly_canonical(p, ec);
      if (ec) continue;
      for (;; p = p.parent_path()) {
        std::error_code missing;  // set for every folder without the file
        if (fs::is_regular_file(p / "data" / "maps" / "rooms.yaml", missing)) {
          path = (p / "data" / "maps" / "rooms.yaml").string();
          break;
        }
        if (p == p.parent_path()) break;
      }
      if (!path.empty()) break;
    }
    if (path.empty())
      throw InputError(
          "no rooms map: found no data/maps/rooms.yaml above the current folder or the gaplan "
          "executable; give --maps DIR");
  }
  LoadedMap m = loadRosMap(path);
  if (!m.grid) throw InputError(m.error);
  auto map = std::make_shared<StaticMap>();
  map->grid = std::move(*m.grid);
  return {path, std::move(map)};
}

}  // namespace gaplan::cli
