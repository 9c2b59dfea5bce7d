// Output directories and atomic writes (POSIX: open O_EXCL, write, fsync, rename).
#include <gouge/io/files.hpp>

#include <fmt/format.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace gouge::io {
namespace fs = std::filesystem;

namespace {

constexpr std::array<std::string_view, 6> run_file_names{"config.toml",  "timeseries.csv", "events.csv",
                                                         "summary.json", "checkpoint.bin", "snapshots.pvd"};

std::string errno_text(int err) { return std::generic_category().message(err); }

/// Closes a descriptor and removes a temporary file unless released.
struct TempFile {
    fs::path path;
    int fd = -1;
    bool keep = false;
    ~TempFile() {
        if (fd >= 0) ::close(fd);
        if (!keep) {
            std::error_code ignored;
            fs::remove(path, ignored);
        }
    }
};

/// A temporary name next to `target`, unique within this process and across processes.
fs::path temp_name(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    return fs::path(target).concat(fmt::format(".tmp.{}.{}", ::getpid(), counter++));
}

}  // namespace

std::span<const std::string_view> run_files() noexcept { return run_file_names; }

RunPaths::RunPaths(const fs::path& run_dir)
    : dir(run_dir),
      config(run_dir / "config.toml"),
      timeseries(run_dir / "timeseries.csv"),
      events(run_dir / "events.csv"),
      summary(run_dir / "summary.json"),
      checkpoint(run_dir / "checkpoint.bin"),
      pvd(run_dir / "snapshots.pvd"),
      snapshots(run_dir / "snapshots") {}

std::string RunPaths::particles_snapshot(std::uint64_t step) { return fmt::format("snapshots/particles_{:010}.vtp", step); }

std::string RunPaths::contacts_snapshot(std::uint64_t step) { return fmt::format("snapshots/contacts_{:010}.vtp", step); }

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
        const fs::path probe = temp_name(dir / ".gouge-probe");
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
                throw IoError(fmt::format("{}: already holds a run ({}); use --resume to continue it or --force "
                                          "to overwrite it",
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

void write_file_atomic(const fs::path& path, std::span<const std::byte> content) {
    TempFile tmp{temp_name(path)};
    tmp.fd = ::open(tmp.path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (tmp.fd < 0) throw IoError(fmt::format("{}: cannot create a temporary file: {}", path.string(), errno_text(errno)));
    const auto* data = reinterpret_cast<const char*>(content.data());
    std::size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(tmp.fd, data, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw IoError(fmt::format("{}: write failed: {}", path.string(), errno_text(errno)));
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(tmp.fd) != 0) throw IoError(fmt::format("{}: fsync failed: {}", path.string(), errno_text(errno)));
    const int fd = tmp.fd;
    tmp.fd = -1;
    if (::close(fd) != 0) throw IoError(fmt::format("{}: close failed: {}", path.string(), errno_text(errno)));
    if (::rename(tmp.path.c_str(), path.c_str()) != 0) {
        throw IoError(fmt::format("{}: cannot replace the file: {}", path.string(), errno_text(errno)));
    }
    tmp.keep = true;
}

void write_file_atomic(const fs::path& path, std::string_view content) {
    write_file_atomic(path, std::as_bytes(std::span(content.data(), content.size())));
}

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(fmt::format("{}: cannot open for reading: {}", path.string(), errno_text(errno)));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw IoError(fmt::format("{}: read error", path.string()));
    return text.str();
}

}  // namespace gouge::io
