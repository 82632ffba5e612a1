// Atomic file replacement: temporary file in the same folder, fsync, rename (see atomic_file.hpp).
#include "output/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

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

}  // namespace

atomic_file::atomic_file(std::string path, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  if (path_.empty() || path_.back() == '/') fail("cannot write to", EISDIR);
  mode_t mode;
  struct stat existing {};
  if (stat(path_.c_str(), &existing) == 0) {
    if (S_ISDIR(existing.st_mode)) fail("cannot write to", EISDIR);
    mode = existing.st_mode & 07777;
  } else {
    const mode_t mask = umask(0);
    umask(mask);
    mode = 0666 & ~mask;
  }
  const auto slash = path_.rfind('/');
  const std::string name = slash == std::string::npos ? path_ : path_.substr(slash + 1);
  const std::string folder = folder_of(path_);
  std::string temporary = (folder == "/" ? "" : folder) + "/." + name + ".tmp-XXXXXX";
  if (temporary.size() >= max_name) fail("cannot write to", ENAMETOOLONG);
  temporary_ = std::move(temporary);
  // Block the cleanup signals while the name exists but is not yet registered.
  sigset_t block, old;
  sigemptyset(&block);
  for (int s : cleanup_signals) sigaddset(&block, s);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  fd_ = mkstemp(temporary_.data());
  const int error_number = errno;
  if (fd_ >= 0) slot_ = register_temporary(temporary_);
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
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
  // fsync can say EINVAL on file systems without it (e.g. some FUSE): nothing to flush there.
  if (fsync(fd_) != 0 && errno != EINVAL) fail("cannot flush", errno);
  const int fd = fd_;
  fd_ = -1;
  if (close(fd) != 0) fail("cannot write", errno);
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) fail("cannot replace", errno);
  temporary_.clear();
  unregister_temporary(slot_);
  slot_ = -1;
  // Make the rename itself durable; a failure here leaves a complete file either way.
  const int folder = open(folder_of(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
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
