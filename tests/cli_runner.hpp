// Runs the beams-design executable from the tests: exit status, stdout and stderr apart.
#pragma once

#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#ifndef BEAMS_CLI
#error "BEAMS_CLI must name the beams-design executable"
#endif

namespace beams::testing {

struct cli_outcome {
  int status = -1;     ///< exit status, or -1 when the process did not exit normally
  std::string out;     ///< standard output
  std::string err;     ///< standard error
  std::string output;  ///< out followed by err, for checks that do not care which
};

namespace detail {
inline std::string read_all(int fd) {
  std::string text;
  char buffer[4096];
  lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<std::size_t>(n));
  return text;
}
}  // namespace detail

/// Runs BEAMS_CLI with `args` (no shell), capturing stdout and stderr in temporary files.
/// `while_running`, when given, is called with the child's pid once it is started (to signal
/// it, say) before the runner waits for it.
template <class WhileRunning>
cli_outcome run_cli_with(const std::vector<std::string>& args, WhileRunning&& while_running) {
  char out_name[] = "/tmp/beams_cli_out_XXXXXX", err_name[] = "/tmp/beams_cli_err_XXXXXX";
  const int out_fd = mkstemp(out_name), err_fd = mkstemp(err_name);
  REQUIRE(out_fd >= 0);
  REQUIRE(err_fd >= 0);
  unlink(out_name);
  unlink(err_name);
  std::vector<std::string> storage{BEAMS_CLI};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  while_running(pid);
  int wstatus = 0;
  REQUIRE(waitpid(pid, &wstatus, 0) == pid);
  cli_outcome result;
  result.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
  result.out = detail::read_all(out_fd);
  result.err = detail::read_all(err_fd);
  result.output = result.out + result.err;
  close(out_fd);
  close(err_fd);
  return result;
}

inline cli_outcome run_cli(const std::vector<std::string>& args) {
  return run_cli_with(args, [](pid_t) {});
}

/// The same with the arguments as one string of words separated by spaces (no quoting).
inline cli_outcome run_cli(const std::string& words) {
  std::vector<std::string> args;
  std::istringstream in(words);
  for (std::string word; in >> word;) args.push_back(word);
  return run_cli(args);
}

}  // namespace beams::testing
