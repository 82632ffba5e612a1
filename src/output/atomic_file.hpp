// Files replaced all at once: written beside the target, flushed to disk, then renamed over it.
#pragma once

#include <string>
#include <string_view>

namespace beams::output {

/// A file being written to replace `path` atomically. The bytes go to a temporary file in the
/// same folder (".<name>.tmp-XXXXXX"); commit() flushes it to disk (fsync), closes it and renames
/// it over `path`, so readers see either the previous file or the complete new one. Until then
/// `path` is untouched: if the writer is destroyed without commit(), a write fails, or the
/// process receives SIGINT, SIGTERM, SIGHUP or SIGPIPE, the temporary file is removed and the
/// previous file (or no file) stays. Only SIGKILL and power loss can leave the temporary file
/// behind, never a truncated `path`. A new file gets the permissions 0666 minus the umask; a
/// replaced file keeps its permissions. `path` names the file itself: a symbolic link at `path`
/// is replaced, not followed.
/// Errors throw std::runtime_error naming `what` (e.g. "--output") and the path.
class atomic_file {
 public:
  /// Creates the temporary file. REQUIRES: `path` is not empty.
  atomic_file(std::string path, std::string what);
  ~atomic_file();
  atomic_file(const atomic_file&) = delete;
  atomic_file& operator=(const atomic_file&) = delete;

  /// Appends bytes to the temporary file (unbuffered: each call is one or more write(2)).
  void write(std::string_view bytes);
  /// Makes the new contents visible at `path`. After it, the object only releases nothing.
  void commit();

  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(std::string_view action, int error_number);
  void discard() noexcept;

  std::string path_, what_, temporary_;
  int fd_ = -1;
  int slot_ = -1;  ///< index of the temporary name in the signal-handler registry
};

/// Writes `contents` to `path` through an atomic_file (see there).
void write_file_atomically(const std::string& path, std::string_view contents,
                           const std::string& what);

}  // namespace beams::output
