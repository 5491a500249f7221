<?xml version="1.0"?>
<package format="3">
  <name>seadyn</name>
  <version>0.1.0</version>
  <description>
    SEADYN cable dynamics (NCEL, 1982) for ROS: a finite-element engine for cable and truss
    structures in the ocean (line and catenary elements, lumped and rigid bodies, drag, limits,
    payout) read from SEADYN free-field decks, a batch CLI and a live roscpp node.
  </description>
  <maintainer email="seadyn@example.org">seadyn developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>nodelet</depend>
  <depend>rosgraph_msgs</depend>
  <depend>eigen</depend>
  <depend>urdfdom</depend>
  <depend>muparser</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
