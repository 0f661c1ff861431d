<?xml version="1.0"?>
<!-- Every joint type (fixed, revolute, continuous, prismatic) and every geometry (box, cylinder,
     sphere, scaled mesh) on the chain base_link -> tool0; arm_serial.yaml is the same arm written as a
     YAML serial chain (tests/scene/urdf_arm_test.cpp). The camera and floater branches are off the
     chain and are ignored. -->
<robot name="test_arm">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><box size="0.4 0.4 0.1"/></geometry>
    </collision>
  </link>
  <joint name="mount" type="fixed">
    <parent link="base_link"/>
    <child link="pedestal"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.3"/>
  </joint>
  <link name="pedestal">
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.08" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="pedestal"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <link name="upper_arm">
    <collision name="upper_arm_tube">
      <origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.5"/></geometry>
    </collision>
    <collision>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.5 0 0" rpy="0.2 -0.1 0.4"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="forearm">
    <collision>
      <origin xyz="0.15 0 0"/>
      <geometry><box size="0.3 0.06 0.06"/></geometry>
    </collision>
  </link>
  <joint name="camera_mount" type="fixed">
    <parent link="forearm"/>
    <child link="camera"/>
    <origin xyz="0.1 0 0.1"/>
  </joint>
  <link name="camera">
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="wrist_mount" type="fixed">
    <parent link="forearm"/>
    <child link="wrist_housing"/>
    <origin xyz="0.3 0 0" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="wrist_housing">
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0.5"/>
      <geometry><mesh filename="meshes/cube.stl" scale="0.1 0.1 0.2"/></geometry>
    </collision>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="wrist_housing"/>
    <child link="carriage"/>
    <origin xyz="0 0.05 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.2" effort="10" velocity="0.1"/>
  </joint>
  <link name="carriage">
    <collision><geometry><box size="0.04 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="twist" type="revolute">
    <parent link="carriage"/>
    <child link="hand"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0.3 0.4 0.5"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="hand">
    <collision><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="hand"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.15" rpy="0 0.5 0"/>
  </joint>
  <link name="tool0"/>
  <joint name="free" type="floating">
    <parent link="base_link"/>
    <child link="floater"/>
  </joint>
  <link name="floater"/>
</robot>
