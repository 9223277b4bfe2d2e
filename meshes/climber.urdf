<?xml version="1.0"?>
<!-- A small lattice-climbing inspection robot carrying an OS1 on a 0.9 m pan-tilt mast (tall enough that its body lies beyond the OS1's 0.8 m minimum range) (Trellis example,
     used by scenes/climber_urdf.yaml). base_link sits on the member's face, z along its normal.
     The lidar link's own visual is left out of the scene by Trellis (rays start inside it). -->
<robot name="climber">
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.45 0.30 0.10"/></geometry>
    </visual>
    <visual>
      <!-- magnetic feet -->
      <origin xyz="0.17 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.08 0.28 0.02"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.17 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.08 0.28 0.02"/></geometry>
    </visual>
  </link>
  <link name="mast_link">
    <visual>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.90"/></geometry>
    </visual>
    <visual>
      <!-- a 2 m camera boom across the mast, 0.3 m below the lidar: inside the OS1's field of view -->
      <origin xyz="0 0 0.75" rpy="0 0 0"/>
      <geometry><box size="0.04 2.0 0.04"/></geometry>
    </visual>
  </link>
  <link name="head_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </visual>
  </link>
  <link name="lidar_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.043" length="0.07"/></geometry>
    </visual>
  </link>
  <joint name="pan" type="revolute">
    <parent link="base_link"/>
    <child link="mast_link"/>
    <origin xyz="-0.1 0 0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="5" velocity="1"/>
  </joint>
  <joint name="tilt" type="revolute">
    <parent link="mast_link"/>
    <child link="head_link"/>
    <origin xyz="0 0 0.92" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="0.6" effort="5" velocity="1"/>
  </joint>
  <joint name="lidar_mount" type="fixed">
    <parent link="head_link"/>
    <child link="lidar_link"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
  </joint>
</robot>
