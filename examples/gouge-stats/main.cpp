// gouge-stats: statistics of avalanche catalogues (power laws, b-values, Omori, ETAS, ...).
// Each subcommand lives in a cmd_*.cpp file and registers itself; see command.hpp.
#include "command.hpp"

#include <gouge/stats/table.hpp>
#include <gouge/version.hpp>

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"gouge-stats: statistics of avalanche sizes, durations and catalogues", "gouge-stats"};
  app.set_version_flag("--version", std::string(gouge::version));
  app.require_subcommand(1);
  for (const auto& command : gouge::stats::cli::commands()) {
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    command.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    (void)app.exit(e);
    return 2;
  } catch (const gouge::stats::InputError& e) {
    std::cerr << "gouge-stats: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "gouge-stats: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
