<?xml version="1.0"?>
<!-- PUMA 560, the same robot as the built-in preset `puma560`: Corke's standard-DH parameter set
     (Robotics Toolbox mdl_puma560; Armstrong, Khatib & Burdick 1986; docs/robots.md).
     Layout: link i's frame is DH frame i-1 turned by q_i about its z, so joint i+1's <origin> is
     link i's fixed DH part Tz(d) Tx(a) Rx(alpha), and link i's <inertial> is Corke's CoM r_i and
     principal moments seen through that same transform (rpy = alpha_i).
     Inertias: Corke's table is not a set of rigid bodies (link 1: a moment about one axis and no
     mass; link 3 breaks the triangle inequality). Moments delta*(1 - a a^T) about joint axes are
     regrouped without changing any joint torque (see solvers/presets.cpp): link 1's 0.35 kg m^2
     about the waist moves to link 2's x and y moments, and 0.004 kg m^2 moves from link 2's x, y
     to link 3's x, z. Link 1 is then massless: it has no <inertial>.
     The arm positions the wrist centre, the common origin of frames 4, 5, 6 = the origin of link6
     (the default tip). The wrist joints are locked (default 0) when this is used as a 3-DOF arm.
     Limits: Corke's qlim (in this sign convention q2 > 0 raises the upper arm); efforts are the
     peak torques of Armstrong, Khatib & Burdick (1986); velocities are chosen plausible values,
     no manufacturer figure being available to us.
     Collision geometry (the <collision> elements): where each figure comes from is in
     docs/robots.md, "Collision geometry of the bundled arms". -->
<robot name="puma560">
  <link name="base_link">
    <!-- pedestal column below the trunk (shoulder 0.672 m above the floor) -->
    <collision>
      <origin xyz="0 0 -0.41" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.52"/></geometry>
    </collision>
  </link>

  <joint name="waist" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" effort="97.6" velocity="1.9"/>
  </joint>

  <link name="link1">
    <!-- trunk top -->
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.25"/></geometry>
    </collision>
    <!-- shoulder housing along the axis of joint 2 (-y here) -->
    <collision>
      <origin xyz="0 -0.095 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.19"/></geometry>
    </collision>
  </link>

  <joint name="shoulder" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" effort="186.4" velocity="1.5"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="0.068 0.006 0.2275" rpy="0 0 0"/>
      <mass value="17.4"/>
      <inertia ixx="0.476" ixy="0" ixz="0" iyy="0.87" iyz="0" izz="0.539"/>
    </inertial>
    <!-- upper arm, a2 = 0.4318 m, 0.2435 m along the shoulder axis -->
    <collision>
      <origin xyz="0.2159 0 0.2435" rpy="0 0 0"/>
      <geometry><box size="0.53 0.16 0.1"/></geometry>
    </collision>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4318 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9269908169872414" upper="0.7853981633974483" effort="89.4" velocity="2.4"/>
  </joint>

  <link name="link3">
    <inertial>
      <origin xyz="0 0.07 0.16415" rpy="-1.5707963267948966 0 0"/>
      <mass value="4.8"/>
      <inertia ixx="0.07" ixy="0" ixz="0" iyy="0.086" iyz="0" izz="0.0165"/>
    </inertial>
    <!-- elbow housing, from the upper arm (z 0.2435) to the forearm (z 0.15005) -->
    <collision>
      <origin xyz="0 0 0.195" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.19"/></geometry>
    </collision>
    <!-- forearm along the wrist-roll axis (+y here), d4 = 0.4318 m -->
    <collision>
      <origin xyz="0.0203 0.165 0.15005" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.43"/></geometry>
    </collision>
  </link>

  <joint name="wrist_roll" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0203 0 0.15005" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625" upper="2.9670597283903604" effort="24.2" velocity="5.0"/>
  </joint>

  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.4508" rpy="1.5707963267948966 0 0"/>
      <mass value="0.82"/>
      <inertia ixx="0.0018" ixy="0" ixz="0" iyy="0.0013" iyz="0" izz="0.0018"/>
    </inertial>
    <!-- wrist-roll section before the wrist centre -->
    <collision>
      <origin xyz="0 0 0.41" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>

  <joint name="wrist_bend" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.4318" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" effort="20.1" velocity="5.0"/>
  </joint>

  <link name="link5">
    <inertial>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <mass value="0.34"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0003"/>
    </inertial>
    <!-- wrist housing about the wrist centre -->
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>

  <joint name="wrist_swivel" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.642575810304916" upper="4.642575810304916" effort="21.3" velocity="5.0"/>
  </joint>

  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.032" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="0.00015" ixy="0" ixz="0" iyy="0.00015" iyz="0" izz="0.00004"/>
    </inertial>
    <!-- tool flange, 0.05625 m from the wrist centre -->
    <collision>
      <origin xyz="0 0 0.038" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.036"/></geometry>
    </collision>
  </link>
</robot>
