// gouge-shear: one shear experiment with the paper's contact law (DESIGN.md §2; docs/shear.md).
//
//   gouge-shear [CONFIG.toml] [--set key=value]... [--steps N | --strain G] --out DIR [--force]
//   gouge-shear --resume DIR [--steps N | --strain G]
#include <gouge/experiment/program.hpp>

int main(int argc, char** argv) {
  return gouge::experiment::main(argc, argv, gouge::experiment::DefaultLawSpec{},
                                 {"gouge-shear", "one shear experiment on a packing of convex polygons (outputs: "
                                                 "timeseries.csv, events.csv, summary.json, config.toml, VTK snapshots, "
                                                 "checkpoints)"});
}
