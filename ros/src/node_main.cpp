// vsnav_ros: the navigator as a ROS 1 node (docs/ros.md). `rosrun`-free: run the executable with ROS_MASTER_URI set,
// or from a launch file (ros/launch/vsnav.launch).

#include <ros/ros.h>

#include "vsnav/error.hpp"
#include "vsnav_ros/navigator_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "vsnav");
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  try {
    vsnav::ros_adapter::NavigatorNode navigator(node, private_node,
                                                 vsnav::ros_adapter::read_node_parameters(private_node));
    ros::spin();
  } catch (const vsnav::Error& e) {
    ROS_FATAL("vsnav: %s", e.what());
    return 2;
  }
  return 0;
}
