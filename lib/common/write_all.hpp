#pragma once
// write(2) until every byte is out, retrying when a signal interrupts it: the
// one loop the run directory's files, the terrain maps and the seed workers'
// pipes share.

#include <unistd.h>

#include <cerrno>
#include <cstddef>

namespace pab {

// False, with errno set, if a write failed or wrote nothing.
inline bool writeAll(int fd, const void* data, std::size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::write(fd, p, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    bytes -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace pab
