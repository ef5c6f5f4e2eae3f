#include "read_regular_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <filesystem>

#include <fmt/format.h>

namespace gaplan::io_detail {

std::string readRegularFile(const std::string& path, std::size_t max_bytes, std::string& text) {
  text.clear();
  // stat before open: opening a FIFO blocks and opening some devices acts on them.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) return fmt::format("{}: cannot read: no such file", path);
  if (!std::filesystem::is_regular_file(st))
    return fmt::format("{}: cannot read: not a regular file", path);
  // O_NONBLOCK and fstat on the descriptor: a file swapped for a FIFO after the stat
  // still neither blocks nor is read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fmt::format("{}: cannot read: permission denied or unreadable", path);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat fst {};
  if (::fstat(fd, &fst) != 0 || !S_ISREG(fst.st_mode))
    return fmt::format("{}: cannot read: not a regular file", path);
  if (fst.st_size < 0 || static_cast<std::uintmax_t>(fst.st_size) > max_bytes)
    return fmt::format("{}: cannot read: larger than the limit of {} bytes", path, max_bytes);
  text.resize(static_cast<std::size_t>(fst.st_size));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      text.clear();
      return fmt::format("{}: cannot read: read failed", path);
    }
    done += static_cast<std::size_t>(n);
  }
  // A file that grew since the fstat is read only up to that size (a snapshot).
  return {};
}

}  // namespace gaplan::io_detail
