#include "command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <iostream>

#include <unistd.h>

namespace gouge::stats::cli {
namespace {
std::vector<Command>& registry() {
  static std::vector<Command> all;
  return all;
}

void print_human(const nlohmann::json& value, const std::string& prefix) {
  for (const auto& [key, item] : value.items()) {
    if (item.is_object()) {
      print_human(item, prefix + key + ".");
    } else {
      std::cout << prefix << key << ": " << item.dump() << '\n';
    }
  }
}
}  // namespace

bool register_command(Command c) {
  registry().push_back(std::move(c));
  return true;
}

std::vector<Command> commands() {
  auto sorted = registry();
  std::ranges::sort(sorted, {}, &Command::name);
  return sorted;
}

void Output::print(const nlohmann::json& result) const {
  if (json) {
    std::cout << result.dump() << '\n';
  } else {
    print_human(result, "");
  }
  std::cout.flush();
}

namespace {
/// The number in an option value, or an error message.
std::string parse_finite(const std::string& text, double& value) {
  std::string_view s = text;
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range) return fmt::format("{} is out of the range of a double", text);
  if (ec != std::errc() || end != s.data() + s.size()) return fmt::format("'{}' is not a number", text);
  if (!std::isfinite(value)) return fmt::format("{} is not a finite number", text);
  return {};
}

CLI::Validator bounded(double lo, double hi, bool open_lo, std::string description) {
  return CLI::Validator(
      [lo, hi, open_lo](std::string& text) -> std::string {
        double v = 0.0;
        if (std::string e = parse_finite(text, v); !e.empty()) return e;
        if (open_lo ? !(v > lo) : !(v >= lo)) return fmt::format("must be {} {}, got {}", open_lo ? ">" : ">=", lo, text);
        if (!(v <= hi)) return fmt::format("must be <= {}, got {}", hi, text);
        return {};
      },
      std::move(description));
}
}  // namespace

CLI::Validator finite_number() {
  return bounded(-HUGE_VAL, HUGE_VAL, false, "FINITE");
}
CLI::Validator finite_in(double lo, double hi) { return bounded(lo, hi, false, fmt::format("in [{}, {}]", lo, hi)); }
CLI::Validator finite_positive() { return bounded(0.0, HUGE_VAL, true, "POSITIVE"); }
CLI::Validator finite_non_negative() { return bounded(0.0, HUGE_VAL, false, "NONNEGATIVE"); }

std::string choose_column(const Table& table, const std::string& requested) {
  if (!requested.empty()) {
    (void)table.column(requested);  // throws naming the columns, or the non-numeric cell
    return requested;
  }
  std::vector<std::string> numeric;
  for (std::size_t i = 0; i < table.names.size(); ++i)
    if (table.problems[i].empty()) numeric.push_back(table.names[i]);
  if (numeric.size() == 1) return numeric.front();
  if (numeric.empty()) throw InputError(table.problems.front());
  std::string list;
  for (const auto& n : numeric) list += fmt::format("{}'{}'", list.empty() ? "" : ", ", n);
  throw InputError(fmt::format("{}: {} numeric columns ({}); choose one with --column NAME", table.source,
                               numeric.size(), list));
}

void write_file_atomically(const std::string& path, const std::string& what,
                           const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(fmt::format("{}: {} names a directory, expected a file", path, what));
  const fs::path temp = fs::path(path).concat(fmt::format(".tmp.{}.{}", ::getpid(), counter++));
  try {
    {
      std::ofstream out(temp);
      if (!out) throw InputError(fmt::format("{}: cannot open for writing ({})", temp.string(), what));
      write(out);
      if (!out.flush()) throw InputError(fmt::format("{}: write failed ({})", temp.string(), what));
    }
    fs::rename(temp, path);
  } catch (const fs::filesystem_error& e) {
    fs::remove(temp, ec);
    throw InputError(fmt::format("{}: cannot write the file ({}): {}", path, what, e.code().message()));
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
}

void Warnings::add(std::string text) {
  std::cerr << "gouge-stats: warning: " << text << '\n';
  items.push_back(std::move(text));
}

nlohmann::json Warnings::json() const { return nlohmann::json(items); }

std::shared_ptr<Output> add_output_options(CLI::App& sub) {
  auto out = std::make_shared<Output>();
  sub.add_flag("--json", out->json, "Print one JSON object on stdout");
  return out;
}

}  // namespace gouge::stats::cli
