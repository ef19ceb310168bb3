#include "vsnav_ros/bag_io.hpp"

#include <geometry_msgs/PolygonStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "vsnav/error.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav_ros/message_conversions.hpp"

namespace vsnav::ros_adapter {

namespace {

// The message `m` as an M. MessageInstance::instantiate gives null when the bag holds another type on the topic
// (a real robot's bag may carry geometry_msgs/TwistStamped on cmd_vel): an InputError naming both types instead.
template <typename M>
boost::shared_ptr<M> message_as(const rosbag::MessageInstance& m) {
  boost::shared_ptr<M> message = m.instantiate<M>();
  if (!message) {
    throw InputError("topic " + m.getTopic() + " carries " + m.getDataType() + ", not the " +
                     ros::message_traits::DataType<M>::value() + " vsnav reads there");
  }
  return message;
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, double stamp,
                                          const Eigen::Isometry3d& parent_T_child) {
  geometry_msgs::TransformStamped message;
  message.header.frame_id = parent;
  message.header.stamp = ::ros::Time(stamp);
  message.child_frame_id = child;
  const Eigen::Vector3d t = parent_T_child.translation();
  const Eigen::Quaterniond q(parent_T_child.rotation());
  message.transform.translation.x = t.x();
  message.transform.translation.y = t.y();
  message.transform.translation.z = t.z();
  message.transform.rotation.x = q.x();
  message.transform.rotation.y = q.y();
  message.transform.rotation.z = q.z();
  message.transform.rotation.w = q.w();
  return message;
}

sensor_msgs::LaserScan scan_message(const laser::LaserScan& scan, const std::string& frame, double stamp) {
  sensor_msgs::LaserScan message;
  message.header.frame_id = frame;
  message.header.stamp = ::ros::Time(stamp);
  message.angle_min = static_cast<float>(scan.angle_min);
  message.angle_max = static_cast<float>(scan.angle_max());
  message.angle_increment = static_cast<float>(scan.angle_increment);
  message.range_min = static_cast<float>(scan.range_min);
  message.range_max = static_cast<float>(scan.range_max);
  message.ranges.assign(scan.ranges.begin(), scan.ranges.end());
  return message;
}

void open_bag(rosbag::Bag& bag, const std::filesystem::path& path, rosbag::bagmode::BagMode mode) {
  try {
    bag.open(path.string(), mode);
  } catch (const rosbag::BagException& e) {
    throw InputError(std::string(mode == rosbag::bagmode::Read ? "cannot read" : "cannot write") + " the bag '" +
                     path.string() + "' (" + e.what() + ")");
  }
}

}  // namespace

struct BagTickWriter::Impl {
  rosbag::Bag bag;
  BagTopics topics;

  template <typename Message>
  void write(const std::string& topic, double stamp, const Message& message) {
    bag.write(topic, ::ros::Time(stamp), message);
  }
};

BagTickWriter::BagTickWriter(const std::filesystem::path& bag, const BagTopics& topics, BagCompression compression)
    : path_(bag), impl_(std::make_unique<Impl>()) {
  impl_->topics = topics;
  open_bag(impl_->bag, bag, rosbag::bagmode::Write);
  switch (compression) {
    case BagCompression::none:
      impl_->bag.setCompression(rosbag::compression::Uncompressed);
      break;
    case BagCompression::lz4:
      impl_->bag.setCompression(rosbag::compression::LZ4);
      break;
    case BagCompression::bz2:
      impl_->bag.setCompression(rosbag::compression::BZ2);
      break;
  }
}

BagTickWriter::~BagTickWriter() {
  if (impl_->bag.isOpen()) {
    impl_->bag.close();
  }
}

namespace {

// A route's key views without their images, as /vsnav/route carries them (BagTopics::route).
std::string route_json(const navigation::Route& route) {
  nlohmann::json key_views = nlohmann::json::array();
  for (const navigation::KeyView& key : route.key_views) {
    nlohmann::json corners = nlohmann::json::array();
    for (const Eigen::Vector2d& corner : key.reference_corners) {
      corners.push_back({corner.x(), corner.y()});
    }
    key_views.push_back(
        {{"landmark", key.landmark},
         {"corners", corners},
         {"landmark_size", key.landmark_size ? nlohmann::json{key.landmark_size->x(), key.landmark_size->y()}
                                             : nlohmann::json(nullptr)},
         {"from_previous", {{"x", key.previous_T_key.x}, {"y", key.previous_T_key.y}, {"heading", key.previous_T_key.theta}}}});
  }
  return nlohmann::json{{"key_views", key_views}}.dump();
}

// The route of /vsnav/route's JSON and the key images by index; InputError naming what is missing or wrong.
navigation::Route route_of(const std::string& json_text, const std::map<std::uint32_t, cv::Mat>& images,
                           const BagTopics& topics) {
  navigation::Route route;
  try {
    const nlohmann::json json = nlohmann::json::parse(json_text);
    for (const nlohmann::json& entry : json.at("key_views")) {
      navigation::KeyView key;
      key.landmark = entry.at("landmark").get<std::string>();
      for (std::size_t i = 0; i < 4; ++i) {
        key.reference_corners[i] = {entry.at("corners").at(i).at(0).get<double>(),
                                    entry.at("corners").at(i).at(1).get<double>()};
      }
      if (!entry.at("landmark_size").is_null()) {
        key.landmark_size = Eigen::Vector2d(entry.at("landmark_size").at(0).get<double>(),
                                            entry.at("landmark_size").at(1).get<double>());
      }
      const nlohmann::json& pose = entry.at("from_previous");
      key.previous_T_key = {pose.at("x").get<double>(), pose.at("y").get<double>(), pose.at("heading").get<double>()};
      const auto image = images.find(static_cast<std::uint32_t>(route.key_views.size()));
      if (image == images.end()) {
        throw InputError("no image of key view " + std::to_string(route.key_views.size()) + " on " +
                         topics.route_images);
      }
      key.reference_image = image->second;
      route.key_views.push_back(std::move(key));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(topics.route + " is not a route: " + e.what());
  }
  navigation::validate(route);
  return route;
}

}  // namespace

void BagTickWriter::write_mission_start(const navigation::MissionTarget& target, double laser_height,
                                       const geometry::Pose2& map_T_goal, double stamp,
                                       const std::optional<navigation::Route>& route) {
  Impl& s = *impl_;
  const BagTopics& topics = s.topics;
  try {
    tf2_msgs::TFMessage mounts;
    // The camera as a chain of two frames: its body on base_link, its optical frame on the body (REP-103).
    Eigen::Isometry3d body_T_optical = Eigen::Isometry3d::Identity();
    body_T_optical.linear() = geometry::robot_R_optical();
    mounts.transforms.push_back(transform(topics.base_frame, topics.camera_body_frame, stamp,
                                          target.robot_T_cam * body_T_optical.inverse()));
    mounts.transforms.push_back(transform(topics.camera_body_frame, topics.camera_frame, stamp, body_T_optical));
    Eigen::Isometry3d robot_T_laser = geometry::to_isometry3(target.robot_T_laser);
    robot_T_laser.translation().z() = laser_height;
    mounts.transforms.push_back(transform(topics.base_frame, topics.laser_frame, stamp, robot_T_laser));
    s.write("/tf_static", stamp, mounts);

    s.write(topics.reference_image, stamp, to_image_message(target.reference_image, topics.camera_frame, stamp));
    geometry_msgs::PolygonStamped corners;
    corners.header.frame_id = topics.camera_frame;
    corners.header.stamp = ::ros::Time(stamp);
    for (const Eigen::Vector2d& corner : target.reference_corners) {
      geometry_msgs::Point32 point;
      point.x = static_cast<float>(corner.x());
      point.y = static_cast<float>(corner.y());
      corners.polygon.points.push_back(point);
    }
    s.write(topics.reference_corners, stamp, corners);
    if (route) {
      std_msgs::String text;
      text.data = route_json(*route);
      s.write(topics.route, stamp, text);
      for (std::size_t i = 0; i < route->key_views.size(); ++i) {
        sensor_msgs::Image image = to_image_message(route->key_views[i].reference_image, topics.camera_frame, stamp);
        image.header.seq = static_cast<std::uint32_t>(i);
        s.write(topics.route_images, stamp, image);
      }
    }

    geometry_msgs::PoseStamped goal;
    goal.header.frame_id = topics.map_frame;
    goal.header.stamp = ::ros::Time(stamp);
    const geometry_msgs::TransformStamped goal_transform =
        transform(topics.map_frame, "goal", stamp, geometry::to_isometry3(map_T_goal));
    goal.pose.position.x = goal_transform.transform.translation.x;
    goal.pose.position.y = goal_transform.transform.translation.y;
    goal.pose.position.z = goal_transform.transform.translation.z;
    goal.pose.orientation = goal_transform.transform.rotation;
    s.write(topics.ground_truth_goal, stamp, goal);
  } catch (const rosbag::BagException& e) {
    throw InputError("cannot write the bag '" + path_.string() + "' (" + e.what() + ")");
  }
}

void BagTickWriter::write_tick(const navigation::TickReport& tick, const TickDrawing& drawing,
                               const std::string& status, const sim::GroundTruth& truth,
                               const navigation::SensorFrame& frame, const geometry::PinholeCamera& camera,
                               double epoch) {
  Impl& s = *impl_;
  const BagTopics& topics = s.topics;
  const double stamp = frame.stamp + epoch;
  try {
    if (frame.image) {
      s.write(topics.image, stamp, to_image_message(*frame.image, topics.camera_frame, stamp));
      s.write(topics.camera_info, stamp, to_camera_info(camera, topics.camera_frame, stamp));
    }
    if (frame.scan) {
      const double scan_stamp = frame.scan->stamp + epoch;
      s.write(topics.scan, std::max(stamp, scan_stamp), scan_message(*frame.scan, topics.laser_frame, scan_stamp));
    }
    if (frame.odom) {
      navigation::OdometryReading odom = *frame.odom;
      odom.stamp += epoch;
      s.write(topics.odom, stamp, to_odometry_message(odom, topics.odom_frame, topics.base_frame));
      tf2_msgs::TFMessage tf;
      tf.transforms.push_back(
          transform(topics.odom_frame, topics.base_frame, odom.stamp, geometry::to_isometry3(odom.odom_T_robot)));
      // REP-105: map → odom corrects the odometry's drift; the simulator knows it exactly.
      tf.transforms.push_back(transform(topics.map_frame, topics.odom_frame, stamp,
                                        geometry::to_isometry3(truth.world_T_robot * odom.odom_T_robot.inverse())));
      s.write("/tf", stamp, tf);
    }
    navigation::OdometryReading true_pose;
    true_pose.stamp = stamp;
    true_pose.odom_T_robot = truth.world_T_robot;
    true_pose.linear = truth.velocity.linear;
    true_pose.angular = truth.velocity.angular;
    s.write(topics.ground_truth, stamp, to_odometry_message(true_pose, topics.map_frame, topics.base_frame));

    s.write(topics.cmd_vel, stamp, to_twist(tick.command));
    std_msgs::String status_message;
    status_message.data = status;
    s.write(topics.status, stamp, status_message);
    s.write(topics.markers, stamp, tick_markers(tick, drawing, {topics.base_frame, stamp}));
  } catch (const rosbag::BagException& e) {
    throw InputError("cannot write the bag '" + path_.string() + "' (" + e.what() + ")");
  }
}

void BagTickWriter::close() {
  try {
    impl_->bag.close();
  } catch (const rosbag::BagException& e) {
    throw InputError("cannot finish the bag '" + path_.string() + "' (" + e.what() + ")");
  }
}

BagContents read_bag_contents(const std::filesystem::path& path, const BagTopics& topics) {
  rosbag::Bag bag;
  open_bag(bag, path, rosbag::bagmode::Read);
  BagContents contents;
  try {
    rosbag::View view(bag, rosbag::TopicQuery({topics.camera_info, topics.image, topics.scan, "/tf_static",
                                               topics.reference_image, topics.reference_corners, topics.cmd_vel,
                                               topics.ground_truth_goal, topics.route, topics.route_images}));
    std::optional<std::string> route_text;
    std::map<std::uint32_t, cv::Mat> route_images;
    for (const rosbag::MessageInstance& m : view) {
      const std::string& topic = m.getTopic();
      if (topic == topics.camera_info && !contents.camera) {
        contents.camera = camera_from_info(*message_as<sensor_msgs::CameraInfo>(m));
      } else if (topic == topics.image && contents.image_frame.empty()) {
        contents.image_frame = message_as<sensor_msgs::Image>(m)->header.frame_id;
      } else if (topic == topics.scan && contents.scan_frame.empty()) {
        contents.scan_frame = message_as<sensor_msgs::LaserScan>(m)->header.frame_id;
      } else if (topic == "/tf_static") {
        // The message held apart from the loop: a range-for over a member of the temporary shared_ptr would read
        // the transforms after the pointer released them (ASan, heap-use-after-free).
        const auto tf_static = message_as<tf2_msgs::TFMessage>(m);
        for (const geometry_msgs::TransformStamped& t : tf_static->transforms) {
          contents.static_transforms.set(t.header.frame_id, t.child_frame_id, transform_of(t));
        }
      } else if (topic == topics.reference_image && contents.reference_image.empty()) {
        contents.reference_image = grey_image(*message_as<sensor_msgs::Image>(m));
      } else if (topic == topics.reference_corners && !contents.reference_corners) {
        const auto polygon = message_as<geometry_msgs::PolygonStamped>(m);
        if (polygon->polygon.points.size() == 4) {
          vision::Quad corners;
          for (std::size_t i = 0; i < 4; ++i) {
            corners[i] = Eigen::Vector2d(polygon->polygon.points[i].x, polygon->polygon.points[i].y);
          }
          contents.reference_corners = corners;
        }
      } else if (topic == topics.route && !route_text) {
        route_text = message_as<std_msgs::String>(m)->data;
      } else if (topic == topics.route_images) {
        const auto image = message_as<sensor_msgs::Image>(m);
        route_images.emplace(image->header.seq, grey_image(*image));
      } else if (topic == topics.ground_truth_goal && !contents.map_T_goal) {
        contents.map_T_goal = planar_pose(message_as<geometry_msgs::PoseStamped>(m)->pose);
      } else if (topic == topics.cmd_vel) {
        const auto twist = message_as<geometry_msgs::Twist>(m);
        contents.commands[m.getTime().toSec()] = {twist->linear.x, twist->angular.z};
      }
    }
    if (route_text) {
      contents.route = route_of(*route_text, route_images, topics);
    }
  } catch (const InputError& e) {
    throw InputError("bag '" + path.string() + "': " + e.what());
  } catch (const ::ros::Exception& e) {  // rosbag's BagException, or a message that does not deserialize
    throw InputError("cannot read the bag '" + path.string() + "' (" + e.what() + ")");
  }
  return contents;
}

void for_each_sensor_message(const std::filesystem::path& path, const BagTopics& topics,
                             const std::function<bool(const BagSensorMessage&)>& visit) {
  rosbag::Bag bag;
  open_bag(bag, path, rosbag::bagmode::Read);
  try {
    rosbag::View view(bag, rosbag::TopicQuery({topics.image, topics.scan, topics.odom, topics.ground_truth}));
    for (const rosbag::MessageInstance& m : view) {
      BagSensorMessage message;
      message.bag_time = m.getTime().toSec();
      const std::string& topic = m.getTopic();
      try {
        if (topic == topics.scan) {
          message.kind = BagSensorMessage::Kind::scan;
          message.scan = from_message(*message_as<sensor_msgs::LaserScan>(m));
        } else if (topic == topics.odom) {
          message.kind = BagSensorMessage::Kind::odometry;
          message.odometry = from_message(*message_as<nav_msgs::Odometry>(m));
        } else if (topic == topics.ground_truth) {
          message.kind = BagSensorMessage::Kind::ground_truth;
          message.odometry = from_message(*message_as<nav_msgs::Odometry>(m));
        } else {
          const auto image = message_as<sensor_msgs::Image>(m);
          message.kind = BagSensorMessage::Kind::image;
          message.image = grey_image(*image);
          message.image_stamp = image->header.stamp.toSec();
        }
      } catch (const InputError& e) {
        throw InputError("bag '" + path.string() + "', " + topic + " at " + std::to_string(message.bag_time) +
                         " s: " + e.what());
      }
      if (!visit(message)) {
        return;
      }
    }
  } catch (const ::ros::Exception& e) {  // rosbag's BagException, or a message that does not deserialize
    throw InputError("cannot read the bag '" + path.string() + "' (" + e.what() + ")");
  }
}

}  // namespace vsnav::ros_adapter
