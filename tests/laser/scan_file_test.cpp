#include "vsnav/laser/scan_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "laser/scan_scenes.hpp"
#include "vsnav/error.hpp"

namespace vsnav::laser {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ScanCsv, RoundTripsScansExactlyIncludingInvalidReturns) {
  LaserScan scan = testutil::cast_scan(testutil::Scene().box({2.0, 0.0}, 0.5, 0.5, 0.2));
  scan.stamp = 12.25;
  scan.ranges[3] = std::numeric_limits<double>::quiet_NaN();
  scan.ranges[4] = -std::numeric_limits<double>::infinity();
  std::vector<LaserScan> scans{scan, scan};
  scans[1].stamp = 12.35;
  std::ostringstream out;
  write_scan_csv(out, scans);
  const auto read = parse_scan_csv(out.str());
  ASSERT_EQ(read.size(), 2U);
  EXPECT_EQ(read[1].stamp, 12.35);
  EXPECT_EQ(read[0].angle_min, scan.angle_min);
  EXPECT_EQ(read[0].angle_increment, scan.angle_increment);
  ASSERT_EQ(read[0].ranges.size(), scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (std::isnan(scan.ranges[i])) {
      EXPECT_TRUE(std::isnan(read[0].ranges[i]));
    } else {
      EXPECT_EQ(read[0].ranges[i], scan.ranges[i]);
    }
  }
}

TEST(ScanCsv, SkipsCommentsBlankLinesAndAHeaderRow) {
  const auto scans = parse_scan_csv(
      "stamp,angle_min,angle_increment,range_min,range_max,ranges\n# a comment\n\n0.5, -1, 0.5, 0.1, 4, 1, 2, inf\n");
  ASSERT_EQ(scans.size(), 1U);
  EXPECT_EQ(scans[0].ranges.size(), 3U);
  EXPECT_TRUE(std::isinf(scans[0].ranges[2]));
}

TEST(ScanCsv, NamesTheLineAndFieldOfAMalformedNumber) {
  EXPECT_THAT([] { parse_scan_csv("# header\n0, -1, 0.5, 0.1, 4, 1, 2x, 3\n", "log.csv"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("log.csv:2"), HasSubstr("field 7 (range 1)"), HasSubstr("'2x'"))));
  EXPECT_THAT([] { parse_scan_csv("0, , 0.5, 0.1, 4, 1\n"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr(":1"), HasSubstr("angle_min"), HasSubstr("is empty"))));
}

TEST(ScanCsv, RejectsALineTooShortToBeAScan) {
  EXPECT_THAT([] { parse_scan_csv("0, -1, 0.5, 0.1, 4\n"); },
              ThrowsMessage<InputError>(HasSubstr("at least one range")));
}

TEST(ScanCsv, RejectsATruncatedLine) {
  EXPECT_THAT([] { parse_scan_csv("0, -1, 0.5, 0.1, 4, 1, 2, 3\n0.1, -1, 0.5, 0.1, 4, 1, 2\n", "log.csv"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("log.csv:2"), HasSubstr("2 ranges"), HasSubstr("has 3"))));
  EXPECT_THAT([] { parse_scan_csv("0, -1, 0.5, 0.1, 4, 1, 2,\n"); }, ThrowsMessage<InputError>(HasSubstr("is empty")));
}

TEST(ScanCsv, RejectsAScanThatCannotBeInterpreted) {
  EXPECT_THAT([] { parse_scan_csv("0, -1, 0, 0.1, 4, 1, 2\n", "log.csv"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("log.csv:1"), HasSubstr("angle_increment must be > 0"))));
  EXPECT_THAT([] { parse_scan_csv("0, -1, -0.1, 0.1, 4, 1, 2\n"); },
              ThrowsMessage<InputError>(HasSubstr("angle_increment must be > 0")));
}

TEST(ScanYaml, ReadsOneDocumentWithTheSensorMsgsFields) {
  const auto scans = parse_scan_yaml(R"(
header:
  seq: 7
  stamp: {secs: 12, nsecs: 500000000}
  frame_id: laser
angle_min: -1.0
angle_max: 0.0
angle_increment: 0.5
time_increment: 0.0
scan_time: 0.1
range_min: 0.1
range_max: 4.0
ranges: [1.0, .nan, inf]
intensities: []
)");
  ASSERT_EQ(scans.size(), 1U);
  EXPECT_DOUBLE_EQ(scans[0].stamp, 12.5);
  EXPECT_EQ(scans[0].ranges.size(), 3U);
  EXPECT_TRUE(std::isnan(scans[0].ranges[1]));
  EXPECT_TRUE(std::isinf(scans[0].ranges[2]));
}

TEST(ScanYaml, ReadsAListAndRostopicEchoDocuments) {
  const auto list = parse_scan_yaml(R"(
- {stamp: 1.0, angle_min: 0, angle_increment: 0.1, range_min: 0, range_max: 5, ranges: [1, 2]}
- {stamp: 1.1, angle_min: 0, angle_increment: 0.1, range_min: 0, range_max: 5, ranges: [1, 2]}
)");
  ASSERT_EQ(list.size(), 2U);
  EXPECT_DOUBLE_EQ(list[1].stamp, 1.1);
  const auto echoed = parse_scan_yaml(R"(header:
  stamp: {sec: 3, nanosec: 0}
angle_min: 0
angle_increment: 0.1
range_min: 0
range_max: 5
ranges: [1, 2]
---
header:
  stamp: {sec: 4, nanosec: 0}
angle_min: 0
angle_increment: 0.1
range_min: 0
range_max: 5
ranges: [1, 2]
---
)");
  ASSERT_EQ(echoed.size(), 2U);
  EXPECT_DOUBLE_EQ(echoed[1].stamp, 4.0);
}

TEST(ScanYaml, NamesAMissingOrMisspeltField) {
  EXPECT_THAT([] { parse_scan_yaml("angle_min: 0\nangle_increment: 0.1\nrange_min: 0\nranges: [1]\n", "s.yaml"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("s.yaml"), HasSubstr("no field 'range_max'"))));
  EXPECT_THAT(
      [] { parse_scan_yaml("angle_min: 0\nangle_incremnt: 0.1\nrange_min: 0\nrange_max: 5\nranges: [1]\n", "s.yaml"); },
      ThrowsMessage<InputError>(AllOf(HasSubstr("s.yaml:2"), HasSubstr("unknown field 'angle_incremnt'"))));
}

TEST(ScanYaml, NamesTheLineOfABadNumber) {
  EXPECT_THAT([] { parse_scan_yaml("angle_min: 0\nangle_increment: 0.1\nrange_min: 0\nrange_max: 5\nranges: [1, x]\n", "s.yaml"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("s.yaml:5"), HasSubstr("ranges[1]"), HasSubstr("'x'"))));
}

TEST(ScanYaml, RejectsRangesThatDisagreeWithAngleMax) {
  EXPECT_THAT([] {
    parse_scan_yaml("angle_min: 0\nangle_max: 1.0\nangle_increment: 0.1\nrange_min: 0\nrange_max: 5\nranges: [1, 2, 3]\n");
  }, ThrowsMessage<InputError>(HasSubstr("angle_max 1 rad disagrees")));
}

TEST(ScanYaml, RejectsTextThatIsNotYaml) {
  EXPECT_THAT([] { parse_scan_yaml("ranges: [1, 2\nangle_min: 0\n", "s.yaml"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("s.yaml"), HasSubstr("not valid YAML"))));
  EXPECT_THAT([] { parse_scan_yaml("just a sentence\n", "s.yaml"); },
              ThrowsMessage<InputError>(HasSubstr("must be a mapping")));
}

TEST(ScanYaml, ReadsDocumentsEndedByDotsAndPrecededByDirectives) {
  const auto scans = parse_scan_yaml(R"(%YAML 1.2
---
{stamp: 1.0, angle_min: 0, angle_increment: 0.1, range_min: 0, range_max: 5, ranges: [1, 2]}
...
# the next message
--- {stamp: 2.0, angle_min: 0, angle_increment: 0.1, range_min: 0, range_max: 5, ranges: [3, 4]}
...
)");
  ASSERT_EQ(scans.size(), 2U);
  EXPECT_DOUBLE_EQ(scans[1].stamp, 2.0);
  EXPECT_DOUBLE_EQ(scans[1].ranges[1], 4.0);
  // Lines are counted in the whole text, also in a later document.
  const std::string scan = "angle_min: 0\nangle_increment: 0.1\nrange_min: 0\nrange_max: 5\n";
  EXPECT_THAT([&] { parse_scan_yaml(scan + "ranges: [1, 2]\n---\n" + scan + "ranges: [1, x]\n", "s.yaml"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("s.yaml:11"), HasSubstr("ranges[1]"))));
}

// Found by fuzz/scan_yaml_fuzz: yaml-cpp 0.7's LoadAll loops forever, allocating, on the first two. All must
// give scans or an InputError within moments (the child process is killed after 5 s).
TEST(ScanYamlDeathTest, MalformedStreamsEndInsteadOfLoopingForever) {
  for (const char* text : {",eader:r: {stam", ",", "a: 1\n,\n", "- !+(.,.)"}) {
    EXPECT_EXIT(
        {
          alarm(5);
          try {
            parse_scan_yaml(text);
          } catch (const InputError&) {
          }
          std::exit(0);
        },
        ::testing::ExitedWithCode(0), "")
        << text;
  }
}

TEST(ReadScanFile, ChoosesTheFormatByExtensionAndExplainsFailures) {
  const auto dir = std::filesystem::temp_directory_path() / "vsnav_scan_file_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "one.yml") << "angle_min: 0\nangle_increment: 0.1\nrange_min: 0\nrange_max: 5\nranges: [1, 2]\n";
  EXPECT_EQ(read_scan_file(dir / "one.yml").size(), 1U);
  std::ofstream(dir / "empty.csv") << "# nothing here\n";
  EXPECT_THAT([&] { read_scan_file(dir / "empty.csv"); }, ThrowsMessage<InputError>(HasSubstr("holds no scan")));
  std::ofstream(dir / "scan.txt") << "1\n";
  EXPECT_THAT([&] { read_scan_file(dir / "scan.txt"); }, ThrowsMessage<InputError>(HasSubstr("unknown extension")));
  EXPECT_THAT([&] { read_scan_file(dir / "missing.csv"); }, ThrowsMessage<InputError>(HasSubstr("cannot read")));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vsnav::laser
