<?xml version="1.0"?>
<!-- A synthetic 6-joint arm for the compiled-chain tests: revolute axes that are negative or
     not along x/y/z (Pinocchio: RevoluteUnaligned), a continuous joint (RUBZ), an unaligned
     continuous joint (RevoluteUnboundedUnaligned), a prismatic joint along a negative axis
     (PrismaticUnaligned), a fixed joint folded into the placements, and a gripper finger that is
     not on the chain (locked). -->
<robot name="unaligned_arm">
  <link name="base"/>
  <link name="l1"/><link name="l2"/><link name="l2b"/><link name="l3"/><link name="l4"/>
  <link name="l5"/><link name="flange"/><link name="finger"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.15" rpy="0 0 0.2"/><axis xyz="0 0 -1"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="2"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.05 0 0.1" rpy="0.1 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-1.8" upper="1.8" effort="10" velocity="2"/>
  </joint>
  <joint name="j2_fixed" type="fixed">
    <parent link="l2"/><child link="l2b"/>
    <origin xyz="0 0 0.3" rpy="0 0.15 0"/>
  </joint>
  <joint name="j3" type="continuous">
    <parent link="l2b"/><child link="l3"/>
    <origin xyz="0.02 0.03 0.1" rpy="0.3 -0.2 0.1"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/><axis xyz="0.6 0 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="2"/>
  </joint>
  <joint name="j5" type="prismatic">
    <parent link="l4"/><child link="l5"/>
    <origin xyz="0.1 0 0.05" rpy="0 0.4 0"/><axis xyz="-1 0 0"/>
    <limit lower="-0.1" upper="0.15" effort="10" velocity="0.5"/>
  </joint>
  <joint name="j6" type="continuous">
    <parent link="l5"/><child link="flange"/>
    <origin xyz="0.08 0.01 0" rpy="0 0 0.5"/><axis xyz="0 0.70710678 0.70710678"/>
  </joint>
  <joint name="finger_joint" type="prismatic">
    <parent link="l5"/><child link="finger"/>
    <origin xyz="0.02 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="0.1"/>
  </joint>
</robot>
