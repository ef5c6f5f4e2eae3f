#include "data_lookup.hpp"

#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "gaplan/io/barn_io.hpp"
#include "gaplan/io/map_io.hpp"

// apps/CMakeLists.txt: the install's bin -> share/gaplan, from GNUInstallDirs.
#ifndef GAPLAN_SHARE_FROM_BIN
#error "GAPLAN_SHARE_FROM_BIN (the relative path from the install's bin to share/gaplan) is not set"
#endif

namespace gaplan::cli {
namespace {

namespace fs = std::filesystem;

bool isDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

}  // namespace

std::string shippedDataDir(std::string_view name, const std::string& given, std::string_view flag) {
  if (!given.empty()) {
    if (!isDir(given)) throw InputError(fmt::format("{} {}: not a folder", flag, given));
    return given;
  }
  const fs::path sub = fs::path("data") / name;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw InputError(fmt::format(
        "no {}: cannot tell where the gaplan executable is (/proc/self/exe: {}); give {} DIR",
        sub.string(), ec.message(), flag));
  const fs::path bin = exe.parent_path();
  const fs::path installed = (bin / GAPLAN_SHARE_FROM_BIN / sub).lexically_normal();
  if (isDir(installed)) return installed.string();
  for (fs::path p = bin;; p = p.parent_path()) {
    if (isDir(p / sub)) return (p / sub).string();
    if (p == p.parent_path()) break;
  }
  throw InputError(fmt::format(
      "no {0}: searched {1} (beside the gaplan executable), then {2} in {3} and every folder above "
      "it (a source tree); give {4} DIR",
      sub.string(), installed.string(), sub.string(), bin.string(), flag));
}

std::string pedestrianDataDir(const std::string& given) {
  if (!given.empty() && isDir(fs::path(given) / "pedestrians"))
    return (fs::path(given) / "pedestrians").string();
  return shippedDataDir("pedestrians", given, "--data");
}

std::string pedestrianFile(const std::string& file, const std::string& given_data) {
  std::error_code ec;
  if (fs::is_regular_file(file, ec)) return file;
  const bool bare = fs::path(file).parent_path().empty();
  if (!bare || (given_data.empty() && fs::exists(file, ec)))
    return file;  // a path: let the reader say what is wrong with it
  const std::string dir = pedestrianDataDir(given_data);
  for (const std::string& name : {file, file + ".txt"})
    if (fs::is_regular_file(fs::path(dir) / name, ec)) return (fs::path(dir) / name).string();
  throw InputError(fmt::format("{}: cannot read: no such file here or in {}", file, dir));
}

RoomsMap loadRoomsMap(const std::string& given) {
  const std::string path =
      (fs::path(shippedDataDir("maps", given, "--maps")) / "rooms.yaml").string();
  LoadedMap m = loadRosMap(path);
  if (!m.grid) throw InputError(m.error);
  auto map = std::make_shared<StaticMap>();
  map->grid = std::move(*m.grid);
  return {path, std::move(map)};
}

std::shared_ptr<const std::vector<BarnWorld>> loadBarn(const std::string& given) {
  // --data DIR: DIR/barn (as share/gaplan/data holds it), or DIR itself.
  std::string dir;
  if (!given.empty() && isDir(fs::path(given) / "barn"))
    dir = (fs::path(given) / "barn").string();
  else
    dir = shippedDataDir("barn", given, "--data");
  LoadedBarn b = loadBarnWorlds((fs::path(dir) / "worlds.json").string());
  if (!b.error.empty()) throw InputError(b.error);
  return std::make_shared<const std::vector<BarnWorld>>(std::move(b.worlds));
}

}  // namespace gaplan::cli
