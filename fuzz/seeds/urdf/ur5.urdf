<robot name="ur5_copy">
<link name="base"/>
<link name="l0"><collision><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision></link>
<joint name="j0" type="revolute"><parent link="base"/><child link="l0"/><origin xyz="0 0 0" rpy="0 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="1" velocity="1"/></joint>
<link name="l1"><collision><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision></link>
<joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/><origin xyz="0 0 0.089159000000000002" rpy="1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="1" velocity="1"/></joint>
<link name="l2"><collision><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision></link>
<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="-0.42499999999999999 0 0" rpy="0 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="1" velocity="1"/></joint>
<link name="l3"><collision><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision></link>
<joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="-0.39224999999999999 0 0" rpy="0 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="1" velocity="1"/></joint>
<link name="l4"><collision><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision></link>
<joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0 0 0.10915" rpy="1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="1" velocity="1"/></joint>
<link name="l5"><collision><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision></link>
<joint name="j5" type="continuous"><parent link="l4"/><child link="l5"/><origin xyz="0 0 0.094649999999999998" rpy="-1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="1" velocity="1"/></joint>
<link name="flange"><collision><geometry><sphere radius="0.04"/></geometry></collision></link><joint name="tool" type="fixed"><parent link="l5"/><child link="flange"/><origin xyz="0 0 0.082299999999999998" rpy="0 -0 0"/></joint>
</robot>
