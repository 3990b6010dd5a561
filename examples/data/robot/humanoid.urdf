<?xml version="1.0" encoding="UTF-8"?>
<!-- The wbgrasp robot humanoid as URDF (SI units, radians), written by wbgrasp.
     What URDF cannot say is in its sidecar humanoid.sidecar.json: each link's body part, the root's
     place at the table, the floor, the arms, the hands with their knuckles and preshapes.
     A collision cylinder is a capsule: the cylinder with a hemisphere on each end.
     Joint velocity limits are not used by wbgrasp (written as 0). -->
<robot name="humanoid">
  <link name="torso">
    <inertial>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <mass value="23"/>
      <inertia ixx="0.555833" ixy="0" ixz="0" iyy="0.629433" iyz="0" izz="0.226933"/>
    </inertial>
    <collision><origin xyz="-0.035 0 -0.06"/><geometry><sphere radius="0.095"/></geometry></collision>
    <collision><origin xyz="0.035 0 -0.06"/><geometry><sphere radius="0.095"/></geometry></collision>
    <collision><origin xyz="-0.035 0 -0.17"/><geometry><sphere radius="0.095"/></geometry></collision>
    <collision><origin xyz="0.035 0 -0.17"/><geometry><sphere radius="0.095"/></geometry></collision>
    <collision><origin xyz="-0.035 0 -0.28"/><geometry><sphere radius="0.095"/></geometry></collision>
    <collision><origin xyz="0.035 0 -0.28"/><geometry><sphere radius="0.095"/></geometry></collision>
    <collision name="capsule"><origin xyz="-0.035 0 -0.225" rpy="0 0 0"/><geometry><cylinder radius="0.095" length="0.35"/></geometry></collision>
    <collision name="capsule"><origin xyz="0.035 0 -0.225" rpy="0 0 0"/><geometry><cylinder radius="0.095" length="0.35"/></geometry></collision>
  </link>
  <link name="head">
    <inertial>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.025" iyz="0" izz="0.018"/>
    </inertial>
    <collision><origin xyz="0 0.01 0.11"/><geometry><sphere radius="0.095"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision>
  </link>
  <link name="buttocks">
    <inertial>
      <origin xyz="0 -0.02 0" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
    <collision name="capsule"><origin xyz="0 -0.02 0" rpy="0 1.570796326795 0"/><geometry><cylinder radius="0.075" length="0.16"/></geometry></collision>
  </link>
  <link name="legs">
    <inertial>
      <origin xyz="0 0.25 -0.15" rpy="0 0 0"/>
      <mass value="17"/>
      <inertia ixx="0.6" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.5"/>
    </inertial>
    <collision name="capsule"><origin xyz="-0.09 0.2 0" rpy="-1.570796326795 0 0"/><geometry><cylinder radius="0.07" length="0.4"/></geometry></collision>
    <collision name="capsule"><origin xyz="0.09 0.2 0" rpy="-1.570796326795 0 0"/><geometry><cylinder radius="0.07" length="0.4"/></geometry></collision>
    <collision name="capsule"><origin xyz="-0.09 0.41 -0.23" rpy="-0.043450895392 3.14159265359 0"/><geometry><cylinder radius="0.05" length="0.460434577329"/></geometry></collision>
    <collision name="capsule"><origin xyz="0.09 0.41 -0.23" rpy="-0.043450895392 3.14159265359 0"/><geometry><cylinder radius="0.05" length="0.460434577329"/></geometry></collision>
  </link>
  <link name="feet">
    <inertial>
      <origin xyz="0 0.07 -0.02" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.01"/>
    </inertial>
    <collision name="capsule"><origin xyz="-0.09 0.07 -0.015" rpy="-1.421906379185 3.14159265359 0"/><geometry><cylinder radius="0.035" length="0.202237484162"/></geometry></collision>
    <collision name="capsule"><origin xyz="0.09 0.07 -0.015" rpy="-1.421906379185 3.14159265359 0"/><geometry><cylinder radius="0.035" length="0.202237484162"/></geometry></collision>
  </link>
  <link name="l_shoulder">
    <inertial>
      <origin xyz="0.03 0 0.01" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="5e-04" ixy="0" ixz="0" iyy="5e-04" iyz="0" izz="5e-04"/>
    </inertial>
    <collision><origin xyz="0.03 0 0.01"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="l_shoulder_flexion_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <link name="l_shoulder_abduction_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.015212" ixy="0" ixz="0" iyy="0.015212" iyz="0" izz="0.001924"/>
    </inertial>
    <collision><origin xyz="0 0 -0.05"/><geometry><sphere radius="0.042"/></geometry></collision>
    <collision><origin xyz="0 0 -0.117"/><geometry><sphere radius="0.042"/></geometry></collision>
    <collision><origin xyz="0 0 -0.183"/><geometry><sphere radius="0.042"/></geometry></collision>
    <collision><origin xyz="0 0 -0.25"/><geometry><sphere radius="0.042"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.15" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.04" length="0.24"/></geometry></collision>
  </link>
  <link name="l_forearm">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.005657" ixy="0" ixz="0" iyy="0.005657" iyz="0" izz="0.000735"/>
    </inertial>
    <collision><origin xyz="0 0 -0.03"/><geometry><sphere radius="0.036"/></geometry></collision>
    <collision><origin xyz="0 0 -0.085"/><geometry><sphere radius="0.034"/></geometry></collision>
    <collision><origin xyz="0 0 -0.14"/><geometry><sphere radius="0.031"/></geometry></collision>
    <collision><origin xyz="0 0 -0.195"/><geometry><sphere radius="0.028"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.11" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.032" length="0.18"/></geometry></collision>
  </link>
  <link name="l_wrist_pronation_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <link name="l_wrist_flexion_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <link name="l_palm">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.000342" ixy="0" ixz="0" iyy="0.000227" iyz="0" izz="0.000152"/>
    </inertial>
    <collision><origin xyz="0 -0.025 -0.02"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 0 -0.02"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 0.025 -0.02"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 -0.025 -0.05"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 0 -0.05"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 0.025 -0.05"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 -0.025 -0.08"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 0 -0.08"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 0.025 -0.08"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 -0.025 -0.05" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.015" length="0.07"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.05" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.015" length="0.07"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0.025 -0.05" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.015" length="0.07"/></geometry></collision>
  </link>
  <link name="l_thumb_abduction_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <link name="l_thumb_flexion_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <link name="l_thumb_metacarpal">
    <inertial>
      <origin xyz="0 0 -0.021" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="5.32e-06" ixy="0" ixz="0" iyy="5.32e-06" iyz="0" izz="1.81e-06"/>
    </inertial>
    <collision><origin xyz="0 0 -0.015"/><geometry><sphere radius="0.011"/></geometry></collision>
    <collision><origin xyz="0 0 -0.035"/><geometry><sphere radius="0.01"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.023" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.01" length="0.026"/></geometry></collision>
  </link>
  <link name="l_thumb_proximal">
    <inertial>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1.62e-06" ixy="0" ixz="0" iyy="1.62e-06" iyz="0" izz="6.77e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.01"/><geometry><sphere radius="0.0095"/></geometry></collision>
    <collision><origin xyz="0 0 -0.026"/><geometry><sphere radius="0.0095"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.0165" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.0095" length="0.023"/></geometry></collision>
  </link>
  <link name="l_thumb_distal">
    <inertial>
      <origin xyz="0 0 -0.013" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="8.1e-07" ixy="0" ixz="0" iyy="8.1e-07" iyz="0" izz="4.05e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.009"/><geometry><sphere radius="0.009"/></geometry></collision>
    <collision><origin xyz="0 0 -0.0185"/><geometry><sphere radius="0.0085"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.01175" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.0085" length="0.0135"/></geometry></collision>
  </link>
  <link name="l_index_proximal">
    <inertial>
      <origin xyz="0 0 -0.018" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1.89e-06" ixy="0" ixz="0" iyy="1.89e-06" iyz="0" izz="5.42e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0108"/><geometry><sphere radius="0.0085"/></geometry></collision>
    <collision><origin xyz="0 0 -0.0288"/><geometry><sphere radius="0.0085"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.0189" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.0085" length="0.0234"/></geometry></collision>
  </link>
  <link name="l_index_middle">
    <inertial>
      <origin xyz="0 0 -0.0105" rpy="0 0 0"/>
      <mass value="0.009"/>
      <inertia ixx="4.78e-07" ixy="0" ixz="0" iyy="4.78e-07" iyz="0" izz="2.94e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.01155"/><geometry><sphere radius="0.00808"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.01155" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00808" length="0.0105"/></geometry></collision>
  </link>
  <link name="l_index_distal">
    <inertial>
      <origin xyz="0 0 -0.009" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="2.5e-07" ixy="0" ixz="0" iyy="2.5e-07" iyz="0" izz="1.76e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0054"/><geometry><sphere radius="0.00765"/></geometry></collision>
    <collision><origin xyz="0 0 -0.01035"/><geometry><sphere radius="0.00765"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.007875" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00765" length="0.00495"/></geometry></collision>
  </link>
  <link name="l_middle_proximal">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.29e-06" ixy="0" ixz="0" iyy="2.29e-06" iyz="0" izz="5.81e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.012"/><geometry><sphere radius="0.0088"/></geometry></collision>
    <collision><origin xyz="0 0 -0.032"/><geometry><sphere radius="0.0088"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.021" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.0088" length="0.026"/></geometry></collision>
  </link>
  <link name="l_middle_middle">
    <inertial>
      <origin xyz="0 0 -0.012" rpy="0 0 0"/>
      <mass value="0.009"/>
      <inertia ixx="5.89e-07" ixy="0" ixz="0" iyy="5.89e-07" iyz="0" izz="3.15e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0132"/><geometry><sphere radius="0.00836"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.0132" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00836" length="0.012"/></geometry></collision>
  </link>
  <link name="l_middle_distal">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="2.94e-07" ixy="0" ixz="0" iyy="2.94e-07" iyz="0" izz="1.88e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.006"/><geometry><sphere radius="0.00792"/></geometry></collision>
    <collision><origin xyz="0 0 -0.01208"/><geometry><sphere radius="0.00792"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.00904" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00792" length="0.00608"/></geometry></collision>
  </link>
  <link name="l_ring_proximal">
    <inertial>
      <origin xyz="0 0 -0.0185" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1.97e-06" ixy="0" ixz="0" iyy="1.97e-06" iyz="0" izz="5.17e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0111"/><geometry><sphere radius="0.0083"/></geometry></collision>
    <collision><origin xyz="0 0 -0.0296"/><geometry><sphere radius="0.0083"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.019425" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.0083" length="0.02405"/></geometry></collision>
  </link>
  <link name="l_ring_middle">
    <inertial>
      <origin xyz="0 0 -0.0115" rpy="0 0 0"/>
      <mass value="0.009"/>
      <inertia ixx="5.36e-07" ixy="0" ixz="0" iyy="5.36e-07" iyz="0" izz="2.79e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.01265"/><geometry><sphere radius="0.00788"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.01265" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00788" length="0.0115"/></geometry></collision>
  </link>
  <link name="l_ring_distal">
    <inertial>
      <origin xyz="0 0 -0.0095" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="2.64e-07" ixy="0" ixz="0" iyy="2.64e-07" iyz="0" izz="1.67e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0057"/><geometry><sphere radius="0.00747"/></geometry></collision>
    <collision><origin xyz="0 0 -0.01153"/><geometry><sphere radius="0.00747"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.008615" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00747" length="0.00583"/></geometry></collision>
  </link>
  <link name="l_little_proximal">
    <inertial>
      <origin xyz="0 0 -0.0145" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1.26e-06" ixy="0" ixz="0" iyy="1.26e-06" iyz="0" izz="4.22e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0087"/><geometry><sphere radius="0.0075"/></geometry></collision>
    <collision><origin xyz="0 0 -0.0232"/><geometry><sphere radius="0.0075"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.015225" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.0075" length="0.01885"/></geometry></collision>
  </link>
  <link name="l_little_middle">
    <inertial>
      <origin xyz="0 0 -0.009" rpy="0 0 0"/>
      <mass value="0.009"/>
      <inertia ixx="3.57e-07" ixy="0" ixz="0" iyy="3.57e-07" iyz="0" izz="2.28e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0099"/><geometry><sphere radius="0.00712"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.0099" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00712" length="0.009"/></geometry></collision>
  </link>
  <link name="l_little_distal">
    <inertial>
      <origin xyz="0 0 -0.0085" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="2.13e-07" ixy="0" ixz="0" iyy="2.13e-07" iyz="0" izz="1.37e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0051"/><geometry><sphere radius="0.00675"/></geometry></collision>
    <collision><origin xyz="0 0 -0.01025"/><geometry><sphere radius="0.00675"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.007675" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00675" length="0.00515"/></geometry></collision>
  </link>
  <link name="r_shoulder">
    <inertial>
      <origin xyz="-0.03 0 0.01" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="5e-04" ixy="0" ixz="0" iyy="5e-04" iyz="0" izz="5e-04"/>
    </inertial>
    <collision><origin xyz="-0.03 0 0.01"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="r_shoulder_flexion_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <link name="r_shoulder_abduction_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.015212" ixy="0" ixz="0" iyy="0.015212" iyz="0" izz="0.001924"/>
    </inertial>
    <collision><origin xyz="0 0 -0.05"/><geometry><sphere radius="0.042"/></geometry></collision>
    <collision><origin xyz="0 0 -0.117"/><geometry><sphere radius="0.042"/></geometry></collision>
    <collision><origin xyz="0 0 -0.183"/><geometry><sphere radius="0.042"/></geometry></collision>
    <collision><origin xyz="0 0 -0.25"/><geometry><sphere radius="0.042"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.15" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.04" length="0.24"/></geometry></collision>
  </link>
  <link name="r_forearm">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.005657" ixy="0" ixz="0" iyy="0.005657" iyz="0" izz="0.000735"/>
    </inertial>
    <collision><origin xyz="0 0 -0.03"/><geometry><sphere radius="0.036"/></geometry></collision>
    <collision><origin xyz="0 0 -0.085"/><geometry><sphere radius="0.034"/></geometry></collision>
    <collision><origin xyz="0 0 -0.14"/><geometry><sphere radius="0.031"/></geometry></collision>
    <collision><origin xyz="0 0 -0.195"/><geometry><sphere radius="0.028"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.11" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.032" length="0.18"/></geometry></collision>
  </link>
  <link name="r_wrist_pronation_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <link name="r_wrist_flexion_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <link name="r_palm">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.000342" ixy="0" ixz="0" iyy="0.000227" iyz="0" izz="0.000152"/>
    </inertial>
    <collision><origin xyz="0 -0.025 -0.02"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 0 -0.02"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 0.025 -0.02"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 -0.025 -0.05"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 0 -0.05"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 0.025 -0.05"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 -0.025 -0.08"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 0 -0.08"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision><origin xyz="0 0.025 -0.08"/><geometry><sphere radius="0.016"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 -0.025 -0.05" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.015" length="0.07"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.05" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.015" length="0.07"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0.025 -0.05" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.015" length="0.07"/></geometry></collision>
  </link>
  <link name="r_thumb_abduction_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <link name="r_thumb_flexion_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <link name="r_thumb_metacarpal">
    <inertial>
      <origin xyz="0 0 -0.021" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="5.32e-06" ixy="0" ixz="0" iyy="5.32e-06" iyz="0" izz="1.81e-06"/>
    </inertial>
    <collision><origin xyz="0 0 -0.015"/><geometry><sphere radius="0.011"/></geometry></collision>
    <collision><origin xyz="0 0 -0.035"/><geometry><sphere radius="0.01"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.023" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.01" length="0.026"/></geometry></collision>
  </link>
  <link name="r_thumb_proximal">
    <inertial>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1.62e-06" ixy="0" ixz="0" iyy="1.62e-06" iyz="0" izz="6.77e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.01"/><geometry><sphere radius="0.0095"/></geometry></collision>
    <collision><origin xyz="0 0 -0.026"/><geometry><sphere radius="0.0095"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.0165" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.0095" length="0.023"/></geometry></collision>
  </link>
  <link name="r_thumb_distal">
    <inertial>
      <origin xyz="0 0 -0.013" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="8.1e-07" ixy="0" ixz="0" iyy="8.1e-07" iyz="0" izz="4.05e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.009"/><geometry><sphere radius="0.009"/></geometry></collision>
    <collision><origin xyz="0 0 -0.0185"/><geometry><sphere radius="0.0085"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.01175" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.0085" length="0.0135"/></geometry></collision>
  </link>
  <link name="r_index_proximal">
    <inertial>
      <origin xyz="0 0 -0.018" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1.89e-06" ixy="0" ixz="0" iyy="1.89e-06" iyz="0" izz="5.42e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0108"/><geometry><sphere radius="0.0085"/></geometry></collision>
    <collision><origin xyz="0 0 -0.0288"/><geometry><sphere radius="0.0085"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.0189" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.0085" length="0.0234"/></geometry></collision>
  </link>
  <link name="r_index_middle">
    <inertial>
      <origin xyz="0 0 -0.0105" rpy="0 0 0"/>
      <mass value="0.009"/>
      <inertia ixx="4.78e-07" ixy="0" ixz="0" iyy="4.78e-07" iyz="0" izz="2.94e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.01155"/><geometry><sphere radius="0.00808"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.01155" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00808" length="0.0105"/></geometry></collision>
  </link>
  <link name="r_index_distal">
    <inertial>
      <origin xyz="0 0 -0.009" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="2.5e-07" ixy="0" ixz="0" iyy="2.5e-07" iyz="0" izz="1.76e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0054"/><geometry><sphere radius="0.00765"/></geometry></collision>
    <collision><origin xyz="0 0 -0.01035"/><geometry><sphere radius="0.00765"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.007875" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00765" length="0.00495"/></geometry></collision>
  </link>
  <link name="r_middle_proximal">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.29e-06" ixy="0" ixz="0" iyy="2.29e-06" iyz="0" izz="5.81e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.012"/><geometry><sphere radius="0.0088"/></geometry></collision>
    <collision><origin xyz="0 0 -0.032"/><geometry><sphere radius="0.0088"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.021" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.0088" length="0.026"/></geometry></collision>
  </link>
  <link name="r_middle_middle">
    <inertial>
      <origin xyz="0 0 -0.012" rpy="0 0 0"/>
      <mass value="0.009"/>
      <inertia ixx="5.89e-07" ixy="0" ixz="0" iyy="5.89e-07" iyz="0" izz="3.15e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0132"/><geometry><sphere radius="0.00836"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.0132" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00836" length="0.012"/></geometry></collision>
  </link>
  <link name="r_middle_distal">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="2.94e-07" ixy="0" ixz="0" iyy="2.94e-07" iyz="0" izz="1.88e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.006"/><geometry><sphere radius="0.00792"/></geometry></collision>
    <collision><origin xyz="0 0 -0.01208"/><geometry><sphere radius="0.00792"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.00904" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00792" length="0.00608"/></geometry></collision>
  </link>
  <link name="r_ring_proximal">
    <inertial>
      <origin xyz="0 0 -0.0185" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1.97e-06" ixy="0" ixz="0" iyy="1.97e-06" iyz="0" izz="5.17e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0111"/><geometry><sphere radius="0.0083"/></geometry></collision>
    <collision><origin xyz="0 0 -0.0296"/><geometry><sphere radius="0.0083"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.019425" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.0083" length="0.02405"/></geometry></collision>
  </link>
  <link name="r_ring_middle">
    <inertial>
      <origin xyz="0 0 -0.0115" rpy="0 0 0"/>
      <mass value="0.009"/>
      <inertia ixx="5.36e-07" ixy="0" ixz="0" iyy="5.36e-07" iyz="0" izz="2.79e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.01265"/><geometry><sphere radius="0.00788"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.01265" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00788" length="0.0115"/></geometry></collision>
  </link>
  <link name="r_ring_distal">
    <inertial>
      <origin xyz="0 0 -0.0095" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="2.64e-07" ixy="0" ixz="0" iyy="2.64e-07" iyz="0" izz="1.67e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0057"/><geometry><sphere radius="0.00747"/></geometry></collision>
    <collision><origin xyz="0 0 -0.01153"/><geometry><sphere radius="0.00747"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.008615" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00747" length="0.00583"/></geometry></collision>
  </link>
  <link name="r_little_proximal">
    <inertial>
      <origin xyz="0 0 -0.0145" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1.26e-06" ixy="0" ixz="0" iyy="1.26e-06" iyz="0" izz="4.22e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0087"/><geometry><sphere radius="0.0075"/></geometry></collision>
    <collision><origin xyz="0 0 -0.0232"/><geometry><sphere radius="0.0075"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.015225" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.0075" length="0.01885"/></geometry></collision>
  </link>
  <link name="r_little_middle">
    <inertial>
      <origin xyz="0 0 -0.009" rpy="0 0 0"/>
      <mass value="0.009"/>
      <inertia ixx="3.57e-07" ixy="0" ixz="0" iyy="3.57e-07" iyz="0" izz="2.28e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0099"/><geometry><sphere radius="0.00712"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.0099" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00712" length="0.009"/></geometry></collision>
  </link>
  <link name="r_little_distal">
    <inertial>
      <origin xyz="0 0 -0.0085" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="2.13e-07" ixy="0" ixz="0" iyy="2.13e-07" iyz="0" izz="1.37e-07"/>
    </inertial>
    <collision><origin xyz="0 0 -0.0051"/><geometry><sphere radius="0.00675"/></geometry></collision>
    <collision><origin xyz="0 0 -0.01025"/><geometry><sphere radius="0.00675"/></geometry></collision>
    <collision name="capsule"><origin xyz="0 0 -0.007675" rpy="0 3.14159265359 0"/><geometry><cylinder radius="0.00675" length="0.00515"/></geometry></collision>
  </link>
  <joint name="neck" type="fixed">
    <parent link="torso"/><child link="head"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>
  <joint name="hips" type="fixed">
    <parent link="torso"/><child link="buttocks"/>
    <origin xyz="0 0 -0.46" rpy="0 0 0"/>
  </joint>
  <joint name="thighs" type="fixed">
    <parent link="torso"/><child link="legs"/>
    <origin xyz="0 0 -0.46" rpy="0 0 0"/>
  </joint>
  <joint name="ankles" type="fixed">
    <parent link="legs"/><child link="feet"/>
    <origin xyz="0 0.42 -0.46" rpy="0 0 0"/>
  </joint>
  <joint name="l_shoulder_joint" type="fixed">
    <parent link="torso"/><child link="l_shoulder"/>
    <origin xyz="-0.175 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="l_shoulder_flexion" type="revolute">
    <parent link="l_shoulder"/><child link="l_shoulder_flexion_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0471975511965976" upper="3.141592653589793" effort="21" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="l_shoulder_abduction" type="revolute">
    <parent link="l_shoulder_flexion_link"/><child link="l_shoulder_abduction_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5235987755982988" upper="2.9670597283903604" effort="21" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="l_humeral_rotation" type="revolute">
    <parent link="l_shoulder_abduction_link"/><child link="l_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.3962634015954636" upper="1.5707963267948966" effort="12.6" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/><child link="l_forearm"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.6179938779914944" effort="12.6" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="l_wrist_pronation" type="revolute">
    <parent link="l_forearm"/><child link="l_wrist_pronation_link"/>
    <origin xyz="0 0 -0.23" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.4835298641951802" upper="1.3962634015954636" effort="4.2" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="l_wrist_flexion" type="revolute">
    <parent link="l_wrist_pronation_link"/><child link="l_wrist_flexion_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2217304763960306" upper="1.3962634015954636" effort="4.2" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="l_wrist_deviation" type="revolute">
    <parent link="l_wrist_flexion_link"/><child link="l_palm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6108652381980153" upper="0.3490658503988659" effort="4.2" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="l_thumb_abduction" type="revolute">
    <parent link="l_palm"/><child link="l_thumb_abduction_link"/>
    <origin xyz="0.008 0.022 -0.022" rpy="0.698131700798 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6108652381980153" upper="0.8726646259971648" effort="0.8" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_thumb_flexion" type="revolute">
    <parent link="l_thumb_abduction_link"/><child link="l_thumb_flexion_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.2617993877991494" upper="1.2217304763960306" effort="0.8" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_thumb_rotation" type="revolute">
    <parent link="l_thumb_flexion_link"/><child link="l_thumb_metacarpal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.5235987755982988" upper="1.0471975511965976" effort="0.8" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_thumb_mcp" type="revolute">
    <parent link="l_thumb_metacarpal"/><child link="l_thumb_proximal"/>
    <origin xyz="0 0 -0.042" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.17453292519943295" upper="1.0471975511965976" effort="0.4" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_thumb_ip" type="revolute">
    <parent link="l_thumb_proximal"/><child link="l_thumb_distal"/>
    <origin xyz="0 0 -0.032" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.2617993877991494" upper="1.3962634015954636" effort="0.25" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_index_mcp" type="revolute">
    <parent link="l_palm"/><child link="l_index_proximal"/>
    <origin xyz="0 0.0285 -0.092" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.3490658503988659" upper="1.5707963267948966" effort="0.4" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_index_pip" type="revolute">
    <parent link="l_index_proximal"/><child link="l_index_middle"/>
    <origin xyz="0 0 -0.036" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.9198621771937625" effort="0.25" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_index_dip" type="revolute">
    <parent link="l_index_middle"/><child link="l_index_distal"/>
    <origin xyz="0 0 -0.021" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.15" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_middle_mcp" type="revolute">
    <parent link="l_palm"/><child link="l_middle_proximal"/>
    <origin xyz="0 0.0095 -0.095" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.3490658503988659" upper="1.5707963267948966" effort="0.4" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_middle_pip" type="revolute">
    <parent link="l_middle_proximal"/><child link="l_middle_middle"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.9198621771937625" effort="0.25" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_middle_dip" type="revolute">
    <parent link="l_middle_middle"/><child link="l_middle_distal"/>
    <origin xyz="0 0 -0.024" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.15" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_ring_mcp" type="revolute">
    <parent link="l_palm"/><child link="l_ring_proximal"/>
    <origin xyz="0 -0.0095 -0.092" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.3490658503988659" upper="1.5707963267948966" effort="0.4" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_ring_pip" type="revolute">
    <parent link="l_ring_proximal"/><child link="l_ring_middle"/>
    <origin xyz="0 0 -0.037" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.9198621771937625" effort="0.25" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_ring_dip" type="revolute">
    <parent link="l_ring_middle"/><child link="l_ring_distal"/>
    <origin xyz="0 0 -0.023" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.15" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_little_mcp" type="revolute">
    <parent link="l_palm"/><child link="l_little_proximal"/>
    <origin xyz="0 -0.0285 -0.085" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.3490658503988659" upper="1.5707963267948966" effort="0.4" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_little_pip" type="revolute">
    <parent link="l_little_proximal"/><child link="l_little_middle"/>
    <origin xyz="0 0 -0.029" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.9198621771937625" effort="0.25" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="l_little_dip" type="revolute">
    <parent link="l_little_middle"/><child link="l_little_distal"/>
    <origin xyz="0 0 -0.018" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.15" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_shoulder_joint" type="fixed">
    <parent link="torso"/><child link="r_shoulder"/>
    <origin xyz="0.175 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="r_shoulder_flexion" type="revolute">
    <parent link="r_shoulder"/><child link="r_shoulder_flexion_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0471975511965976" upper="3.141592653589793" effort="21" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="r_shoulder_abduction" type="revolute">
    <parent link="r_shoulder_flexion_link"/><child link="r_shoulder_abduction_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.5235987755982988" upper="2.9670597283903604" effort="21" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="r_humeral_rotation" type="revolute">
    <parent link="r_shoulder_abduction_link"/><child link="r_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3962634015954636" upper="1.5707963267948966" effort="12.6" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/><child link="r_forearm"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.6179938779914944" effort="12.6" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="r_wrist_pronation" type="revolute">
    <parent link="r_forearm"/><child link="r_wrist_pronation_link"/>
    <origin xyz="0 0 -0.23" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.4835298641951802" upper="1.3962634015954636" effort="4.2" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="r_wrist_flexion" type="revolute">
    <parent link="r_wrist_pronation_link"/><child link="r_wrist_flexion_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2217304763960306" upper="1.3962634015954636" effort="4.2" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="r_wrist_deviation" type="revolute">
    <parent link="r_wrist_flexion_link"/><child link="r_palm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6108652381980153" upper="0.3490658503988659" effort="4.2" velocity="0"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="r_thumb_abduction" type="revolute">
    <parent link="r_palm"/><child link="r_thumb_abduction_link"/>
    <origin xyz="-0.008 0.022 -0.022" rpy="0.698131700798 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6108652381980153" upper="0.8726646259971648" effort="0.8" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_thumb_flexion" type="revolute">
    <parent link="r_thumb_abduction_link"/><child link="r_thumb_flexion_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2617993877991494" upper="1.2217304763960306" effort="0.8" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_thumb_rotation" type="revolute">
    <parent link="r_thumb_flexion_link"/><child link="r_thumb_metacarpal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5235987755982988" upper="1.0471975511965976" effort="0.8" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_thumb_mcp" type="revolute">
    <parent link="r_thumb_metacarpal"/><child link="r_thumb_proximal"/>
    <origin xyz="0 0 -0.042" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.17453292519943295" upper="1.0471975511965976" effort="0.4" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_thumb_ip" type="revolute">
    <parent link="r_thumb_proximal"/><child link="r_thumb_distal"/>
    <origin xyz="0 0 -0.032" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2617993877991494" upper="1.3962634015954636" effort="0.25" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_index_mcp" type="revolute">
    <parent link="r_palm"/><child link="r_index_proximal"/>
    <origin xyz="0 0.0285 -0.092" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3490658503988659" upper="1.5707963267948966" effort="0.4" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_index_pip" type="revolute">
    <parent link="r_index_proximal"/><child link="r_index_middle"/>
    <origin xyz="0 0 -0.036" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.9198621771937625" effort="0.25" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_index_dip" type="revolute">
    <parent link="r_index_middle"/><child link="r_index_distal"/>
    <origin xyz="0 0 -0.021" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.15" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_middle_mcp" type="revolute">
    <parent link="r_palm"/><child link="r_middle_proximal"/>
    <origin xyz="0 0.0095 -0.095" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3490658503988659" upper="1.5707963267948966" effort="0.4" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_middle_pip" type="revolute">
    <parent link="r_middle_proximal"/><child link="r_middle_middle"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.9198621771937625" effort="0.25" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_middle_dip" type="revolute">
    <parent link="r_middle_middle"/><child link="r_middle_distal"/>
    <origin xyz="0 0 -0.024" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.15" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_ring_mcp" type="revolute">
    <parent link="r_palm"/><child link="r_ring_proximal"/>
    <origin xyz="0 -0.0095 -0.092" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3490658503988659" upper="1.5707963267948966" effort="0.4" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_ring_pip" type="revolute">
    <parent link="r_ring_proximal"/><child link="r_ring_middle"/>
    <origin xyz="0 0 -0.037" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.9198621771937625" effort="0.25" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_ring_dip" type="revolute">
    <parent link="r_ring_middle"/><child link="r_ring_distal"/>
    <origin xyz="0 0 -0.023" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.15" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_little_mcp" type="revolute">
    <parent link="r_palm"/><child link="r_little_proximal"/>
    <origin xyz="0 -0.0285 -0.085" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3490658503988659" upper="1.5707963267948966" effort="0.4" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_little_pip" type="revolute">
    <parent link="r_little_proximal"/><child link="r_little_middle"/>
    <origin xyz="0 0 -0.029" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.9198621771937625" effort="0.25" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
  <joint name="r_little_dip" type="revolute">
    <parent link="r_little_middle"/><child link="r_little_distal"/>
    <origin xyz="0 0 -0.018" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.15" velocity="0"/>
    <dynamics damping="0.005"/>
  </joint>
</robot>
