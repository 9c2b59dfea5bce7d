// Streaming CSV writer with exact (17 significant digit) numbers and truncate-on-resume.
#include <gouge/io/csv.hpp>

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <unistd.h>

namespace gouge::io {
namespace fs = std::filesystem;

namespace {
std::string errno_text() { return std::generic_category().message(errno); }
}  // namespace

std::string csv_header(std::span<const Column> columns) {
  std::string names;
  std::string units = "# ";
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].name.find_first_of(",\n\"#") != std::string::npos || columns[i].name.empty()) {
      throw std::invalid_argument(
          fmt::format("CSV column name \"{}\" is empty or holds , \" # or a newline", columns[i].name));
    }
    names += (i ? "," : "") + columns[i].name;
    units += (i ? "," : "") + columns[i].unit;
  }
  return names + "\n" + units + "\n";
}

CsvWriter::CsvWriter(fs::path path, std::vector<Column> columns, std::FILE* file, CsvPosition at)
    : path_(std::move(path)), columns_(std::move(columns)), file_(file), position_(at) {}

CsvWriter::CsvWriter(CsvWriter&& other) noexcept
    : path_(std::move(other.path_)),
      columns_(std::move(other.columns_)),
      file_(std::exchange(other.file_, nullptr)),
      position_(other.position_),
      line_(std::move(other.line_)) {}

CsvWriter& CsvWriter::operator=(CsvWriter&& other) noexcept {
  if (this != &other) {
    if (file_) std::fclose(file_);
    path_ = std::move(other.path_);
    columns_ = std::move(other.columns_);
    file_ = std::exchange(other.file_, nullptr);
    position_ = other.position_;
    line_ = std::move(other.line_);
  }
  return *this;
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

CsvWriter CsvWriter::create(const fs::path& path, std::vector<Column> columns) {
  const std::string header = csv_header(columns);
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) throw IoError(fmt::format("{}: cannot create: {}", path.string(), errno_text()));
  CsvWriter writer(path, std::move(columns), file, CsvPosition{header.size(), 0});
  if (std::fwrite(header.data(), 1, header.size(), file) != header.size()) {
    throw IoError(fmt::format("{}: write failed: {}", path.string(), errno_text()));
  }
  writer.flush();
  return writer;
}

CsvWriter CsvWriter::resume(const fs::path& path, std::vector<Column> columns, CsvPosition at) {
  const std::string header = csv_header(columns);
  std::FILE* file = std::fopen(path.c_str(), "r+b");
  if (!file) throw IoError(fmt::format("{}: cannot reopen to resume: {}", path.string(), errno_text()));
  CsvWriter writer(path, std::move(columns), file, at);
  std::string head(header.size(), '\0');
  if (std::fread(head.data(), 1, head.size(), file) != head.size() || head != header) {
    throw IoError(
        fmt::format("{}: the header differs from the columns this program writes "
                    "(expected \"{}\"); cannot resume",
                    path.string(), header.substr(0, header.find('\n'))));
  }
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec || at.bytes < header.size() || at.bytes > size) {
    throw IoError(fmt::format("{}: holds {} bytes, the checkpoint expects at least {} (header {}); cannot resume",
                              path.string(), ec ? 0 : size, at.bytes, header.size()));
  }
  if (std::fflush(file) != 0 || ::ftruncate(::fileno(file), static_cast<off_t>(at.bytes)) != 0 ||
      std::fseek(file, 0, SEEK_END) != 0) {
    throw IoError(fmt::format("{}: cannot truncate to {} bytes: {}", path.string(), at.bytes, errno_text()));
  }
  return writer;
}

void CsvWriter::write_row(std::span<const double> values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument(
        fmt::format("{}: row of {} values for {} columns", path_.string(), values.size(), columns_.size()));
  }
  line_.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw IoError(fmt::format("{}: row {}: column {} is {} (expected a finite number)", path_.string(),
                                position_.rows + 1, columns_[i].name, values[i]));
    }
    if (i) line_.push_back(',');
    fmt::format_to(std::back_inserter(line_), "{:.17g}", values[i]);
  }
  line_.push_back('\n');
  if (std::fwrite(line_.data(), 1, line_.size(), file_) != line_.size()) {
    throw IoError(fmt::format("{}: write failed: {}", path_.string(), errno_text()));
  }
  position_.bytes += line_.size();
  ++position_.rows;
}

void CsvWriter::flush() {
  if (std::fflush(file_) != 0) throw IoError(fmt::format("{}: write failed: {}", path_.string(), errno_text()));
}

CsvPosition CsvWriter::position() {
  flush();
  return position_;
}

void CsvWriter::sync() {
  flush();
  if (::fsync(::fileno(file_)) != 0) throw IoError(fmt::format("{}: fsync failed: {}", path_.string(), errno_text()));
}

}  // namespace gouge::io
