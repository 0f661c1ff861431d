base tip 0
<robot name="m">
  <link name="base"/>
  <link name="mid"><collision><geometry><mesh filename="package://nowhere/x.stl" scale="0 1 1"/></geometry></collision></link>
  <link name="tip"><collision><geometry><mesh filename="file:///dev/zero"/></geometry></collision></link>
  <joint name="f" type="floating"><parent link="base"/><child link="mid"/></joint>
  <joint name="j" type="continuous"><parent link="mid"/><child link="tip"/></joint>
</robot>
