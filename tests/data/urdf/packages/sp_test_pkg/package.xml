<?xml version="1.0"?>
<!-- A stand-in ROS package for the package:// tests (tests/scene/urdf_arm_test.cpp). -->
<package format="2">
  <name>sp_test_pkg</name>
  <version>0.0.0</version>
  <description>sensorplan test meshes</description>
  <maintainer email="nobody@example.com">nobody</maintainer>
  <license>BSD</license>
</package>
