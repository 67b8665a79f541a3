// scratch_dir.hpp — a temporary folder for a test's files, removed with its contents at the end
// of its scope (unique per process and instance). Tests that write data files to load (an
// experiment naming shipped bridges and vehicles by absolute path, say) use it.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

namespace vbi::testing {

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag = "vbi_test") {
    static std::atomic<int> n{0};
    dir_ = std::filesystem::temp_directory_path() /
           (tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    std::filesystem::create_directories(dir_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  /// Writes `text` to `name` inside the folder; returns its path.
  std::filesystem::path Write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = dir_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

}  // namespace vbi::testing
