// gouge-sample: makes an x-periodic Voronoi sample of polygons, writes it in the text format of
// docs/samples.md (and optionally as SVG) and prints a JSON report on stdout.
#include <gouge/sample/sample.hpp>
#include <gouge/sample/svg.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <charconv>
#include <exception>
#include <filesystem>
#include <system_error>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  CLI::App app{"Generate an x-periodic Voronoi sample of convex polygons (see docs/samples.md)", "gouge-sample"};
  gouge::sample::SampleOptions opt;
  std::string orientation = "H", out, svg;
  app.add_option("--nx", opt.nx, "lattice columns (>= 3)")->capture_default_str();
  app.add_option("--ny", opt.ny, "lattice rows (>= 3); bottom and top rows are the walls")->capture_default_str();
  app.add_option("--spacing", opt.spacing, "lattice spacing in metres (> 0)")->capture_default_str();
  app.add_option("--lambda", opt.lambda, "mean aspect ratio <lambda> in [1, 100]; 1 = no stretch")
      ->capture_default_str()
      ->check(CLI::Range(1.0, gouge::sample::max_lambda));
  app.add_option("--orientation", orientation, "long axes: H (along x), V (along y) or degrees from x")
      ->capture_default_str();
  std::string seed = std::to_string(opt.seed);
  app.add_option("--seed", seed, "random seed (std::mt19937_64), an integer from 0 to 2^64-1")->capture_default_str();
  app.add_option("--shrink", opt.shrink, "shrink each cell about its centroid by this factor, (0, 1]; 1 = off")
      ->capture_default_str();
  app.add_option("--out", out, "sample file to write")->required();
  app.add_option("--svg", svg, "also draw the sample to this SVG file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    opt.orientation_deg = gouge::sample::parse_orientation(orientation);
  } catch (const std::invalid_argument& e) {
    std::cerr << "gouge-sample: error: --" << e.what() << '\n';
    return 2;
  }
  // an unsigned parse that refuses a sign (CLI11 would wrap -1 to 2^64 - 1)
  if (auto [p, ec] = std::from_chars(seed.data(), seed.data() + seed.size(), opt.seed);
      seed.empty() || ec != std::errc{} || p != seed.data() + seed.size()) {
    std::cerr << "gouge-sample: error: --seed: expected an integer from 0 to 18446744073709551615, got \"" << seed
              << "\"\n";
    return 2;
  }
  // nothing is written when an output cannot be: check the SVG's directory before the sample
  if (!svg.empty()) {
    const std::filesystem::path dir = std::filesystem::path(svg).parent_path();
    std::error_code ec;
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec)) {
      std::cerr << "gouge-sample: error: --svg " << svg << ": the directory " << dir.string() << " does not exist\n";
      return 2;
    }
  }
  try {
    gouge::sample::SampleReport r;
    const gouge::sample::Sample s = gouge::sample::generate(opt, &r);
    gouge::sample::write_sample(s, out);
    if (!svg.empty()) gouge::sample::write_svg(s, svg);
    const nlohmann::json j = {
        {"n_particles", s.cells.size()}, {"n_wall", r.n_wall},
        {"n_bulk", s.cells.size() - static_cast<std::size_t>(r.n_wall)},
        {"mean_lambda", r.mean_lambda}, {"sd_lambda", r.sd_lambda}, {"nematic_order", r.nematic_order},
        {"total_area", r.total_area}, {"box_width", s.width}, {"box_height", s.height},
        {"max_vertices", r.max_vertices}, {"stretch", r.stretch}, {"map", {r.map_a, r.map_b, r.map_d}},
        {"nx", opt.nx}, {"ny", opt.ny}, {"spacing", opt.spacing}, {"lambda", opt.lambda},
        {"orientation_deg", opt.orientation_deg}, {"seed", opt.seed}, {"shrink", opt.shrink}, {"out", out}};
    std::cout << j.dump() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "gouge-sample: error: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
