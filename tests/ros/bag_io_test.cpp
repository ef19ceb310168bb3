// read_bag_contents on bags written here with rosbag, as a robot's recorder would write them.

#include "vsnav_ros/bag_io.hpp"

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <filesystem>

#include "vsnav/error.hpp"

namespace vsnav::ros_adapter {
namespace {

geometry_msgs::TransformStamped mount(const std::string& parent, const std::string& child, double x, double z,
                                      const Eigen::Quaterniond& q) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = ::ros::Time(1.0);
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.z = z;
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

TEST(BagContents, ResolvesTheCameraMountThroughATwoLinkTfStaticChain) {
  // base_link → camera_link (0.12 m ahead, 0.85 m up, tilted 0.1 rad down) → camera_optical (REP-103's optical
  // axes), in two /tf_static messages as two static_transform_publishers record them; and the laser directly.
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "vsnav_bag_io_test_chain.bag";
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()));
  Eigen::Matrix3d optical_axes;
  optical_axes << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Eigen::Quaterniond optical(optical_axes);
  {
    rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
    tf2_msgs::TFMessage bracket;
    bracket.transforms.push_back(mount("base_link", "camera_link", 0.12, 0.85, tilt));
    bracket.transforms.push_back(mount("base_link", "laser", 0.2, 0.3, Eigen::Quaterniond::Identity()));
    bag.write("/tf_static", ::ros::Time(1.0), bracket);
    tf2_msgs::TFMessage lens;
    lens.transforms.push_back(mount("camera_link", "camera_optical", 0.0, 0.0, optical));
    bag.write("/tf_static", ::ros::Time(1.0), lens);
  }
  const BagContents contents = read_bag_contents(path, BagTopics{});
  std::filesystem::remove(path);

  const std::optional<Eigen::Isometry3d> base_T_optical = contents.static_transforms.lookup("base_link", "camera_optical");
  ASSERT_TRUE(base_T_optical) << "the chain base_link → camera_link → camera_optical was not followed";
  Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
  expected.translation() = Eigen::Vector3d(0.12, 0.0, 0.85);
  expected.linear() = (tilt * optical).toRotationMatrix();
  EXPECT_LT((base_T_optical->matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  // The optical axis (z) looks ahead and 0.1 rad down.
  const Eigen::Vector3d axis = base_T_optical->linear().col(2);
  EXPECT_NEAR(std::atan2(-axis.z(), axis.x()), 0.1, 1e-12);
  ASSERT_TRUE(contents.static_transforms.lookup("base_link", "laser"));
  EXPECT_NEAR(contents.static_transforms.lookup("base_link", "laser")->translation().x(), 0.2, 1e-12);
}

// A real robot's bag may carry another type where vsnav reads one (geometry_msgs/TwistStamped on cmd_vel, as
// many bases publish): rosbag then instantiates nothing, which was dereferenced.
TEST(BagContents, AnotherMessageTypeOnATopicIsAnInputErrorNamingBothTypes) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "vsnav_bag_io_test_types.bag";
  {
    rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
    geometry_msgs::TwistStamped command;
    command.header.stamp = ::ros::Time(2.0);
    command.twist.linear.x = 0.2;
    bag.write("/cmd_vel", ::ros::Time(2.0), command);
  }
  EXPECT_THAT([&] { read_bag_contents(path, BagTopics{}); },
              ::testing::ThrowsMessage<InputError>(::testing::AllOf(
                  ::testing::HasSubstr(path.string()), ::testing::HasSubstr("/cmd_vel carries geometry_msgs/TwistStamped"),
                  ::testing::HasSubstr("not the geometry_msgs/Twist"))));
  std::filesystem::remove(path);
}

TEST(BagContents, ATfStaticTransformThatIsNotFiniteIsAnInputErrorNamingTheBagAndFrames) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "vsnav_bag_io_test_nan.bag";
  {
    rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
    tf2_msgs::TFMessage mounts;
    mounts.transforms.push_back(mount("base_link", "laser", std::nan(""), 0.3, Eigen::Quaterniond::Identity()));
    bag.write("/tf_static", ::ros::Time(1.0), mounts);
  }
  EXPECT_THAT([&] { read_bag_contents(path, BagTopics{}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::AllOf(::testing::HasSubstr(path.string()), ::testing::HasSubstr("base_link → laser"))));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace vsnav::ros_adapter
