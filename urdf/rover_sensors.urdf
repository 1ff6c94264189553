<?xml version="1.0"?>
<!-- rover_sensors: urdf/rover.urdf (the paper rover, generated from presets/paper.json) with the sensors it
     carries declared in its <mobmanip_rover> element (docs/robot.md, Sensors): an IMU in the body, wheel
     encoders, suspension angle sensors and a 2D lidar at the front of the body. A world that uses it gets
     these sensors, its own <sensors> overriding them (docs/world-format.md; worlds/rover_sensors.world).
     Everything else is urdf/rover.urdf's: when that file is regenerated, copy it here again and put the
     <sensors> element back. -->
<robot name="mobmanip_rover">
  <material name="aluminium"><color rgba="0.75 0.76 0.78 1"/></material>
  <material name="dark_grey"><color rgba="0.25 0.25 0.27 1"/></material>
  <material name="rubber"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="orange"><color rgba="0.95 0.45 0.1 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.2192" ixy="0" ixz="0" iyy="0.5156" iyz="0" izz="0.6836"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/body.ply"/></geometry>
      <material name="aluminium"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.7 0.44 0.16"/></geometry>
    </collision>
  </link>

  <link name="rocker_left">
    <inertial>
      <origin xyz="-0.1537164232 0.00768698563 -0.04887366983" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.002584477827" ixy="0.003185681827" ixz="-0.0006504858595" iyy="0.05342737967" iyz="0.0003012490868" izz="0.05295855281"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/rocker_left.ply"/></geometry>
      <material name="aluminium"/>
    </visual>
    <collision>
      <origin xyz="-0.215 0 -0.0375" rpy="0 -0.17268149161800544 0"/>
      <geometry><box size="0.4364916952 0.04 0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.075 0 -0.065" rpy="0 0.714090698612158 0"/>
      <geometry><box size="0.1984943324 0.04 0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.43 0.08 -0.075" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.03"/></geometry>
    </collision>
  </link>

  <link name="rocker_right">
    <inertial>
      <origin xyz="-0.1537164232 -0.00768698563 -0.04887366983" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.002584477827" ixy="-0.003185681827" ixz="-0.0006504858595" iyy="0.05342737967" iyz="-0.0003012490868" izz="0.05295855281"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/rocker_right.ply"/></geometry>
      <material name="aluminium"/>
    </visual>
    <collision>
      <origin xyz="-0.215 0 -0.0375" rpy="0 -0.17268149161800544 0"/>
      <geometry><box size="0.4364916952 0.04 0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.075 0 -0.065" rpy="0 0.714090698612158 0"/>
      <geometry><box size="0.1984943324 0.04 0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.43 -0.08 -0.075" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.03"/></geometry>
    </collision>
  </link>

  <link name="bogie_left">
    <inertial>
      <origin xyz="0.02148654284 0.01062651657 -0.009008148685" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.003146882623" ixy="-0.001517580969" ixz="-0.005425864695" iyy="0.01561171378" iyz="-0.0005441469222" izz="0.01389310377"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/bogie_left.ply"/></geometry>
      <material name="aluminium"/>
    </visual>
    <collision>
      <origin xyz="0.1 0 0.0275" rpy="0 -0.26836621090590684 0"/>
      <geometry><box size="0.2074246851 0.04 0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.1 0 -0.06" rpy="0 -0.5404195002705842 0"/>
      <geometry><box size="0.2332380758 0.04 0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2 0.08 0.055" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.03"/></geometry>
    </collision>
  </link>

  <link name="bogie_right">
    <inertial>
      <origin xyz="0.02148654284 -0.01062651657 -0.009008148685" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.003146882623" ixy="0.001517580969" ixz="-0.005425864695" iyy="0.01561171378" iyz="0.0005441469222" izz="0.01389310377"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/bogie_right.ply"/></geometry>
      <material name="aluminium"/>
    </visual>
    <collision>
      <origin xyz="0.1 0 0.0275" rpy="0 -0.26836621090590684 0"/>
      <geometry><box size="0.2074246851 0.04 0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.1 0 -0.06" rpy="0 -0.5404195002705842 0"/>
      <geometry><box size="0.2332380758 0.04 0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2 -0.08 0.055" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.03"/></geometry>
    </collision>
  </link>

  <link name="steer_1">
    <inertial>
      <origin xyz="0 0 -0.02409090909" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.001719366391" ixy="0" ixz="0" iyy="0.0009957300275" iyz="0" izz="0.000903030303"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/steer_knuckle.ply"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.06 0.12 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.055 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.04 0.01 0.15"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.055 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.04 0.01 0.15"/></geometry>
    </collision>
  </link>

  <link name="steer_3">
    <inertial>
      <origin xyz="0 0 -0.02409090909" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.001719366391" ixy="0" ixz="0" iyy="0.0009957300275" iyz="0" izz="0.000903030303"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/steer_knuckle.ply"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.06 0.12 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.055 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.04 0.01 0.15"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.055 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.04 0.01 0.15"/></geometry>
    </collision>
  </link>

  <link name="steer_4">
    <inertial>
      <origin xyz="0 0 -0.02409090909" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.001719366391" ixy="0" ixz="0" iyy="0.0009957300275" iyz="0" izz="0.000903030303"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/steer_knuckle.ply"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.06 0.12 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.055 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.04 0.01 0.15"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.055 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.04 0.01 0.15"/></geometry>
    </collision>
  </link>

  <link name="steer_6">
    <inertial>
      <origin xyz="0 0 -0.02409090909" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.001719366391" ixy="0" ixz="0" iyy="0.0009957300275" iyz="0" izz="0.000903030303"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/steer_knuckle.ply"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.06 0.12 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.055 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.04 0.01 0.15"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.055 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.04 0.01 0.15"/></geometry>
    </collision>
  </link>

  <link name="wheel_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.003033333333" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.003033333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/wheel.ply"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.08"/></geometry>
    </collision>
  </link>

  <link name="wheel_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.003033333333" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.003033333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/wheel.ply"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.08"/></geometry>
    </collision>
  </link>

  <link name="wheel_3">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.003033333333" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.003033333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/wheel.ply"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.08"/></geometry>
    </collision>
  </link>

  <link name="wheel_4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.003033333333" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.003033333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/wheel.ply"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.08"/></geometry>
    </collision>
  </link>

  <link name="wheel_5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.003033333333" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.003033333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/wheel.ply"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.08"/></geometry>
    </collision>
  </link>

  <link name="wheel_6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.003033333333" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.003033333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/wheel.ply"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.08"/></geometry>
    </collision>
  </link>

  <link name="arm_base">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.001413333333" ixy="0" ixz="0" iyy="0.001413333333" iyz="0" izz="0.002613333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_base.ply"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.14 0.14 0.04"/></geometry>
    </collision>
  </link>

  <link name="arm_link_1">
    <inertial>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00255" ixy="0" ixz="0" iyy="0.00255" iyz="0" izz="0.00135"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_link_1.ply"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><box size="0.09 0.09 0.15"/></geometry>
    </collision>
  </link>

  <link name="arm_link_2">
    <inertial>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00072" ixy="0" ixz="0" iyy="0.01261" iyz="0" izz="0.01261"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_link_2.ply"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.06 0.06"/></geometry>
    </collision>
  </link>

  <link name="arm_link_3">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.000375" ixy="0" ixz="0" iyy="0.0069375" iyz="0" izz="0.0069375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_link_3.ply"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.05 0.05"/></geometry>
    </collision>
  </link>

  <link name="arm_link_4">
    <inertial>
      <origin xyz="0.04 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0001666666667" ixy="0" ixz="0" iyy="0.0002966666667" iyz="0" izz="0.0002966666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_link_4.ply"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.04 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.05 0.05"/></geometry>
    </collision>
  </link>

  <link name="arm_link_5">
    <inertial>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000265" ixy="0" ixz="0" iyy="0.000265" iyz="0" izz="0.000125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_link_5.ply"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.09"/></geometry>
    </collision>
  </link>

  <link name="tool">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.083333333e-05" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="6.083333333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/tool.ply"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.08 0.03"/></geometry>
    </collision>
  </link>

  <!-- rocker pivot: 0.05 m ahead of the middle axle, 0.25 m above the wheel centres -->
  <joint name="rocker_left_joint" type="revolute">
    <parent link="base_link"/>
    <child link="rocker_left"/>
    <origin xyz="0.05 0.27 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="0.6" effort="150" velocity="3"/>
  </joint>

  <!-- the differential: q_right = -q_left (the simulator enforces it as a constraint) -->
  <joint name="rocker_right_joint" type="revolute">
    <parent link="base_link"/>
    <child link="rocker_right"/>
    <origin xyz="0.05 -0.27 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="0.6" effort="150" velocity="3"/>
    <mimic joint="rocker_left_joint" multiplier="-1" offset="0"/>
  </joint>

  <!-- bogie pivot: 0.2 m ahead of the middle axle, 0.12 m above the wheel centres -->
  <joint name="bogie_left_joint" type="revolute">
    <parent link="rocker_left"/>
    <child link="bogie_left"/>
    <origin xyz="0.15 0 -0.13" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="0.6" effort="150" velocity="3"/>
  </joint>

  <joint name="bogie_right_joint" type="revolute">
    <parent link="rocker_right"/>
    <child link="bogie_right"/>
    <origin xyz="0.15 0 -0.13" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="0.6" effort="150" velocity="3"/>
  </joint>

  <!-- steering axes are vertical through the wheel centres -->
  <joint name="steer_1_joint" type="revolute">
    <parent link="bogie_left"/>
    <child link="steer_1"/>
    <origin xyz="0.2 0.08 0.02" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="20" velocity="2"/>
  </joint>

  <!-- wheel axes +y: a positive rate drives the rover forward (+x) -->
  <joint name="wheel_1_joint" type="continuous">
    <parent link="steer_1"/>
    <child link="wheel_1"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="15" velocity="10"/>
  </joint>

  <joint name="wheel_2_joint" type="continuous">
    <parent link="bogie_left"/>
    <child link="wheel_2"/>
    <origin xyz="-0.2 0.08 -0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="15" velocity="10"/>
  </joint>

  <joint name="steer_3_joint" type="revolute">
    <parent link="rocker_left"/>
    <child link="steer_3"/>
    <origin xyz="-0.43 0.08 -0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="20" velocity="2"/>
  </joint>

  <joint name="wheel_3_joint" type="continuous">
    <parent link="steer_3"/>
    <child link="wheel_3"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="15" velocity="10"/>
  </joint>

  <joint name="steer_4_joint" type="revolute">
    <parent link="rocker_right"/>
    <child link="steer_4"/>
    <origin xyz="-0.43 -0.08 -0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="20" velocity="2"/>
  </joint>

  <joint name="wheel_4_joint" type="continuous">
    <parent link="steer_4"/>
    <child link="wheel_4"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="15" velocity="10"/>
  </joint>

  <joint name="wheel_5_joint" type="continuous">
    <parent link="bogie_right"/>
    <child link="wheel_5"/>
    <origin xyz="-0.2 -0.08 -0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="15" velocity="10"/>
  </joint>

  <joint name="steer_6_joint" type="revolute">
    <parent link="bogie_right"/>
    <child link="steer_6"/>
    <origin xyz="0.2 -0.08 0.02" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="20" velocity="2"/>
  </joint>

  <joint name="wheel_6_joint" type="continuous">
    <parent link="steer_6"/>
    <child link="wheel_6"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="15" velocity="10"/>
  </joint>

  <!-- arm DH frame 0: on the deck, z up, x forward -->
  <joint name="arm_mount_joint" type="fixed">
    <parent link="base_link"/>
    <child link="arm_base"/>
    <origin xyz="0.2 0 0.13" rpy="0 0 0"/>
  </joint>

  <!-- DH row i: arm_joint_i turns about z of DH frame i-1; the origin of arm_joint_{i+1} is Tz(d_i) Tx(a_i) Rx(alpha_i) -->
  <joint name="arm_joint_1" type="revolute">
    <parent link="arm_base"/>
    <child link="arm_link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="40" velocity="1.5"/>
  </joint>

  <!-- row 1 -->
  <joint name="arm_joint_2" type="revolute">
    <parent link="arm_link_1"/>
    <child link="arm_link_2"/>
    <origin xyz="0 0 0.15" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="1.5"/>
  </joint>

  <!-- row 2 -->
  <joint name="arm_joint_3" type="revolute">
    <parent link="arm_link_2"/>
    <child link="arm_link_3"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="40" velocity="1.5"/>
  </joint>

  <!-- row 3 -->
  <joint name="arm_joint_4" type="revolute">
    <parent link="arm_link_3"/>
    <child link="arm_link_4"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="15" velocity="2"/>
  </joint>

  <!-- row 4 -->
  <joint name="arm_joint_5" type="revolute">
    <parent link="arm_link_4"/>
    <child link="arm_link_5"/>
    <origin xyz="0.08 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="10" velocity="2"/>
  </joint>

  <!-- row 5; the tool frame is DH frame 5 -->
  <joint name="tool_joint" type="fixed">
    <parent link="arm_link_5"/>
    <child link="tool"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>

  <mobmanip_rover version="1">
    <wheel number="1" joint="wheel_1_joint" steer="steer_1_joint"/>
    <wheel number="2" joint="wheel_2_joint"/>
    <wheel number="3" joint="wheel_3_joint" steer="steer_3_joint"/>
    <wheel number="4" joint="wheel_4_joint" steer="steer_4_joint"/>
    <wheel number="5" joint="wheel_5_joint"/>
    <wheel number="6" joint="wheel_6_joint" steer="steer_6_joint"/>
    <rocker side="left" joint="rocker_left_joint"/>
    <rocker side="right" joint="rocker_right_joint"/>
    <bogie side="left" joint="bogie_left_joint"/>
    <bogie side="right" joint="bogie_right_joint"/>
    <differential joint="rocker_right_joint"/>
    <arm base="arm_base" tool="tool">
      <joint name="arm_joint_1"/>
      <joint name="arm_joint_2"/>
      <joint name="arm_joint_3"/>
      <joint name="arm_joint_4"/>
      <joint name="arm_joint_5"/>
    </arm>
    <sensors>
      <imu link="base_link" rate_hz="200" accel_noise_density="0.002" gyro_noise_density="0.0002"/>
      <encoders rate_hz="100" ticks_per_rev="4096"/>
      <suspension rate_hz="50" resolution_deg="0.05"/>
      <lidar name="front" link="base_link" xyz="0.3 0 0.2" rate_hz="10" beams="360" range_min="0.1"
             range_max="20" noise="0.01"/>
    </sensors>
  </mobmanip_rover>
</robot>
