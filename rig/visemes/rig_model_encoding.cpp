#include "visemes/rig_model_encoding.h"

#include <cstring>

namespace orator::rig {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash) {
  for (char c : bytes) {
    hash ^= std::uint8_t(c);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

void ByteWriter::u32(std::uint32_t value) {
  for (int i = 0; i < 4; ++i) u8(std::uint8_t(value >> (8 * i)));
}

void ByteWriter::u64(std::uint64_t value) {
  for (int i = 0; i < 8; ++i) u8(std::uint8_t(value >> (8 * i)));
}

void ByteWriter::f64(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  u64(bits);
}

void ByteWriter::f32(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  u32(bits);
}

void ByteWriter::text(std::string_view value) {
  u32(std::uint32_t(value.size()));
  raw(value);
}

ByteReadError::ByteReadError(std::size_t at, const std::string& field, const std::string& problem)
    : std::runtime_error("at byte " + std::to_string(at) + ", " + field + ": " + problem), offset(at) {}

void ByteReader::fail(const char* field, const std::string& problem) const {
  throw ByteReadError(offset(), field, problem);
}

std::string_view ByteReader::take(const char* field, std::size_t n) {
  if (n > left())
    fail(field, "the file ends here (truncated?): " + std::to_string(n) + " bytes needed, " + std::to_string(left()) +
                    " left");
  const std::string_view bytes = bytes_.substr(position_, n);
  position_ += n;
  return bytes;
}

std::uint8_t ByteReader::u8(const char* field) { return std::uint8_t(take(field, 1)[0]); }

std::uint32_t ByteReader::u32(const char* field) {
  const std::string_view b = take(field, 4);
  std::uint32_t value = 0;
  for (int i = 0; i < 4; ++i) value |= std::uint32_t(std::uint8_t(b[size_t(i)])) << (8 * i);
  return value;
}

std::uint64_t ByteReader::u64(const char* field) {
  const std::string_view b = take(field, 8);
  std::uint64_t value = 0;
  for (int i = 0; i < 8; ++i) value |= std::uint64_t(std::uint8_t(b[size_t(i)])) << (8 * i);
  return value;
}

double ByteReader::f64(const char* field) {
  const std::uint64_t bits = u64(field);
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

float ByteReader::f32(const char* field) {
  const std::uint32_t bits = u32(field);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::string ByteReader::text(const char* field, std::size_t maxLength) {
  const std::size_t at = offset();
  const std::uint32_t length = u32(field);
  if (length > maxLength)
    throw ByteReadError(
        at, field,
        "a text of " + std::to_string(length) + " bytes; at most " + std::to_string(maxLength) + " expected");
  return std::string(take(field, length));
}

std::size_t ByteReader::count(const char* field, std::size_t elementBytes) {
  const std::size_t at = offset();
  const std::uint32_t n = u32(field);
  if (elementBytes > 0 && std::size_t(n) > left() / elementBytes)
    throw ByteReadError(
        at, field,
        "a count of " + std::to_string(n) + " that the " + std::to_string(left()) + " bytes left cannot hold");
  return n;
}

std::int32_t ByteReader::bounded(const char* field, std::int32_t low, std::int32_t high) {
  const std::size_t at = offset();
  const std::int32_t value = i32(field);
  if (value < low || value > high)
    throw ByteReadError(at, field,
                        std::to_string(value) + " is outside " + std::to_string(low) + " … " + std::to_string(high));
  return value;
}

}  // namespace orator::rig
