// libFuzzer target: the checkpoint reader. The input is an archive payload; it is wrapped in a
// valid header and checksum (so that the fuzzer reaches the structure, as a crafted file with a
// recomputed checksum does) and restored into a small sheared simulation through io::BinaryReader
// (as gouge-shear does). A restore must succeed or throw std::runtime_error; a state it accepts
// must step without a memory error (a SimulationError is fine).
//
// GOUGE_FUZZ_WRITE_SEEDS=DIR writes seed payloads of real states into DIR and exits.
#include <gouge/io/archive.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/simulation.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

// instrumented here (the library's instantiation is not)
template class gouge::Simulation<gouge::DefaultLaw, gouge::VelocityVerlet>;

namespace {

using Sim = gouge::Simulation<>;
constexpr const char* kind = "gouge fuzz checkpoint";

const gouge::sample::Sample& sample() {
  static const gouge::sample::Sample s = [] {
    gouge::sample::SampleOptions o;
    o.nx = 8;
    o.ny = 8;
    return gouge::sample::generate(o);
  }();
  return s;
}

gouge::SimulationParameters params() {
  gouge::SimulationParameters p;
  p.shear_rate = 1e-3;
  return p;
}

/// The payload of the simulation's state after `steps` steps (a seed input).
std::vector<std::byte> payload(std::uint64_t steps) {
  Sim sim(sample(), params());
  sim.run(steps);
  gouge::io::BinaryWriter w(kind, 1);
  sim.serialize(w);
  return {w.payload().begin(), w.payload().end()};
}

/// The archive (header and payload) holding `payload`.
std::vector<std::byte> archive(std::span<const std::byte> payload) {
  gouge::io::BinaryWriter w(kind, 1);
  w.raw(payload.data(), payload.size());
  return w.bytes();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("GOUGE_FUZZ_WRITE_SEEDS")) {
    std::filesystem::create_directories(dir);
    int k = 0;
    for (const std::uint64_t steps : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{200}}) {
      const auto p = payload(steps);
      std::ofstream out(std::filesystem::path(dir) / ("state_" + std::to_string(k++)), std::ios::binary);
      out.write(reinterpret_cast<const char*>(p.data()), static_cast<std::streamsize>(p.size()));
    }
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Sim sim(sample(), params());
  static const std::vector<std::byte> good = archive(payload(50));
  {  // start from the same valid state every time
    gouge::io::BinaryReader r(good, "good.bin", kind, 1);
    sim.serialize(r);
  }
  try {
    gouge::io::BinaryReader reader(archive(std::as_bytes(std::span(data, size))), "fuzz.bin", kind, 1);
    sim.serialize(reader);
  } catch (const std::runtime_error&) {
    return 0;  // refused (ArchiveError is a runtime_error)
  }
  try {
    sim.run(3);
    (void)sim.observe();
  } catch (const std::exception&) {
  }
  return 0;
}
