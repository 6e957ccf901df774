#include "visemes/capture_csv.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace orator::rig {

std::vector<std::string> splitCsvLine(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::vector<std::string> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.emplace_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

namespace {

template <class T>
bool parse(const std::string& text, T& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && !text.empty();
}

}  // namespace

// fmt's default float format is the shortest text that reads back exactly (Dragonbox).
std::string formatNumber(float value) { return fmt::to_string(value); }
std::string formatNumber(double value) { return fmt::to_string(value); }

CsvReader::CsvReader(std::filesystem::path path) : path_(std::move(path)), in_(path_) {
  if (!in_) throw CaptureFileError(path_.string() + ": cannot open");
  if (!next()) throw CaptureFileError(path_.string() + ": empty, expected a header row");
  header_ = row_;
  row_.clear();
}

bool CsvReader::next() {
  std::string text;
  while (std::getline(in_, text)) {
    ++line_;
    // The format ends every row with a newline: a last row without one was cut short, perhaps
    // inside a number that would still parse.
    if (in_.eof()) failLine("the last line has no newline: the file is cut short");
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    row_ = splitCsvLine(text);
    if (!header_.empty() && row_.size() != header_.size())
      failLine(std::to_string(row_.size()) + " fields, the header has " + std::to_string(header_.size()));
    return true;
  }
  return false;
}

int CsvReader::integer(size_t column) const {
  int value = 0;
  if (!parse(row_[column], value)) fail(column, "'" + row_[column] + "' is not an integer");
  return value;
}

float CsvReader::number(size_t column) const {
  float value = 0;
  if (!parse(row_[column], value) || !std::isfinite(value))
    fail(column, "'" + row_[column] + "' is not a finite number");
  return value;
}

double CsvReader::real(size_t column) const {
  double value = 0;
  if (!parse(row_[column], value) || !std::isfinite(value))
    fail(column, "'" + row_[column] + "' is not a finite number");
  return value;
}

void CsvReader::fail(size_t column, const std::string& message) const {
  throw CaptureFileError(path_.string() + ":" + std::to_string(line_) + ": column '" + header_[column] +
                         "': " + message);
}

void CsvReader::failLine(const std::string& message) const {
  throw CaptureFileError(path_.string() + ":" + std::to_string(line_) + ": " + message);
}

}  // namespace orator::rig
