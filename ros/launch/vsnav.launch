<!-- vsnav on a robot (docs/ros.md): the navigator drives base_link towards the pose where reference.png was taken.
     roslaunch vsnav.launch reference_image:=/path/reference.png reference_corners:="x1,y1,x2,y2,x3,y3,x4,y4"
     Remap the topics to the robot's drivers; the camera's image must be rectified (image_proc's image_rect). -->
<launch>
  <arg name="reference_image"/>
  <arg name="reference_corners"/>
  <arg name="config" default=""/>
  <arg name="image" default="/camera/image_rect"/>
  <arg name="camera_info" default="/camera/camera_info"/>
  <arg name="scan" default="/scan"/>
  <arg name="odom" default="/odom"/>
  <arg name="cmd_vel" default="/cmd_vel"/>

  <node pkg="vsnav" type="vsnav_ros" name="vsnav" output="screen" required="true">
    <param name="reference_image" value="$(arg reference_image)"/>
    <param name="reference_corners" value="$(arg reference_corners)"/>
    <param name="config" value="$(arg config)"/>
    <!-- Navigator parameters over the config file: docs/navigation.md lists every key. -->
    <rosparam param="set">["avoidance.d0=0.6", "safety.laser_timeout=0.35"]</rosparam>
    <!-- The mounts on base_link (REP-103: x forward, y left, z up). -->
    <param name="camera_x" value="0.1"/>
    <param name="camera_y" value="0.0"/>
    <param name="camera_z" value="0.9"/>
    <param name="camera_tilt" value="0.0"/>
    <param name="laser_x" value="0.0"/>
    <param name="laser_y" value="0.0"/>
    <param name="laser_yaw" value="0.0"/>
    <param name="odom_timeout" value="0.25"/>
    <param name="image_timeout" value="0.5"/>
    <param name="autostart" value="true"/>

    <remap from="camera/image_raw" to="$(arg image)"/>
    <remap from="camera/camera_info" to="$(arg camera_info)"/>
    <remap from="scan" to="$(arg scan)"/>
    <remap from="odom" to="$(arg odom)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
  </node>
</launch>
