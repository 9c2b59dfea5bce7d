#pragma once
/// @file
/// The shear experiment as a library, templated on the contact law: the configuration →
/// parameters → law mapping, the integrator dispatch, the run loop and its observers (time
/// series, streaming avalanche detection, VTK snapshots before the largest events and on a
/// schedule, checkpoints, progress), resume, failure handling and summary.json.
///
/// gouge-shear is `experiment::main(argc, argv, DefaultLawSpec{}, ...)` (experiment/program.hpp);
/// a user's program with its own LawSpec gets the same command line and outputs. The loop is
/// the MercuryDPM `solve()` pattern without virtual functions: every observer is a member
/// function of the templated Driver, called on its cadence; nothing allocates per step once
/// the buffers have grown.

#include <gouge/experiment/columns.hpp>
#include <gouge/experiment/config.hpp>
#include <gouge/experiment/frame.hpp>
#include <gouge/experiment/law_spec.hpp>
#include <gouge/experiment/run_directory.hpp>
#include <gouge/experiment/summary.hpp>
#include <gouge/io/archive.hpp>
#include <gouge/io/csv.hpp>
#include <gouge/io/files.hpp>
#include <gouge/io/progress.hpp>
#include <gouge/io/vtk.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/simulation.hpp>
#include <gouge/stats/avalanche.hpp>
#include <gouge/stats/running.hpp>

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace gouge::experiment {

/// Exit status of an experiment program.
enum ExitCode : int {
  exit_ok = 0,          ///< the run finished (or had nothing left to do)
  exit_io = 1,          ///< a file could not be read or written (checkpoint, output directory)
  exit_usage = 2,       ///< bad command line or configuration; nothing was written
  exit_simulation = 3,  ///< the simulation failed (non-finite value, containment); state saved
};

/// One invocation of an experiment.
struct Request {
  ExperimentConfig config;                   ///< validated, fully resolved configuration
  std::filesystem::path dir;                 ///< output directory
  ExistingRun mode = ExistingRun::refuse;    ///< fresh run, --force or --resume
  /// Threads of the contact loop (Simulation::set_threads; --threads): the results do not depend
  /// on it, so it is not part of the configuration.
  unsigned threads = 1;
};

/// The one mapping from a configuration to the simulation's parameters.
[[nodiscard]] inline SimulationParameters simulation_parameters(const ExperimentConfig& c) {
  SimulationParameters p;
  p.material = c.material;
  p.dt = c.run.dt;
  p.shear_rate = c.run.shear_rate;
  p.wall_mode = c.run.wall_mode;
  p.integrator.gear_c0 = c.run.gear_c0 == GearC0::three_sixteenths ? 3.0 / 16.0 : 3.0 / 20.0;
  p.skin = c.run.skin;
  p.profile_bins = c.events.profile_bins;
  p.check_time_step = c.run.check_time_step;
  return p;
}

/// The law of `spec` for configuration `c` and its sample.
template <LawSpec Spec>
[[nodiscard]] typename Spec::Law make_law(const Spec& spec, const ExperimentConfig& c, const sample::Sample& s) {
  return spec.make(c, LawContext{0.5 * mean_bulk_mass(s, c.material.density)});
}

namespace detail {

inline constexpr std::string_view checkpoint_kind = "gouge experiment checkpoint";
inline constexpr std::uint32_t checkpoint_version = 5;

/// A pre-event snapshot kept on disk (one of the largest events so far).
struct KeptEvent {
  double energy = 0;        ///< E_r of the event
  double time = 0;          ///< time of the snapshot (s)
  std::uint64_t index = 0;  ///< row of the event in events.csv (0-based)
};

/// Everything of the driver that a checkpoint must restore (besides the simulation).
struct DriverState {
  bool profiling = true;               ///< the mean velocity profile is being accumulated
  bool detecting = false;              ///< the detector is fed (from the start with the baseline K0)
  double k0 = 0;                       ///< "profile"/"affine": K0 (J/m), fixed at events.k0_window
  stats::AvalancheDetector detector;   ///< streaming detector, fed every step (trivially copyable)
  stats::TrailingSlope stiffness;      ///< Δτ/Δγ over the last events.stiffness_window
  double kinetic_max = 0;              ///< largest K since the last time-series row
  io::CsvPosition timeseries, events;  ///< CSV positions
  std::uint64_t n_events = 0;          ///< rows of events.csv
  std::uint64_t n_samples = 0;         ///< rows of timeseries.csv
  double coordination_sum = 0;         ///< Σ coordination over the rows
  double wall_seconds = 0;             ///< stepping wall time of all sessions (s)
  std::vector<KeptEvent> kept;         ///< pre-event snapshots on disk
  bool have_previous = false;          ///< `previous` holds the frame of the last row
  Frame previous;                      ///< state at the last row (detecting phase)
  Frame candidate;                     ///< state just before the event in progress
  std::vector<io::PvdEntry> snapshots; ///< the entries of snapshots.pvd at the checkpoint

  template <class Archive>
  void serialize(Archive& ar) {
    ar(profiling, detecting, k0, detector, stiffness, kinetic_max, timeseries, events, n_events, n_samples, coordination_sum,
       wall_seconds, kept, have_previous, previous, candidate, snapshots);
  }
};

/// The configuration as the checkpoint stores it, with what a resume may change left out: the
/// run length (a resume may extend it) and the memory cap (a check, not part of the physics).
inline std::string identity(ExperimentConfig c) {
  c.run.steps = 0;
  c.run.strain = 0;
  c.run.memory_limit_gb.reset();
  return to_toml(c);
}

/// Removes the temporary files ("NAME.tmp.PID.N") that a killed run left in `dir`.
inline void remove_stale_temporaries(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const auto& p : {dir, dir / "snapshots"}) {
    if (!std::filesystem::is_directory(p, ec)) continue;
    for (const auto& e : std::filesystem::directory_iterator(p, ec)) {
      if (e.path().filename().string().find(".tmp.") != std::string::npos) std::filesystem::remove(e.path(), ec);
    }
  }
}

/// The experiment in progress for one law specification and integrator.
template <LawSpec Spec, class Integ>
class Driver {
 public:
  using Law = typename Spec::Law;
  using Sim = Simulation<Law, Integ>;

  /// Builds the sample and the simulation: a Δt the time-step rule refuses, or a bad sample,
  /// throws std::invalid_argument here, before anything is written.
  Driver(const Request& r, const Spec& spec, const sample::Sample& s, const std::string& program)
      : req_(r), spec_(spec), cfg_(r.config), paths_(r.dir), program_(program),
        sim_(s, simulation_parameters(r.config), make_law(spec, r.config, s)), total_(total_steps(r.config)) {
    sim_.set_threads(r.threads);
  }

  /// Creates or reopens the output; returns the exit code of the run.
  int run() {
    prepare_output_dir(req_.dir, req_.mode == ExistingRun::resume ? ExistingRun::resume : req_.mode);
    const RunLock lock(req_.dir);
    if (req_.mode != ExistingRun::refuse) remove_stale_temporaries(req_.dir);
    if (req_.mode == ExistingRun::resume && std::filesystem::exists(paths_.checkpoint)) {
      if (!resume()) return exit_ok;
    } else {
      // a fresh run; also a --resume of a run stopped before its first checkpoint, which starts
      // again from the saved configuration and gives the files of an uninterrupted run
      start();
    }
    if (!sim_.time_step_limit().checked)
      std::fprintf(stderr, "%s: warning: the contact law states no stiffness bound; run.dt is not checked\n",
                   program_.c_str());
    else if (cfg_.run.dt > sim_.time_step_limit().max_dt)
      std::fprintf(stderr, "%s: warning: run.dt = %g s exceeds the time-step rule's %g s (run.time_step_check = \"off\")\n",
                   program_.c_str(), cfg_.run.dt, sim_.time_step_limit().max_dt);
    return loop();
  }

 private:
  // ---- set-up -------------------------------------------------------------------------------
  void start() {
    std::error_code ec;
    for (const auto& p : {paths_.events_pvd, paths_.pvd, paths_.failure_checkpoint, paths_.checkpoint})
      std::filesystem::remove(p, ec);
    std::filesystem::remove_all(paths_.snapshots, ec);
    std::filesystem::create_directories(paths_.snapshots, ec);
    if (ec) throw io::IoError(fmt::format("{}: cannot create: {}", paths_.snapshots.string(), ec.message()));
    io::write_file_atomic(paths_.config, to_toml(cfg_));
    state_.stiffness = stats::TrailingSlope(cfg_.events.stiffness_window);
    if (cfg_.events.k0_method == K0Method::baseline) {
      state_.detecting = true;
      state_.detector = stats::AvalancheDetector({.min_gap = cfg_.events.min_quiet_gap,
                                                  .shear_rate = cfg_.run.shear_rate,
                                                  .baseline_window = cfg_.events.baseline_window,
                                                  .baseline_quantile = cfg_.events.baseline_quantile,
                                                  .threshold_factor = cfg_.events.threshold_factor});
    }
    ts_.emplace(io::CsvWriter::create(paths_.timeseries, csv_columns(timeseries_columns)));
    ev_.emplace(io::CsvWriter::create(paths_.events, csv_columns(event_columns)));
    if (cfg_.output.snapshot_every > 0) snapshot();
  }

  /// Restores the checkpoint; false when the run has already reached its target (nothing changed).
  bool resume() {
    // one archive: the configuration's identity, the simulation's named entries, the driver's state
    io::BinaryReader reader(paths_.checkpoint, checkpoint_kind, checkpoint_version);
    std::string stored;
    reader(stored);
    if (stored != identity(cfg_))
      throw io::IoError(fmt::format("{}: was written for another configuration than {} (only run.steps, run.strain "
                                    "and run.memory_limit_gb may change on --resume)",
                                    paths_.checkpoint.string(), paths_.config.string()));
    try {
      sim_.serialize(reader);
    } catch (const io::ArchiveError&) {
      throw;
    } catch (const std::exception& e) {
      throw io::ArchiveError(fmt::format("{}: {}", paths_.checkpoint.string(), e.what()));
    }
    reader(state_);
    reader.finish();
    if (sim_.steps() >= total_) {
      std::printf("%s: %s is already at step %llu (strain %.6g), at or past the target of %llu steps: nothing to do\n",
                  program_.c_str(), req_.dir.string().c_str(), static_cast<unsigned long long>(sim_.steps()),
                  sim_.strain(), static_cast<unsigned long long>(total_));
      return false;
    }
    ts_.emplace(io::CsvWriter::resume(paths_.timeseries, csv_columns(timeseries_columns), state_.timeseries));
    ev_.emplace(io::CsvWriter::resume(paths_.events, csv_columns(event_columns), state_.events));
    // the scheduled snapshots as they stood at the checkpoint (the file may be lost or ahead)
    if (!state_.snapshots.empty()) snapshots_ = io::PvdIndex::restore(paths_.pvd, state_.snapshots);
    write_event_index();
    io::write_file_atomic(paths_.config, to_toml(cfg_));  // the run length may have changed
    return true;
  }

  // ---- the loop -----------------------------------------------------------------------------
  int loop() {
    const std::uint64_t first = sim_.steps();
    const auto& out = cfg_.output;
    io::Progress progress(first, total_);
    const auto t0 = std::chrono::steady_clock::now();
    cpu0_ = std::clock();
    const auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    try {
      while (sim_.steps() < total_) {
        sim_.step();
        const std::uint64_t s = sim_.steps();
        progress.update(s, sim_.strain(), state_.n_events);
        monitor();
        if (s % out.timeseries_every == 0) record();
        if (out.snapshot_every > 0 && s % out.snapshot_every == 0) snapshot();
        if (out.checkpoint_every > 0 && s % out.checkpoint_every == 0) checkpoint(seconds(), first, false);
      }
    } catch (const SimulationError& e) {
      progress.finish();
      return fail(e, seconds(), first);
    }
    progress.finish();
    checkpoint(seconds(), first, true);
    std::printf("%s: %llu steps to strain %.6g, %llu events, %.1f steps/s; output in %s\n", program_.c_str(),
                static_cast<unsigned long long>(sim_.steps()), sim_.strain(),
                static_cast<unsigned long long>(state_.n_events), session_rate(seconds(), first),
                req_.dir.string().c_str());
    return exit_ok;
  }

  [[nodiscard]] double current_k0(const Observables& o) const noexcept {
    switch (cfg_.events.k0_method) {
      case K0Method::baseline: return state_.detector.baseline.value();
      case K0Method::profile: return state_.profiling ? o.k0_profile : state_.k0;
      case K0Method::affine: return state_.profiling ? o.k0_affine : state_.k0;
    }
    return 0.0;
  }

  /// Every step: one sample for the detector (and the stiffness), independent of the output cadence.
  void monitor() {
    const Observables o = sim_.observe_scalars();
    state_.kinetic_max = std::max(state_.kinetic_max, o.kinetic);
    state_.stiffness.push(o.strain, o.shear_stress);
    if (!state_.detecting) return;
    const auto before = state_.detector.phase;
    stats::Avalanche done;
    std::array<double, stats::max_extra_channels> extra{};
    extra[channel_stress] = o.shear_stress;
    extra[channel_stored] = o.stored_energy;
    extra[channel_sliding] = o.sliding_fraction;
    extra[channel_stiffness] = state_.stiffness.slope();
    extra[channel_friction] = o.friction_ratio;
    const bool completed = state_.detector.push({o.time, o.strain, o.kinetic, extra}, done);
    if (completed) event(done);
    using Phase = stats::AvalancheDetector::Phase;
    if (cfg_.output.snapshots_before_events > 0 && state_.detector.phase == Phase::active &&
        (before == Phase::idle || completed)) {
      // the state at the last time-series row before the crossing
      if (state_.have_previous) {
        state_.candidate = state_.previous;
      } else {
        state_.candidate.capture(sim_);
      }
    }
  }

  /// One row of the time series (and, for K0 from a velocity profile, the profile's transient).
  void record() {
    const auto& ev = cfg_.events;
    // the mean velocity profile over the first k0_window of strain: K0 of "profile" and
    // "affine", and the k0_profile column beside the running baseline
    if (state_.profiling) sim_.accumulate_profile();
    const Observables o = sim_.observe();
    if (state_.profiling) {
      if (o.strain >= ev.k0_window) {
        state_.profiling = false;
        if (ev.k0_method != K0Method::baseline) {
          state_.detecting = true;
          state_.k0 = ev.k0_method == K0Method::profile ? o.k0_profile : o.k0_affine;
          state_.detector = stats::AvalancheDetector({.threshold = ev.threshold_factor * state_.k0,
                                                      .min_gap = ev.min_quiet_gap,
                                                      .shear_rate = cfg_.run.shear_rate,
                                                      .threshold_factor = ev.threshold_factor});
        }
      }
    }
    const double threshold = state_.detecting && state_.detector.warmed_up() ? state_.detector.threshold() : 0.0;
    ts_->write_row(row(timeseries_columns, TimeseriesRecord{o, current_k0(o), threshold, state_.kinetic_max}));
    state_.kinetic_max = 0;
    ++state_.n_samples;
    state_.coordination_sum += o.coordination;
    if (cfg_.output.snapshots_before_events > 0) {
      current_.capture(sim_);
      std::swap(state_.previous, current_);
      state_.have_previous = true;
    }
  }

  /// Writes one event row and, if it is among the largest so far, the snapshot before it.
  void event(const stats::Avalanche& a) {
    ev_->write_row(row(event_columns, EventRecord{a, cfg_.events.transient_strain}));
    const std::uint64_t index = state_.n_events++;
    const std::size_t n_keep = cfg_.output.snapshots_before_events;
    if (n_keep == 0) return;
    auto& kept = state_.kept;
    const auto smallest =
        std::min_element(kept.begin(), kept.end(), [](const KeptEvent& x, const KeptEvent& y) { return x.energy < y.energy; });
    if (kept.size() >= n_keep && a.released_energy <= smallest->energy) return;
    state_.candidate.write(event_stem(index), cfg_.output.vtk_encoding);
    if (kept.size() >= n_keep) {
      std::error_code ec;
      std::filesystem::remove(std::filesystem::path(event_stem(smallest->index)).concat("_particles.vtp"), ec);
      std::filesystem::remove(std::filesystem::path(event_stem(smallest->index)).concat("_contacts.vtp"), ec);
      kept.erase(smallest);
    }
    kept.push_back({a.released_energy, state_.candidate.time, index});
    write_event_index();
  }

  [[nodiscard]] std::filesystem::path event_stem(std::uint64_t index) const {
    return paths_.snapshots / fmt::format("before_event_{:06}", index);
  }

  /// Rewrites events.pvd: the kept pre-event snapshots in time order.
  void write_event_index() const {
    if (state_.kept.empty()) return;
    auto kept = state_.kept;
    std::sort(kept.begin(), kept.end(), [](const KeptEvent& x, const KeptEvent& y) { return x.time < y.time; });
    io::PvdIndex index(paths_.events_pvd);
    for (const KeptEvent& k : kept) {
      const std::string stem = fmt::format("snapshots/before_event_{:06}", k.index);
      index.add({k.time, 0, stem + "_particles.vtp"});
      index.add({k.time, 1, stem + "_contacts.vtp"});
    }
  }

  void snapshot() {
    current_.capture(sim_);
    const std::string stem = fmt::format("snapshots/step_{:010}", sim_.steps());
    current_.write(req_.dir / stem, cfg_.output.vtk_encoding);
    snapshots_.add({sim_.time(), 0, stem + "_particles.vtp"});
    snapshots_.add({sim_.time(), 1, stem + "_contacts.vtp"});
  }

  [[nodiscard]] double session_rate(double seconds, std::uint64_t first) const {
    return seconds > 0 ? static_cast<double>(sim_.steps() - first) / seconds : 0.0;
  }

  /// Writes the checkpoint (atomically, after the CSV files are synced) and summary.json.
  void checkpoint(double seconds, std::uint64_t first, bool completed) { checkpoint_to(paths_.checkpoint, seconds, first, completed); }

  void checkpoint_to(const std::filesystem::path& path, double seconds, std::uint64_t first, bool completed) {
    state_.timeseries = ts_->position();
    state_.events = ev_->position();
    state_.snapshots = snapshots_.entries();
    ts_->sync();
    ev_->sync();
    DriverState saved = state_;
    saved.wall_seconds += seconds;
    io::BinaryWriter w(checkpoint_kind, checkpoint_version);
    w(identity(cfg_));
    sim_.serialize(w);
    w(saved);
    w.commit(path);
    write_summary_file(saved.wall_seconds, seconds, first, completed);
  }

  void write_summary_file(double wall_total, double seconds, std::uint64_t first, bool completed) {
    const auto o = sim_.observe();
    const double cpu = static_cast<double>(std::clock() - cpu0_) / CLOCKS_PER_SEC;
    const TimeStepLimit& limit = sim_.time_step_limit();
    RunSummary s;
    s.steps = sim_.steps();
    s.wall_seconds = wall_total;
    s.steps_per_second = session_rate(seconds, first);
    s.n_particles = sim_.size();
    s.n_wall = sim_.size() - sim_.bulk_count();
    s.contacts_per_particle = state_.n_samples > 0 ? state_.coordination_sum / static_cast<double>(state_.n_samples) : 0.0;
    s.n_events = state_.n_events;
    s.simulated_time = sim_.time();
    s.final_strain = sim_.strain();
    s.completed = completed;
    const bool warm = state_.detecting && state_.detector.warmed_up();
    s.extra = {{"k0", warm ? state_.detector.k0() : 0.0},
               {"threshold", warm ? state_.detector.threshold() : 0.0},
               {"transient_strain", cfg_.events.transient_strain},
               {"event_open_at_end", state_.detector.phase == stats::AvalancheDetector::Phase::idle ? 0.0 : 1.0}};
    if (state_.detector.phase != stats::AvalancheDetector::Phase::idle)
      s.extra.emplace_back("open_event_start_time", state_.detector.event.start_time);
    if constexpr (requires { spec_.summary(sim_.law()); }) {
      for (auto& e : spec_.summary(sim_.law())) s.extra.push_back(std::move(e));
    }
    if (limit.checked) {
      s.extra.emplace_back("contact_duration", limit.contact_time);
      s.extra.emplace_back("steps_per_contact", limit.steps_per_contact(cfg_.run.dt));
      s.extra.emplace_back("max_stable_dt", limit.max_dt);
      s.extra.emplace_back("fastest_mode_damping_ratio", limit.damping_ratio);
      s.extra.emplace_back("fraction_of_stability_boundary", limit.omega * cfg_.run.dt / limit.boundary);
    }
    s.extra.emplace_back("multiple_crossings", static_cast<double>(o.multiple_crossings));
    s.extra.emplace_back("vanishing_lines", static_cast<double>(o.vanishing_lines));
    s.extra.emplace_back("neighbor_builds", static_cast<double>(o.neighbor_builds));
    s.extra.emplace_back("session_steps", static_cast<double>(sim_.steps() - first));
    s.extra.emplace_back("session_cpu_seconds", cpu);
    s.extra.emplace_back("steps_per_cpu_second", cpu > 0 ? static_cast<double>(sim_.steps() - first) / cpu : 0.0);
    write_summary(paths_.summary, s, cfg_);
  }

  /// After a SimulationError: saves the failed state for a post-mortem and reports.
  int fail(const SimulationError& e, double seconds, std::uint64_t first) {
    std::fprintf(stderr, "%s: the simulation failed at step %llu (strain %.6g): %s\n", program_.c_str(),
                 static_cast<unsigned long long>(e.step()), sim_.strain(), e.what());
    try {
      current_.capture(sim_);
      current_.write(paths_.snapshots / "failure", cfg_.output.vtk_encoding);
      checkpoint_to(paths_.failure_checkpoint, seconds, first, false);
      const std::string last = std::filesystem::exists(paths_.checkpoint)
                                   ? "the last regular checkpoint is " + paths_.checkpoint.string()
                                   : std::string("no regular checkpoint was written before the failure");
      std::fprintf(stderr, "%s: failed state saved in %s (failure_particles.vtp, failure_contacts.vtp) and %s; %s\n",
                   program_.c_str(), paths_.snapshots.string().c_str(), paths_.failure_checkpoint.string().c_str(),
                   last.c_str());
    } catch (const std::exception& x) {
      std::fprintf(stderr, "%s: could not save the failed state: %s\n", program_.c_str(), x.what());
    }
    return exit_simulation;
  }

  const Request& req_;
  const Spec& spec_;
  const ExperimentConfig& cfg_;
  RunPaths paths_;
  std::string program_;
  Sim sim_;
  std::uint64_t total_;
  std::optional<io::CsvWriter> ts_, ev_;
  io::PvdIndex snapshots_{paths_.pvd};
  DriverState state_;
  Frame current_;
  std::clock_t cpu0_ = 0;  ///< process CPU time at the start of the loop
};

}  // namespace detail

/// Runs or resumes the experiment of `request` with the law of `spec` and returns the exit code.
/// Set-up problems (a bad sample or configuration, or a Δt that the time-step rule refuses) throw
/// std::invalid_argument, an unreadable or changed sample file std::runtime_error, before
/// anything is written; output problems throw io::IoError, unreadable checkpoints
/// io::ArchiveError. `program` names the program in messages.
template <LawSpec Spec>
int run(const Request& request, const Spec& spec, const std::string& program = "gouge-shear") {
  Request resolved = request;
  resolve_output(resolved.config);  // the cadence "auto" is fixed here and written into config.toml
  const sample::Sample s = make_sample(resolved.config);
  return with_integrator(resolved.config.run.integrator, [&]<class Integ>(std::type_identity<Integ>) {
    detail::Driver<Spec, Integ> d(resolved, spec, s, program);
    return d.run();
  });
}

}  // namespace gouge::experiment
