<?xml version="1.0"?>
<package format="2">
  <name>humanoid_skills</name>
  <version>0.1.0</version>
  <description>
    A humanoid learns to reach and grasp an object, then stands up and walks holding it, by
    composing separately learned policies: ODE simulation of batched envs, the interaction
    representation (ISDF, CHWSC, interaction scores), an achievement-triggered reward graph,
    PPO training and a joint-ownership composer, as ROS 1 nodes and nodelets.
  </description>
  <maintainer email="dev@humanoid-skills.invalid">humanoid_skills developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>urdfdom</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libode-dev</depend>
  <depend>opencv</depend>
  <depend>libtorch-dev</depend>
  <depend>roslib</depend>
  <depend>rosbag</depend>
  <depend>tinyxml2</depend>
  <depend>visualization_msgs</depend>

  <exec_depend>liburdfdom-tools</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>libmujoco-dev</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
