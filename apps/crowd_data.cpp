#include "crowd_data.hpp"

#include <filesystem>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "cli_common.hpp"

namespace gaplan::cli {
namespace {

namespace fs = std::filesystem;

bool isDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// The first ancestor of `from` (itself included) holding shared/data/pedestrians.
std::string findUpwards(fs::path from) {
  std::error_code ec;
  from = fs::weakly_canonical(from, ec);
  if (ec) return {};
  for (fs::path p = from;; p = p.parent_path()) {
    if (isDir(p / "shared" / "data" / "pedestrians"))
      return (p / "shared" / "data" / "pedestrians").string();
    if (p == p.parent_path()) return {};
  }
}

}  // namespace

std::string pedestrianDataDir(const std::string& given) {
  if (!given.empty()) {
    if (!isDir(given)) throw InputError(fmt::format("--data {}: not a folder", given));
    if (isDir(fs::path(given) / "pedestrians")) return (fs::path(given) / "pedestrians").string();
    return given;
  }
  std::error_code ec;
  std::vector<fs::path> starts;
  if (auto cwd = fs::current_path(ec); !ec) starts.push_back(cwd);
  if (auto exe = fs::read_symlink("/proc/self/exe", ec); !ec) starts.push_back(exe.parent_path());
  for (const auto& s : starts)
    if (auto d = findUpwards(s); !d.empty()) return d;
  throw InputError(
      "no pedestrian data: found no shared/data/pedestrians above the current folder or the gaplan "
      "executable; give --data DIR");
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

}  // namespace gaplan::cli
