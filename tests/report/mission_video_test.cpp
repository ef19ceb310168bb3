#include "vsnav/report/mission_video.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/videoio.hpp>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::report {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;

const cv::Vec3b kGreen(44, 160, 44);    // BGR of the tracked target
const cv::Vec3b kOrange(14, 127, 255);  // BGR of the virtual target

CameraFrame grey_frame() {
  CameraFrame frame;
  frame.t = 12.5;
  frame.image = cv::Mat(240, 320, CV_8UC1, cv::Scalar(128));
  frame.behavior = "avoidance";
  frame.target = TargetState::estimated;
  return frame;
}

TEST(MissionVideo, DrawsTheTrackedTargetInGreenAndTheVirtualOneInOrange) {
  CameraFrame frame = grey_frame();
  frame.tracked_corners = std::array<Eigen::Vector2d, 4>{Eigen::Vector2d(50, 60), Eigen::Vector2d(120, 60),
                                                         Eigen::Vector2d(120, 150), Eigen::Vector2d(50, 150)};
  frame.virtual_corners = std::array<Eigen::Vector2d, 4>{Eigen::Vector2d(200, 60), Eigen::Vector2d(280, 60),
                                                         Eigen::Vector2d(280, 150), Eigen::Vector2d(200, 150)};
  const cv::Mat out = annotate_camera_frame(frame);
  ASSERT_EQ(out.type(), CV_8UC3);
  EXPECT_EQ(out.at<cv::Vec3b>(100, 50), kGreen);    // on the tracked quad's left side
  EXPECT_EQ(out.at<cv::Vec3b>(100, 280), kOrange);  // on the virtual quad's right side
  EXPECT_EQ(out.at<cv::Vec3b>(100, 160), cv::Vec3b(128, 128, 128));  // between them: the image
}

TEST(MissionVideo, BoxesTheTrackedObstaclesMovingInPinkStaticInGrey) {
  CameraFrame frame = grey_frame();
  frame.tracks = {{3, true, {40.0, 30.0}, {90.0, 200.0}}, {4, false, {200.0, 30.0}, {250.0, 200.0}}};
  const cv::Mat out = annotate_camera_frame(frame);
  EXPECT_EQ(out.at<cv::Vec3b>(120, 40), cv::Vec3b(194, 119, 227));   // the moving one's left side
  EXPECT_EQ(out.at<cv::Vec3b>(120, 250), cv::Vec3b(160, 160, 160));  // the static one's right side
  EXPECT_EQ(out.at<cv::Vec3b>(120, 150), cv::Vec3b(128, 128, 128));  // between them: the image
}

TEST(MissionVideo, DrawsAVirtualTargetThatIsMostlyOutsideTheImage) {
  CameraFrame frame = grey_frame();
  frame.virtual_corners = std::array<Eigen::Vector2d, 4>{Eigen::Vector2d(-5000, 60), Eigen::Vector2d(100, 60),
                                                         Eigen::Vector2d(100, 150), Eigen::Vector2d(-5000, 150)};
  const cv::Mat out = annotate_camera_frame(frame);
  EXPECT_EQ(out.at<cv::Vec3b>(60, 10), kOrange);   // the top edge, clipped at the image border
  EXPECT_EQ(out.at<cv::Vec3b>(100, 100), kOrange); // the right edge, inside
}

TEST(MissionVideo, PointsAtAVirtualTargetWhollyOutsideTheImage) {
  CameraFrame frame = grey_frame();
  frame.virtual_corners = std::array<Eigen::Vector2d, 4>{Eigen::Vector2d(-900, 100), Eigen::Vector2d(-800, 100),
                                                         Eigen::Vector2d(-800, 140), Eigen::Vector2d(-900, 140)};
  const cv::Mat out = annotate_camera_frame(frame);
  EXPECT_EQ(out.at<cv::Vec3b>(120, 100), kOrange);  // on the arrow from the centre (160, 120) to the left border
  EXPECT_EQ(out.at<cv::Vec3b>(120, 240), cv::Vec3b(128, 128, 128));  // nothing on the other side
}

TEST(MissionVideo, WritesTheCaptionInADarkBandAtTheBottom) {
  const cv::Mat out = annotate_camera_frame(grey_frame());
  int bright = 0;
  for (int x = 0; x < out.cols; ++x) {
    bright += out.at<cv::Vec3b>(out.rows - 14, x)[0] > 200 ? 1 : 0;
  }
  EXPECT_GT(bright, 20);  // white text across the band
  EXPECT_EQ(out.at<cv::Vec3b>(out.rows - 2, out.cols - 2), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(out.at<cv::Vec3b>(2, 2), cv::Vec3b(128, 128, 128));  // the top of the image is left as it is
}

TEST(MissionVideo, RejectsAnEmptyImage) {
  CameraFrame frame = grey_frame();
  frame.image = cv::Mat();
  EXPECT_THROW(annotate_camera_frame(frame), InputError);
}

TEST(MissionVideo, WritesAnMp4ThatOpenCvReadsBack) {
  const auto file = std::filesystem::temp_directory_path() / "vsnav_mission_video_test.mp4";
  {
    MissionVideoWriter writer(file, {320, 240}, 10.0);
    EXPECT_THAT(writer.codec(), AnyOf("avc1", "mp4v"));
    for (int i = 0; i < 12; ++i) {
      CameraFrame frame = grey_frame();
      frame.t = 0.1 * i;
      writer.write(frame);
    }
    EXPECT_EQ(writer.frames_written(), 12);
  }
  cv::VideoCapture capture(file.string());
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH)), 320);
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT)), 240);
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_COUNT)), 12);
  std::filesystem::remove(file);
}

TEST(MissionVideo, AFrameOfAnotherSizeIsAnInputError) {
  const auto file = std::filesystem::temp_directory_path() / "vsnav_mission_video_size_test.mp4";
  MissionVideoWriter writer(file, {640, 480}, 10.0);
  EXPECT_THROW(writer.write(grey_frame()), InputError);
  std::filesystem::remove(file);
}

TEST(MissionVideo, AnUnwritableFolderIsAnInputErrorThatSaysWhatToDo) {
  try {
    MissionVideoWriter writer("/nonexistent_vsnav_folder/camera.mp4", {320, 240}, 10.0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent_vsnav_folder/camera.mp4"));
    EXPECT_THAT(e.what(), HasSubstr("without --video"));
  }
}

}  // namespace
}  // namespace vsnav::report
