a c 0 0
<robot name="cycle">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="ab" type="revolute"><parent link="a"/><child link="b"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="bc" type="revolute"><parent link="b"/><child link="c"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="ca" type="revolute"><parent link="c"/><child link="a"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
