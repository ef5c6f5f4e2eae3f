#pragma once
// Shared pieces of the gaplan subcommands: error reporting and safe output files.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "gaplan/planning/budget.hpp"
#include "gaplan/planning/params.hpp"

namespace gaplan::cli {

// Thrown for bad input anywhere in a command; main prints "error: <message>" and exits 2.
// `message` keeps the whole text: what() stops at a NUL, which a JSON key may hold.
struct InputError : std::runtime_error {
  explicit InputError(const std::string& m) : std::runtime_error(m), message(m) {}
  std::string message;
};

// The check of every --seed flag (run, bench, gen): a seed as a scenario file holds
// it, an integer in [0, 2^63 - 1]. Without it an unsigned option takes "-1" as 2^64 - 1.
// Decimal digits only (CLI::Range let 2^63 through, read as an int64 that wrapped).
inline CLI::Validator seedRange() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size() ||
            v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
          return "must be an integer in [0, 9223372036854775807] (got " + s + ")";
        return {};
      },
      "SEED");
}

// The check of a real-valued flag: a finite number in [lo, hi]. CLI::Range lets NaN
// through (every comparison with it is false), and a NaN step never ends a loop.
inline CLI::Validator numberRange(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        double v = 0.0;
        const char* first = s.data();
        if (!s.empty() && *first == '+' && s.size() > 1 && s[1] != '-') ++first;
        const auto [end, ec] = std::from_chars(first, s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v) ||
            v < lo || v > hi)
          return fmt::format("must be a number in [{:g}, {:g}] (got {})", lo, hi, s);
        return {};
      },
      fmt::format("NUMBER in [{:g} - {:g}]", lo, hi));
}

// `text` with every control character made visible, so a message is one line whatever
// the input held: newline -> \n, other bytes below 0x20, 0x7f and the UTF-8 C1
// controls (U+0080..U+009F) -> \xNN. Everything else is kept as it is.
std::string escapeControl(std::string_view text);

// `run` with std::bad_alloc turned into InputError "FILE: out of memory ...", so the
// message names the command's input.
Action namingInput(const std::string& file, Action run);

// --max-memory BYTES and --max-steps-budget N (docs/cli.md#the-resource-budget).
void addBudgetOptions(CLI::App& sub, ResourceBudget& budget);
// " (--max-steps-budget raises it)" for a message about steps, else " (--max-memory raises it)".
std::string budgetHint(std::string_view message);

// Parses "key=value" (number, true/false, or text).
Param parseParamArg(const std::string& arg);

// A path a command reads or writes, with the option that named it ("--svg"; the
// input's name for inputs), for messages.
struct NamedPath {
  std::string option;
  std::string path;
};

// Throws InputError when an output names the same file as an input or as another
// output (compared by device and inode when the file exists, else by the absolute
// path with its symlinks resolved). Two outputs may share a character device
// (/dev/null), but not both be "-" (stdout). Call it before any work, so nothing is made when it
// throws.
void refuseClashes(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

// An output file, written piece by piece and committed only on success. The rules
// (docs/cli.md, "Outputs"):
// - a regular file or a new path: written to a temporary file beside it (a unique
//   name made with O_EXCL) that commit() renames into place; destroyed uncommitted, or
//   on SIGINT, SIGTERM, SIGHUP or SIGPIPE, the temporary file is removed and the
//   target is untouched;
// - a symlink is followed: the file it leads to is replaced (the link stays); a link
//   to nothing is refused;
// - a character device (/dev/null), a FIFO or a socket: written through, never
//   replaced or removed; "-" is stdout;
// - a directory, or a folder that does not exist: refused when opened.
// Throws InputError naming the path when it cannot open, write or commit.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  void write(std::string_view text);
  void commit();

 private:
  [[noreturn]] void fail(int err) const;
  std::string path_;    // as given, for messages
  std::string target_;  // the file that commit() replaces (a symlink resolved)
  std::string tmp_;     // empty: written through
  std::FILE* f_ = nullptr;
  int slot_ = -1;  // in the table of temporary files the signal handler removes
};

// A temporary file made by another library (the bag writer's), removed like an
// AtomicFile's if a cleanup signal ends the process while the guard lives; its owner
// renames or removes it otherwise.
class RemovedOnSignal {
 public:
  explicit RemovedOnSignal(std::string path);
  ~RemovedOnSignal();
  RemovedOnSignal(const RemovedOnSignal&) = delete;
  RemovedOnSignal& operator=(const RemovedOnSignal&) = delete;

 private:
  std::string path_;
  int slot_ = -1;
};

// AtomicFile(path), written with `text` and committed.
void writeFileAtomically(const std::string& path, std::string_view text);

}  // namespace gaplan::cli
