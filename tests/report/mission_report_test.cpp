#include "vsnav/report/mission_report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mission_trace.hpp"

namespace vsnav::report {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

MissionMetrics metrics() {
  const auto ticks = testtrace::mission_ticks();
  MissionMetrics m = compute_mission_metrics(ticks, {1.43, 0.04, 0.0}, MissionVerdict{true, false, "", 0});
  m.scenario = "thesis_experiment";
  m.method = "full";
  return m;
}

TEST(MissionReport, ShowsTheVerdictTheMetricsAndTheBehaviours) {
  const std::string html = mission_report_html(metrics(), {});
  EXPECT_THAT(html, HasSubstr("SUCCESS"));
  EXPECT_THAT(html, HasSubstr("<th>final_position_error_m</th><td>0.0500</td>"));
  EXPECT_THAT(html, HasSubstr("<th>target_lost_s</th><td>2.00</td>"));
  EXPECT_THAT(html, HasSubstr("<td>reacquisition</td>"));
  EXPECT_THAT(html, HasSubstr("<img src=\"map.svg\""));
  EXPECT_THAT(html, HasSubstr("<img src=\"timeseries.png\""));
  EXPECT_THAT(html, HasSubstr("href=\"trajectory.csv\""));
  EXPECT_THAT(html, Not(HasSubstr("<video")));
}

TEST(MissionReport, ARouteHasATableWithARowPerLeg) {
  EXPECT_THAT(mission_report_html(metrics(), {}), Not(HasSubstr("<h2>Route</h2>")));
  MissionMetrics m = metrics();
  m.route = RouteMetrics{.legs = 3,
                         .legs_completed = 2,
                         .stops_between_legs = 1,
                         .leg_records = {{12.5, 3.21, 0.0, 0.241}, {30.3, 6.5, 11.0, 0.012}}};
  const std::string html = mission_report_html(m, {});
  EXPECT_THAT(html, HasSubstr("<h2>Route</h2>"));
  EXPECT_THAT(html, HasSubstr("<th>legs_completed</th><td>2</td>"));
  EXPECT_THAT(html, HasSubstr("<th>stops_between_legs</th><td>1</td>"));
  EXPECT_THAT(html, HasSubstr("<tr><th>1</th><td>12.5</td><td>3.21</td><td>0.0</td><td>0.241</td></tr>"));
  EXPECT_THAT(html, HasSubstr("<tr><th>2</th><td>30.3</td><td>6.50</td><td>11.0</td><td>0.012</td></tr>"));
  EXPECT_THAT(html, Not(HasSubstr("<tr><th>3</th><td>")));
}

TEST(MissionReport, LinksTheVideoWhenThereIsOne) {
  MissionReportFiles files;
  files.video = "camera.mp4";
  EXPECT_THAT(mission_report_html(metrics(), files), HasSubstr("<video controls src=\"camera.mp4\""));
}

TEST(MissionReport, SaysWhyAFailedMissionFailedWithTheTextEscaped) {
  MissionMetrics m = metrics();
  m.success = false;
  m.failure_reason = "timeout <180 s> & no goal";
  const std::string html = mission_report_html(m, {});
  EXPECT_THAT(html, HasSubstr("FAILED: timeout &lt;180 s&gt; &amp; no goal"));
}

TEST(MissionReport, IsWrittenToAFile) {
  const auto file = std::filesystem::temp_directory_path() / "vsnav_mission_report_test.html";
  write_mission_report(metrics(), {}, file);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("<!DOCTYPE html>"));
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace vsnav::report
