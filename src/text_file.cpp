// Reading a text input file in bounded memory (see text_file.hpp).
#include "beams/text_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "beams/error.hpp"

namespace beams {

namespace {

std::string size_text(std::size_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return fmt::format("{} MiB", bytes >> 20);
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return fmt::format("{} KiB", bytes >> 10);
  return fmt::format("{} bytes", bytes);
}

/// Closes a descriptor on every way out.
struct descriptor {
  int fd;
  ~descriptor() {
    if (fd >= 0) close(fd);
  }
};

}  // namespace

std::string read_text_file(const std::string& path, std::size_t max_bytes, std::string_view what) {
  const auto cannot = [&](std::string_view why) {
    return input_error(fmt::format("cannot read {} '{}': {}", what, path, why));
  };
  const auto too_large = [&]() {
    return input_error(fmt::format("invalid {} '{}': larger than {}, the most this file may hold",
                                   what, path, size_text(max_bytes)));
  };
  if (path.empty()) throw input_error(fmt::format("invalid {} '': expected a file name", what));
  descriptor file{-1};
  do file.fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  while (file.fd < 0 && errno == EINTR);
  if (file.fd < 0) throw cannot(std::strerror(errno));
  struct stat info {};
  if (fstat(file.fd, &info) != 0) throw cannot(std::strerror(errno));
  if (S_ISDIR(info.st_mode)) throw cannot("it is a directory, not a file");
  if (S_ISREG(info.st_mode) && static_cast<std::size_t>(info.st_size) > max_bytes)
    throw too_large();
  std::string text;
  char buffer[65536];
  while (true) {
    const ssize_t n = read(file.fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EISDIR) throw cannot("it is a directory, not a file");
      throw cannot(std::strerror(errno));
    }
    if (n == 0) break;
    if (static_cast<std::size_t>(n) > max_bytes - text.size()) throw too_large();
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace beams
