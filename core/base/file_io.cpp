#include "core/base/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

namespace kosei {
namespace {

Error path_error(const std::string& path, const std::string& message) {
  return Error{path, 0, message};
}

std::string reason(int err) {
  return std::strerror(err);
}

// Closes a POSIX file descriptor when it goes out of scope.
struct FdCloser {
  int fd = -1;
  ~FdCloser() {
    if (fd >= 0) ::close(fd);
  }
};

// A name for the temporary file next to `path`: ".NAME.tmp-<random>" in the same directory, so the
// final rename never crosses a file system.
std::string temp_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  thread_local std::mt19937_64 rng{std::random_device{}()};
  const std::filesystem::path p(path);
  const std::string suffix =
      std::to_string(rng() ^ (static_cast<std::uint64_t>(::getpid()) << 20)) + "-" +
      std::to_string(counter++);
  return (p.parent_path() / ("." + p.filename().string() + ".tmp-" + suffix)).string();
}

// Creates a new temporary file (mode 0666 minus the umask, as for any new file).
int create_temp(const std::string& path, std::string& temp) {
  for (int attempt = 0; attempt < 16; ++attempt) {
    temp = temp_name(path);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

bool write_all(int fd, std::string_view content) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    content.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

// Writes and flushes the temporary file; returns 0 or the errno of the first failure.
int fill_temp(int fd, const std::string& path, std::string_view content) {
  if (!write_all(fd, content)) return errno;
  // Keep the permissions of a file being replaced.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) ::fchmod(fd, st.st_mode & 07777);
  if (::fsync(fd) != 0) return errno;
  return 0;
}

}  // namespace

Result<std::string> read_text_file(const std::string& path, size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return path_error(path, "is a directory");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return path_error(path, "cannot open file: " + reason(errno));
  std::string out;
  if (const auto size = std::filesystem::file_size(path, ec); !ec) {
    if (size > max_bytes) {
      std::fclose(f);
      return path_error(path, "file is larger than " + std::to_string(max_bytes) + " bytes");
    }
    out.reserve(static_cast<size_t>(size));
  }
  char buffer[1 << 16];
  while (true) {
    const size_t n = std::fread(buffer, 1, sizeof buffer, f);
    if (out.size() + n > max_bytes) {
      std::fclose(f);
      return path_error(path, "file is larger than " + std::to_string(max_bytes) + " bytes");
    }
    out.append(buffer, n);
    if (n < sizeof buffer) break;
  }
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) return path_error(path, "cannot read file: " + reason(err));
  return out;
}

Status write_file_atomic(const std::string& path, std::string_view content) {
  std::string temp;
  FdCloser fd{create_temp(path, temp)};
  if (fd.fd < 0) return path_error(path, "cannot write file: " + reason(errno));
  int err = fill_temp(fd.fd, path, content);
  if (::close(fd.fd) != 0 && err == 0) err = errno;
  fd.fd = -1;
  if (err == 0 && std::rename(temp.c_str(), path.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(temp.c_str());
    return path_error(path, "cannot write file: " + reason(err));
  }
  return Ok{};
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  const bool same = std::filesystem::equivalent(a, b, ec);
  return !ec && same;
}

}  // namespace kosei
