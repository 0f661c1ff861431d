base tip 0
<robot name="nan">
  <link name="base"><collision><geometry><box size="nan 1e308 -1"/></geometry></collision></link>
  <link name="tip"><collision><origin xyz="inf 0 0" rpy="0 0 1e300"/><geometry><cylinder radius="-0" length="1e-320"/></geometry></collision></link>
  <joint name="j" type="prismatic"><parent link="base"/><child link="tip"/><axis xyz="0 0 0"/><limit lower="nan" upper="1e308" effort="1" velocity="1"/></joint>
</robot>
