// The local process pool and the progress line (campaign/executor.hpp); MPI is in mpi.cpp.
#include <gouge/campaign/executor.hpp>

#include <gouge/io/files.hpp>

#include <fmt/core.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <map>
#include <numeric>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace gouge::campaign {
namespace fs = std::filesystem;
namespace {

volatile std::sig_atomic_t stop_signal = 0;
extern "C" void on_stop(int sig) { stop_signal = sig; }

/// SIGINT and SIGTERM set stop_signal while the object lives; the previous handlers come back after.
class StopSignals {
 public:
  StopSignals() {
    stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

/// Starts `program args...` with stdout and stderr appended to `log`; returns its pid.
pid_t spawn(const fs::path& program, const std::vector<std::string>& args, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, STDIN_FILENO);
  std::vector<std::string> all{program.string()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) throw io::IoError(fmt::format("{}: cannot start: {}", program.string(), std::strerror(err)));
  return pid;
}

int exit_status(int wstatus) {
  if (WIFEXITED(wstatus)) return WEXITSTATUS(wstatus);
  if (WIFSIGNALED(wstatus)) return 128 + WTERMSIG(wstatus);
  return 1;
}

std::string hours(double seconds) {
  if (seconds < 120) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200) return fmt::format("{:.0f} min", seconds / 60);
  return fmt::format("{:.1f} h", seconds / 3600);
}

}  // namespace

std::vector<std::size_t> runs_to_do(const fs::path& dir, const Campaign& c) {
  std::vector<std::size_t> started, waiting;
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const RunStatus s = inspect(dir, c.runs[i]).status;
    if (s != RunStatus::done) (s == RunStatus::partial ? started : waiting).push_back(i);
  }
  started.insert(started.end(), waiting.begin(), waiting.end());
  return started;
}

std::string progress_line(const fs::path& dir, const Campaign& c, std::size_t running, double work_per_second) {
  std::size_t done = 0;
  double strain = 0, target = 0, left = 0;
  for (const Run& r : c.runs) {
    const RunProgress p = inspect(dir, r);
    done += p.status == RunStatus::done;
    strain += std::min(p.strain, r.config.run.strain);
    target += r.config.run.strain;
    left += p.remaining_work(r);
  }
  std::string line = fmt::format("{} of {} runs done", done, c.runs.size());
  if (running > 0) line += fmt::format(", {} running", running);
  line += fmt::format("; strain {:.4g} of {:.4g} ({:.0f} %)", strain, target, target > 0 ? 100 * strain / target : 100.0);
  if (left > 0 && work_per_second > 0) line += fmt::format("; about {} left", hours(left / work_per_second));
  return line;
}

std::vector<Failure> run_pool(const fs::path& dir, const Campaign& c, const std::vector<std::size_t>& todo,
                              const PoolOptions& o) {
  using Clock = std::chrono::steady_clock;
  const StopSignals signals;
  const auto t0 = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  fs::create_directories(dir / "logs");
  double work0 = 0;  // remaining work at the start, to measure the pace of this session
  for (const Run& r : c.runs) work0 += inspect(dir, r).remaining_work(r);
  const auto pace = [&] {
    double left = 0;
    for (const Run& r : c.runs) left += inspect(dir, r).remaining_work(r);
    const double t = elapsed();
    return t > 0 ? (work0 - left) / t : 0.0;
  };

  // a worker's run and its state when it started (a worker stopped by a signal writes no session:
  // this process records it, with the CPU time wait4() reports)
  struct Worker {
    std::size_t run;
    RunProgress before;
  };
  std::map<pid_t, Worker> running;
  const auto reap = [&](pid_t pid, const Worker& w, int ws, const rusage& usage) {
    if (!WIFSIGNALED(ws)) return;
    const double cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                       1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    try {
      record_session(dir, c.runs[w.run], w.before, cpu);
    } catch (const std::exception& e) {
      std::fprintf(o.out, "gouge-campaign: %s (pid %d): its session is not recorded: %s\n", c.runs[w.run].id.c_str(),
                   pid, e.what());
    }
  };
  std::vector<Failure> failures;
  std::size_t next = 0;
  double last_report = 0;
  const auto report = [&] {
    std::fprintf(o.out, "gouge-campaign: %s\n", progress_line(dir, c, running.size(), pace()).c_str());
    std::fflush(o.out);
    last_report = elapsed();
  };
  const std::size_t jobs = std::max<std::size_t>(o.jobs, 1);
  while (next < todo.size() || !running.empty()) {
    while (stop_signal == 0 && next < todo.size() && running.size() < jobs) {
      const Run& r = c.runs[todo[next++]];
      std::vector<std::string> args = o.arguments;
      args.insert(args.end(), {"--only", r.id});
      const RunProgress before = inspect(dir, r);
      running.emplace(spawn(o.program, args, dir / "logs" / (r.id + ".log")), Worker{todo[next - 1], before});
      std::fprintf(o.out, "gouge-campaign: started %s (log: %s)\n", r.id.c_str(), (dir / "logs" / (r.id + ".log")).c_str());
      std::fflush(o.out);
    }
    if (stop_signal != 0) {
      for (const auto& [pid, w] : running) kill(pid, SIGTERM);
      for (const auto& [pid, w] : running) {
        int ws = 0;
        rusage usage{};
        while (wait4(pid, &ws, 0, &usage) < 0 && errno == EINTR) {}
        reap(pid, w, ws, usage);
        failures.push_back({c.runs[w.run].id, 128 + stop_signal});
      }
      running.clear();
      for (; next < todo.size(); ++next) failures.push_back({c.runs[todo[next]].id, 128 + stop_signal});
      std::fprintf(o.out, "gouge-campaign: stopped by signal %d; the runs continue from their checkpoints next time\n",
                   static_cast<int>(stop_signal));
      break;
    }
    int ws = 0;
    rusage usage{};
    const pid_t pid = wait4(-1, &ws, WNOHANG, &usage);
    if (pid > 0) {
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const Run& r = c.runs[it->second.run];
      reap(pid, it->second, ws, usage);
      const int status = exit_status(ws);
      running.erase(it);
      if (status != 0) {
        failures.push_back({r.id, status});
        std::fprintf(o.out, "gouge-campaign: %s failed with status %d (see %s)\n", r.id.c_str(), status,
                     (dir / "logs" / (r.id + ".log")).c_str());
      } else {
        std::fprintf(o.out, "gouge-campaign: finished %s\n", r.id.c_str());
      }
      report();
      continue;
    }
    if (o.progress_every > 0 && elapsed() - last_report >= o.progress_every) report();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return failures;
}

bool launched_by_mpi() noexcept {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

}  // namespace gouge::campaign
