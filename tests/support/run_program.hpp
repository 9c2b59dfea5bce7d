// Test support: run a built program through the shell and collect its exit status and output.
#pragma once

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace gouge::testing {

/// What a program run produced.
struct ProgramResult {
  int status = -1;  ///< exit status; -1 when the program was killed by a signal
  std::string out;  ///< everything it wrote on stdout
  std::string err;  ///< everything it wrote on stderr
};

/// The whole content of the file at `path` (empty when it cannot be read).
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace detail {
/// The scratch folders this process made; removed with their contents when it exits.
struct ScratchFolders {
  std::vector<std::filesystem::path> paths;
  ScratchFolders() = default;
  ScratchFolders(const ScratchFolders&) = delete;
  ScratchFolders& operator=(const ScratchFolders&) = delete;
  ~ScratchFolders() {
    std::error_code ignored;
    for (const auto& p : paths) std::filesystem::remove_all(p, ignored);
  }
};
inline ScratchFolders& scratch_folders() {
  static ScratchFolders folders;
  return folders;
}
}  // namespace detail

/// A scratch folder under the system temporary directory that belongs to this process only
/// (`gouge_<tag>_<pid>`), created when missing and removed when the process exits. CTest runs
/// the test cases of one program as separate processes in parallel, so nothing written here
/// collides with another case (or with another build's run of the same test).
inline std::filesystem::path scratch_dir(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() / ("gouge_" + tag + "_" + std::to_string(::getpid()));
  if (std::filesystem::create_directories(dir)) detail::scratch_folders().paths.push_back(dir);
  return dir;
}

/// A fresh, empty folder `name` in this process's scratch folder `tag` (scratch_dir): what a
/// test case that writes files starts from.
inline std::filesystem::path fresh_dir(const std::string& tag, const std::string& name) {
  const auto dir = scratch_dir(tag) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `program` with `args` (a shell word list, quoted by the caller where needed) through
/// /bin/sh and returns its exit status, stdout and stderr. The output goes through two files of
/// this process's scratch folder `run`, unique per call and removed afterwards.
inline ProgramResult run_program(const std::string& program, const std::string& args) {
  static std::atomic<int> counter = 0;
  const auto dir = scratch_dir("run");
  const std::string stem = std::to_string(++counter);
  const auto out = dir / (stem + ".out"), err = dir / (stem + ".err");
  const std::string command = "'" + program + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int raw = std::system(command.c_str());
  ProgramResult r{raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
  std::error_code ignored;
  std::filesystem::remove(out, ignored);
  std::filesystem::remove(err, ignored);
  return r;
}

}  // namespace gouge::testing
