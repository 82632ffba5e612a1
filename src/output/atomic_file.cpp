// Atomic file replacement: temporary file in the same folder, fsync, rename (see atomic_file.hpp).
#include "output/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace beams::output {

namespace {

// The temporary files open in this process, so that a terminating signal can remove them. The
// handler only reads these with async-signal-safe calls (unlink, sigaction, raise).
constexpr std::size_t max_open = 8, max_name = 4096;
std::array<std::array<char, max_name>, max_open> temporary_names;
std::array<std::atomic<bool>, max_open> in_use{};
constexpr std::array<int, 4> cleanup_signals = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
std::array<struct sigaction, cleanup_signals.size()> previous_actions;
std::array<bool, cleanup_signals.size()> installed{};
std::mutex registry_mutex;
std::size_t open_count = 0;

extern "C" void remove_temporaries_and_die(int signal_number) {
  for (std::size_t i = 0; i < max_open; ++i)
    if (in_use[i].load(std::memory_order_acquire)) unlink(temporary_names[i].data());
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  sigaction(signal_number, &fallback, nullptr);
  raise(signal_number);
}

/// Registers a temporary name; installs the handler on the signals that would kill the process
/// (those whose disposition is the default: a program's own handler or SIG_IGN is left alone).
int register_temporary(const std::string& name) {
  std::lock_guard lock(registry_mutex);
  for (std::size_t i = 0; i < max_open; ++i) {
    if (in_use[i].load()) continue;
    std::memcpy(temporary_names[i].data(), name.c_str(), name.size() + 1);
    in_use[i].store(true, std::memory_order_release);
    if (open_count++ == 0)
      for (std::size_t s = 0; s < cleanup_signals.size(); ++s) {
        struct sigaction current {};
        installed[s] = false;
        if (sigaction(cleanup_signals[s], nullptr, &current) != 0 || current.sa_handler != SIG_DFL)
          continue;
        struct sigaction action {};
        action.sa_handler = remove_temporaries_and_die;
        sigemptyset(&action.sa_mask);
        installed[s] = sigaction(cleanup_signals[s], &action, &previous_actions[s]) == 0;
      }
    return static_cast<int>(i);
  }
  return -1;  // more than max_open at once: still atomic, only not removed on a signal
}

void unregister_temporary(int slot) {
  if (slot < 0) return;
  std::lock_guard lock(registry_mutex);
  in_use[static_cast<std::size_t>(slot)].store(false, std::memory_order_release);
  if (--open_count == 0)
    for (std::size_t s = 0; s < cleanup_signals.size(); ++s)
      if (installed[s]) sigaction(cleanup_signals[s], &previous_actions[s], nullptr);
}

std::string folder_of(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// `path` with its symbolic links followed (the final target, which may not exist yet).
/// Returns false with errno set when a link cannot be read or there are more than 40 in a row
/// (ELOOP, as the kernel counts); a path that cannot be looked at is left to the later steps.
bool follow_links(std::string& path) {
  for (int hops = 0; hops <= 40; ++hops) {
    struct stat info {};
    if (lstat(path.c_str(), &info) != 0) return true;  // a new file, or an error reported later
    if (!S_ISLNK(info.st_mode)) return true;
    std::string target(PATH_MAX, '\0');
    const ssize_t n = readlink(path.c_str(), target.data(), target.size());
    if (n < 0) return false;
    if (static_cast<std::size_t>(n) >= target.size()) {
      errno = ENAMETOOLONG;
      return false;
    }
    target.resize(static_cast<std::size_t>(n));
    if (target.empty()) {
      errno = ENOENT;
      return false;
    }
    if (target.front() == '/' || path.find('/') == std::string::npos)
      path = target;
    else
      path = folder_of(path) + "/" + target;
  }
  errno = ELOOP;
  return false;
}

/// The part of a temporary's name that comes from the target's name: the name itself, or when
/// ".NAME.tmp-XXXXXX" would pass NAME_MAX, a prefix (cut on a UTF-8 character boundary) and a
/// hash of the whole name, so that the same target always gets the same stem.
std::string temporary_stem(const std::string& name, std::size_t name_max) {
  constexpr std::size_t decoration = 1 + 5 + 6;  // "." ".tmp-" "XXXXXX"
  if (name.size() + decoration <= name_max) return name;
  std::uint32_t hash = 2166136261u;  // FNV-1a
  for (unsigned char c : name) hash = (hash ^ c) * 16777619u;
  const std::string tag = fmt::format("~{:08x}", hash);
  std::size_t cut = name_max > decoration + tag.size() ? name_max - decoration - tag.size() : 0;
  while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;
  return name.substr(0, cut) + tag;
}

/// Removes the temporaries ".STEM.tmp-XXXXXX" in `folder` that a killed writer left: regular
/// files of this user that no live writer holds locked. Writers create and lock their
/// temporary under a shared lock of the folder and this runs under an exclusive one, so a
/// temporary is never seen between its creation and its lock. Best effort: a folder that cannot
/// be opened or locked is left alone.
void remove_stale_temporaries(int folder_fd, const std::string& stem) {
  if (flock(folder_fd, LOCK_EX) != 0) return;
  const int listing_fd = dup(folder_fd);
  DIR* listing = listing_fd >= 0 ? fdopendir(listing_fd) : nullptr;
  if (!listing) {
    if (listing_fd >= 0) close(listing_fd);
    flock(folder_fd, LOCK_UN);
    return;
  }
  const std::string prefix = "." + stem + ".tmp-";
  std::vector<std::string> stale;
  while (const dirent* entry = readdir(listing)) {
    const std::string_view name = entry->d_name;
    if (name.size() == prefix.size() + 6 && name.starts_with(prefix)) stale.emplace_back(name);
  }
  closedir(listing);
  for (const std::string& name : stale) {
    const int fd = openat(folder_fd, name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) continue;
    struct stat opened {};
    struct stat now {};
    if (fstat(fd, &opened) == 0 && S_ISREG(opened.st_mode) && opened.st_uid == geteuid() &&
        flock(fd, LOCK_EX | LOCK_NB) == 0 &&
        fstatat(folder_fd, name.c_str(), &now, AT_SYMLINK_NOFOLLOW) == 0 &&
        now.st_dev == opened.st_dev && now.st_ino == opened.st_ino)
      unlinkat(folder_fd, name.c_str(), 0);
    close(fd);
  }
  flock(folder_fd, LOCK_UN);
}

}  // namespace

atomic_file::atomic_file(std::string path, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  if (path_.empty() || path_.back() == '/') fail("cannot write to", EISDIR);
  target_ = path_;
  if (!follow_links(target_)) fail("cannot follow the link", errno);
  mode_t mode;
  struct stat existing {};
  if (stat(target_.c_str(), &existing) == 0) {
    if (S_ISDIR(existing.st_mode)) fail("cannot write to", EISDIR);
    if (S_ISCHR(existing.st_mode) || S_ISFIFO(existing.st_mode)) {
      // Not a file to replace: write to the device or pipe itself (docs in the header).
      direct_ = true;
      do fd_ = open(target_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      while (fd_ < 0 && errno == EINTR);
      if (fd_ < 0) fail("cannot write to", errno);
      return;
    }
    if (!S_ISREG(existing.st_mode))
      fail_because("cannot write to", S_ISBLK(existing.st_mode)
                                          ? "a block device, not a file (refused)"
                                      : S_ISSOCK(existing.st_mode) ? "a socket, not a file"
                                                                   : "not a regular file");
    mode = existing.st_mode & 07777;
  } else {
    const mode_t mask = umask(0);
    umask(mask);
    mode = 0666 & ~mask;
  }
  const std::string folder = folder_of(target_);
  const long name_max = pathconf(folder.c_str(), _PC_NAME_MAX);
  const std::string stem = temporary_stem(
      name_of(target_), name_max > 0 ? static_cast<std::size_t>(name_max) : NAME_MAX);
  std::string temporary = (folder == "/" ? "" : folder) + "/." + stem + ".tmp-XXXXXX";
  if (temporary.size() >= max_name) fail("cannot write to", ENAMETOOLONG);
  temporary_ = std::move(temporary);
  const int folder_fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder_fd >= 0) remove_stale_temporaries(folder_fd, stem);
  // Create and lock the temporary under a shared lock of the folder (see
  // remove_stale_temporaries), with the cleanup signals blocked while the name exists but is not
  // yet registered.
  if (folder_fd >= 0) flock(folder_fd, LOCK_SH);
  sigset_t block, old;
  sigemptyset(&block);
  for (int s : cleanup_signals) sigaddset(&block, s);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  fd_ = mkostemp(temporary_.data(), O_CLOEXEC);
  const int error_number = errno;
  if (fd_ >= 0) {
    slot_ = register_temporary(temporary_);
    flock(fd_, LOCK_EX);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (folder_fd >= 0) close(folder_fd);  // also releases the shared lock
  if (fd_ < 0) {
    temporary_.clear();
    fail("cannot create a file beside", error_number);
  }
  if (fchmod(fd_, mode) != 0) fail("cannot set the permissions of", errno);
}

atomic_file::~atomic_file() {
  discard();
}

void atomic_file::write(std::string_view bytes) {
  if (fd_ < 0) throw std::logic_error("atomic_file::write after commit");
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", errno);
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void atomic_file::commit() {
  if (fd_ < 0) throw std::logic_error("atomic_file::commit twice");
  if (direct_) {
    const int fd = fd_;
    fd_ = -1;
    if (close(fd) != 0 && errno != EINTR) fail("cannot write", errno);
    return;
  }
  // fsync can say EINVAL on file systems without it (e.g. some FUSE): nothing to flush there.
  if (fsync(fd_) != 0 && errno != EINVAL) fail("cannot flush", errno);
  // Renamed while still open, so the lock that marks it live is held until it has its name.
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) fail("cannot replace", errno);
  temporary_.clear();
  unregister_temporary(slot_);
  slot_ = -1;
  close(fd_);  // flushed above: a late close error cannot lose what is on disk
  fd_ = -1;
  // Make the rename itself durable; a failure here leaves a complete file either way.
  const int folder = open(folder_of(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder >= 0) {
    fsync(folder);
    close(folder);
  }
}

void atomic_file::fail(std::string_view action, int error_number) {
  discard();
  throw std::runtime_error(
      fmt::format("{} {} '{}': {}", action, what_, path_, std::strerror(error_number)));
}

void atomic_file::fail_because(std::string_view action, std::string_view reason) {
  discard();
  throw std::runtime_error(fmt::format("{} {} '{}': {}", action, what_, path_, reason));
}

void atomic_file::discard() noexcept {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) unlink(temporary_.c_str());
  temporary_.clear();
  unregister_temporary(slot_);
  slot_ = -1;
}

void write_file_atomically(const std::string& path, std::string_view contents,
                           const std::string& what) {
  atomic_file file(path, what);
  file.write(contents);
  file.commit();
}

}  // namespace beams::output
