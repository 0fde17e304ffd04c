<?xml version="1.0"?>
<!-- Universal Robots UR5 (CB3), a six-axis arm WITHOUT a spherical wrist (its wrist axes are
     offset by d4, d5, d6), the test case of robotour's numerical pose IK. Written for robotour
     (not copied from any file); each number's source is named. Checked on 2026-12-15 against:
     [UR-DH] Universal Robots' support article "DH Parameters for calculations of kinematics and
       dynamics" (universal-robots.com/articles/ur/application-installation/dh-parameters-for-
       calculations-of-kinematics-and-dynamics), and the UR5/CB3 manual's appendix "Robot DH
       parameter", table "UR5 serie 3" (the CB3 arm): the standard-DH table below;
     [ROS-I] ROS-Industrial's ur_description config/ur5 (physical_parameters.yaml: the same DH
       numbers and the link masses; joint_limits.yaml: efforts 150 / 28 N m from UR's article
       "Max. joint torques", +-360 deg and 180 deg/s from the UR5/CB3 user manual).
     Standard DH (Rz(theta) Tz(d) Tx(a) Rx(alpha)) [UR-DH]: a = [0, -0.425, -0.39225, 0, 0, 0] m,
     d = [0.089159, 0, 0, 0.10915, 0.09465, 0.0823] m, alpha = [pi/2, 0, 0, pi/2, -pi/2, 0].
     Layout as jobs/robots/puma560.urdf: link i's frame is DH frame i-1 turned by q_i about its
     z, so joint i+1's <origin> is link i's fixed DH part (xyz = a_i 0 d_i, rpy = alpha_i 0 0),
     and link i's <inertial> origin is UR's centre of mass r_i (given in DH frame i) seen through
     that transform. The tip is tool0, the origin of DH frame 6 (the flange), whose z axis is
     the flange z (the tool's approach axis). At q = 0 the flange is at
     (a2 + a3, -(d4 + d6), d1 - d5) = (-0.81725, -0.19145, -0.005491) m.
     Masses [3.7, 8.393, 2.275, 1.219, 1.219, 0.1879] kg [ROS-I, UR's figures]; centres of mass
     (DH frame i) r1 = (0, -0.02561, 0.00193), r2 = (0.2125, 0, 0.11336), r3 = (0.15, 0, 0.0265),
     r4 = (0, -0.0018, 0.01634), r5 = (0, 0.0018, 0.01634), r6 = (0, 0, -0.001159) m ([UR-DH]'s
     table, where the same centres of mass are listed for the UR5e); joint ranges +-360 deg and
     speeds 180 deg/s; efforts 150 N m (axes 1-3) and 28 N m (axes 4-6) [ROS-I, from UR's "Max.
     joint torques"].
     ESTIMATES: UR does not publish the UR5's inertia tensors there; each link's is that of a
     uniform cylinder of radius 0.06 m (0.0375 m for link 6) and the link's length, principal
     axes along DH frame i (the convention of the cylinder approximations in ROS-Industrial's
     ur_description).
     Collision geometry (the <collision> elements): where each figure comes from is in
     docs/robots.md, "Collision geometry of the bundled arms". -->
<robot name="ur5">
  <link name="base_link">
    <!-- base: the 149 mm mounting flange -->
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_pan" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.00193 0.063549" rpy="1.5707963267948966 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.010267" ixy="0" ixz="0" iyy="0.010267" iyz="0" izz="0.00666"/>
    </inertial>
    <!-- shoulder column, up to the top of the shoulder joint housing -->
    <collision>
      <origin xyz="0 0 0.0745" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.149"/></geometry>
    </collision>
    <!-- shoulder joint housing along the axis of joint 2 (-y here) -->
    <collision>
      <origin xyz="0 -0.045 0.089159" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.13"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_lift" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="-0.2125 0 0.11336" rpy="0 0 0"/>
      <mass value="8.393"/>
      <inertia ixx="0.015107" ixy="0" ixz="0" iyy="0.133886" iyz="0" izz="0.133886"/>
    </inertial>
    <!-- upper arm end at the shoulder, 0.136 m along the joint axis -->
    <collision>
      <origin xyz="0 0 0.136" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.09"/></geometry>
    </collision>
    <!-- upper arm tube, a2 = 0.425 m long -->
    <collision>
      <origin xyz="-0.2125 0 0.136" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0425" length="0.425"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-0.24225 0 0.0265" rpy="0 0 0"/>
      <mass value="2.275"/>
      <inertia ixx="0.004095" ixy="0" ixz="0" iyy="0.031217" iyz="0" izz="0.031217"/>
    </inertial>
    <!-- elbow joint housing, from the upper arm (z 0.136) to the forearm (z 0.016) -->
    <collision>
      <origin xyz="0 0 0.076" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.18"/></geometry>
    </collision>
    <!-- forearm tube, a3 = 0.39225 m long -->
    <collision>
      <origin xyz="-0.196125 0 0.01615" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.035" length="0.39225"/></geometry>
    </collision>
  </link>
  <joint name="wrist_1" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 -0.01634 0.10735" rpy="1.5707963267948966 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.00256" ixy="0" ixz="0" iyy="0.00256" iyz="0" izz="0.002194"/>
    </inertial>
    <!-- wrist 1 housing along its axis, up to the axis of joint 5 (d4 = 0.10915 m) -->
    <collision>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="wrist_2" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0.01634 0.09285" rpy="-1.5707963267948966 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.00256" ixy="0" ixz="0" iyy="0.00256" iyz="0" izz="0.002194"/>
    </inertial>
    <!-- wrist 2 housing along its axis, up to the axis of joint 6 (d5 = 0.09465 m) -->
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="wrist_3" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.081141" rpy="0 0 0"/>
      <mass value="0.1879"/>
      <inertia ixx="8.47e-05" ixy="0" ixz="0" iyy="8.47e-05" iyz="0" izz="0.0001321"/>
    </inertial>
    <!-- wrist 3 housing and the 75 mm tool flange, up to the flange face (d6 = 0.0823 m) -->
    <collision>
      <origin xyz="0 0 0.01865" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0375" length="0.1273"/></geometry>
    </collision>
  </link>
  <joint name="flange" type="fixed">
    <parent link="link6"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>
</robot>

