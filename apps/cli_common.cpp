#include "cli_common.hpp"

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>
#include <optional>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace gaplan::cli {

std::string escapeControl(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      out += "\\n";
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\x{:02x}", c);
    } else if (c == 0xc2 && i + 1 < text.size() &&
               static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(text[i + 1]) <= 0x9f) {
      // U+0080..U+009F: C1 controls (0x9b is a terminal's CSI).
      out += fmt::format("\\xc2\\x{:02x}", static_cast<unsigned char>(text[++i]));
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

Action namingInput(const std::string& file, Action run) {
  return [file, run = std::move(run)] {
    try {
      return run();
    } catch (const std::bad_alloc&) {
      // The failed allocation was large; the frames it came from are gone by now.
      throw InputError(
          fmt::format("{}: out of memory (the run needs more memory than it may have)", file));
    }
  };
}

Param parseParamArg(const std::string& arg) {
  Param p;
  if (!parseParamAssignment(arg, "--param " + arg, p).empty())
    throw InputError(fmt::format("--param {}: expected key=value", arg));
  return p;
}

namespace {

// Which file a path names, to tell whether two paths are one file.
struct FileIdentity {
  bool exists = false;
  bool char_device = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string resolved;  // when it does not exist: absolute, symlinks of its folders resolved
};

FileIdentity identify(const std::string& path) {
  FileIdentity id;
  struct stat st {};
  const bool found =
      path == "-" ? ::fstat(STDOUT_FILENO, &st) == 0 : ::stat(path.c_str(), &st) == 0;
  if (found) {
    id.exists = true;
    id.char_device = S_ISCHR(st.st_mode);
    id.dev = st.st_dev;
    id.ino = st.st_ino;
    return id;
  }
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(path, ec);
  if (ec) p = path;
  const auto canonical = std::filesystem::weakly_canonical(p, ec);
  id.resolved = (ec ? p : canonical).lexically_normal().string();
  return id;
}

bool sameFile(const FileIdentity& a, const FileIdentity& b) {
  if (a.exists != b.exists) return false;
  return a.exists ? a.dev == b.dev && a.ino == b.ino : a.resolved == b.resolved;
}

// Temporary files the signal handler removes. A fixed table of atomics, because
// the handler may read it at any moment and may call only async-signal-safe functions.
constexpr int kTempSlots = 64;
std::atomic<const char*> g_temps[kTempSlots];
std::atomic<bool> g_handlers_installed{false};
constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
static_assert(std::atomic<const char*>::is_always_lock_free);

extern "C" void removeTempsAndDie(int sig) {
  for (auto& slot : g_temps)
    if (const char* p = slot.load()) ::unlink(p);
  ::signal(sig, SIG_DFL);
  ::raise(sig);  // delivered with the default action when the handler returns
}

void installHandlers() {
  if (g_handlers_installed.exchange(true)) return;
  for (int sig : kCleanupSignals) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler == SIG_IGN)
      continue;  // nohup, `cmd &`
    struct sigaction sa {};
    sa.sa_handler = removeTempsAndDie;
    sigemptyset(&sa.sa_mask);
    ::sigaction(sig, &sa, nullptr);
  }
}

// Blocks the cleanup signals while a temporary file is made and registered, so none
// is left between the two.
class SignalsBlocked {
 public:
  SignalsBlocked() {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : kCleanupSignals) sigaddset(&set, sig);
    ::pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalsBlocked() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SignalsBlocked(const SignalsBlocked&) = delete;
  SignalsBlocked& operator=(const SignalsBlocked&) = delete;

 private:
  sigset_t old_;
};

int registerTemp(const char* path) {
  for (int i = 0; i < kTempSlots; ++i) {
    const char* expected = nullptr;
    if (g_temps[i].compare_exchange_strong(expected, path)) return i;
  }
  return -1;  // full: still removed by the destructor, only not on a signal
}

void unregisterTemp(int slot) {
  if (slot >= 0) g_temps[slot].store(nullptr);
}

std::string errnoText(int err) {
  switch (err) {
    case ENOENT:
      return "no such folder";
    case EACCES:
      return "permission denied";
    case EISDIR:
      return "is a directory";
    default:
      return std::strerror(err);
  }
}

}  // namespace

void refuseClashes(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  std::vector<FileIdentity> in_ids, out_ids;
  for (const auto& i : inputs) in_ids.push_back(identify(i.path));
  for (const auto& o : outputs) out_ids.push_back(identify(o.path));
  for (std::size_t a = 0; a < outputs.size(); ++a) {
    for (std::size_t i = 0; i < inputs.size(); ++i)
      if (sameFile(out_ids[a], in_ids[i]))
        throw InputError(fmt::format("{}: {} names the input file {}; give another path",
                                     outputs[a].path, outputs[a].option, inputs[i].path));
    for (std::size_t b = 0; b < a; ++b)
      if ((outputs[a].path == "-" && outputs[b].path == "-") ||
          (sameFile(out_ids[a], out_ids[b]) && !out_ids[a].char_device))
        throw InputError(
            fmt::format("{}: {} names the same file as {} {}; give each output its own file",
                        outputs[a].path, outputs[a].option, outputs[b].option, outputs[b].path));
  }
}

RemovedOnSignal::RemovedOnSignal(std::string path) : path_(std::move(path)) {
  installHandlers();
  slot_ = registerTemp(path_.c_str());
}

RemovedOnSignal::~RemovedOnSignal() { unregisterTemp(slot_); }

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_ == "-") {
    f_ = stdout;
    return;
  }
  if (path_.empty()) throw InputError("an output path is empty");
  struct stat st {};
  const bool exists = ::stat(path_.c_str(), &st) == 0;
  if (!exists) {
    struct stat lst {};
    if (::lstat(path_.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode))
      throw InputError(fmt::format("{}: cannot write: a symbolic link to a missing file", path_));
  }
  if (exists && S_ISDIR(st.st_mode))
    throw InputError(fmt::format("{}: cannot write: is a directory", path_));
  struct stat out {};
  if (exists && ::fstat(STDOUT_FILENO, &out) == 0 && out.st_dev == st.st_dev &&
      out.st_ino == st.st_ino) {
    f_ = stdout;  // /dev/stdout, or the file stdout was sent to: replacing it would lose the report
    return;
  }
  if (exists && !S_ISREG(st.st_mode)) {
    // A device, a FIFO or a socket: written through (a FIFO's open waits for its reader).
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0 || !(f_ = ::fdopen(fd, "wb"))) {
      const int err = errno;
      if (fd >= 0) ::close(fd);
      fail(err);
    }
    return;
  }
  // A regular file (the one a symlink leads to) or a new one: a temporary file beside it.
  target_ = path_;
  if (exists) {
    char* real = ::realpath(path_.c_str(), nullptr);
    if (!real) fail(errno);
    target_ = real;
    std::free(real);
  }
  const std::filesystem::path t(target_);
  const std::string stem = (t.parent_path() / ("." + t.filename().string())).string();
  installHandlers();
  const SignalsBlocked blocked;
  int fd = -1;
  for (int n = 0; fd < 0 && n < 1000; ++n) {
    tmp_ = fmt::format("{}.tmp.{}.{}", stem, ::getpid(), n);
    fd = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    const int err = errno;
    tmp_.clear();
    fail(err);
  }
  slot_ = registerTemp(tmp_.c_str());
  if (exists) (void)::fchmod(fd, st.st_mode & 07777);  // the replaced file's permissions
  f_ = ::fdopen(fd, "wb");
  if (!f_) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp_.c_str());
    unregisterTemp(slot_);
    fail(err);
  }
}

AtomicFile::~AtomicFile() {
  if (!f_) return;  // committed, or its commit failed and cleaned up
  if (f_ != stdout) std::fclose(f_);
  if (!tmp_.empty()) {
    ::unlink(tmp_.c_str());
    unregisterTemp(slot_);
  }
}

void AtomicFile::fail(int err) const {
  throw InputError(fmt::format("{}: cannot write: {}", path_, errnoText(err)));
}

void AtomicFile::write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size()) fail(errno);
}

void AtomicFile::commit() {
  if (f_ == stdout) {
    if (std::fflush(f_) != 0) fail(errno);
    f_ = nullptr;
    return;
  }
  const bool ok = std::fclose(f_) == 0;
  const int err = errno;
  f_ = nullptr;
  if (tmp_.empty()) {
    if (!ok) fail(err);
    return;
  }
  const bool renamed = ok && std::rename(tmp_.c_str(), target_.c_str()) == 0;
  const int rename_err = errno;
  if (!renamed) ::unlink(tmp_.c_str());
  unregisterTemp(slot_);
  if (!renamed) fail(ok ? rename_err : err);
}

void writeFileAtomically(const std::string& path, std::string_view text) {
  AtomicFile f(path);
  f.write(text);
  f.commit();
}

void addBudgetOptions(CLI::App& sub, ResourceBudget& budget) {
  sub.add_option(
         "--max-memory", budget.bytes,
         fmt::format(
             "Memory one run may need, and the largest output it may write, in bytes (default {})",
             budget.bytes))
      ->check(CLI::Range(std::uint64_t{1} << 20, std::uint64_t{1} << 50));
  sub.add_option("--max-steps-budget", budget.steps,
                 fmt::format("Steps one run may take (its max_steps; default {})", budget.steps))
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{10000000}));
}

std::string budgetHint(std::string_view message) {
  return message.find("step budget") != std::string_view::npos ? " (--max-steps-budget raises it)"
                                                               : " (--max-memory raises it)";
}

}  // namespace gaplan::cli
