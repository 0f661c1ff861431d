base_link tool 0 0 0
<?xml version="1.0"?>
<!-- A 3-link arm turning about z, links of 1 m (boxes 1 x 0.1 x 0.1), on a pedestal; the flange and
     tool links hang off link3 through fixed joints. planar3.yaml plans with it; the self-collision
     tests fold link3 back across link1. -->
<robot name="planar3">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 -0.3"/>
      <geometry><cylinder radius="0.15" length="0.4"/></geometry>
    </collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="1" velocity="1"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.5 0 0"/>
      <geometry><box size="1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <joint name="j2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="1" velocity="1"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.5 0 0"/>
      <geometry><box size="1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <joint name="j3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="1 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="1" velocity="1"/>
  </joint>
  <link name="link3">
    <collision>
      <origin xyz="0.5 0 0"/>
      <geometry><box size="1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="link3"/>
    <child link="flange"/>
    <origin xyz="1 0 0"/>
  </joint>
  <link name="flange">
    <collision><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="flange"/>
    <child link="tool"/>
    <origin xyz="0.05 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
