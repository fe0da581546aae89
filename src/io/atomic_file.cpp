#include "impnav/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <fmt/format.h>

#include "impnav/core/error.hpp"

namespace impnav {
namespace {

// write(2) until done (it may write less than asked, or be interrupted by a signal).
bool writeAll(int fd, std::string_view text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

// Best effort: a folder that cannot be opened or synced (some file systems) is not an error.
void syncFolder(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& file, std::string_view text) {
  const std::filesystem::path dir = file.parent_path();
  const std::filesystem::path tmp =
      dir / fmt::format(".{}.tmp-{}", file.filename().string(), ::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(fmt::format("{}: cannot write: {}", tmp.string(), std::strerror(errno)));
  const bool written = writeAll(fd, text);
  int saved = errno;
  const bool synced = written && ::fsync(fd) == 0;
  if (written && !synced) saved = errno;
  const bool closed = ::close(fd) == 0;
  if (synced && !closed) saved = errno;
  if (!written || !synced || !closed) {
    std::remove(tmp.c_str());
    throw Error(fmt::format("{}: write failed: {}", file.string(), std::strerror(saved)));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error(fmt::format("{}: cannot rename into place: {}", file.string(), ec.message()));
  }
  syncFolder(dir);
}

}  // namespace impnav
