#include "experiment.hpp"

#include "frame.hpp"

#include <gouge/io/archive.hpp>
#include <gouge/io/csv.hpp>
#include <gouge/io/progress.hpp>
#include <gouge/io/summary.hpp>
#include <gouge/io/vtk.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/archive.hpp>
#include <gouge/sim/simulation.hpp>
#include <gouge/stats/avalanche.hpp>

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <optional>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

namespace gouge::shear {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view checkpoint_kind = "gouge-shear checkpoint";
constexpr std::uint32_t checkpoint_version = 1;
/// The regular checkpoint (resumed from) and the state saved when the simulation fails.
constexpr const char* checkpoint_file = "checkpoint.bin";
constexpr const char* failure_checkpoint_file = "failure_checkpoint.bin";

/// Channels carried through the detector: τ (for the stress drop), E_s, n_s.
enum Channel : std::size_t { ch_stress = 0, ch_stored = 1, ch_sliding = 2 };

/// A pre-event snapshot kept on disk (one of the largest events so far).
struct KeptEvent {
  double energy = 0;        ///< E_r of the event
  double time = 0;          ///< time of the snapshot (s)
  std::uint64_t index = 0;  ///< row of the event in events.csv (0-based)
};

/// Everything of the driver that a checkpoint must restore (besides the simulation).
struct DriverState {
  bool detecting = false;                ///< transient over, K0 fixed
  double k0 = 0;                         ///< K0 (J/m), fixed at the end of the transient
  stats::AvalancheDetector detector;     ///< streaming detector (trivially copyable)
  io::CsvPosition timeseries, events;    ///< CSV positions
  std::uint64_t n_events = 0;            ///< rows of events.csv
  std::uint64_t n_samples = 0;           ///< rows of timeseries.csv
  double coordination_sum = 0;           ///< Σ coordination over the rows
  double wall_seconds = 0;               ///< stepping wall time of all sessions (s)
  std::vector<KeptEvent> kept;           ///< pre-event snapshots on disk
  bool have_previous = false;            ///< `previous` holds the frame of the last row
  Frame previous;                        ///< state at the last row (detecting phase)
  Frame candidate;                       ///< state just before the event in progress

  template <class Archive>
  void serialize(Archive& ar) {
    ar(detecting, k0, detector, timeseries, events, n_events, n_samples, coordination_sum, wall_seconds, kept,
       have_previous, previous, candidate);
  }
};

/// The configuration as the checkpoint stores it, with the run length left out (a resume may extend it).
std::string identity(io::ExperimentConfig c) {
  c.run.steps = 0;
  c.run.strain = 0;
  return io::to_toml(c);
}

sample::Sample make_sample(const io::SampleConfig& s) {
  sample::SampleOptions o;
  o.nx = s.nx;
  o.ny = s.ny;
  o.spacing = s.spacing;
  o.lambda = s.lambda;
  o.orientation_deg = s.orientation;
  o.seed = s.seed;
  o.shrink = s.shrink;
  return sample::generate(o);
}

SimulationParameters make_parameters(const io::ExperimentConfig& c) {
  SimulationParameters p;
  p.material.kn = c.material.kn;
  p.material.kt_over_kn = c.material.kt_over_kn;
  p.material.friction = c.material.friction;
  p.material.restitution_n = c.material.restitution_n;
  if (c.material.damping == io::Damping::rate) p.material.damping_n = c.material.damping_n;
  p.material.restitution_t_over_n = c.material.restitution_t_over_n;
  p.density = c.material.density;
  p.dt = c.run.dt;
  p.shear_rate = c.run.shear_rate;
  p.wall_mode = c.run.wall_mode;
  p.integrator_kind = c.run.integrator;
  p.integrator.gear_c0 = c.run.gear_c0 == io::GearC0::three_sixteenths ? 3.0 / 16.0 : 3.0 / 20.0;
  p.profile_bins = c.events.profile_bins;
  p.skin = c.run.skin;
  return p;
}

std::vector<io::Column> timeseries_columns() {
  auto c = io::timeseries_columns();
  c.push_back({"k0_affine", "J", "K0 of the affine velocity profile between the walls"});
  c.push_back({"k0_profile", "J", "K0 of the measured mean velocity profile (running estimate during the transient)"});
  c.push_back({"translational_energy", "J", "translational part of K"});
  return c;
}

std::vector<io::Column> event_columns() {
  auto c = io::event_columns();
  c.push_back({"size", "J s", "integral of (K - K0)+ over the event"});
  c.push_back({"runs", "-", "runs above the threshold merged into the event"});
  return c;
}

/// The experiment in progress for one simulation type.
template <class Sim>
class Driver {
 public:
  Driver(const Request& r, const sample::Sample& s)
      : req_(r), cfg_(r.config), sim_(s, make_parameters(r.config)), total_(io::total_steps(r.config)),
        snapshots_dir_(r.dir / "snapshots") {}

  /// Creates or reopens the output; returns the exit code of the run.
  int run() {
    io::prepare_output_dir(req_.dir, req_.mode);
    if (req_.mode == io::ExistingRun::resume) {
      resume();
    } else {
      start();
    }
    return loop();
  }

 private:
  // ---- set-up -------------------------------------------------------------------------------
  void start() {
    std::error_code ec;
    if (req_.mode == io::ExistingRun::overwrite) {
      fs::remove_all(snapshots_dir_, ec);
      fs::remove(req_.dir / "events.pvd", ec);
      fs::remove(req_.dir / failure_checkpoint_file, ec);
    }
    fs::create_directories(snapshots_dir_, ec);
    if (ec) throw io::IoError(fmt::format("{}: cannot create: {}", snapshots_dir_.string(), ec.message()));
    io::write_file_atomic(req_.dir / "config.toml", io::to_toml(cfg_));
    ts_.emplace(io::CsvWriter::create(req_.dir / "timeseries.csv", timeseries_columns()));
    ev_.emplace(io::CsvWriter::create(req_.dir / "events.csv", event_columns()));
    if (cfg_.output.snapshot_every > 0) snapshot();
  }

  void resume() {
    const fs::path path = req_.dir / checkpoint_file;
    io::BinaryReader reader(path, checkpoint_kind, checkpoint_version);
    std::string stored;
    std::vector<std::byte> sim_bytes;
    reader(stored, sim_bytes, state_);
    reader.finish();
    if (stored != identity(cfg_))
      throw io::IoError(fmt::format("{}: was written for another configuration than {} (only run.steps and "
                                    "run.strain may change on --resume)",
                                    path.string(), (req_.dir / "config.toml").string()));
    MemoryReader mr(sim_bytes);
    sim_.serialize(mr);
    if (!mr.done()) throw io::IoError(fmt::format("{}: simulation state has trailing bytes", path.string()));
    ts_.emplace(io::CsvWriter::resume(req_.dir / "timeseries.csv", timeseries_columns(), state_.timeseries));
    ev_.emplace(io::CsvWriter::resume(req_.dir / "events.csv", event_columns(), state_.events));
    const fs::path pvd = req_.dir / "snapshots.pvd";
    if (fs::exists(pvd)) {
      snapshots_ = io::PvdIndex::load(pvd);
      snapshots_.drop_after(sim_.time());
    }
    write_event_index();
    io::write_file_atomic(req_.dir / "config.toml", io::to_toml(cfg_));  // the run length may have changed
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
    std::printf("gouge-shear: %llu steps to strain %.6g, %llu events, %.1f steps/s; output in %s\n",
                 static_cast<unsigned long long>(sim_.steps()), sim_.strain(),
                 static_cast<unsigned long long>(state_.n_events), session_rate(seconds(), first),
                 req_.dir.string().c_str());
    return exit_ok;
  }

  /// One row of the time series, the K0 transient, and one sample for the detector.
  void record() {
    auto o = sim_.observe();
    const auto& ev = cfg_.events;
    if (!state_.detecting) {
      sim_.accumulate_profile();
      o = sim_.observe();
      if (o.strain >= ev.k0_window) {
        state_.detecting = true;
        state_.k0 = ev.k0_method == io::K0Method::profile ? o.k0_profile : o.k0_affine;
        state_.detector = stats::AvalancheDetector(
            {.threshold = ev.threshold_factor * state_.k0, .min_gap = ev.min_quiet_gap, .shear_rate = cfg_.run.shear_rate});
      }
    }
    const double k0 = state_.detecting ? state_.k0 : (ev.k0_method == io::K0Method::profile ? o.k0_profile : o.k0_affine);
    const std::array<double, 22> row{o.time,
                                     o.strain,
                                     o.kinetic,
                                     k0,
                                     o.shear_force,
                                     o.normal_force,
                                     o.stored_energy,
                                     o.sliding_fraction,
                                     static_cast<double>(o.step),
                                     o.kinetic_rotational,
                                     o.shear_force_bottom,
                                     o.shear_force_top,
                                     o.normal_force_bottom,
                                     o.normal_force_top,
                                     o.friction_ratio,
                                     o.shear_stress,
                                     o.normal_stress,
                                     o.coordination,
                                     static_cast<double>(o.contacts),
                                     o.k0_affine,
                                     o.k0_profile,
                                     o.kinetic_translational};
    ts_->write_row(row);
    ++state_.n_samples;
    state_.coordination_sum += o.coordination;
    if (!state_.detecting) return;

    const bool keep_frames = cfg_.output.snapshots_before_events > 0;
    if (keep_frames) current_.capture(sim_);
    const auto before = state_.detector.phase;
    stats::Avalanche done;
    const bool completed = state_.detector.push({o.time, o.strain, o.kinetic, {o.shear_stress, o.stored_energy, o.sliding_fraction, 0.0}}, done);
    if (completed) event(done);
    using Phase = stats::AvalancheDetector::Phase;
    if (keep_frames && state_.detector.phase == Phase::active && (before == Phase::idle || completed))
      state_.candidate = state_.have_previous ? state_.previous : current_;
    if (keep_frames) {
      std::swap(state_.previous, current_);
      state_.have_previous = true;
    }
  }

  /// Writes one event row and, if it is among the largest so far, the snapshot before it.
  void event(const stats::Avalanche& a) {
    const std::array<double, 13> row{a.start_time,
                                     a.end_time,
                                     a.start_strain,
                                     a.duration,
                                     a.released_energy,
                                     a.peak,
                                     a.end_strain,
                                     a.extra_drop[ch_stress],
                                     a.extra_drop[ch_stored],
                                     a.extra_before[ch_sliding],
                                     static_cast<double>(a.n_samples),
                                     a.size,
                                     static_cast<double>(a.n_runs)};
    ev_->write_row(row);
    const std::uint64_t index = state_.n_events++;
    const std::size_t n_keep = cfg_.output.snapshots_before_events;
    if (n_keep == 0) return;
    auto& kept = state_.kept;
    const auto smallest = std::min_element(kept.begin(), kept.end(),
                                           [](const KeptEvent& x, const KeptEvent& y) { return x.energy < y.energy; });
    if (kept.size() >= n_keep && a.released_energy <= smallest->energy) return;
    state_.candidate.write(event_stem(index), cfg_.output.vtk_encoding);
    if (kept.size() >= n_keep) {
      std::error_code ec;
      fs::remove(fs::path(event_stem(smallest->index)).concat("_particles.vtp"), ec);
      fs::remove(fs::path(event_stem(smallest->index)).concat("_contacts.vtp"), ec);
      kept.erase(smallest);
    }
    kept.push_back({a.released_energy, state_.candidate.time, index});
    write_event_index();
  }

  [[nodiscard]] fs::path event_stem(std::uint64_t index) const {
    return snapshots_dir_ / fmt::format("before_event_{:06}", index);
  }

  /// Rewrites events.pvd: the kept pre-event snapshots in time order.
  void write_event_index() const {
    if (state_.kept.empty()) return;
    auto kept = state_.kept;
    std::sort(kept.begin(), kept.end(), [](const KeptEvent& x, const KeptEvent& y) { return x.time < y.time; });
    io::PvdIndex index(req_.dir / "events.pvd");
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

  /// Writes checkpoint.bin (atomically, after the CSV files are synced) and summary.json.
  void checkpoint(double seconds, std::uint64_t first, bool completed, const fs::path& name = checkpoint_file) {
    state_.timeseries = ts_->position();
    state_.events = ev_->position();
    ts_->sync();
    ev_->sync();
    DriverState saved = state_;
    saved.wall_seconds += seconds;
    MemoryWriter mw;
    sim_.serialize(mw);
    io::BinaryWriter w(checkpoint_kind, checkpoint_version);
    w(identity(cfg_), mw.bytes(), saved);
    w.commit(req_.dir / name);
    write_summary(saved.wall_seconds, seconds, first, completed);
  }

  void write_summary(double wall_total, double seconds, std::uint64_t first, bool completed,
                     std::vector<std::pair<std::string, double>> extra = {}) {
    const auto o = sim_.observe();
    const double cpu = static_cast<double>(std::clock() - cpu0_) / CLOCKS_PER_SEC;
    io::RunSummary s;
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
    s.extra = {{"k0", state_.k0},
               {"threshold", cfg_.events.threshold_factor * state_.k0},
               {"transient_strain", cfg_.events.k0_window},
               {"event_open_at_end", state_.detector.phase == stats::AvalancheDetector::Phase::idle ? 0.0 : 1.0},
               {"nu_n", sim_.law().normal.nu_n},
               {"nu_t", sim_.law().tangential.nu_t},
               {"contact_duration", sim_.shortest_contact_duration()},
               {"steps_per_contact", sim_.shortest_contact_duration() / cfg_.run.dt},
               {"multiple_crossings", static_cast<double>(o.multiple_crossings)},
               {"vanishing_lines", static_cast<double>(o.vanishing_lines)},
               {"neighbor_builds", static_cast<double>(o.neighbor_builds)},
               {"session_steps", static_cast<double>(sim_.steps() - first)},
               {"session_cpu_seconds", cpu},
               {"steps_per_cpu_second", cpu > 0 ? static_cast<double>(sim_.steps() - first) / cpu : 0.0}};
    for (auto& e : extra) s.extra.push_back(std::move(e));
    io::write_summary(req_.dir / "summary.json", s, cfg_);
  }

  /// After a SimulationError: saves the failed state for a post-mortem and reports.
  int fail(const SimulationError& e, double seconds, std::uint64_t first) {
    std::fprintf(stderr, "gouge-shear: the simulation failed at step %llu (strain %.6g): %s\n",
                 static_cast<unsigned long long>(e.step()), sim_.strain(), e.what());
    try {
      current_.capture(sim_);
      current_.write(snapshots_dir_ / "failure", cfg_.output.vtk_encoding);
      checkpoint(seconds, first, false, failure_checkpoint_file);
      const fs::path regular = req_.dir / checkpoint_file;
      const std::string last = fs::exists(regular) ? "the last regular checkpoint is " + regular.string()
                                                   : std::string("no regular checkpoint was written before the failure");
      std::fprintf(stderr, "gouge-shear: failed state saved in %s (failure_particles.vtp, failure_contacts.vtp) and %s; %s\n",
                   snapshots_dir_.string().c_str(), (req_.dir / failure_checkpoint_file).string().c_str(), last.c_str());
    } catch (const std::exception& x) {
      std::fprintf(stderr, "gouge-shear: could not save the failed state: %s\n", x.what());
    }
    return exit_simulation;
  }

  const Request& req_;
  const io::ExperimentConfig& cfg_;
  Sim sim_;
  std::uint64_t total_;
  fs::path snapshots_dir_;
  std::optional<io::CsvWriter> ts_, ev_;
  io::PvdIndex snapshots_{req_.dir / "snapshots.pvd"};
  DriverState state_;
  Frame current_;
  std::clock_t cpu0_ = 0;  ///< process CPU time at the start of the loop
};

}  // namespace

int run_experiment(const Request& request) {
  const sample::Sample s = make_sample(request.config.sample);
  if (request.config.run.integrator == IntegratorKind::gear5) {
    Driver<Simulation<DefaultLaw, Gear5>> d(request, s);
    return d.run();
  }
  Driver<Simulation<DefaultLaw, VelocityVerlet>> d(request, s);
  return d.run();
}

}  // namespace gouge::shear
