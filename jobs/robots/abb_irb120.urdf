<?xml version="1.0"?>
<!-- ABB IRB 120 (3 kg / 0.58 m), a six-axis arm with a spherical wrist (axes 4, 5, 6 meet in the
     wrist centre). Written for robotour (not copied from any file); each number's source is named.
     Kinematics, joint ranges and speeds: ABB's product specification "IRB 120" (3HAC035960-001;
     the dimension drawing, and the "Robot motion" table), checked on 2026-12-15 against the same
     figures in ROS-Industrial's abb_irb120_support/urdf/irb120_3_58_macro.xacro (github.com/
     ros-industrial/abb: joint origins 0.29, 0.27, 0.07, 0.302, 0.072 m; limits +-2.87979,
     +-1.91986, -1.91986..1.22173, +-2.79253, +-2.094395, +-6.98132 rad; speeds 4.36332 (axes
     1-3), 5.58505 (4, 5), 7.33038 (6) rad/s) and against the product specification's wrist-load
     formula J5 = m ((Z + 0.072)^2 + L^2), whose 0.072 m is the wrist centre to flange distance.
     Dimensions: axis 2 is 290 mm above the base (axis 1 vertical); upper arm 270 mm (axis 2 to
     axis 3); the forearm axis (axis 4) is 70 mm above axis 3; axis 3 to the wrist centre (axis 5)
     302 mm; wrist centre to the tool flange 72 mm. At q = 0 (the calibration position) the upper
     arm is vertical, the forearm horizontal along +x, and the wrist centre is at (302, 0, 630) mm;
     the flange centre at (374, 0, 630) mm. Reach (wrist centre from axis 2 at full stretch)
     270 + |(302, 70)| = 580 mm, the published 580 mm.
     Joint frames are aligned with the base frame at q = 0 (axes z, y, y, x, y as ABB's positive
     directions); joint_6's frame is turned so that its z axis (the flange z, the tool's
     approach axis) points along the forearm: at q = 0 flange z = +x, flange x = -z (base), as
     ABB's tool0 (ROS-Industrial's link_6 turns about x instead; the same motion). The tip is
     tool0, the flange centre.
     Limits: axis 1 +-165 deg, axis 2 +-110 deg, axis 3 -110..+70 deg, axis 4 +-160 deg, axis 5
     +-120 deg, axis 6 +-400 deg; maximum speeds 250, 250, 250, 320, 320, 420 deg/s.
     Masses, centres of mass and inertias: ABB publishes none of them. Those of base_link and
     link_1 .. link_5, and link_6's mass and centre of mass, are ROS-Industrial's (the same
     irb120_3_58_macro.xacro; CAD-derived values, 18.1 kg in all against the 25 kg of the data
     sheet, so treat them as estimates with a source), the link frames being the same as here
     (link_6's centre of mass turned into this file's link_6 frame). ESTIMATE: link_6's inertia,
     that of a uniform disc of radius 0.03 m and 0.01 m thickness with link_6's mass
     (ROS-Industrial gives only a nominal 0.001 kg m^2 on every axis there).
     ESTIMATES, not from ABB: the efforts (torque bounds) 50, 90, 45, 10, 10, 5 N m. ABB publishes
     no joint torques (ROS-Industrial's efforts are 0); these are at least 2.1 times the largest
     static gravity torque with the rated 3 kg payload at the flange over the working range
     (tests/unit/test_urdf_arms.cpp; axes 1 and 6 carry no gravity load and get values of the same
     order).
     Collision geometry (the <collision> elements): where each figure comes from is in
     docs/robots.md, "Collision geometry of the bundled arms". -->
<robot name="abb_irb120">
  <link name="base_link">
    <inertial>
      <origin xyz="-0.04204 8.01e-05 0.07964" rpy="0 0 0"/>
      <mass value="6.215"/>
      <inertia ixx="0.0247272" ixy="-8.0784e-05" ixz="0.00130902" iyy="0.0491285" iyz="-8.0419e-06" izz="0.0472376"/>
    </inertial>
    <!-- base: the 180 mm x 180 mm foot -->
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.18 0.18 0.1"/></geometry>
    </collision>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="50" velocity="4.363323129985824"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="9.77e-05 -0.00012 0.23841" rpy="0 0 0"/>
      <mass value="3.067"/>
      <inertia ixx="0.0142175" ixy="-1.28579e-05" ixz="-2.31364e-05" iyy="0.0144041" iyz="1.93404e-05" izz="0.0104533"/>
    </inertial>
    <!-- axis-1 column up to above axis 2 (290 mm) -->
    <collision>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.25"/></geometry>
    </collision>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0.29" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9198621771937625" upper="1.9198621771937625" effort="90" velocity="4.363323129985824"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0.00078 -0.00212 0.10124" rpy="0 0 0"/>
      <mass value="3.909"/>
      <inertia ixx="0.0603111" ixy="9.83431e-06" ixz="5.72407e-05" iyy="0.041569" iyz="-0.00050497" izz="0.0259548"/>
    </inertial>
    <!-- upper arm, 270 mm from axis 2 to axis 3 -->
    <collision>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <geometry><box size="0.1 0.12 0.32"/></geometry>
    </collision>
  </link>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0 0.27" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9198621771937625" upper="1.2217304763960306" effort="45" velocity="4.363323129985824"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0.02281 0.00106 0.05791" rpy="0 0 0"/>
      <mass value="2.944"/>
      <inertia ixx="0.00835606" ixy="-8.01545e-05" ixz="0.00142884" iyy="0.016713" iyz="-0.000182227" izz="0.0126984"/>
    </inertial>
    <!-- axis-3 housing, with the forearm axis 70 mm above axis 3 -->
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.14 0.12 0.14"/></geometry>
    </collision>
  </link>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" effort="10" velocity="5.585053606381854"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0.2247 0.00015 0.00041" rpy="0 0 0"/>
      <mass value="1.328"/>
      <inertia ixx="0.00284661" ixy="-2.12765e-05" ixz="-1.6435e-05" iyy="0.00401346" iyz="1.31336e-05" izz="0.0052535"/>
    </inertial>
    <!-- forearm along axis 4, up to the wrist (302 mm from axis 3) -->
    <collision>
      <origin xyz="0.16 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.22"/></geometry>
    </collision>
  </link>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0.302 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="10" velocity="5.585053606381854"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="-0.00109 3.68e-05 6.22e-05" rpy="0 0 0"/>
      <mass value="0.546"/>
      <inertia ixx="0.000404891" ixy="1.61943e-06" ixz="8.46805e-07" iyy="0.000892825" iyz="-1.51792e-08" izz="0.000815468"/>
    </inertial>
    <!-- wrist housing about axis 5, at the wrist centre -->
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.035" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0.072 0 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.981317007977318" upper="6.981317007977318" effort="5" velocity="7.3303828583761845"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="1.32e-06 -0.00017 -0.00706" rpy="0 0 0"/>
      <mass value="0.137"/>
      <inertia ixx="3.197e-05" ixy="0" ixz="0" iyy="3.197e-05" iyz="0" izz="6.165e-05"/>
    </inertial>
    <!-- the 40 mm tool flange, up to its face 72 mm from the wrist centre -->
    <collision>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.032"/></geometry>
    </collision>
  </link>
  <joint name="flange" type="fixed">
    <parent link="link_6"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>
</robot>

