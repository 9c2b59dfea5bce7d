// summary.json, written with fmt.
#include <gouge/io/files.hpp>
#include <gouge/experiment/summary.hpp>
#include <gouge/version.hpp>

#include <fmt/format.h>

#include <cmath>

namespace gouge::experiment {

namespace {
std::string number(double x) { return std::isfinite(x) ? fmt::format("{}", x) : "null"; }

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}
}  // namespace

std::string summary_json(const RunSummary& s, const ExperimentConfig& config) {
  std::string out = fmt::format(
      "{{\n  \"steps\": {},\n  \"wall_seconds\": {},\n  \"steps_per_second\": {},\n  \"n_particles\": {},\n"
      "  \"n_wall\": {},\n  \"contacts_per_particle\": {},\n  \"n_events\": {},\n  \"simulated_time\": {},\n"
      "  \"final_strain\": {},\n  \"completed\": {},\n",
      s.steps, number(s.wall_seconds), number(s.steps_per_second), s.n_particles, s.n_wall,
      number(s.contacts_per_particle), s.n_events, number(s.simulated_time), number(s.final_strain),
      s.completed ? "true" : "false");
  for (const auto& [key, value] : s.extra) out += fmt::format("  {}: {},\n", json_string(key), number(value));
  out += fmt::format("  \"version\": {},\n  \"parameters\": {}\n}}\n", json_string(gouge::version), to_json(config));
  return out;
}

void write_summary(const std::filesystem::path& path, const RunSummary& summary, const ExperimentConfig& config) {
  io::write_file_atomic(path, summary_json(summary, config));
}

}  // namespace gouge::experiment
