// Atomic file replacement: a failed or interrupted write leaves the previous file and no debris.
#include "output/atomic_file.hpp"

#include <doctest/doctest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using beams::output::atomic_file;
using beams::output::write_file_atomically;

namespace {

/// A fresh empty folder, removed at the end of the test.
struct scratch_folder {
  fs::path path;
  scratch_folder() {
    std::string pattern = (fs::temp_directory_path() / "beams_atomic_XXXXXX").string();
    REQUIRE(mkdtemp(pattern.data()) != nullptr);
    path = pattern;
  }
  ~scratch_folder() { fs::remove_all(path); }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& entry : fs::directory_iterator(path))
      out.push_back(entry.path().filename().string());
    return out;
  }
};

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_plain(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

TEST_SUITE("atomic_file") {
  TEST_CASE("a write creates the file with its contents and leaves nothing else") {
    scratch_folder folder;
    const fs::path target = folder.path / "out.svg";
    write_file_atomically(target.string(), "<svg/>\n", "--output");
    CHECK(contents(target) == "<svg/>\n");
    CHECK(folder.names() == std::vector<std::string>{"out.svg"});
  }

  TEST_CASE("a write replaces the previous file and keeps its permissions") {
    scratch_folder folder;
    const fs::path target = folder.path / "out.svg";
    write_plain(target, "old");
    REQUIRE(chmod(target.c_str(), 0640) == 0);
    write_file_atomically(target.string(), "new contents", "--output");
    CHECK(contents(target) == "new contents");
    struct stat info {};
    REQUIRE(stat(target.c_str(), &info) == 0);
    CHECK((info.st_mode & 07777) == 0640);
  }

  TEST_CASE("nothing is visible at the path until commit, and no commit keeps the previous file") {
    scratch_folder folder;
    const fs::path target = folder.path / "out.csv";
    write_plain(target, "previous");
    {
      atomic_file file(target.string(), "--output");
      file.write("half of the new");
      CHECK(contents(target) == "previous");
      CHECK(folder.names().size() == 2);  // the target and the temporary beside it
    }  // destroyed without commit: an exception unwinding through the writer
    CHECK(contents(target) == "previous");
    CHECK(folder.names() == std::vector<std::string>{"out.csv"});
  }

  TEST_CASE("a write that fails midway leaves the previous file and removes the temporary") {
    scratch_folder folder;
    const fs::path target = folder.path / "big.svg";
    write_plain(target, "previous");
    // In a child: a file size limit makes write(2) fail with EFBIG after 4 KiB.
    std::fflush(nullptr);
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      std::signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{4096, 4096};
      setrlimit(RLIMIT_FSIZE, &limit);
      try {
        write_file_atomically(target.string(), std::string(1 << 20, 'x'), "--output");
      } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        _exit(message.find("--output") != std::string::npos &&
                      message.find("big.svg") != std::string::npos
                  ? 42
                  : 1);
      }
      _exit(0);
    }
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 42);  // it threw, naming the option and the file
    CHECK(contents(target) == "previous");
    CHECK(folder.names() == std::vector<std::string>{"big.svg"});
  }

  TEST_CASE("a run interrupted during the write leaves the previous file, or no file") {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      for (bool previous : {true, false}) {
        CAPTURE(sig);
        CAPTURE(previous);
        scratch_folder folder;
        const fs::path target = folder.path / "plot.svg";
        if (previous) write_plain(target, "previous");
        std::fflush(nullptr);
        const pid_t pid = fork();
        REQUIRE(pid >= 0);
        if (pid == 0) {
          std::signal(sig, SIG_DFL);
          try {
            atomic_file file(target.string(), "--plot");
            file.write(std::string(100000, 'x'));
            raise(sig);  // as if Ctrl-C or kill arrived in the middle of the write
            file.write("never");
            file.commit();
          } catch (...) {
            _exit(3);
          }
          _exit(0);
        }
        int status = 0;
        REQUIRE(waitpid(pid, &status, 0) == pid);
        CHECK(WIFSIGNALED(status));  // the signal still ends the process
        if (WIFSIGNALED(status)) CHECK(WTERMSIG(status) == sig);
        if (previous) {
          CHECK(contents(target) == "previous");
          CHECK(folder.names() == std::vector<std::string>{"plot.svg"});
        } else {
          CHECK(folder.names().empty());
        }
      }
    }
  }

  TEST_CASE("a signal handler of the program's own is left alone, and restored after") {
    scratch_folder folder;
    static volatile std::sig_atomic_t seen = 0;
    auto previous = std::signal(SIGHUP, [](int) { seen = 1; });
    {
      atomic_file file((folder.path / "a").string(), "--output");
      file.write("a");
      raise(SIGHUP);
      file.commit();
    }
    CHECK(seen == 1);
    CHECK(contents(folder.path / "a") == "a");
    seen = 0;
    raise(SIGHUP);
    CHECK(seen == 1);
    std::signal(SIGHUP, previous);
  }

  TEST_CASE("a missing folder or a directory as target is an error naming the option") {
    scratch_folder folder;
    const auto message = [](const std::string& path) {
      try {
        write_file_atomically(path, "x", "--output");
      } catch (const std::runtime_error& e) {
        return std::string(e.what());
      }
      return std::string("no error");
    };
    const std::string missing = message((folder.path / "no/such/file.svg").string());
    CHECK(missing.find("--output") != std::string::npos);
    CHECK(missing.find("No such file or directory") != std::string::npos);
    const std::string directory = message(folder.path.string());
    CHECK(directory.find("Is a directory") != std::string::npos);
    CHECK(fs::is_directory(folder.path));
    CHECK(folder.names().empty());
  }

  TEST_CASE("a file name without a folder is written in the working directory") {
    scratch_folder folder;
    const fs::path here = fs::current_path();
    fs::current_path(folder.path);
    write_file_atomically("plain.txt", "text", "--output");
    fs::current_path(here);
    CHECK(contents(folder.path / "plain.txt") == "text");
    CHECK(folder.names() == std::vector<std::string>{"plain.txt"});
  }
}
