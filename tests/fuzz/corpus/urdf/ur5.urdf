base_link tool0 0 -1.5708 1.5708 -1.5708 -1.5708 0
<?xml version="1.0"?>
<!-- A 6-joint industrial arm with the published kinematics of the Universal Robots UR5 (DH: d1 0.089159,
     a2 -0.425, a3 -0.39225, d4 0.10915, d5 0.09465, d6 0.0823 m; joint frames as in ROS-Industrial's
     ur_description). Written for sensorplan: collision geometry is primitive (cylinders and spheres
     sized from the arm's published outline), joint limits +-pi (the real arm turns +-2 pi). -->
<robot name="ur5">
  <link name="base_link">
    <collision><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.075" length="0.08"/></geometry></collision>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.089159"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="150" velocity="3.15"/>
  </joint>
  <link name="shoulder_link">
    <collision><origin xyz="0 0.06 0" rpy="1.5707963267949 0 0"/><geometry><cylinder radius="0.06" length="0.15"/></geometry></collision>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 1.5707963267949 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="150" velocity="3.15"/>
  </joint>
  <link name="upper_arm_link">
    <collision><origin xyz="0 0 0.2125"/><geometry><cylinder radius="0.054" length="0.425"/></geometry></collision>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0 -0.1197 0.425"/><axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="150" velocity="3.15"/>
  </joint>
  <link name="forearm_link">
    <collision><origin xyz="0 0 0.196125"/><geometry><cylinder radius="0.04" length="0.39225"/></geometry></collision>
  </link>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 1.5707963267949 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="28" velocity="3.2"/>
  </joint>
  <link name="wrist_1_link">
    <collision><origin xyz="0 0.093 0" rpy="1.5707963267949 0 0"/><geometry><cylinder radius="0.04" length="0.12"/></geometry></collision>
  </link>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0.093 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="28" velocity="3.2"/>
  </joint>
  <link name="wrist_2_link">
    <collision><origin xyz="0 0 0.09465"/><geometry><cylinder radius="0.04" length="0.12"/></geometry></collision>
  </link>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465"/><axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="28" velocity="3.2"/>
  </joint>
  <link name="wrist_3_link">
    <collision><origin xyz="0 0.06 0" rpy="1.5707963267949 0 0"/><geometry><cylinder radius="0.035" length="0.05"/></geometry></collision>
  </link>
  <joint name="ee_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="tool0"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267949 0 0"/>
  </joint>
  <link name="tool0">
    <collision><origin xyz="0 0 0.03"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
</robot>
