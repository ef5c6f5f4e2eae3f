#include "cli_common.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <unistd.h>

#include <fmt/format.h>

namespace gaplan::cli {

Param parseParamArg(const std::string& arg) {
  Param p;
  if (!parseParamAssignment(arg, "--param " + arg, p).empty())
    throw InputError(fmt::format("--param {}: expected key=value", arg));
  return p;
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  tmp_ = fmt::format("{}.tmp.{}", path_, ::getpid());
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw InputError(fmt::format("{}: cannot write: {}", path_, std::strerror(errno)));
}

AtomicFile::~AtomicFile() {
  if (f_) {
    std::fclose(f_);
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::write(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size())
    throw InputError(fmt::format("{}: cannot write: {}", path_, std::strerror(errno)));
}

void AtomicFile::commit() {
  const bool ok = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw InputError(fmt::format("{}: cannot write: {}", path_, std::strerror(errno)));
  }
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.write(text);
  f.commit();
}

}  // namespace gaplan::cli
