// The sample of an experiment: generated from the [sample] options, or read from sample.file.
#include <gouge/experiment/config.hpp>
#include <gouge/io/archive.hpp>
#include <gouge/io/files.hpp>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

namespace gouge::experiment {
namespace {

/// The bytes of sample.file; io::IoError naming the key and the file when it cannot be read.
std::string read_sample_file(const std::string& file) {
  const auto fail = [&](const std::string& why) { throw io::IoError(fmt::format("sample.file: {}: {}", file, why)); };
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) fail("no such file (a sample file written by gouge-sample --out)");
  if (!std::filesystem::is_regular_file(status)) fail("not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(fmt::format("cannot open the sample file for reading: {}", std::strerror(errno)));
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) fail("read error");
  return std::move(bytes).str();
}

/// Refuses bytes that do not match the recorded hash.
void check_hash(const ExperimentConfig& c, const std::string& bytes) {
  if (c.sample.file_hash.empty()) return;
  if (const std::string h = sample_file_hash(bytes); h != c.sample.file_hash)
    throw io::IoError(fmt::format(
        "sample.file: {} has changed: its FNV-1a 64 hash is {}, the configuration records sample.file_hash = \"{}\" "
        "(the file the run was started from; on a fresh run, set sample.file_hash = \"\" to take the file as it is "
        "now)",
        c.sample.file, h, c.sample.file_hash));
}

}  // namespace

std::string sample_file_hash(std::string_view bytes) {
  return fmt::format("{:016x}", io::fnv1a64(std::as_bytes(std::span(bytes.data(), bytes.size()))));
}

void resolve_sample_file(ExperimentConfig& config) {
  if (config.sample.file.empty()) return;
  const std::string bytes = read_sample_file(config.sample.file);
  check_hash(config, bytes);
  config.sample.file_hash = sample_file_hash(bytes);
}

sample::Sample make_sample(const ExperimentConfig& config) {
  if (config.sample.file.empty()) return sample::generate(config.sample);
  const std::string bytes = read_sample_file(config.sample.file);
  check_hash(config, bytes);
  sample::Sample s;
  try {
    s = sample::parse_sample(bytes, config.sample.file);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("sample.file: {}", e.what()));  // "FILE:LINE: what"
  }
  // the memory rule of a generated sample's nx x ny (validate()), for the file's particles
  if (const std::string why = memory_problem(config, static_cast<double>(s.cells.size())); !why.empty())
    throw std::invalid_argument(
        fmt::format("sample.file: {}: {} particles {}", config.sample.file, s.cells.size(), why));
  return s;
}

}  // namespace gouge::experiment
