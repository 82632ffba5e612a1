// Files replaced all at once: written beside the target, flushed to disk, then renamed over it.
#pragma once

#include <string>
#include <string_view>

namespace beams::output {

/// A file being written to replace `path` atomically. The bytes go to a temporary file in the
/// same folder (".<name>.tmp-XXXXXX"); commit() flushes it to disk (fsync), renames it over
/// `path` and closes it, so readers see either the previous file or the complete new one. Until
/// then `path` is untouched: if the writer is destroyed without commit(), a write fails, or the
/// process receives SIGINT, SIGTERM, SIGHUP or SIGPIPE, the temporary file is removed and the
/// previous file (or no file) stays. Only SIGKILL and power loss can leave the temporary file
/// behind, never a truncated `path`; such a stale temporary of ours (same name pattern, owned by
/// this user, not locked by a live writer: each writer holds an flock on its temporary) is
/// removed by the next write to the same path. A new file gets the permissions 0666 minus the
/// umask; a replaced file keeps its permissions.
///
/// What `path` names:
/// - a symbolic link (or a chain of them, dangling or not) is followed: its final target is
///   replaced atomically, with the temporary beside the target, and the link stays a link;
/// - a character device (/dev/null, a terminal) or a FIFO is not a file that can be replaced:
///   the bytes are written to it directly (opening a FIFO waits for a reader, as a shell's `>`
///   does), nothing is renamed, and the node stays what it was. Such a write is not atomic;
/// - a directory, a block device or a socket is refused (std::runtime_error, one line).
/// Temporary names stay within the folder's NAME_MAX: a name too long for the suffix is
/// shortened to a prefix of it plus a hash of the whole name ("~1a2b3c4d"), so every valid
/// name can be written.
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
  [[noreturn]] void fail_because(std::string_view action, std::string_view reason);
  void discard() noexcept;

  std::string path_, what_;
  std::string target_;     ///< `path` with its symbolic links followed: what gets replaced
  std::string temporary_;  ///< empty when writing directly (a device or FIFO)
  int fd_ = -1;
  bool direct_ = false;  ///< writing straight to a character device or FIFO
  int slot_ = -1;        ///< index of the temporary name in the signal-handler registry
};

/// Writes `contents` to `path` through an atomic_file (see there).
void write_file_atomically(const std::string& path, std::string_view contents,
                           const std::string& what);

}  // namespace beams::output
