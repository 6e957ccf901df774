// The byte level of the rig model file (rig_model_io.h): little-endian integers and IEEE-754
// doubles whatever the machine, a reader that never reads past its end, and the FNV-1a hash
// used for the file's checksum and its inputs' fingerprint. Not a general serialisation library:
// just what one versioned binary needs to be written and read back safely.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace orator::rig {

// FNV-1a, 64 bits (Fowler, Noll, Vo): fast and well spread; it detects corruption, it does not
// resist forgery, which a local cache file does not need.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ull);

class ByteWriter {
 public:
  void u8(std::uint8_t value) { bytes_.push_back(char(value)); }
  void u32(std::uint32_t value);
  void u64(std::uint64_t value);
  void i32(std::int32_t value) { u32(std::uint32_t(value)); }
  void f64(double value);
  void f32(float value);
  void text(std::string_view value);  // u32 length, then the bytes
  void raw(std::string_view bytes) { bytes_.append(bytes); }

  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// What went wrong, at which byte and in which field; rig_model_io.h adds the file name.
struct ByteReadError : std::runtime_error {
  ByteReadError(std::size_t offset, const std::string& field, const std::string& problem);
  std::size_t offset;
};

class ByteReader {
 public:
  // `base`: the offset of bytes[0] in the file, for the messages.
  explicit ByteReader(std::string_view bytes, std::size_t base = 0) : bytes_(bytes), base_(base) {}

  std::uint8_t u8(const char* field);
  std::uint32_t u32(const char* field);
  std::uint64_t u64(const char* field);
  std::int32_t i32(const char* field) { return std::int32_t(u32(field)); }
  double f64(const char* field);
  float f32(const char* field);
  std::string text(const char* field, std::size_t maxLength);
  // A count of elements of `elementBytes` each, which the bytes left must be able to hold: a
  // corrupt count cannot make the reader allocate more than the file's size.
  std::size_t count(const char* field, std::size_t elementBytes);
  // An i32 in [low, high].
  std::int32_t bounded(const char* field, std::int32_t low, std::int32_t high);

  std::size_t offset() const { return base_ + position_; }
  std::size_t left() const { return bytes_.size() - position_; }
  [[noreturn]] void fail(const char* field, const std::string& problem) const;

 private:
  std::string_view take(const char* field, std::size_t n);

  std::string_view bytes_;
  std::size_t base_ = 0;
  std::size_t position_ = 0;
};

}  // namespace orator::rig
