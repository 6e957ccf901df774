// The capture format's tables (capture_csv.h): fields split on commas only, numbers written as
// the shortest text that reads back to the same bits, and a reader whose every refusal (a
// missing or empty file, a row of the wrong width, text, NaN or infinity where a number
// belongs) is a CaptureFileError naming "file:line" and, for a field, the column.
#include "visemes/capture_csv.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>

#include "support/temp_folder.h"

using namespace orator::rig;
using orator::test::TempFolder;

namespace {

template <class T>
bool sameBits(T a, T b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// The message of the CaptureFileError that `f` throws; "" if it throws nothing. Any other
// exception escapes and fails the test.
template <class F>
std::string captureError(F&& f) {
  try {
    f();
  } catch (const CaptureFileError& e) {
    return e.what();
  }
  return "";
}

// Reads every row, asking for column `column` as a float.
void readNumbers(const std::filesystem::path& path, size_t column) {
  CsvReader csv(path);
  while (csv.next()) (void)csv.number(column);
}

void readReals(const std::filesystem::path& path, size_t column) {
  CsvReader csv(path);
  while (csv.next()) (void)csv.real(column);
}

template <class T>
std::vector<T> awkwardValues() {
  using L = std::numeric_limits<T>;
  return {T(0),
          -T(0),
          T(1),
          T(-1),
          T(0.1),
          T(1) / T(3),
          T(-2) / T(3),
          T(9.66),
          T(-5.46),
          T(1e-7),
          T(123456789),
          L::min(),
          -L::min(),
          L::denorm_min(),
          -L::denorm_min(),
          L::max(),
          L::lowest(),
          L::epsilon(),
          std::nextafter(T(1), T(2)),
          std::nextafter(T(1), T(0)),
          std::nextafter(L::min(), T(0))};
}

}  // namespace

TEST_CASE("splitCsvLine splits on every comma and keeps empty fields") {
  using V = std::vector<std::string>;
  CHECK(splitCsvLine("take,frame,lip_upper_m.x") == V{"take", "frame", "lip_upper_m.x"});
  CHECK(splitCsvLine("") == V{""});
  CHECK(splitCsvLine("a") == V{"a"});
  CHECK(splitCsvLine("a,,b") == V{"a", "", "b"});
  CHECK(splitCsvLine("a,") == V{"a", ""});
  CHECK(splitCsvLine(",") == V{"", ""});
  CHECK(splitCsvLine(",a") == V{"", "a"});
  // No quoting and no trimming: a blank stays in its field (and a number reader refuses it).
  CHECK(splitCsvLine(" a, b ") == V{" a", " b "});
  CHECK(splitCsvLine("\"a,b\"") == V{"\"a", "b\""});
}

TEST_CASE("splitCsvLine drops one carriage return, so CRLF files read as LF files") {
  using V = std::vector<std::string>;
  CHECK(splitCsvLine("0,1.5\r") == V{"0", "1.5"});
  CHECK(splitCsvLine("0,\r") == V{"0", ""});
  CHECK(splitCsvLine("\r") == V{""});
  CHECK(splitCsvLine("a\r\r") == V{"a\r"});
  CHECK(splitCsvLine("a\rb") == V{"a\rb"});
}

TEST_CASE("formatNumber writes the shortest text") {
  CHECK(formatNumber(0.1f) == "0.1");
  CHECK(formatNumber(0.1) == "0.1");
  CHECK(formatNumber(1.0f) == "1");
  CHECK(formatNumber(-5.46f) == "-5.46");
  CHECK(formatNumber(0.0f) == "0");
  CHECK(formatNumber(-0.0) == "-0");
  // The float overload is the float's shortest text, not that of the float widened to a double.
  CHECK(formatNumber(double(0.1f)) == "0.10000000149011612");
  CHECK(formatNumber(std::numeric_limits<float>::denorm_min()) == "1e-45");
  CHECK(formatNumber(std::numeric_limits<double>::max()) == "1.7976931348623157e+308");
}

TEMPLATE_TEST_CASE("formatNumber round-trips exactly through CsvReader", "", float, double) {
  TempFolder folder;
  const std::vector<TestType> values = awkwardValues<TestType>();
  std::string text = "i,value\n";
  for (size_t i = 0; i < values.size(); ++i) text += std::to_string(i) + "," + formatNumber(values[i]) + "\n";
  const auto path = folder.write("values.csv", text);

  CsvReader csv(path);
  size_t i = 0;
  while (csv.next()) {
    REQUIRE(i < values.size());
    CHECK(csv.integer(0) == int(i));
    TestType read;
    if constexpr (std::is_same_v<TestType, float>)
      read = csv.number(1);
    else
      read = csv.real(1);
    INFO("value " << i << ": written as '" << csv.field(1) << "'");
    CHECK(sameBits(read, values[i]));
    ++i;
  }
  CHECK(i == values.size());
}

TEMPLATE_TEST_CASE("formatNumber round-trips exactly for random finite bit patterns", "", float, double) {
  using Bits = std::conditional_t<std::is_same_v<TestType, float>, std::uint32_t, std::uint64_t>;
  std::mt19937_64 random(20261214);
  TempFolder folder;
  std::string text = "value\n";
  std::vector<TestType> values;
  while (values.size() < 20000) {
    const Bits bits = Bits(random());
    TestType value;
    std::memcpy(&value, &bits, sizeof value);
    if (!std::isfinite(value)) continue;
    values.push_back(value);
    text += formatNumber(value) + "\n";
  }
  const auto path = folder.write("random.csv", text);
  CsvReader csv(path);
  size_t i = 0, mismatches = 0;
  while (csv.next()) {
    REQUIRE(i < values.size());
    TestType read;
    if constexpr (std::is_same_v<TestType, float>)
      read = csv.number(0);
    else
      read = csv.real(0);
    if (!sameBits(read, values[i])) {
      ++mismatches;
      UNSCOPED_INFO("'" << csv.field(0) << "' did not read back");
    }
    ++i;
  }
  CHECK(i == values.size());
  CHECK(mismatches == 0);
}

TEST_CASE("CsvReader reads the header, then the rows, skipping blank lines and counting them") {
  TempFolder folder;
  const auto path =
      folder.write("table.csv", "\ntake,frame,viseme\n0,0,silence\n\n  \t\n\r\n0,1,vowel_a\n0,2,vowel_u\n");
  CsvReader csv(path);
  CHECK(csv.header() == std::vector<std::string>{"take", "frame", "viseme"});
  CHECK(csv.line() == 2);
  REQUIRE(csv.next());
  CHECK(csv.line() == 3);
  CHECK(csv.integer(0) == 0);
  CHECK(csv.integer(1) == 0);
  CHECK(csv.field(2) == "silence");
  REQUIRE(csv.next());
  CHECK(csv.line() == 7);
  CHECK(csv.integer(1) == 1);
  CHECK(csv.field(2) == "vowel_a");
  REQUIRE(csv.next());
  CHECK(csv.line() == 8);
  CHECK(csv.field(2) == "vowel_u");
  CHECK_FALSE(csv.next());
  CHECK_FALSE(csv.next());
}

TEST_CASE("CsvReader reads CRLF files like LF files") {
  TempFolder folder;
  const auto path = folder.write("crlf.csv", "a,b\r\n1,2.5\r\n\r\n3,-4\r\n");
  CsvReader csv(path);
  CHECK(csv.header() == std::vector<std::string>{"a", "b"});
  REQUIRE(csv.next());
  CHECK(csv.integer(0) == 1);
  CHECK(csv.number(1) == 2.5f);
  REQUIRE(csv.next());
  CHECK(csv.line() == 4);
  CHECK(csv.real(1) == -4.0);
  CHECK_FALSE(csv.next());
}

TEST_CASE("CsvReader refuses a missing or an empty file, naming it") {
  TempFolder folder;
  const auto missing = folder / "missing.csv";
  CHECK(captureError([&] { CsvReader csv(missing); }) == missing.string() + ": cannot open");
  const auto empty = folder.write("empty.csv", "");
  CHECK(captureError([&] { CsvReader csv(empty); }) == empty.string() + ": empty, expected a header row");
  const auto blank = folder.write("blank.csv", "\n  \n\r\n");
  CHECK(captureError([&] { CsvReader csv(blank); }) == blank.string() + ": empty, expected a header row");
}

TEST_CASE("CsvReader refuses a row with another field count than the header, naming file and line") {
  TempFolder folder;
  const auto fewer = folder.write("fewer.csv", "take,frame,x\n0,0,1\n\n0,1\n");
  CHECK(captureError([&] { readNumbers(fewer, 2); }) == fewer.string() + ":4: 2 fields, the header has 3");
  const auto more = folder.write("more.csv", "take,frame,x\n0,0,1,\n");
  CHECK(captureError([&] { readNumbers(more, 2); }) == more.string() + ":2: 4 fields, the header has 3");
  // A file cut in its last row: every row of the format ends in a newline, so a cut one is
  // refused even where its fields would still parse.
  const auto cut = folder.write("cut.csv", "take,frame,x,y\n0,0,1,2\n0,1,3");
  CHECK(captureError([&] { readNumbers(cut, 2); }) ==
        cut.string() + ":3: the last line has no newline: the file is cut short");
  const auto cutNumber = folder.write("cut_number.csv", "take,frame,x,y\n0,0,1,2\n0,1,3,3.14");
  CHECK(captureError([&] { readNumbers(cutNumber, 2); }) ==
        cutNumber.string() + ":3: the last line has no newline: the file is cut short");
}

TEST_CASE("CsvReader refuses text where a number belongs, naming file, line and column") {
  TempFolder folder;
  for (const std::string bad : {"abc", "1.5x", "", " 1", "1 ", "+1", "1.5e", "0x10", "--1", "1e"}) {
    INFO("field '" << bad << "'");
    const std::string& field = bad;
    const auto path = folder.write("numbers.csv", "x,y\n1,2\n3," + field + "\n");
    CHECK(captureError([&] { readNumbers(path, 1); }) ==
          path.string() + ":3: column 'y': '" + field + "' is not a finite number");
    CHECK(captureError([&] { readReals(path, 1); }) ==
          path.string() + ":3: column 'y': '" + field + "' is not a finite number");
  }
}

TEST_CASE("CsvReader refuses a fraction or text where an integer belongs") {
  TempFolder folder;
  for (const std::string bad : {"1.5", "x", "", "1e3", " 2", "99999999999"}) {
    INFO("field '" << bad << "'");
    const auto path = folder.write("ints.csv", "take,frame\n0,0\n0," + bad + "\n");
    CsvReader csv(path);
    REQUIRE(csv.next());
    CHECK(csv.integer(1) == 0);
    REQUIRE(csv.next());
    CHECK(captureError([&] { (void)csv.integer(1); }) ==
          path.string() + ":3: column 'frame': '" + bad + "' is not an integer");
  }
}

TEST_CASE("CsvReader refuses NaN and infinities, and numbers out of the type's range") {
  TempFolder folder;
  for (const std::string bad : {"nan", "NaN", "-nan", "nan(0x1)", "inf", "-inf", "INF", "infinity", "-Infinity"}) {
    INFO("field '" << bad << "'");
    const auto path = folder.write("nan.csv", "x,lip_upper_m.y\n1," + bad + "\n");
    const std::string expected = path.string() + ":2: column 'lip_upper_m.y': '" + bad + "' is not a finite number";
    CHECK(captureError([&] { readNumbers(path, 1); }) == expected);
    CHECK(captureError([&] { readReals(path, 1); }) == expected);
  }
  const auto floatRange = folder.write("float_range.csv", "x\n3.5e38\n");
  CHECK(captureError([&] { readNumbers(floatRange, 0); }) ==
        floatRange.string() + ":2: column 'x': '3.5e38' is not a finite number");
  CHECK(captureError([&] { readReals(floatRange, 0); }).empty());
  const auto doubleRange = folder.write("double_range.csv", "x\n-1e309\n");
  CHECK(captureError([&] { readReals(doubleRange, 0); }) ==
        doubleRange.string() + ":2: column 'x': '-1e309' is not a finite number");
}

TEST_CASE("CsvReader::fail and failLine name file, line and column") {
  TempFolder folder;
  const auto path = folder.write("sites.csv", "dot,name,vertex\n0,chin_m,12\n\n1,chin_l1,13\n");
  CsvReader csv(path);
  REQUIRE(csv.next());
  REQUIRE(csv.next());
  CHECK(captureError([&] { csv.fail(2, "off the skin"); }) == path.string() + ":4: column 'vertex': off the skin");
  CHECK(captureError([&] { csv.failLine("too many rows"); }) == path.string() + ":4: too many rows");
}
