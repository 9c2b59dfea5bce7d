// The run directory: file names, the treatment of an existing run, the lock.
#include <gouge/experiment/run_directory.hpp>
#include <gouge/io/files.hpp>

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace gouge::experiment {
namespace fs = std::filesystem;
using io::IoError;

namespace {

constexpr std::array<std::string_view, 8> run_file_names{"config.toml",  "timeseries.csv",        "events.csv",
                                                         "summary.json", "checkpoint.bin",        "snapshots.pvd",
                                                         "events.pvd",   "failure_checkpoint.bin"};

std::string errno_text(int err) { return std::generic_category().message(err); }

}  // namespace

std::span<const std::string_view> run_files() noexcept { return run_file_names; }

RunPaths::RunPaths(const fs::path& run_dir)
    : dir(run_dir),
      config(run_dir / "config.toml"),
      timeseries(run_dir / "timeseries.csv"),
      events(run_dir / "events.csv"),
      summary(run_dir / "summary.json"),
      checkpoint(run_dir / "checkpoint.bin"),
      failure_checkpoint(run_dir / "failure_checkpoint.bin"),
      pvd(run_dir / "snapshots.pvd"),
      events_pvd(run_dir / "events.pvd"),
      snapshots(run_dir / "snapshots"),
      lock(run_dir / ".lock") {}

void prepare_output_dir(const fs::path& dir, ExistingRun mode) {
  std::error_code ec;
  const auto status = fs::status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw IoError(fmt::format("{}: exists and is not a directory", dir.string()));
  }
  if (!fs::exists(status)) {
    if (mode == ExistingRun::resume) throw IoError(fmt::format("{}: no such directory to resume", dir.string()));
    fs::create_directories(dir, ec);
    if (ec) throw IoError(fmt::format("{}: cannot create the output directory: {}", dir.string(), ec.message()));
  }
  // Writable? Create and remove a probe file (access(2) ignores read-only mounts and ACL details).
  {
    const fs::path probe = io::unique_temp_name(dir / ".gouge-probe");
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) {
      throw IoError(fmt::format("{}: the output directory is not writable: {}", dir.string(), errno_text(errno)));
    }
    ::close(fd);
    fs::remove(probe, ec);
  }
  std::string found;
  for (std::string_view name : run_file_names) {
    if (fs::exists(dir / name, ec)) found += (found.empty() ? "" : ", ") + std::string(name);
  }
  switch (mode) {
    case ExistingRun::refuse:
      if (!found.empty()) {
        throw IoError(
            fmt::format("{}: already holds a run ({}); use --resume to continue it or --force to overwrite it",
                        dir.string(), found));
      }
      break;
    case ExistingRun::overwrite:
      for (std::string_view name : run_file_names) {
        fs::remove(dir / name, ec);
        if (ec) throw IoError(fmt::format("{}: cannot remove: {}", (dir / name).string(), ec.message()));
      }
      fs::remove_all(RunPaths(dir).snapshots, ec);
      if (ec) throw IoError(fmt::format("{}: cannot remove: {}", RunPaths(dir).snapshots.string(), ec.message()));
      break;
    case ExistingRun::resume:
      if (found.empty()) throw IoError(fmt::format("{}: holds no run to resume", dir.string()));
      break;
  }
}

RunLock::RunLock(const fs::path& dir) {
  const fs::path path = RunPaths(dir).lock;
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw IoError(fmt::format("{}: cannot open the lock file: {}", path.string(), errno_text(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char holder[32] = {};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      std::string pid(holder, n > 0 ? static_cast<std::size_t>(n) : 0);
      while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
      throw IoError(
          fmt::format("{}: another run (PID {}) is using this directory; wait for it or choose another "
                      "--out",
                      dir.string(), pid.empty() ? "unknown" : pid));
    }
    throw IoError(fmt::format("{}: cannot lock: {}", path.string(), errno_text(err)));
  }
  const std::string pid = fmt::format("{}\n", ::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // the lock holds without the PID; the message of a second run then says "unknown"
  }
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

}  // namespace gouge::experiment
