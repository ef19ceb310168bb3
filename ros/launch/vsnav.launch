<!-- vsnav on a robot (docs/ros.md): the navigator drives base_link to the pose from which reference_image was taken.

       roslaunch vsnav vsnav.launch reference_image:=/path/goal.png reference_corners:=160,120,480,120,480,360,160,360
       roslaunch vsnav vsnav.launch route:=/path/taught_route

     roslaunch finds this package through ROS_PACKAGE_PATH (PREFIX/share) and the node in PREFIX/lib/vsnav/, a
     catkin-style install location (CMAKE_PREFIX_PATH=PREFIX; nothing to set for the prefix /usr). Every argument
     below is a parameter of the node, ~name, with the node's own default. Remap the topics to the robot's drivers:
     the camera's image must be rectified (image_proc's image_rect). -->
<launch>
  <!-- The goal: one reference image and its corners, or a route. -->
  <!-- Image file: the camera's view at the goal pose (required without route). -->
  <arg name="reference_image" default=""/>
  <!-- [px] The poster's corners in it, x1,y1,...,x4,y4: top-left, top-right, bottom-right, bottom-left (required
       without route). -->
  <arg name="reference_corners" default=""/>
  <!-- A route folder (route.yaml and its key images; vsnav teach writes one), repeated from where the robot stands;
       empty: the one reference above. -->
  <arg name="route" default=""/>
  <!-- [m] "width,height" of the poster: enables memory.model known-target; empty: unknown size. -->
  <arg name="poster_size" default=""/>

  <!-- The navigator (docs/navigation.md lists every key). -->
  <!-- YAML map of navigator parameters, like a scenario's navigator: section; empty: the thesis defaults. -->
  <arg name="config" default=""/>
  <!-- YAML list of KEY=VALUE over the file, e.g. "[avoidance.d0=0.7, safety.laser_timeout=0.35]". -->
  <arg name="set" default="[]"/>
  <!-- Run the mission from the start; false: wait for the ~start service. -->
  <arg name="autostart" default="true"/>

  <!-- The mounts on base_link (REP-103: x forward, y left, z up); defaults: the thesis robot. -->
  <arg name="camera_x" default="0.1"/>     <!-- [m] optical centre ahead of base_link -->
  <arg name="camera_y" default="0.0"/>     <!-- [m] to its left -->
  <arg name="camera_z" default="0.9"/>     <!-- [m] above the floor -->
  <arg name="camera_tilt" default="0.0"/>  <!-- [rad] tilt down from level -->
  <arg name="laser_x" default="0.0"/>      <!-- [m] the laser ahead of base_link -->
  <arg name="laser_y" default="0.0"/>      <!-- [m] to its left -->
  <arg name="laser_yaw" default="0.0"/>    <!-- [rad] its x axis from base_link's, counter-clockwise -->
  <!-- Frame of the ~markers for rviz. -->
  <arg name="base_frame" default="base_link"/>

  <!-- Stale data stops the robot (zero cmd_vel, ~status says why). -->
  <arg name="odom_timeout" default="0.25"/>   <!-- [s] odometry older than this at an image's stamp -->
  <arg name="image_timeout" default="0.5"/>   <!-- [s] no camera image received for this long -->

  <!-- Topics: the robot's drivers. -->
  <arg name="image" default="/camera/image_rect"/>        <!-- sensor_msgs/Image: mono8, bgr8, rgb8, bgra8, rgba8 -->
  <arg name="camera_info" default="/camera/camera_info"/> <!-- sensor_msgs/CameraInfo: P when set, else K -->
  <arg name="scan" default="/scan"/>                      <!-- sensor_msgs/LaserScan -->
  <arg name="odom" default="/odom"/>                      <!-- nav_msgs/Odometry, odom to base_link -->
  <arg name="cmd_vel" default="/cmd_vel"/>                <!-- geometry_msgs/Twist to the base -->

  <!-- A command put before the node's, e.g. "valgrind" or "xterm -e gdb -ex run -args" (gdb takes one dash too); empty: none. -->
  <arg name="launch_prefix" default=""/>

  <node pkg="vsnav" type="vsnav_ros" name="vsnav" output="screen" required="true"
        launch-prefix="$(arg launch_prefix)">
    <param name="reference_image" value="$(arg reference_image)"/>
    <param name="reference_corners" type="str" value="$(arg reference_corners)"/>
    <param name="route" value="$(arg route)"/>
    <param name="poster_size" type="str" value="$(arg poster_size)"/>
    <param name="config" value="$(arg config)"/>
    <rosparam param="set" subst_value="true">$(arg set)</rosparam>
    <param name="autostart" value="$(arg autostart)"/>
    <param name="camera_x" value="$(arg camera_x)"/>
    <param name="camera_y" value="$(arg camera_y)"/>
    <param name="camera_z" value="$(arg camera_z)"/>
    <param name="camera_tilt" value="$(arg camera_tilt)"/>
    <param name="laser_x" value="$(arg laser_x)"/>
    <param name="laser_y" value="$(arg laser_y)"/>
    <param name="laser_yaw" value="$(arg laser_yaw)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="odom_timeout" value="$(arg odom_timeout)"/>
    <param name="image_timeout" value="$(arg image_timeout)"/>

    <remap from="camera/image_raw" to="$(arg image)"/>
    <remap from="camera/camera_info" to="$(arg camera_info)"/>
    <remap from="scan" to="$(arg scan)"/>
    <remap from="odom" to="$(arg odom)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
  </node>
</launch>
