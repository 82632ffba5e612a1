// Atomic file replacement: a failed or interrupted write leaves the previous file and no debris.
#include "output/atomic_file.hpp"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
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

std::string error_of(const std::string& path, const std::string& text = "x") {
  try {
    write_file_atomically(path, text, "--output");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

bool is_link(const fs::path& path) {
  struct stat info {};
  return lstat(path.c_str(), &info) == 0 && S_ISLNK(info.st_mode);
}

/// In a child: starts writing `path`, then dies by SIGKILL before the commit.
void killed_during_write(const fs::path& path) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    atomic_file file(path.string(), "--output");
    file.write(std::string(10000, 'k'));
    raise(SIGKILL);
    _exit(0);
  }
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFSIGNALED(status));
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

  TEST_CASE("a symbolic link is followed: its target is replaced atomically, the link stays") {
    scratch_folder folder;
    fs::create_directory(folder.path / "real");
    const fs::path target = folder.path / "real" / "family.json";
    write_plain(target, "old");
    REQUIRE(chmod(target.c_str(), 0600) == 0);
    fs::create_symlink("real/family.json", folder.path / "link.json");          // relative link
    fs::create_symlink(folder.path / "link.json", folder.path / "chain.json");  // link to a link
    write_file_atomically((folder.path / "chain.json").string(), "new", "--save");
    CHECK(is_link(folder.path / "chain.json"));
    CHECK(is_link(folder.path / "link.json"));
    CHECK(contents(target) == "new");
    struct stat info {};
    REQUIRE(stat(target.c_str(), &info) == 0);
    CHECK((info.st_mode & 07777) == 0600);
    // The temporary was beside the target, and nothing is left in either folder.
    std::vector<std::string> names = folder.names();
    std::sort(names.begin(), names.end());
    CHECK(names == std::vector<std::string>{"chain.json", "link.json", "real"});
    CHECK(fs::directory_iterator(folder.path / "real")->path().filename() == "family.json");
  }

  TEST_CASE("a dangling link creates its target; a loop of links is refused naming the option") {
    scratch_folder folder;
    fs::create_symlink("made.txt", folder.path / "dangling");
    write_file_atomically((folder.path / "dangling").string(), "made", "--output");
    CHECK(is_link(folder.path / "dangling"));
    CHECK(contents(folder.path / "made.txt") == "made");
    fs::create_symlink("loop_b", folder.path / "loop_a");
    fs::create_symlink("loop_a", folder.path / "loop_b");
    const std::string loop = error_of((folder.path / "loop_a").string());
    CHECK(loop.find("--output") != std::string::npos);
    CHECK(loop.find("loop_a") != std::string::npos);
    CHECK(loop.find(std::strerror(ELOOP)) != std::string::npos);
    CHECK(is_link(folder.path / "loop_a"));
    CHECK(is_link(folder.path / "loop_b"));
  }

  TEST_CASE("a FIFO is written directly and stays a FIFO") {
    scratch_folder folder;
    const fs::path fifo = folder.path / "pipe";
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
    const std::string text(200000, 'f');  // more than a pipe buffer: the reader must drain it
    std::string received;
    std::thread reader([&] {
      const int fd = open(fifo.c_str(), O_RDONLY);
      if (fd < 0) return;
      char buffer[4096];
      ssize_t n;
      while ((n = read(fd, buffer, sizeof buffer)) > 0)
        received.append(buffer, static_cast<std::size_t>(n));
      close(fd);
    });
    write_file_atomically(fifo.string(), text, "--output");
    reader.join();
    CHECK(received == text);
    struct stat info {};
    REQUIRE(lstat(fifo.c_str(), &info) == 0);
    CHECK(S_ISFIFO(info.st_mode));
    CHECK(folder.names() == std::vector<std::string>{"pipe"});
  }

  TEST_CASE("a character device (a link to /dev/null) is written directly, never replaced") {
    struct stat before {};
    if (stat("/dev/null", &before) != 0 || !S_ISCHR(before.st_mode)) return;  // no /dev/null here
    scratch_folder folder;
    fs::create_symlink("/dev/null", folder.path / "null");
    write_file_atomically((folder.path / "null").string(), "discarded", "--output");
    CHECK(is_link(folder.path / "null"));
    struct stat after {};
    REQUIRE(stat("/dev/null", &after) == 0);  // only read: it still is the same device
    CHECK(S_ISCHR(after.st_mode));
    CHECK(after.st_rdev == before.st_rdev);
    CHECK(after.st_ino == before.st_ino);
    CHECK(folder.names() == std::vector<std::string>{"null"});
  }

  TEST_CASE("a socket is refused with one line, and stays") {
    scratch_folder folder;
    const fs::path path = folder.path / "sock";
    const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
    REQUIRE(fd >= 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    REQUIRE(path.string().size() < sizeof address.sun_path);
    std::strcpy(address.sun_path, path.c_str());
    REQUIRE(bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0);
    CHECK(error_of(path.string()) ==
          "cannot write to --output '" + path.string() + "': a socket, not a file");
    close(fd);
    struct stat info {};
    REQUIRE(lstat(path.c_str(), &info) == 0);
    CHECK(S_ISSOCK(info.st_mode));
  }

  TEST_CASE("names up to NAME_MAX can be written: the temporary's name is shortened to fit") {
    scratch_folder folder;
    for (std::size_t length : {243u, 244u, 250u, 255u}) {
      CAPTURE(length);
      const std::string name(length, 'n');
      const fs::path target = folder.path / name;
      write_file_atomically(target.string(), "long", "--output");
      CHECK(contents(target) == "long");
      write_file_atomically(target.string(), "again", "--output");  // replacing works too
      CHECK(contents(target) == "again");
      CHECK(folder.names() == std::vector<std::string>{name});
      fs::remove(target);
    }
    // A multibyte name is cut on a character boundary (the name stays valid UTF-8 text).
    std::string accents;
    while (accents.size() + 2 <= 254) accents += "\xc3\xa9";
    write_file_atomically((folder.path / accents).string(), "e", "--output");
    CHECK(contents(folder.path / accents) == "e");
    CHECK(folder.names() == std::vector<std::string>{accents});
  }

  TEST_CASE("a temporary left by a killed writer is removed by the next write to the path") {
    scratch_folder folder;
    for (const std::string& name : {std::string("out.json"), std::string(250, 'L')}) {
      CAPTURE(name.size());
      const fs::path target = folder.path / name;
      write_plain(target, "previous");
      killed_during_write(target);
      REQUIRE(folder.names().size() == 2);  // SIGKILL: the temporary is left behind
      CHECK(contents(target) == "previous");
      write_file_atomically(target.string(), "next", "--output");
      CHECK(contents(target) == "next");
      CHECK(folder.names() == std::vector<std::string>{name});
      fs::remove(target);
    }
  }

  TEST_CASE("stale-temporary removal spares a live writer's temporary and other names") {
    scratch_folder folder;
    const fs::path target = folder.path / "out.json";
    write_plain(folder.path / ".out.json.tmp-abc", "not ours: too short");
    write_plain(folder.path / ".other.json.tmp-abcdef", "another path's");
    atomic_file live(target.string(), "--output");
    live.write("the live writer's");
    write_file_atomically(target.string(), "second", "--output");
    CHECK(contents(target) == "second");
    CHECK(folder.names().size() == 4);  // target, the live temporary, the two others
    live.commit();                      // its temporary was not removed under it
    CHECK(contents(target) == "the live writer's");
    CHECK(folder.names().size() == 3);
  }
}
