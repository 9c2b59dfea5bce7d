// gouge-stats subcommands for earthquake-style catalogue statistics: bvalue, gr, omori, etas,
// aftershocks, conditional. Each prints one JSON object (--json) or a key: value summary.
#include "command.hpp"

#include <gouge/stats/aftershocks.hpp>
#include <gouge/stats/bvalue.hpp>
#include <gouge/stats/conditional.hpp>
#include <gouge/stats/etas.hpp>
#include <gouge/stats/omori.hpp>
#include <gouge/stats/table.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace gouge::stats::cli {
namespace {

using nlohmann::json;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Runs an estimator; its std::invalid_argument becomes an InputError naming the file.
template <class F>
auto about(const std::string& file, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", file, e.what()));
  }
}

std::optional<double> parse_number(const std::string& s) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Throws naming file:line when a column is not non-decreasing.
void require_sorted(const Table& t, const std::vector<double>& v, std::string_view name) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i] < v[i - 1])
      throw InputError(fmt::format("{}:{}: column '{}' must be non-decreasing (time order), got {} after {}", t.source,
                                   t.lines[i], name, v[i], v[i - 1]));
}

// A time column, optionally a magnitude column with a threshold applied to both.
struct Catalogue {
  std::vector<double> times, magnitudes;
};

Catalogue read_catalogue(const std::string& file, const std::string& time_col, const std::string& mag_col,
                         std::optional<double> threshold, bool need_magnitudes) {
  const Table t = read_table(file);
  const std::vector<double>& time = t.column(time_col);
  require_sorted(t, time, time_col);
  Catalogue c;
  const bool use_mag = need_magnitudes || threshold.has_value();
  const std::vector<double>* mag = use_mag ? &t.column(mag_col) : nullptr;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (threshold && (*mag)[i] < *threshold) continue;
    c.times.push_back(time[i]);
    if (mag != nullptr) c.magnitudes.push_back((*mag)[i]);
  }
  return c;
}

json fixed(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// ---- bvalue and gr -------------------------------------------------------------------------

struct MagnitudeOptions {
  std::string file, column, mc = "maxc";
  double dm = 0.1, dmc = 0.0, correction = 0.0;
  bool from_energy = false;
  double energy_constant = 0.0;
  mutable std::string used_column;  // the column read (for the JSON)
  std::string method = "classic";
};

void add_magnitude_options(CLI::App& sub, MagnitudeOptions& o) {
  sub.add_option("file", o.file, "Magnitudes: one a line, or CSV (see --column)")->required();
  sub.add_option("--column", o.column, "CSV column of the magnitudes (default: 'magnitude', else the only numeric column)");
  sub.add_option("--mc", o.mc,
                 "Completeness magnitude: a number, 'maxc' (maximum curvature) or 'stability' (both on the dm grid, 0.1 if dm = 0)")
      ->capture_default_str()
      ->check([](const std::string& s) {
        return s == "maxc" || s == "stability" || parse_number(s) ? std::string{}
                                                                  : "expected a number, maxc or stability";
      });
  sub.add_option("--mc-correction", o.correction, "Added to Mc by maximum curvature (0.2 is usual)")
      ->capture_default_str()
      ->check(finite_number());
  sub.add_option("--dm", o.dm, "Magnitude bin width; 0 for continuous magnitudes (at most 10^6 bins over the range)")
      ->capture_default_str()
      ->check(finite_non_negative());
  sub.add_flag("--from-energy", o.from_energy,
               "The column holds energies: M = (2/3) log10(E) + --energy-constant (default column: released_energy)");
  sub.add_option("--energy-constant", o.energy_constant,
                 "Constant of M = (2/3) log10(E) + C (0; -3.2 is Gutenberg-Richter's for E in joules)")
      ->capture_default_str()
      ->check(finite_number());
}

std::vector<double> read_magnitudes(const MagnitudeOptions& o) {
  const Table t = read_table(o.file);
  const auto has = [&](const char* name) { return std::ranges::find(t.names, name) != t.names.end(); };
  if (o.from_energy) {
    o.used_column = !o.column.empty() || !has("released_energy") ? choose_column(t, o.column) : "released_energy";
    require_positive(t, o.used_column, "energies (--from-energy)");
    return magnitudes_from_energies(t.column(o.used_column), o.energy_constant);
  }
  o.used_column = o.column.empty() && has("magnitude") ? "magnitude" : choose_column(t, o.column);
  return t.column(o.used_column);
}

/// The keys every bvalue/gr result carries about its input.
void add_input_keys(json& j, const MagnitudeOptions& o) {
  j["column"] = o.used_column;
  j["from_energy"] = o.from_energy;
  if (o.from_energy) j["energy_constant"] = o.energy_constant;
}

double resolve_mc(const MagnitudeOptions& o, std::span<const double> m) {
  return about(o.file, [&] {
    if (o.mc == "maxc") return mc_max_curvature(m, o.dm > 0 ? o.dm : 0.1, o.correction);
    if (o.mc == "stability") return mc_b_stability(m, o.dm > 0 ? o.dm : 0.1);
    return *parse_number(o.mc);
  });
}

void setup_bvalue(CLI::App& sub) {
  auto o = std::make_shared<MagnitudeOptions>();
  add_magnitude_options(sub, *o);
  sub.add_option("--dmc", o->dmc, "Minimum magnitude difference for the positive methods (default: dm)")
      ->check(finite_non_negative());
  sub.add_option("--method", o->method, "Estimator")
      ->capture_default_str()
      ->check(CLI::IsMember({"classic", "utsu", "positive", "more-positive"}));
  auto out = add_output_options(sub);
  sub.callback([o, out] {
    const std::vector<double> m = read_magnitudes(*o);
    const double mc = resolve_mc(*o, m);
    const BMethod method = parse_bmethod(o->method);
    const BValue r = about(o->file, [&] { return b_value(m, {.mc = mc, .dm = o->dm, .dmc = o->dmc, .method = method}); });
    json j{{"b", r.b}, {"std", r.std}, {"aki_std", r.aki_std}, {"beta", r.beta}, {"a", r.a}, {"n", r.n},
           {"n_used", r.n_used}, {"mc", r.mc}, {"dm", o->dm}, {"dmc", o->dmc > 0 ? o->dmc : o->dm},
           {"method", o->method}, {"energy_pdf_exponent", energy_pdf_exponent(r.b)}};
    add_input_keys(j, *o);
    out->print(j);
  });
}

void setup_gr(CLI::App& sub) {
  auto o = std::make_shared<MagnitudeOptions>();
  add_magnitude_options(sub, *o);
  auto out = add_output_options(sub);
  sub.callback([o, out] {
    if (!(o->dm > 0)) throw InputError("gr: --dm must be > 0 for a magnitude table");
    const std::vector<double> m = read_magnitudes(*o);
    const double mc = resolve_mc(*o, m);
    const GutenbergRichter g = about(o->file, [&] { return gutenberg_richter(m, mc, o->dm); });
    json bins = json::array();
    for (std::size_t i = 0; i < g.magnitudes.size(); ++i)
      bins.push_back({{"m", g.magnitudes[i]}, {"count", g.counts[i]}, {"cumulative", g.cumulative[i]}});
    json j{{"a", g.a}, {"b", g.b}, {"std", g.b_std}, {"a_lsq", g.a_lsq}, {"b_lsq", g.b_lsq}, {"mc", mc},
           {"dm", o->dm}, {"n", g.cumulative.front()}, {"energy_pdf_exponent", energy_pdf_exponent(g.b)},
           {"bins", bins}};
    add_input_keys(j, *o);
    out->print(j);
  });
}

// ---- omori and etas ------------------------------------------------------------------------

struct SequenceOptions {
  std::string file, time_col = "time", mag_col = "magnitude";
  std::optional<double> start, end, threshold;
  double mz = nan;
  bool no_background = false;
};

void add_sequence_options(CLI::App& sub, SequenceOptions& o) {
  sub.add_option("file", o.file, "Catalogue CSV: a time column (time since the mainshock) and magnitudes")->required();
  sub.add_option("--column", o.time_col, "Time column")->capture_default_str();
  sub.add_option("--mag-column", o.mag_col, "Magnitude column")->capture_default_str();
  sub.add_option("--mag-threshold", o.threshold, "Keep events with magnitude >= M")->check(finite_number());
  sub.add_option("--start", o.start, "Start S of the target window (default 0)")->check(finite_number());
  sub.add_option("--end", o.end, "End T of the target window (default: the last event time)")->check(finite_number());
}

/// Longest target window accepted, as a multiple of the span of the events inside it.
constexpr double max_window_factor = 1e4;

/// Refuses a target window [S, T] with S ≥ T, or one that is unreasonably long for its events:
/// T − S more than max_window_factor times t_last − S (t_last the last event in the window).
void check_window(const std::string& file, double S, double T, const std::vector<double>& times) {
  if (!(S < T))
    throw InputError(fmt::format("{}: the window start {} is not before its end {} (start > end: give --start < --end)",
                                 file, S, T));
  double last = S;
  for (double t : times)
    if (t >= S && t <= T) last = t;
  if (last > S && (T - S) > max_window_factor * (last - S))
    throw InputError(fmt::format("{}: --end {} is unreasonable: the window [{}, {}] is more than {:g} times longer than "
                                 "the span of its events (the last at {})",
                                 file, T, S, T, max_window_factor, last));
}

void setup_omori(CLI::App& sub) {
  auto o = std::make_shared<SequenceOptions>();
  add_sequence_options(sub, *o);
  auto out = add_output_options(sub);
  sub.callback([o, out] {
    const Catalogue c = read_catalogue(o->file, o->time_col, o->mag_col, o->threshold, false);
    if (c.times.empty()) throw InputError(fmt::format("{}: no events (after the magnitude threshold)", o->file));
    const double S = o->start.value_or(0.0), T = o->end.value_or(c.times.back());
    if (S < 0.0) throw InputError(fmt::format("omori: --start {} must be >= 0 (time since the mainshock)", S));
    check_window(o->file, S, T, c.times);
    // Aftershocks only: events at t <= 0 (the mainshock, foreshocks) are not in the target set.
    std::vector<double> t;
    for (double x : c.times)
      if (x > 0.0 && x >= S && x <= T) t.push_back(x);
    const OmoriFit f = about(o->file, [&] { return fit_omori(t, S, T); });
    Warnings warnings;
    for (const auto& w : f.warnings) warnings.add(fmt::format("{}: {}", o->file, w));
    const KsTest ks = omori_residual_test(t, S, T, f);
    out->print({{"K", f.K}, {"c", f.c}, {"p", f.p}, {"K_std", fixed(f.K_std)}, {"c_std", fixed(f.c_std)},
                {"p_std", fixed(f.p_std)}, {"loglikelihood", f.loglikelihood}, {"aic", f.aic}, {"n", f.n},
                {"start", S}, {"end", T}, {"ks_distance", ks.statistic}, {"ks_p_value", ks.p_value},
                {"converged", f.converged}, {"warnings", warnings.json()}});
  });
}

void setup_etas(CLI::App& sub) {
  auto o = std::make_shared<SequenceOptions>();
  add_sequence_options(sub, *o);
  sub.add_option("--mz", o->mz, "Reference magnitude Mz (default: the threshold, else the smallest magnitude)")
      ->check(finite_number());
  sub.add_flag("--no-background", o->no_background, "Fix the background rate mu at 0");
  auto out = add_output_options(sub);
  sub.callback([o, out] {
    const Catalogue c = read_catalogue(o->file, o->time_col, o->mag_col, o->threshold, true);
    if (c.times.empty()) throw InputError(fmt::format("{}: no events (after the magnitude threshold)", o->file));
    const double S = o->start.value_or(0.0), T = o->end.value_or(c.times.back());
    check_window(o->file, S, T, c.times);
    const double mz = std::isfinite(o->mz) ? o->mz : o->threshold.value_or(std::ranges::min(c.magnitudes));
    const EtasData data{c.times, c.magnitudes, S, T, mz};
    const EtasFit f = about(o->file, [&] { return fit_etas(data, {.fit_mu = !o->no_background}); });
    Warnings warnings;
    for (const auto& w : f.warnings) warnings.add(fmt::format("{}: {}", o->file, w));
    out->print({{"mu", f.params.mu}, {"K", f.params.K}, {"c", f.params.c}, {"alpha", f.params.alpha},
                {"p", f.params.p}, {"mu_std", fixed(f.std.mu)}, {"K_std", fixed(f.std.K)}, {"c_std", fixed(f.std.c)},
                {"alpha_std", fixed(f.std.alpha)}, {"p_std", fixed(f.std.p)}, {"loglikelihood", f.loglikelihood},
                {"aic", f.aic}, {"n", f.n_target}, {"n_history", f.n_history}, {"mz", mz}, {"start", S},
                {"end", T}, {"evaluations", f.evaluations}, {"converged", f.converged},
                {"warnings", warnings.json()}});
  });
}

// ---- aftershocks and conditional (files of gouge-shear) ------------------------------------

void setup_aftershocks(CLI::App& sub) {
  struct Options {
    std::string file, time_col = "start_time", energy_col = "released_energy";
    double ratio = 0.1, bins_per_decade = 5.0, start = 0.0;
  };
  auto o = std::make_shared<Options>();
  sub.add_option("file", o->file, "events.csv of gouge-shear")->required();
  sub.add_option("--time-column", o->time_col, "Event time column")->capture_default_str();
  sub.add_option("--energy-column", o->energy_col, "Released-energy column")->capture_default_str();
  sub.add_option("--ratio", o->ratio, "New mainshock when E > ratio * E(last mainshock)")
      ->capture_default_str()->check(finite_positive());
  sub.add_option("--bins-per-decade", o->bins_per_decade, "Log bins of the waiting-time histogram (0.01 to 1000)")
      ->capture_default_str()->check(finite_in(0.01, 1000.0));
  sub.add_option("--start", o->start, "Ignore aftershocks earlier than this after their mainshock (MLE window start)")
      ->check(finite_non_negative());
  auto out = add_output_options(sub);
  sub.callback([o, out] {
    const Table t = read_table(o->file);
    const std::vector<double>& time = t.column(o->time_col);
    require_sorted(t, time, o->time_col);
    require_positive(t, o->energy_col, "released energies");
    const std::vector<double>& energy = t.column(o->energy_col);
    const std::vector<Sequence> seq = about(o->file, [&] { return mainshock_sequences(time, energy, o->ratio); });
    const StackedSequences st = stack_sequences(time, seq, o->start);
    json result{{"n_events", time.size()}, {"n_sequences", seq.size()}, {"n_aftershocks", st.elapsed.size()},
                {"ratio", o->ratio}};
    const SequenceLaws laws = sequence_laws(energy, seq);
    result["bath"] = {{"mean", fixed(laws.bath_mean)}, {"std", fixed(laws.bath_std)}, {"n", laws.bath_n}};
    result["productivity"] = fixed(laws.productivity);
    // Each fit needs enough aftershocks; one that cannot be made is null with the reason in "warnings".
    json warnings = json::array();
    try {
      const WaitingTimeFit w = fit_waiting_times(st.elapsed, seq.size(), o->bins_per_decade);
      result["d"] = w.d;
      result["p"] = w.p;
      result["p_std_lsq"] = fixed(w.p_std);
      result["histogram"] = {{"t", w.t}, {"n", w.n}, {"count", w.counts}};
    } catch (const std::invalid_argument& e) {
      result["d"] = result["p"] = result["p_std_lsq"] = result["histogram"] = nullptr;
      warnings.push_back(fmt::format("{}: n(t) fit: {}", o->file, e.what()));
    }
    try {
      const OmoriFit f = fit_omori(st.elapsed, st.windows);
      result["mle"] = {{"K", f.K}, {"c", f.c}, {"p", f.p}, {"K_std", fixed(f.K_std)}, {"c_std", fixed(f.c_std)},
                       {"p_std", fixed(f.p_std)}, {"loglikelihood", f.loglikelihood}, {"aic", f.aic}, {"n", f.n},
                       {"converged", f.converged}};
      for (const auto& w : f.warnings) warnings.push_back(fmt::format("{}: {}", o->file, w));
    } catch (const std::invalid_argument& e) {
      result["mle"] = nullptr;
      warnings.push_back(fmt::format("{}: Omori MLE: {}", o->file, e.what()));
    }
    for (const auto& w : warnings) std::cerr << "gouge-stats: warning: " << w.get<std::string>() << '\n';
    result["warnings"] = warnings;
    out->print(result);
  });
}

void setup_conditional(CLI::App& sub) {
  struct Options {
    std::string series, events, variable = "stiffness", start_col = "start_time", binning = "linear", intervals;
    double dgamma = 0.0016;
    std::size_t bins = 20;
    std::vector<double> range, strain_window;
  };
  auto o = std::make_shared<Options>();
  sub.add_option("timeseries", o->series, "timeseries.csv of gouge-shear (time, strain, shear_force, normal_force)")
      ->required();
  sub.add_option("events", o->events, "events.csv of gouge-shear (start_time)")->required();
  sub.add_option("--dgamma", o->dgamma, "Strain per interval; dt = dgamma / shear rate")
      ->capture_default_str()->check(finite_positive());
  sub.add_option("--variable", o->variable, "Conditioning variable")
      ->capture_default_str()->check(CLI::IsMember({"stiffness", "friction"}));
  sub.add_option("--bins", o->bins, "Bins of the variable (1 to 10^6)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, max_bins));
  sub.add_option("--binning", o->binning, "Bin layout: equal width, equal width in log10 x (x > 0), or quantiles")
      ->capture_default_str()
      ->check(CLI::IsMember({"linear", "log", "quantile"}));
  sub.add_option("--range", o->range, "Bin only x in [LO, HI] (default: the smallest to the largest x)")
      ->delimiter(',')
      ->expected(2)
      ->check(finite_number());
  sub.add_option("--strain-window", o->strain_window, "Use only the time-series rows with strain in [LO, HI]")
      ->delimiter(',')
      ->expected(2)
      ->check(finite_number());
  sub.add_option("--intervals", o->intervals, "Write the per-interval table (CSV) to this file");
  auto out = add_output_options(sub);
  sub.callback([o, out] {
    const Table ts = read_table(o->series);
    const Table ev = read_table(o->events);
    const std::vector<double>& time_all = ts.column("time");
    for (std::size_t i = 1; i < time_all.size(); ++i)
      if (!(time_all[i] > time_all[i - 1]))
        throw InputError(fmt::format("{}:{}: column 'time' must increase, got {} after {}", ts.source, ts.lines[i],
                                     time_all[i], time_all[i - 1]));
    if (o->range.size() == 2 && !(o->range[0] < o->range[1]))
      throw InputError(fmt::format("--range {},{}: LO must be below HI", o->range[0], o->range[1]));
    if (o->strain_window.size() == 2 && !(o->strain_window[0] < o->strain_window[1]))
      throw InputError(fmt::format("--strain-window {},{}: LO must be below HI", o->strain_window[0], o->strain_window[1]));
    const bool has_stress = std::ranges::find(ts.names, "shear_stress") != ts.names.end();
    const auto variable = o->variable == "friction" ? ConditionVariable::friction : ConditionVariable::stiffness;
    const std::string shear_col = variable == ConditionVariable::stiffness && has_stress ? "shear_stress" : "shear_force";
    // The rows in the strain window (all rows by default).
    const std::vector<double>& strain_all = ts.column("strain");
    const std::vector<double>& shear_all = ts.column(shear_col);
    const std::vector<double>& normal_all = ts.column("normal_force");
    std::vector<double> time, strain, shear, normal;
    for (std::size_t i = 0; i < time_all.size(); ++i) {
      if (o->strain_window.size() == 2 && (strain_all[i] < o->strain_window[0] || strain_all[i] > o->strain_window[1]))
        continue;
      time.push_back(time_all[i]);
      strain.push_back(strain_all[i]);
      shear.push_back(shear_all[i]);
      normal.push_back(normal_all[i]);
    }
    if (time.size() < 2)
      throw InputError(fmt::format("{}: {} rows in --strain-window [{}, {}]; need at least 2", ts.source, time.size(),
                                   o->strain_window[0], o->strain_window[1]));
    const RunSeries run{time, strain, shear, normal, ev.column(o->start_col)};
    const IntervalSeries s = about(o->series, [&] { return interval_series(run, o->dgamma, variable); });
    ConditionalOptions copt;
    copt.bins = o->bins;
    copt.binning = parse_binning(o->binning);
    if (o->range.size() == 2) copt.lo = o->range[0], copt.hi = o->range[1];
    const Conditional c = about(o->events, [&] { return conditional_probabilities(s.x, s.starts, copt); });
    const auto arr = [](const std::vector<double>& v) {
      json a = json::array();
      for (double x : v) a.push_back(fixed(x));
      return a;
    };
    json result{{"variable", o->variable}, {"shear_column", shear_col}, {"dgamma", o->dgamma}, {"dt", s.dt},
                {"n_intervals", c.n_pairs}, {"n_outside", c.n_outside}, {"n_avalanches", c.n_avalanche},
                {"p_a", c.p_a}, {"q", fixed(c.q)}, {"r", fixed(c.r)}, {"q_bins", c.q_bins}, {"binning", o->binning},
                {"range", {c.edges.front(), c.edges.back()}}, {"n_bins", c.count_x.size()},
                {"t0", s.t0}, {"n_rows", time.size()}};
    result["strain_window"] = o->strain_window.size() == 2 ? json(o->strain_window) : json(nullptr);
    result["bins"] = {{"edges", c.edges}, {"centres", c.centres}, {"count_x", c.count_x}, {"count_xa", c.count_xa},
                      {"p_x", arr(c.p_x)}, {"p_x_given_a", arr(c.p_x_given_a)},
                      {"p_a_given_x_bayes", arr(c.p_a_given_x_bayes)}, {"p_a_given_x_direct", arr(c.p_a_given_x_direct)}};
    if (c.has_normal_fit) {
      const NormalFit& nf = c.x_given_a;
      result["normal"] = {{"mean", nf.mean}, {"sd", nf.sd}, {"ad_statistic", nf.ad_statistic},
                          {"p_value", nf.p_value}, {"n", nf.n}};
    } else {
      result["normal"] = nullptr;
    }
    if (!o->intervals.empty()) {
      // One row per interval k: its time span, x_k, whether an avalanche starts in it, and the pair
      // (x_{k-1}, A_k) it contributes: the bin of x_{k-1} (empty when out of range, or for k = 0).
      write_file_atomically(o->intervals, "--intervals", [&](std::ostream& f) {
        f << "interval,start_time,end_time,x,avalanche_starts,x_previous,bin\n";
        for (std::size_t k = 0; k < s.x.size(); ++k) {
          const double t0 = s.t0 + static_cast<double>(k) * s.dt;
          f << fmt::format("{},{},{},{},{},", k, t0, t0 + s.dt, s.x[k], static_cast<int>(s.starts[k]));
          if (k > 0) {
            f << fmt::format("{},", s.x[k - 1]);
            if (c.pair_bin[k - 1] >= 0) f << c.pair_bin[k - 1];
          } else {
            f << ',';
          }
          f << '\n';
        }
      });
      result["intervals_file"] = o->intervals;
    }
    out->print(result);
  });
}

[[maybe_unused]] const bool registered = [] {
  register_command({"bvalue", "Gutenberg-Richter b-value (classic, utsu, positive, more-positive)", setup_bvalue});
  register_command({"gr", "Gutenberg-Richter table: counts per magnitude bin, a and b", setup_gr});
  register_command({"omori", "Omori-Utsu MLE of (K, c, p) on an aftershock sequence", setup_omori});
  register_command({"etas", "Temporal ETAS MLE of (mu, K, c, alpha, p)", setup_etas});
  register_command({"aftershocks", "Mainshock sequences of gouge-shear events: n(t) fit, Omori MLE, Bath", setup_aftershocks});
  register_command({"conditional", "P(A|x) of avalanche starts given stiffness or F_s/F_n (Bayes and direct)",
                    setup_conditional});
  return true;
}();

}  // namespace
}  // namespace gouge::stats::cli
