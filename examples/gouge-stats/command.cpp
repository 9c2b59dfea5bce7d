#include "command.hpp"

#include <algorithm>
#include <iostream>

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

std::shared_ptr<Output> add_output_options(CLI::App& sub) {
  auto out = std::make_shared<Output>();
  sub.add_flag("--json", out->json, "Print one JSON object on stdout");
  return out;
}

}  // namespace gouge::stats::cli
