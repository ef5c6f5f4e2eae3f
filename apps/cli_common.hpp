#pragma once
// Shared pieces of the gaplan subcommands: error reporting and safe output files.

#include <cstdio>
#include <stdexcept>
#include <string>

#include "gaplan/planning/params.hpp"

namespace gaplan::cli {

// Thrown for bad input anywhere in a command; main prints "error: <what>" and exits 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses "key=value" (number, true/false, or text).
Param parseParamArg(const std::string& arg);

// Writes `text` to `path` through a temporary file renamed into place, so a
// failure never leaves a partial file. Throws InputError when it cannot.
void writeFileAtomically(const std::string& path, const std::string& text);

// An output file written line by line, committed (renamed into place) only on success.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  void write(const std::string& text);
  void commit();

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

}  // namespace gaplan::cli
