#pragma once
// Reading an input file whole, safely: only a regular file (a FIFO, a device such as
// /dev/zero or a directory is refused before a byte is read, so nothing hangs or
// grows without end), only up to a size limit. Private to the io module.

#include <cstddef>
#include <string>

namespace gaplan::io_detail {

// Reads `path` into `text`. "" on success, else "PATH: cannot read: why" (the same
// messages as loadScenario: no such file, not a regular file, larger than the limit
// of N bytes, permission denied or unreadable, read failed).
std::string readRegularFile(const std::string& path, std::size_t max_bytes, std::string& text);

}  // namespace gaplan::io_detail
