// Fig. 8 of Peña et al.: the waiting times n(t) of the aftershocks after their mainshock (a new
// mainshock when E_r exceeds --ratio × the last mainshock's), stacked over the sequences of each
// run, with the paper's least-squares fit n(t) = d/(1 + t)^p and the Omori-Utsu MLE of (K, c, p).
// t is in seconds (the "1 +" makes d and p depend on the unit). Writes
//   fig08_histogram.csv  one row per non-empty log bin of each run: t, n(t), count
//   fig08_fits.csv       one row per run: the sequences, the n(t) fit and the MLE with its warnings
#include "figure.hpp"

#include <gouge/stats/aftershocks.hpp>
#include <gouge/stats/omori.hpp>

#include <fmt/format.h>

#include <memory>

using namespace gouge;
using namespace gouge::figures;

namespace {

struct Options {
  double ratio = 0.1;
  double bins_per_decade = 5.0;
  double start = 0.0;
  bool only_steady = false;
};

void body(const Options& o, std::span<const Run> runs, Outputs& out) {
  CsvTable histogram({{"run", "-"}, {"label", ""}, {"t", "s"}, {"n", "1/s"}, {"count", "-"}});
  CsvTable fits({{"run", "-"}, {"label", ""}, {"configuration", ""}, {"directory", ""}, {"n_events", "-"},
                 {"n_sequences", "-"}, {"n_aftershocks", "-"}, {"ratio", "-"}, {"d", "1/s"}, {"p", "-"},
                 {"p_std", "-"}, {"mle_K", "-"}, {"mle_c", "s"}, {"mle_p", "-"}, {"mle_K_std", "-"},
                 {"mle_c_std", "s"}, {"mle_p_std", "-"}, {"mle_n", "-"}, {"mle_converged", "-"},
                 {"warnings", ""}});
  for (const Run& run : runs) {
    const stats::Table& ev = run.reader.events();
    const auto& start_time = column(ev, "start_time");
    const auto& energy = column(ev, "released_energy");
    const std::vector<std::size_t> rows = selected_events(run, o.only_steady);
    for (const std::size_t r : rows)
      if (!(energy[r] > 0))
        throw stats::InputError(
            fmt::format("{}:{}: released_energy must be positive, found {}", ev.source, ev.lines[r], energy[r]));
    const std::vector<double> t = pick(start_time, rows), e = pick(energy, rows);
    const auto index = static_cast<std::int64_t>(run.index);
    std::vector<std::string> warnings;
    double d = missing, p = missing, p_std = missing;
    stats::OmoriFit mle;
    mle.K = mle.c = mle.p = mle.K_std = mle.c_std = mle.p_std = missing;
    std::int64_t converged = -1;  // no fit
    std::vector<stats::Sequence> seq;
    stats::StackedSequences stacked;
    if (!t.empty()) {
      try {
        seq = stats::mainshock_sequences(t, e, o.ratio);
      } catch (const std::invalid_argument& x) {
        throw stats::InputError(fmt::format("{}: {}", ev.source, x.what()));
      }
      stacked = stats::stack_sequences(t, seq, o.start);
    }
    try {
      const stats::WaitingTimeFit w = stats::fit_waiting_times(stacked.elapsed, seq.size(), o.bins_per_decade);
      for (std::size_t b = 0; b < w.t.size(); ++b)
        histogram.add({index, run.label, w.t[b], w.n[b], static_cast<std::int64_t>(w.counts[b])});
      d = w.d, p = w.p, p_std = w.p_std;
    } catch (const std::invalid_argument& x) {
      warnings.push_back(fmt::format("n(t) fit: {}", x.what()));
    }
    try {
      mle = stats::fit_omori(stacked.elapsed, stacked.windows);
      converged = mle.converged ? 1 : 0;
      for (const auto& w : mle.warnings) warnings.push_back(w);
    } catch (const std::invalid_argument& x) {
      warnings.push_back(fmt::format("Omori MLE: {}", x.what()));
    }
    std::string joined;
    for (const auto& w : warnings) {
      warn(fmt::format("{}: {}", ev.source, w));
      joined += (joined.empty() ? "" : "; ") + w;
    }
    fits.add({index, run.label, run.configuration, run.reader.paths().dir.string(), static_cast<std::int64_t>(t.size()),
              static_cast<std::int64_t>(seq.size()), static_cast<std::int64_t>(stacked.elapsed.size()), o.ratio, d, p,
              p_std, mle.K, mle.c, mle.p, mle.K_std, mle.c_std, mle.p_std, static_cast<std::int64_t>(mle.n),
              converged < 0 ? missing : static_cast<double>(converged), joined});
  }
  out.add("fig08_histogram.csv", histogram);
  out.add("fig08_fits.csv", fits);
}

}  // namespace

int main(int argc, char** argv) {
  auto o = std::make_shared<Options>();
  Program p;
  p.name = "fig08_aftershocks";
  p.description = "Fig. 8: aftershock waiting times n(t) per run, the fit d/(1+t)^p and the Omori MLE";
  p.options = [o](CLI::App& app) {
    app.add_option("--ratio", o->ratio, "A new mainshock when E_r > ratio × E_r of the last mainshock")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--bins-per-decade", o->bins_per_decade, "Logarithmic bins a decade of the waiting times")
        ->capture_default_str()
        ->check(CLI::Range(0.01, 1000.0));
    app.add_option("--start", o->start, "Leave out aftershocks earlier than this after their mainshock (s)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    app.add_flag("--only-steady", o->only_steady, "Only the events whose 'steady' column is 1 (when it exists)");
  };
  p.body = [o](std::span<const Run> runs, Outputs& out) { body(*o, runs, out); };
  return figure_main(p, argc, argv);
}
