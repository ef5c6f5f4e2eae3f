#include "barn_data.hpp"

#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "gaplan/io/barn_io.hpp"

namespace gaplan::cli {

namespace fs = std::filesystem;

std::shared_ptr<const std::vector<BarnWorld>> loadBarn(const std::string& given) {
  std::string path;
  std::error_code ec;
  if (!given.empty()) {
    if (!fs::is_directory(given, ec)) throw InputError(fmt::format("--data {}: not a folder", given));
    for (const fs::path& p : {fs::path(given) / "barn" / "worlds.json", fs::path(given) / "worlds.json"})
      if (fs::is_regular_file(p, ec)) {
        path = p.string();
        break;
      }
    if (path.empty())
      throw InputError(fmt::format("--data {}: holds neither barn/worlds.json nor worlds.json", given));
  } else {
    std::vector<fs::path> starts;
    if (auto cwd = fs::current_path(ec); !ec) starts.push_back(cwd);
    if (auto exe = fs::read_symlink("/proc/self/exe", ec); !ec) starts.push_back(exe.parent_path());
    for (auto p : starts) {
      p = fs::weakly_canonical(p, ec);
      if (ec) continue;
      for (;; p = p.parent_path()) {
        std::error_code missing;
        if (fs::is_regular_file(p / "data" / "barn" / "worlds.json", missing)) {
          path = (p / "data" / "barn" / "worlds.json").string();
          break;
        }
        if (p == p.parent_path()) break;
      }
      if (!path.empty()) break;
    }
    if (path.empty())
      throw InputError(
          "no BARN worlds: found no data/barn/worlds.json above the current folder or the gaplan "
          "executable; give --data DIR");
  }
  LoadedBarn b = loadBarnWorlds(path);
  if (!b.error.empty()) throw InputError(b.error);
  return std::make_shared<const std::vector<BarnWorld>>(std::move(b.worlds));
}

}  // namespace gaplan::cli
