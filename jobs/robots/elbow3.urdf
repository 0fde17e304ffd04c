<?xml version="1.0"?>
<!-- robotour's paper-scale reference arm (docs/robots.md), the same robot as the built-in preset
     `elbow3`. Waist about z at the origin, shoulder 0.5 m up, two 0.8 m rods; the shoulder and
     elbow turn about -y so that positive angles raise the arm. The 2 kg tool (a point mass at the
     tip) is lumped into the forearm's inertial: 4 kg rod (CoM 0.4 m, 0.2133 kg·m² transverse,
     0.005 axial) + 2 kg at 0.8 m = 6 kg, CoM 3.2/6 m, transverse 0.2133 + 4·(0.4 − 3.2/6)² +
     2·(0.8 − 3.2/6)² kg·m². Limits: ±170°, −90..150°, ±165°.
     Collision geometry (the <collision> elements): where each figure comes from is in
     docs/robots.md, "Collision geometry of the bundled arms". -->
<robot name="elbow3">
  <link name="base_link"/>

  <joint name="waist" type="revolute">
    <parent link="base_link"/>
    <child link="column"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="140" velocity="3.0"/>
  </joint>

  <!-- Only the column's moment about the waist axis (0.0384) matters; its 1 kg sits on the axis. -->
  <link name="column">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0192" ixy="0" ixz="0" iyy="0.0192" iyz="0" izz="0.0384"/>
    </inertial>
    <!-- column up to the shoulder (0.5 m) -->
    <collision>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.5"/></geometry>
    </collision>
  </link>

  <joint name="shoulder" type="revolute">
    <parent link="column"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5707963267948966" upper="2.6179938779914944" effort="140" velocity="3.0"/>
  </joint>

  <link name="upper_arm">
    <inertial>
      <origin xyz="0.4 0 0" rpy="0 0 0"/>
      <mass value="8.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.4267" iyz="0" izz="0.4267"/>
    </inertial>
    <!-- upper arm, 0.8 m -->
    <collision>
      <origin xyz="0.4 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.07" length="0.8"/></geometry>
    </collision>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.8 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="50" velocity="3.5"/>
  </joint>

  <link name="forearm">
    <inertial>
      <origin xyz="0.5333333333333333 0 0" rpy="0 0 0"/>
      <mass value="6.0"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.4266333333333333" iyz="0" izz="0.4266333333333333"/>
    </inertial>
    <!-- forearm, 0.8 m to the tool point -->
    <collision>
      <origin xyz="0.4 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.8"/></geometry>
    </collision>
  </link>

  <joint name="tool_mount" type="fixed">
    <parent link="forearm"/>
    <child link="tool"/>
    <origin xyz="0.8 0 0" rpy="0 0 0"/>
  </joint>

  <!-- The tool point (its mass is in the forearm above). -->
  <link name="tool"/>
</robot>
