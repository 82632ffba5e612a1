// A fresh scratch directory under /tmp for one test, removed with its contents at the end.
#pragma once

#include <doctest/doctest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace beams::testing {

struct scratch_dir {
  std::string dir;
  scratch_dir() {
    char name[] = "/tmp/beams_test_XXXXXX";
    REQUIRE(mkdtemp(name) != nullptr);
    dir = name;
  }
  ~scratch_dir() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
  scratch_dir(const scratch_dir&) = delete;
  scratch_dir& operator=(const scratch_dir&) = delete;
  std::string path(const std::string& name) const { return dir + "/" + name; }
};

}  // namespace beams::testing
