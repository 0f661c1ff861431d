base_link link1 0
<?xml version="1.0"?>
<!-- A 1-joint arm whose mesh comes from package://sp_test_pkg (packages/sp_test_pkg). -->
<robot name="pkg_arm">
  <link name="base_link"/>
  <joint name="j1" type="continuous">
    <parent link="base_link"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.5 0 0"/>
      <geometry><mesh filename="package://../meshes/cube.stl" scale="1 0.1 0.1"/></geometry>
    </collision>
  </link>
</robot>
