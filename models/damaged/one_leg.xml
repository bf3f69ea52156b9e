<mujoco model="one_leg">
  <compiler angle="radian"/>

  <option timestep="0.0004" iterations="4"/>

  <size memory="4M"/>

  <statistic extent="0.1" center="0.03 0.03 0.03"/>

  <asset>
    <texture type="2d" colorspace="auto" name="grid" builtin="checker" mark="edge" rgb1="0.92 0.92 0.92" rgb2="0.8 0.8 0.8" markrgb="0.55 0.55 0.55" width="64" height="64"/>
    <material name="grid" texture="grid" texrepeat="50 50" texuniform="true"/>
  </asset>

  <worldbody>
    <geom name="floor" size="0.5 0.5 0.01" type="plane" contype="0" conaffinity="0" material="grid"/>
    <light name="sun" pos="0.03 0.03 0.6" type="directional"/>
    <body name="v0" pos="0.045 0.005 0.005">
      <joint name="v0_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v0_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v0_z" type="slide" damping="6.32456"/>
      <geom name="v0_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v0_centre"/>
    </body>
    <body name="v1" pos="0.055 0.005 0.005">
      <joint name="v1_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v1_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v1_z" type="slide" damping="6.32456"/>
      <geom name="v1_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v1_centre"/>
    </body>
    <body name="v2" pos="0.045 0.015 0.005">
      <joint name="v2_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v2_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v2_z" type="slide" damping="6.32456"/>
      <geom name="v2_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v2_centre"/>
    </body>
    <body name="v3" pos="0.055 0.015 0.005">
      <joint name="v3_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v3_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v3_z" type="slide" damping="6.32456"/>
      <geom name="v3_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v3_centre"/>
    </body>
    <body name="v4" pos="0.005 0.045 0.005">
      <joint name="v4_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v4_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v4_z" type="slide" damping="6.32456"/>
      <geom name="v4_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v4_centre"/>
    </body>
    <body name="v5" pos="0.015 0.045 0.005">
      <joint name="v5_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v5_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v5_z" type="slide" damping="6.32456"/>
      <geom name="v5_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v5_centre"/>
    </body>
    <body name="v6" pos="0.045 0.045 0.005">
      <joint name="v6_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v6_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v6_z" type="slide" damping="6.32456"/>
      <geom name="v6_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v6_centre"/>
    </body>
    <body name="v7" pos="0.055 0.045 0.005">
      <joint name="v7_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v7_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v7_z" type="slide" damping="6.32456"/>
      <geom name="v7_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v7_centre"/>
    </body>
    <body name="v8" pos="0.005 0.055 0.005">
      <joint name="v8_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v8_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v8_z" type="slide" damping="6.32456"/>
      <geom name="v8_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v8_centre"/>
    </body>
    <body name="v9" pos="0.015 0.055 0.005">
      <joint name="v9_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v9_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v9_z" type="slide" damping="6.32456"/>
      <geom name="v9_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v9_centre"/>
    </body>
    <body name="v10" pos="0.045 0.055 0.005">
      <joint name="v10_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v10_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v10_z" type="slide" damping="6.32456"/>
      <geom name="v10_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v10_centre"/>
    </body>
    <body name="v11" pos="0.055 0.055 0.005">
      <joint name="v11_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v11_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v11_z" type="slide" damping="6.32456"/>
      <geom name="v11_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v11_centre"/>
    </body>
    <body name="v12" pos="0.045 0.005 0.015">
      <joint name="v12_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v12_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v12_z" type="slide" damping="6.32456"/>
      <geom name="v12_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v12_centre"/>
    </body>
    <body name="v13" pos="0.055 0.005 0.015">
      <joint name="v13_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v13_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v13_z" type="slide" damping="6.32456"/>
      <geom name="v13_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v13_centre"/>
    </body>
    <body name="v14" pos="0.045 0.015 0.015">
      <joint name="v14_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v14_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v14_z" type="slide" damping="6.32456"/>
      <geom name="v14_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v14_centre"/>
    </body>
    <body name="v15" pos="0.055 0.015 0.015">
      <joint name="v15_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v15_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v15_z" type="slide" damping="6.32456"/>
      <geom name="v15_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v15_centre"/>
    </body>
    <body name="v16" pos="0.005 0.045 0.015">
      <joint name="v16_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v16_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v16_z" type="slide" damping="6.32456"/>
      <geom name="v16_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v16_centre"/>
    </body>
    <body name="v17" pos="0.015 0.045 0.015">
      <joint name="v17_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v17_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v17_z" type="slide" damping="6.32456"/>
      <geom name="v17_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v17_centre"/>
    </body>
    <body name="v18" pos="0.045 0.045 0.015">
      <joint name="v18_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v18_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v18_z" type="slide" damping="6.32456"/>
      <geom name="v18_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v18_centre"/>
    </body>
    <body name="v19" pos="0.055 0.045 0.015">
      <joint name="v19_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v19_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v19_z" type="slide" damping="6.32456"/>
      <geom name="v19_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v19_centre"/>
    </body>
    <body name="v20" pos="0.005 0.055 0.015">
      <joint name="v20_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v20_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v20_z" type="slide" damping="6.32456"/>
      <geom name="v20_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v20_centre"/>
    </body>
    <body name="v21" pos="0.015 0.055 0.015">
      <joint name="v21_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v21_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v21_z" type="slide" damping="6.32456"/>
      <geom name="v21_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v21_centre"/>
    </body>
    <body name="v22" pos="0.045 0.055 0.015">
      <joint name="v22_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v22_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v22_z" type="slide" damping="6.32456"/>
      <geom name="v22_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v22_centre"/>
    </body>
    <body name="v23" pos="0.055 0.055 0.015">
      <joint name="v23_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v23_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v23_z" type="slide" damping="6.32456"/>
      <geom name="v23_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v23_centre"/>
    </body>
    <body name="v24" pos="0.005 0.005 0.025">
      <joint name="v24_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v24_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v24_z" type="slide" damping="6.32456"/>
      <geom name="v24_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v24_centre"/>
    </body>
    <body name="v25" pos="0.015 0.005 0.025">
      <joint name="v25_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v25_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v25_z" type="slide" damping="6.32456"/>
      <geom name="v25_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v25_centre"/>
    </body>
    <body name="v26" pos="0.025 0.005 0.025">
      <joint name="v26_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v26_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v26_z" type="slide" damping="6.32456"/>
      <geom name="v26_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v26_centre"/>
    </body>
    <body name="v27" pos="0.035 0.005 0.025">
      <joint name="v27_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v27_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v27_z" type="slide" damping="6.32456"/>
      <geom name="v27_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v27_centre"/>
    </body>
    <body name="v28" pos="0.045 0.005 0.025">
      <joint name="v28_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v28_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v28_z" type="slide" damping="6.32456"/>
      <geom name="v28_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v28_centre"/>
    </body>
    <body name="v29" pos="0.055 0.005 0.025">
      <joint name="v29_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v29_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v29_z" type="slide" damping="6.32456"/>
      <geom name="v29_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v29_centre"/>
    </body>
    <body name="v30" pos="0.005 0.015 0.025">
      <joint name="v30_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v30_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v30_z" type="slide" damping="6.32456"/>
      <geom name="v30_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v30_centre"/>
    </body>
    <body name="v31" pos="0.015 0.015 0.025">
      <joint name="v31_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v31_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v31_z" type="slide" damping="6.32456"/>
      <geom name="v31_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v31_centre"/>
    </body>
    <body name="v32" pos="0.025 0.015 0.025">
      <joint name="v32_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v32_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v32_z" type="slide" damping="6.32456"/>
      <geom name="v32_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v32_centre"/>
    </body>
    <body name="v33" pos="0.035 0.015 0.025">
      <joint name="v33_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v33_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v33_z" type="slide" damping="6.32456"/>
      <geom name="v33_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v33_centre"/>
    </body>
    <body name="v34" pos="0.045 0.015 0.025">
      <joint name="v34_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v34_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v34_z" type="slide" damping="6.32456"/>
      <geom name="v34_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v34_centre"/>
    </body>
    <body name="v35" pos="0.055 0.015 0.025">
      <joint name="v35_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v35_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v35_z" type="slide" damping="6.32456"/>
      <geom name="v35_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v35_centre"/>
    </body>
    <body name="v36" pos="0.005 0.025 0.025">
      <joint name="v36_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v36_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v36_z" type="slide" damping="6.32456"/>
      <geom name="v36_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v36_centre"/>
    </body>
    <body name="v37" pos="0.015 0.025 0.025">
      <joint name="v37_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v37_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v37_z" type="slide" damping="6.32456"/>
      <geom name="v37_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v37_centre"/>
    </body>
    <body name="v38" pos="0.025 0.025 0.025">
      <joint name="v38_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v38_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v38_z" type="slide" damping="6.32456"/>
      <geom name="v38_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v38_centre"/>
    </body>
    <body name="v39" pos="0.035 0.025 0.025">
      <joint name="v39_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v39_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v39_z" type="slide" damping="6.32456"/>
      <geom name="v39_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v39_centre"/>
    </body>
    <body name="v40" pos="0.045 0.025 0.025">
      <joint name="v40_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v40_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v40_z" type="slide" damping="6.32456"/>
      <geom name="v40_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v40_centre"/>
    </body>
    <body name="v41" pos="0.055 0.025 0.025">
      <joint name="v41_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v41_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v41_z" type="slide" damping="6.32456"/>
      <geom name="v41_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v41_centre"/>
    </body>
    <body name="v42" pos="0.005 0.035 0.025">
      <joint name="v42_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v42_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v42_z" type="slide" damping="6.32456"/>
      <geom name="v42_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v42_centre"/>
    </body>
    <body name="v43" pos="0.015 0.035 0.025">
      <joint name="v43_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v43_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v43_z" type="slide" damping="6.32456"/>
      <geom name="v43_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v43_centre"/>
    </body>
    <body name="v44" pos="0.025 0.035 0.025">
      <joint name="v44_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v44_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v44_z" type="slide" damping="6.32456"/>
      <geom name="v44_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v44_centre"/>
    </body>
    <body name="v45" pos="0.035 0.035 0.025">
      <joint name="v45_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v45_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v45_z" type="slide" damping="6.32456"/>
      <geom name="v45_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v45_centre"/>
    </body>
    <body name="v46" pos="0.045 0.035 0.025">
      <joint name="v46_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v46_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v46_z" type="slide" damping="6.32456"/>
      <geom name="v46_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v46_centre"/>
    </body>
    <body name="v47" pos="0.055 0.035 0.025">
      <joint name="v47_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v47_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v47_z" type="slide" damping="6.32456"/>
      <geom name="v47_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v47_centre"/>
    </body>
    <body name="v48" pos="0.005 0.045 0.025">
      <joint name="v48_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v48_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v48_z" type="slide" damping="6.32456"/>
      <geom name="v48_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v48_centre"/>
    </body>
    <body name="v49" pos="0.015 0.045 0.025">
      <joint name="v49_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v49_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v49_z" type="slide" damping="6.32456"/>
      <geom name="v49_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v49_centre"/>
    </body>
    <body name="v50" pos="0.025 0.045 0.025">
      <joint name="v50_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v50_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v50_z" type="slide" damping="6.32456"/>
      <geom name="v50_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v50_centre"/>
    </body>
    <body name="v51" pos="0.035 0.045 0.025">
      <joint name="v51_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v51_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v51_z" type="slide" damping="6.32456"/>
      <geom name="v51_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v51_centre"/>
    </body>
    <body name="v52" pos="0.045 0.045 0.025">
      <joint name="v52_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v52_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v52_z" type="slide" damping="6.32456"/>
      <geom name="v52_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v52_centre"/>
    </body>
    <body name="v53" pos="0.055 0.045 0.025">
      <joint name="v53_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v53_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v53_z" type="slide" damping="6.32456"/>
      <geom name="v53_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v53_centre"/>
    </body>
    <body name="v54" pos="0.005 0.055 0.025">
      <joint name="v54_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v54_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v54_z" type="slide" damping="6.32456"/>
      <geom name="v54_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v54_centre"/>
    </body>
    <body name="v55" pos="0.015 0.055 0.025">
      <joint name="v55_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v55_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v55_z" type="slide" damping="6.32456"/>
      <geom name="v55_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v55_centre"/>
    </body>
    <body name="v56" pos="0.025 0.055 0.025">
      <joint name="v56_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v56_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v56_z" type="slide" damping="6.32456"/>
      <geom name="v56_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v56_centre"/>
    </body>
    <body name="v57" pos="0.035 0.055 0.025">
      <joint name="v57_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v57_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v57_z" type="slide" damping="6.32456"/>
      <geom name="v57_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v57_centre"/>
    </body>
    <body name="v58" pos="0.045 0.055 0.025">
      <joint name="v58_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v58_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v58_z" type="slide" damping="6.32456"/>
      <geom name="v58_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v58_centre"/>
    </body>
    <body name="v59" pos="0.055 0.055 0.025">
      <joint name="v59_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v59_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v59_z" type="slide" damping="6.32456"/>
      <geom name="v59_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v59_centre"/>
    </body>
    <body name="v60" pos="0.005 0.005 0.035">
      <joint name="v60_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v60_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v60_z" type="slide" damping="6.32456"/>
      <geom name="v60_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v60_centre"/>
    </body>
    <body name="v61" pos="0.015 0.005 0.035">
      <joint name="v61_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v61_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v61_z" type="slide" damping="6.32456"/>
      <geom name="v61_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v61_centre"/>
    </body>
    <body name="v62" pos="0.025 0.005 0.035">
      <joint name="v62_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v62_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v62_z" type="slide" damping="6.32456"/>
      <geom name="v62_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v62_centre"/>
    </body>
    <body name="v63" pos="0.035 0.005 0.035">
      <joint name="v63_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v63_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v63_z" type="slide" damping="6.32456"/>
      <geom name="v63_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v63_centre"/>
    </body>
    <body name="v64" pos="0.045 0.005 0.035">
      <joint name="v64_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v64_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v64_z" type="slide" damping="6.32456"/>
      <geom name="v64_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v64_centre"/>
    </body>
    <body name="v65" pos="0.055 0.005 0.035">
      <joint name="v65_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v65_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v65_z" type="slide" damping="6.32456"/>
      <geom name="v65_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v65_centre"/>
    </body>
    <body name="v66" pos="0.005 0.015 0.035">
      <joint name="v66_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v66_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v66_z" type="slide" damping="6.32456"/>
      <geom name="v66_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v66_centre"/>
    </body>
    <body name="v67" pos="0.015 0.015 0.035">
      <joint name="v67_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v67_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v67_z" type="slide" damping="6.32456"/>
      <geom name="v67_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v67_centre"/>
    </body>
    <body name="v68" pos="0.025 0.015 0.035">
      <joint name="v68_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v68_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v68_z" type="slide" damping="6.32456"/>
      <geom name="v68_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v68_centre"/>
    </body>
    <body name="v69" pos="0.035 0.015 0.035">
      <joint name="v69_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v69_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v69_z" type="slide" damping="6.32456"/>
      <geom name="v69_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v69_centre"/>
    </body>
    <body name="v70" pos="0.045 0.015 0.035">
      <joint name="v70_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v70_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v70_z" type="slide" damping="6.32456"/>
      <geom name="v70_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v70_centre"/>
    </body>
    <body name="v71" pos="0.055 0.015 0.035">
      <joint name="v71_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v71_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v71_z" type="slide" damping="6.32456"/>
      <geom name="v71_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v71_centre"/>
    </body>
    <body name="v72" pos="0.005 0.025 0.035">
      <joint name="v72_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v72_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v72_z" type="slide" damping="6.32456"/>
      <geom name="v72_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v72_centre"/>
    </body>
    <body name="v73" pos="0.015 0.025 0.035">
      <joint name="v73_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v73_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v73_z" type="slide" damping="6.32456"/>
      <geom name="v73_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v73_centre"/>
    </body>
    <body name="v74" pos="0.025 0.025 0.035">
      <joint name="v74_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v74_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v74_z" type="slide" damping="6.32456"/>
      <geom name="v74_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v74_centre"/>
    </body>
    <body name="v75" pos="0.035 0.025 0.035">
      <joint name="v75_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v75_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v75_z" type="slide" damping="6.32456"/>
      <geom name="v75_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v75_centre"/>
    </body>
    <body name="v76" pos="0.045 0.025 0.035">
      <joint name="v76_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v76_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v76_z" type="slide" damping="6.32456"/>
      <geom name="v76_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v76_centre"/>
    </body>
    <body name="v77" pos="0.055 0.025 0.035">
      <joint name="v77_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v77_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v77_z" type="slide" damping="6.32456"/>
      <geom name="v77_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v77_centre"/>
    </body>
    <body name="v78" pos="0.005 0.035 0.035">
      <joint name="v78_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v78_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v78_z" type="slide" damping="6.32456"/>
      <geom name="v78_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v78_centre"/>
    </body>
    <body name="v79" pos="0.015 0.035 0.035">
      <joint name="v79_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v79_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v79_z" type="slide" damping="6.32456"/>
      <geom name="v79_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v79_centre"/>
    </body>
    <body name="v80" pos="0.025 0.035 0.035">
      <joint name="v80_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v80_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v80_z" type="slide" damping="6.32456"/>
      <geom name="v80_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v80_centre"/>
    </body>
    <body name="v81" pos="0.035 0.035 0.035">
      <joint name="v81_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v81_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v81_z" type="slide" damping="6.32456"/>
      <geom name="v81_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v81_centre"/>
    </body>
    <body name="v82" pos="0.045 0.035 0.035">
      <joint name="v82_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v82_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v82_z" type="slide" damping="6.32456"/>
      <geom name="v82_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v82_centre"/>
    </body>
    <body name="v83" pos="0.055 0.035 0.035">
      <joint name="v83_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v83_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v83_z" type="slide" damping="6.32456"/>
      <geom name="v83_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v83_centre"/>
    </body>
    <body name="v84" pos="0.005 0.045 0.035">
      <joint name="v84_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v84_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v84_z" type="slide" damping="6.32456"/>
      <geom name="v84_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v84_centre"/>
    </body>
    <body name="v85" pos="0.015 0.045 0.035">
      <joint name="v85_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v85_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v85_z" type="slide" damping="6.32456"/>
      <geom name="v85_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v85_centre"/>
    </body>
    <body name="v86" pos="0.025 0.045 0.035">
      <joint name="v86_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v86_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v86_z" type="slide" damping="6.32456"/>
      <geom name="v86_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v86_centre"/>
    </body>
    <body name="v87" pos="0.035 0.045 0.035">
      <joint name="v87_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v87_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v87_z" type="slide" damping="6.32456"/>
      <geom name="v87_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v87_centre"/>
    </body>
    <body name="v88" pos="0.045 0.045 0.035">
      <joint name="v88_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v88_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v88_z" type="slide" damping="6.32456"/>
      <geom name="v88_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v88_centre"/>
    </body>
    <body name="v89" pos="0.055 0.045 0.035">
      <joint name="v89_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v89_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v89_z" type="slide" damping="6.32456"/>
      <geom name="v89_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v89_centre"/>
    </body>
    <body name="v90" pos="0.005 0.055 0.035">
      <joint name="v90_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v90_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v90_z" type="slide" damping="6.32456"/>
      <geom name="v90_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v90_centre"/>
    </body>
    <body name="v91" pos="0.015 0.055 0.035">
      <joint name="v91_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v91_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v91_z" type="slide" damping="6.32456"/>
      <geom name="v91_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v91_centre"/>
    </body>
    <body name="v92" pos="0.025 0.055 0.035">
      <joint name="v92_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v92_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v92_z" type="slide" damping="6.32456"/>
      <geom name="v92_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v92_centre"/>
    </body>
    <body name="v93" pos="0.035 0.055 0.035">
      <joint name="v93_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v93_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v93_z" type="slide" damping="6.32456"/>
      <geom name="v93_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v93_centre"/>
    </body>
    <body name="v94" pos="0.045 0.055 0.035">
      <joint name="v94_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v94_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v94_z" type="slide" damping="6.32456"/>
      <geom name="v94_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v94_centre"/>
    </body>
    <body name="v95" pos="0.055 0.055 0.035">
      <joint name="v95_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v95_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v95_z" type="slide" damping="6.32456"/>
      <geom name="v95_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v95_centre"/>
    </body>
    <body name="v96" pos="0.005 0.005 0.045">
      <joint name="v96_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v96_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v96_z" type="slide" damping="6.32456"/>
      <geom name="v96_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v96_centre"/>
    </body>
    <body name="v97" pos="0.015 0.005 0.045">
      <joint name="v97_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v97_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v97_z" type="slide" damping="6.32456"/>
      <geom name="v97_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v97_centre"/>
    </body>
    <body name="v98" pos="0.025 0.005 0.045">
      <joint name="v98_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v98_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v98_z" type="slide" damping="6.32456"/>
      <geom name="v98_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v98_centre"/>
    </body>
    <body name="v99" pos="0.035 0.005 0.045">
      <joint name="v99_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v99_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v99_z" type="slide" damping="6.32456"/>
      <geom name="v99_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v99_centre"/>
    </body>
    <body name="v100" pos="0.045 0.005 0.045">
      <joint name="v100_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v100_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v100_z" type="slide" damping="6.32456"/>
      <geom name="v100_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v100_centre"/>
    </body>
    <body name="v101" pos="0.055 0.005 0.045">
      <joint name="v101_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v101_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v101_z" type="slide" damping="6.32456"/>
      <geom name="v101_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v101_centre"/>
    </body>
    <body name="v102" pos="0.005 0.015 0.045">
      <joint name="v102_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v102_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v102_z" type="slide" damping="6.32456"/>
      <geom name="v102_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v102_centre"/>
    </body>
    <body name="v103" pos="0.015 0.015 0.045">
      <joint name="v103_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v103_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v103_z" type="slide" damping="6.32456"/>
      <geom name="v103_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v103_centre"/>
    </body>
    <body name="v104" pos="0.025 0.015 0.045">
      <joint name="v104_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v104_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v104_z" type="slide" damping="6.32456"/>
      <geom name="v104_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v104_centre"/>
    </body>
    <body name="v105" pos="0.035 0.015 0.045">
      <joint name="v105_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v105_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v105_z" type="slide" damping="6.32456"/>
      <geom name="v105_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v105_centre"/>
    </body>
    <body name="v106" pos="0.045 0.015 0.045">
      <joint name="v106_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v106_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v106_z" type="slide" damping="6.32456"/>
      <geom name="v106_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v106_centre"/>
    </body>
    <body name="v107" pos="0.055 0.015 0.045">
      <joint name="v107_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v107_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v107_z" type="slide" damping="6.32456"/>
      <geom name="v107_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v107_centre"/>
    </body>
    <body name="v108" pos="0.005 0.025 0.045">
      <joint name="v108_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v108_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v108_z" type="slide" damping="6.32456"/>
      <geom name="v108_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v108_centre"/>
    </body>
    <body name="v109" pos="0.015 0.025 0.045">
      <joint name="v109_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v109_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v109_z" type="slide" damping="6.32456"/>
      <geom name="v109_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v109_centre"/>
    </body>
    <body name="v110" pos="0.025 0.025 0.045">
      <joint name="v110_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v110_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v110_z" type="slide" damping="6.32456"/>
      <geom name="v110_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v110_centre"/>
    </body>
    <body name="v111" pos="0.035 0.025 0.045">
      <joint name="v111_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v111_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v111_z" type="slide" damping="6.32456"/>
      <geom name="v111_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v111_centre"/>
    </body>
    <body name="v112" pos="0.045 0.025 0.045">
      <joint name="v112_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v112_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v112_z" type="slide" damping="6.32456"/>
      <geom name="v112_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v112_centre"/>
    </body>
    <body name="v113" pos="0.055 0.025 0.045">
      <joint name="v113_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v113_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v113_z" type="slide" damping="6.32456"/>
      <geom name="v113_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v113_centre"/>
    </body>
    <body name="v114" pos="0.005 0.035 0.045">
      <joint name="v114_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v114_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v114_z" type="slide" damping="6.32456"/>
      <geom name="v114_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v114_centre"/>
    </body>
    <body name="v115" pos="0.015 0.035 0.045">
      <joint name="v115_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v115_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v115_z" type="slide" damping="6.32456"/>
      <geom name="v115_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v115_centre"/>
    </body>
    <body name="v116" pos="0.025 0.035 0.045">
      <joint name="v116_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v116_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v116_z" type="slide" damping="6.32456"/>
      <geom name="v116_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v116_centre"/>
    </body>
    <body name="v117" pos="0.035 0.035 0.045">
      <joint name="v117_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v117_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v117_z" type="slide" damping="6.32456"/>
      <geom name="v117_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v117_centre"/>
    </body>
    <body name="v118" pos="0.045 0.035 0.045">
      <joint name="v118_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v118_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v118_z" type="slide" damping="6.32456"/>
      <geom name="v118_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v118_centre"/>
    </body>
    <body name="v119" pos="0.055 0.035 0.045">
      <joint name="v119_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v119_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v119_z" type="slide" damping="6.32456"/>
      <geom name="v119_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v119_centre"/>
    </body>
    <body name="v120" pos="0.005 0.045 0.045">
      <joint name="v120_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v120_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v120_z" type="slide" damping="6.32456"/>
      <geom name="v120_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v120_centre"/>
    </body>
    <body name="v121" pos="0.015 0.045 0.045">
      <joint name="v121_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v121_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v121_z" type="slide" damping="6.32456"/>
      <geom name="v121_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v121_centre"/>
    </body>
    <body name="v122" pos="0.025 0.045 0.045">
      <joint name="v122_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v122_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v122_z" type="slide" damping="6.32456"/>
      <geom name="v122_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v122_centre"/>
    </body>
    <body name="v123" pos="0.035 0.045 0.045">
      <joint name="v123_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v123_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v123_z" type="slide" damping="6.32456"/>
      <geom name="v123_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v123_centre"/>
    </body>
    <body name="v124" pos="0.045 0.045 0.045">
      <joint name="v124_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v124_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v124_z" type="slide" damping="6.32456"/>
      <geom name="v124_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v124_centre"/>
    </body>
    <body name="v125" pos="0.055 0.045 0.045">
      <joint name="v125_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v125_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v125_z" type="slide" damping="6.32456"/>
      <geom name="v125_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v125_centre"/>
    </body>
    <body name="v126" pos="0.005 0.055 0.045">
      <joint name="v126_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v126_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v126_z" type="slide" damping="6.32456"/>
      <geom name="v126_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v126_centre"/>
    </body>
    <body name="v127" pos="0.015 0.055 0.045">
      <joint name="v127_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v127_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v127_z" type="slide" damping="6.32456"/>
      <geom name="v127_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v127_centre"/>
    </body>
    <body name="v128" pos="0.025 0.055 0.045">
      <joint name="v128_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v128_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v128_z" type="slide" damping="6.32456"/>
      <geom name="v128_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v128_centre"/>
    </body>
    <body name="v129" pos="0.035 0.055 0.045">
      <joint name="v129_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v129_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v129_z" type="slide" damping="6.32456"/>
      <geom name="v129_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v129_centre"/>
    </body>
    <body name="v130" pos="0.045 0.055 0.045">
      <joint name="v130_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v130_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v130_z" type="slide" damping="6.32456"/>
      <geom name="v130_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v130_centre"/>
    </body>
    <body name="v131" pos="0.055 0.055 0.045">
      <joint name="v131_x" type="slide" damping="6.32456" axis="1 0 0"/>
      <joint name="v131_y" type="slide" damping="6.32456" axis="0 1 0"/>
      <joint name="v131_z" type="slide" damping="6.32456"/>
      <geom name="v131_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1"/>
      <site name="v131_centre"/>
    </body>
  </worldbody>

  <contact>
    <pair geom1="floor" geom2="v0_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v1_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v2_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v3_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v4_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v5_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v6_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v7_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v8_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v9_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v10_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v11_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v12_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v13_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v14_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v15_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v16_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v17_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v18_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v19_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v20_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v21_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v22_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v23_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v24_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v25_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v26_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v27_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v28_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v29_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v30_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v31_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v32_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v33_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v34_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v35_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v36_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v37_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v38_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v39_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v40_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v41_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v42_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v43_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v44_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v45_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v46_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v47_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v48_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v49_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v50_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v51_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v52_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v53_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v54_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v55_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v56_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v57_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v58_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v59_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v60_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v61_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v62_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v63_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v64_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v65_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v66_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v67_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v68_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v69_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v70_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v71_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v72_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v73_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v74_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v75_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v76_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v77_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v78_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v79_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v80_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v81_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v82_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v83_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v84_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v85_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v86_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v87_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v88_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v89_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v90_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v91_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v92_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v93_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v94_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v95_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v96_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v97_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v98_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v99_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v100_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v101_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v102_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v103_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v104_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v105_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v106_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v107_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v108_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v109_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v110_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v111_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v112_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v113_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v114_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v115_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v116_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v117_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v118_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v119_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v120_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v121_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v122_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v123_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v124_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v125_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v126_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v127_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v128_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v129_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v130_sphere" solref="-200000 -505.964"/>
    <pair geom1="floor" geom2="v131_sphere" solref="-200000 -505.964"/>
  </contact>

  <tendon>
    <spatial name="s0" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v24_centre"/>
      <site site="v25_centre"/>
    </spatial>
    <spatial name="s1" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v60_centre"/>
      <site site="v61_centre"/>
    </spatial>
    <spatial name="s2" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v96_centre"/>
      <site site="v97_centre"/>
    </spatial>
    <spatial name="s3" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v30_centre"/>
      <site site="v31_centre"/>
    </spatial>
    <spatial name="s4" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v66_centre"/>
      <site site="v67_centre"/>
    </spatial>
    <spatial name="s5" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v102_centre"/>
      <site site="v103_centre"/>
    </spatial>
    <spatial name="s6" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v36_centre"/>
      <site site="v37_centre"/>
    </spatial>
    <spatial name="s7" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v72_centre"/>
      <site site="v73_centre"/>
    </spatial>
    <spatial name="s8" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v108_centre"/>
      <site site="v109_centre"/>
    </spatial>
    <spatial name="s9" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v42_centre"/>
      <site site="v43_centre"/>
    </spatial>
    <spatial name="s10" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v78_centre"/>
      <site site="v79_centre"/>
    </spatial>
    <spatial name="s11" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v114_centre"/>
      <site site="v115_centre"/>
    </spatial>
    <spatial name="s12" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v4_centre"/>
      <site site="v5_centre"/>
    </spatial>
    <spatial name="s13" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v16_centre"/>
      <site site="v17_centre"/>
    </spatial>
    <spatial name="s14" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v48_centre"/>
      <site site="v49_centre"/>
    </spatial>
    <spatial name="s15" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v84_centre"/>
      <site site="v85_centre"/>
    </spatial>
    <spatial name="s16" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v120_centre"/>
      <site site="v121_centre"/>
    </spatial>
    <spatial name="s17" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v8_centre"/>
      <site site="v9_centre"/>
    </spatial>
    <spatial name="s18" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v20_centre"/>
      <site site="v21_centre"/>
    </spatial>
    <spatial name="s19" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v54_centre"/>
      <site site="v55_centre"/>
    </spatial>
    <spatial name="s20" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v90_centre"/>
      <site site="v91_centre"/>
    </spatial>
    <spatial name="s21" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v126_centre"/>
      <site site="v127_centre"/>
    </spatial>
    <spatial name="s22" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v25_centre"/>
      <site site="v26_centre"/>
    </spatial>
    <spatial name="s23" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v61_centre"/>
      <site site="v62_centre"/>
    </spatial>
    <spatial name="s24" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v97_centre"/>
      <site site="v98_centre"/>
    </spatial>
    <spatial name="s25" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v31_centre"/>
      <site site="v32_centre"/>
    </spatial>
    <spatial name="s26" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v67_centre"/>
      <site site="v68_centre"/>
    </spatial>
    <spatial name="s27" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v103_centre"/>
      <site site="v104_centre"/>
    </spatial>
    <spatial name="s28" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v37_centre"/>
      <site site="v38_centre"/>
    </spatial>
    <spatial name="s29" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v73_centre"/>
      <site site="v74_centre"/>
    </spatial>
    <spatial name="s30" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v109_centre"/>
      <site site="v110_centre"/>
    </spatial>
    <spatial name="s31" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v43_centre"/>
      <site site="v44_centre"/>
    </spatial>
    <spatial name="s32" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v79_centre"/>
      <site site="v80_centre"/>
    </spatial>
    <spatial name="s33" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v115_centre"/>
      <site site="v116_centre"/>
    </spatial>
    <spatial name="s34" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v49_centre"/>
      <site site="v50_centre"/>
    </spatial>
    <spatial name="s35" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v85_centre"/>
      <site site="v86_centre"/>
    </spatial>
    <spatial name="s36" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v121_centre"/>
      <site site="v122_centre"/>
    </spatial>
    <spatial name="s37" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v55_centre"/>
      <site site="v56_centre"/>
    </spatial>
    <spatial name="s38" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v91_centre"/>
      <site site="v92_centre"/>
    </spatial>
    <spatial name="s39" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v127_centre"/>
      <site site="v128_centre"/>
    </spatial>
    <spatial name="s40" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v26_centre"/>
      <site site="v27_centre"/>
    </spatial>
    <spatial name="s41" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v62_centre"/>
      <site site="v63_centre"/>
    </spatial>
    <spatial name="s42" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v98_centre"/>
      <site site="v99_centre"/>
    </spatial>
    <spatial name="s43" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v32_centre"/>
      <site site="v33_centre"/>
    </spatial>
    <spatial name="s44" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v68_centre"/>
      <site site="v69_centre"/>
    </spatial>
    <spatial name="s45" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v104_centre"/>
      <site site="v105_centre"/>
    </spatial>
    <spatial name="s46" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v38_centre"/>
      <site site="v39_centre"/>
    </spatial>
    <spatial name="s47" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v74_centre"/>
      <site site="v75_centre"/>
    </spatial>
    <spatial name="s48" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v110_centre"/>
      <site site="v111_centre"/>
    </spatial>
    <spatial name="s49" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v44_centre"/>
      <site site="v45_centre"/>
    </spatial>
    <spatial name="s50" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v80_centre"/>
      <site site="v81_centre"/>
    </spatial>
    <spatial name="s51" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v116_centre"/>
      <site site="v117_centre"/>
    </spatial>
    <spatial name="s52" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v50_centre"/>
      <site site="v51_centre"/>
    </spatial>
    <spatial name="s53" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v86_centre"/>
      <site site="v87_centre"/>
    </spatial>
    <spatial name="s54" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v122_centre"/>
      <site site="v123_centre"/>
    </spatial>
    <spatial name="s55" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v56_centre"/>
      <site site="v57_centre"/>
    </spatial>
    <spatial name="s56" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v92_centre"/>
      <site site="v93_centre"/>
    </spatial>
    <spatial name="s57" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v128_centre"/>
      <site site="v129_centre"/>
    </spatial>
    <spatial name="s58" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v27_centre"/>
      <site site="v28_centre"/>
    </spatial>
    <spatial name="s59" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v63_centre"/>
      <site site="v64_centre"/>
    </spatial>
    <spatial name="s60" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v99_centre"/>
      <site site="v100_centre"/>
    </spatial>
    <spatial name="s61" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v33_centre"/>
      <site site="v34_centre"/>
    </spatial>
    <spatial name="s62" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v69_centre"/>
      <site site="v70_centre"/>
    </spatial>
    <spatial name="s63" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v105_centre"/>
      <site site="v106_centre"/>
    </spatial>
    <spatial name="s64" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v39_centre"/>
      <site site="v40_centre"/>
    </spatial>
    <spatial name="s65" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v75_centre"/>
      <site site="v76_centre"/>
    </spatial>
    <spatial name="s66" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v111_centre"/>
      <site site="v112_centre"/>
    </spatial>
    <spatial name="s67" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v45_centre"/>
      <site site="v46_centre"/>
    </spatial>
    <spatial name="s68" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v81_centre"/>
      <site site="v82_centre"/>
    </spatial>
    <spatial name="s69" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v117_centre"/>
      <site site="v118_centre"/>
    </spatial>
    <spatial name="s70" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v51_centre"/>
      <site site="v52_centre"/>
    </spatial>
    <spatial name="s71" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v87_centre"/>
      <site site="v88_centre"/>
    </spatial>
    <spatial name="s72" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v123_centre"/>
      <site site="v124_centre"/>
    </spatial>
    <spatial name="s73" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v57_centre"/>
      <site site="v58_centre"/>
    </spatial>
    <spatial name="s74" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v93_centre"/>
      <site site="v94_centre"/>
    </spatial>
    <spatial name="s75" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v129_centre"/>
      <site site="v130_centre"/>
    </spatial>
    <spatial name="s76" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v0_centre"/>
      <site site="v1_centre"/>
    </spatial>
    <spatial name="s77" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v12_centre"/>
      <site site="v13_centre"/>
    </spatial>
    <spatial name="s78" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v28_centre"/>
      <site site="v29_centre"/>
    </spatial>
    <spatial name="s79" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v64_centre"/>
      <site site="v65_centre"/>
    </spatial>
    <spatial name="s80" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v100_centre"/>
      <site site="v101_centre"/>
    </spatial>
    <spatial name="s81" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v2_centre"/>
      <site site="v3_centre"/>
    </spatial>
    <spatial name="s82" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v14_centre"/>
      <site site="v15_centre"/>
    </spatial>
    <spatial name="s83" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v34_centre"/>
      <site site="v35_centre"/>
    </spatial>
    <spatial name="s84" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v70_centre"/>
      <site site="v71_centre"/>
    </spatial>
    <spatial name="s85" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v106_centre"/>
      <site site="v107_centre"/>
    </spatial>
    <spatial name="s86" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v40_centre"/>
      <site site="v41_centre"/>
    </spatial>
    <spatial name="s87" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v76_centre"/>
      <site site="v77_centre"/>
    </spatial>
    <spatial name="s88" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v112_centre"/>
      <site site="v113_centre"/>
    </spatial>
    <spatial name="s89" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v46_centre"/>
      <site site="v47_centre"/>
    </spatial>
    <spatial name="s90" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v82_centre"/>
      <site site="v83_centre"/>
    </spatial>
    <spatial name="s91" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v118_centre"/>
      <site site="v119_centre"/>
    </spatial>
    <spatial name="s92" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v6_centre"/>
      <site site="v7_centre"/>
    </spatial>
    <spatial name="s93" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v18_centre"/>
      <site site="v19_centre"/>
    </spatial>
    <spatial name="s94" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v52_centre"/>
      <site site="v53_centre"/>
    </spatial>
    <spatial name="s95" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v88_centre"/>
      <site site="v89_centre"/>
    </spatial>
    <spatial name="s96" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v124_centre"/>
      <site site="v125_centre"/>
    </spatial>
    <spatial name="s97" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v10_centre"/>
      <site site="v11_centre"/>
    </spatial>
    <spatial name="s98" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v22_centre"/>
      <site site="v23_centre"/>
    </spatial>
    <spatial name="s99" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v58_centre"/>
      <site site="v59_centre"/>
    </spatial>
    <spatial name="s100" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v94_centre"/>
      <site site="v95_centre"/>
    </spatial>
    <spatial name="s101" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v130_centre"/>
      <site site="v131_centre"/>
    </spatial>
    <spatial name="s102" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v24_centre"/>
      <site site="v30_centre"/>
    </spatial>
    <spatial name="s103" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v60_centre"/>
      <site site="v66_centre"/>
    </spatial>
    <spatial name="s104" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v96_centre"/>
      <site site="v102_centre"/>
    </spatial>
    <spatial name="s105" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v30_centre"/>
      <site site="v36_centre"/>
    </spatial>
    <spatial name="s106" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v66_centre"/>
      <site site="v72_centre"/>
    </spatial>
    <spatial name="s107" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v102_centre"/>
      <site site="v108_centre"/>
    </spatial>
    <spatial name="s108" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v36_centre"/>
      <site site="v42_centre"/>
    </spatial>
    <spatial name="s109" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v72_centre"/>
      <site site="v78_centre"/>
    </spatial>
    <spatial name="s110" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v108_centre"/>
      <site site="v114_centre"/>
    </spatial>
    <spatial name="s111" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v42_centre"/>
      <site site="v48_centre"/>
    </spatial>
    <spatial name="s112" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v78_centre"/>
      <site site="v84_centre"/>
    </spatial>
    <spatial name="s113" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v114_centre"/>
      <site site="v120_centre"/>
    </spatial>
    <spatial name="s114" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v4_centre"/>
      <site site="v8_centre"/>
    </spatial>
    <spatial name="s115" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v16_centre"/>
      <site site="v20_centre"/>
    </spatial>
    <spatial name="s116" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v48_centre"/>
      <site site="v54_centre"/>
    </spatial>
    <spatial name="s117" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v84_centre"/>
      <site site="v90_centre"/>
    </spatial>
    <spatial name="s118" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v120_centre"/>
      <site site="v126_centre"/>
    </spatial>
    <spatial name="s119" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v25_centre"/>
      <site site="v31_centre"/>
    </spatial>
    <spatial name="s120" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v61_centre"/>
      <site site="v67_centre"/>
    </spatial>
    <spatial name="s121" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v97_centre"/>
      <site site="v103_centre"/>
    </spatial>
    <spatial name="s122" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v31_centre"/>
      <site site="v37_centre"/>
    </spatial>
    <spatial name="s123" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v67_centre"/>
      <site site="v73_centre"/>
    </spatial>
    <spatial name="s124" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v103_centre"/>
      <site site="v109_centre"/>
    </spatial>
    <spatial name="s125" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v37_centre"/>
      <site site="v43_centre"/>
    </spatial>
    <spatial name="s126" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v73_centre"/>
      <site site="v79_centre"/>
    </spatial>
    <spatial name="s127" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v109_centre"/>
      <site site="v115_centre"/>
    </spatial>
    <spatial name="s128" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v43_centre"/>
      <site site="v49_centre"/>
    </spatial>
    <spatial name="s129" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v79_centre"/>
      <site site="v85_centre"/>
    </spatial>
    <spatial name="s130" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v115_centre"/>
      <site site="v121_centre"/>
    </spatial>
    <spatial name="s131" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v5_centre"/>
      <site site="v9_centre"/>
    </spatial>
    <spatial name="s132" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v17_centre"/>
      <site site="v21_centre"/>
    </spatial>
    <spatial name="s133" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v49_centre"/>
      <site site="v55_centre"/>
    </spatial>
    <spatial name="s134" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v85_centre"/>
      <site site="v91_centre"/>
    </spatial>
    <spatial name="s135" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v121_centre"/>
      <site site="v127_centre"/>
    </spatial>
    <spatial name="s136" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v26_centre"/>
      <site site="v32_centre"/>
    </spatial>
    <spatial name="s137" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v62_centre"/>
      <site site="v68_centre"/>
    </spatial>
    <spatial name="s138" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v98_centre"/>
      <site site="v104_centre"/>
    </spatial>
    <spatial name="s139" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v32_centre"/>
      <site site="v38_centre"/>
    </spatial>
    <spatial name="s140" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v68_centre"/>
      <site site="v74_centre"/>
    </spatial>
    <spatial name="s141" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v104_centre"/>
      <site site="v110_centre"/>
    </spatial>
    <spatial name="s142" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v38_centre"/>
      <site site="v44_centre"/>
    </spatial>
    <spatial name="s143" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v74_centre"/>
      <site site="v80_centre"/>
    </spatial>
    <spatial name="s144" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v110_centre"/>
      <site site="v116_centre"/>
    </spatial>
    <spatial name="s145" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v44_centre"/>
      <site site="v50_centre"/>
    </spatial>
    <spatial name="s146" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v80_centre"/>
      <site site="v86_centre"/>
    </spatial>
    <spatial name="s147" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v116_centre"/>
      <site site="v122_centre"/>
    </spatial>
    <spatial name="s148" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v50_centre"/>
      <site site="v56_centre"/>
    </spatial>
    <spatial name="s149" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v86_centre"/>
      <site site="v92_centre"/>
    </spatial>
    <spatial name="s150" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v122_centre"/>
      <site site="v128_centre"/>
    </spatial>
    <spatial name="s151" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v27_centre"/>
      <site site="v33_centre"/>
    </spatial>
    <spatial name="s152" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v63_centre"/>
      <site site="v69_centre"/>
    </spatial>
    <spatial name="s153" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v99_centre"/>
      <site site="v105_centre"/>
    </spatial>
    <spatial name="s154" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v33_centre"/>
      <site site="v39_centre"/>
    </spatial>
    <spatial name="s155" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v69_centre"/>
      <site site="v75_centre"/>
    </spatial>
    <spatial name="s156" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v105_centre"/>
      <site site="v111_centre"/>
    </spatial>
    <spatial name="s157" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v39_centre"/>
      <site site="v45_centre"/>
    </spatial>
    <spatial name="s158" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v75_centre"/>
      <site site="v81_centre"/>
    </spatial>
    <spatial name="s159" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v111_centre"/>
      <site site="v117_centre"/>
    </spatial>
    <spatial name="s160" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v45_centre"/>
      <site site="v51_centre"/>
    </spatial>
    <spatial name="s161" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v81_centre"/>
      <site site="v87_centre"/>
    </spatial>
    <spatial name="s162" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v117_centre"/>
      <site site="v123_centre"/>
    </spatial>
    <spatial name="s163" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v51_centre"/>
      <site site="v57_centre"/>
    </spatial>
    <spatial name="s164" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v87_centre"/>
      <site site="v93_centre"/>
    </spatial>
    <spatial name="s165" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v123_centre"/>
      <site site="v129_centre"/>
    </spatial>
    <spatial name="s166" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v0_centre"/>
      <site site="v2_centre"/>
    </spatial>
    <spatial name="s167" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v12_centre"/>
      <site site="v14_centre"/>
    </spatial>
    <spatial name="s168" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v28_centre"/>
      <site site="v34_centre"/>
    </spatial>
    <spatial name="s169" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v64_centre"/>
      <site site="v70_centre"/>
    </spatial>
    <spatial name="s170" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v100_centre"/>
      <site site="v106_centre"/>
    </spatial>
    <spatial name="s171" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v34_centre"/>
      <site site="v40_centre"/>
    </spatial>
    <spatial name="s172" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v70_centre"/>
      <site site="v76_centre"/>
    </spatial>
    <spatial name="s173" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v106_centre"/>
      <site site="v112_centre"/>
    </spatial>
    <spatial name="s174" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v40_centre"/>
      <site site="v46_centre"/>
    </spatial>
    <spatial name="s175" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v76_centre"/>
      <site site="v82_centre"/>
    </spatial>
    <spatial name="s176" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v112_centre"/>
      <site site="v118_centre"/>
    </spatial>
    <spatial name="s177" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v46_centre"/>
      <site site="v52_centre"/>
    </spatial>
    <spatial name="s178" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v82_centre"/>
      <site site="v88_centre"/>
    </spatial>
    <spatial name="s179" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v118_centre"/>
      <site site="v124_centre"/>
    </spatial>
    <spatial name="s180" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v6_centre"/>
      <site site="v10_centre"/>
    </spatial>
    <spatial name="s181" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v18_centre"/>
      <site site="v22_centre"/>
    </spatial>
    <spatial name="s182" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v52_centre"/>
      <site site="v58_centre"/>
    </spatial>
    <spatial name="s183" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v88_centre"/>
      <site site="v94_centre"/>
    </spatial>
    <spatial name="s184" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v124_centre"/>
      <site site="v130_centre"/>
    </spatial>
    <spatial name="s185" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v1_centre"/>
      <site site="v3_centre"/>
    </spatial>
    <spatial name="s186" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v13_centre"/>
      <site site="v15_centre"/>
    </spatial>
    <spatial name="s187" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v29_centre"/>
      <site site="v35_centre"/>
    </spatial>
    <spatial name="s188" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v65_centre"/>
      <site site="v71_centre"/>
    </spatial>
    <spatial name="s189" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v101_centre"/>
      <site site="v107_centre"/>
    </spatial>
    <spatial name="s190" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v35_centre"/>
      <site site="v41_centre"/>
    </spatial>
    <spatial name="s191" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v71_centre"/>
      <site site="v77_centre"/>
    </spatial>
    <spatial name="s192" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v107_centre"/>
      <site site="v113_centre"/>
    </spatial>
    <spatial name="s193" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v41_centre"/>
      <site site="v47_centre"/>
    </spatial>
    <spatial name="s194" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v77_centre"/>
      <site site="v83_centre"/>
    </spatial>
    <spatial name="s195" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v113_centre"/>
      <site site="v119_centre"/>
    </spatial>
    <spatial name="s196" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v47_centre"/>
      <site site="v53_centre"/>
    </spatial>
    <spatial name="s197" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v83_centre"/>
      <site site="v89_centre"/>
    </spatial>
    <spatial name="s198" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v119_centre"/>
      <site site="v125_centre"/>
    </spatial>
    <spatial name="s199" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v7_centre"/>
      <site site="v11_centre"/>
    </spatial>
    <spatial name="s200" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v19_centre"/>
      <site site="v23_centre"/>
    </spatial>
    <spatial name="s201" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v53_centre"/>
      <site site="v59_centre"/>
    </spatial>
    <spatial name="s202" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v89_centre"/>
      <site site="v95_centre"/>
    </spatial>
    <spatial name="s203" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v125_centre"/>
      <site site="v131_centre"/>
    </spatial>
    <spatial name="s204" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v24_centre"/>
      <site site="v60_centre"/>
    </spatial>
    <spatial name="s205" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v60_centre"/>
      <site site="v96_centre"/>
    </spatial>
    <spatial name="s206" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v30_centre"/>
      <site site="v66_centre"/>
    </spatial>
    <spatial name="s207" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v66_centre"/>
      <site site="v102_centre"/>
    </spatial>
    <spatial name="s208" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v36_centre"/>
      <site site="v72_centre"/>
    </spatial>
    <spatial name="s209" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v72_centre"/>
      <site site="v108_centre"/>
    </spatial>
    <spatial name="s210" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v42_centre"/>
      <site site="v78_centre"/>
    </spatial>
    <spatial name="s211" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v78_centre"/>
      <site site="v114_centre"/>
    </spatial>
    <spatial name="s212" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v4_centre"/>
      <site site="v16_centre"/>
    </spatial>
    <spatial name="s213" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v16_centre"/>
      <site site="v48_centre"/>
    </spatial>
    <spatial name="s214" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v48_centre"/>
      <site site="v84_centre"/>
    </spatial>
    <spatial name="s215" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v84_centre"/>
      <site site="v120_centre"/>
    </spatial>
    <spatial name="s216" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v8_centre"/>
      <site site="v20_centre"/>
    </spatial>
    <spatial name="s217" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v20_centre"/>
      <site site="v54_centre"/>
    </spatial>
    <spatial name="s218" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v54_centre"/>
      <site site="v90_centre"/>
    </spatial>
    <spatial name="s219" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v90_centre"/>
      <site site="v126_centre"/>
    </spatial>
    <spatial name="s220" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v25_centre"/>
      <site site="v61_centre"/>
    </spatial>
    <spatial name="s221" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v61_centre"/>
      <site site="v97_centre"/>
    </spatial>
    <spatial name="s222" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v31_centre"/>
      <site site="v67_centre"/>
    </spatial>
    <spatial name="s223" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v67_centre"/>
      <site site="v103_centre"/>
    </spatial>
    <spatial name="s224" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v37_centre"/>
      <site site="v73_centre"/>
    </spatial>
    <spatial name="s225" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v73_centre"/>
      <site site="v109_centre"/>
    </spatial>
    <spatial name="s226" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v43_centre"/>
      <site site="v79_centre"/>
    </spatial>
    <spatial name="s227" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v79_centre"/>
      <site site="v115_centre"/>
    </spatial>
    <spatial name="s228" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v5_centre"/>
      <site site="v17_centre"/>
    </spatial>
    <spatial name="s229" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v17_centre"/>
      <site site="v49_centre"/>
    </spatial>
    <spatial name="s230" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v49_centre"/>
      <site site="v85_centre"/>
    </spatial>
    <spatial name="s231" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v85_centre"/>
      <site site="v121_centre"/>
    </spatial>
    <spatial name="s232" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v9_centre"/>
      <site site="v21_centre"/>
    </spatial>
    <spatial name="s233" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v21_centre"/>
      <site site="v55_centre"/>
    </spatial>
    <spatial name="s234" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v55_centre"/>
      <site site="v91_centre"/>
    </spatial>
    <spatial name="s235" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v91_centre"/>
      <site site="v127_centre"/>
    </spatial>
    <spatial name="s236" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v26_centre"/>
      <site site="v62_centre"/>
    </spatial>
    <spatial name="s237" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v62_centre"/>
      <site site="v98_centre"/>
    </spatial>
    <spatial name="s238" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v32_centre"/>
      <site site="v68_centre"/>
    </spatial>
    <spatial name="s239" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v68_centre"/>
      <site site="v104_centre"/>
    </spatial>
    <spatial name="s240" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v38_centre"/>
      <site site="v74_centre"/>
    </spatial>
    <spatial name="s241" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v74_centre"/>
      <site site="v110_centre"/>
    </spatial>
    <spatial name="s242" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v44_centre"/>
      <site site="v80_centre"/>
    </spatial>
    <spatial name="s243" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v80_centre"/>
      <site site="v116_centre"/>
    </spatial>
    <spatial name="s244" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v50_centre"/>
      <site site="v86_centre"/>
    </spatial>
    <spatial name="s245" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v86_centre"/>
      <site site="v122_centre"/>
    </spatial>
    <spatial name="s246" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v56_centre"/>
      <site site="v92_centre"/>
    </spatial>
    <spatial name="s247" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v92_centre"/>
      <site site="v128_centre"/>
    </spatial>
    <spatial name="s248" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v27_centre"/>
      <site site="v63_centre"/>
    </spatial>
    <spatial name="s249" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v63_centre"/>
      <site site="v99_centre"/>
    </spatial>
    <spatial name="s250" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v33_centre"/>
      <site site="v69_centre"/>
    </spatial>
    <spatial name="s251" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v69_centre"/>
      <site site="v105_centre"/>
    </spatial>
    <spatial name="s252" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v39_centre"/>
      <site site="v75_centre"/>
    </spatial>
    <spatial name="s253" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v75_centre"/>
      <site site="v111_centre"/>
    </spatial>
    <spatial name="s254" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v45_centre"/>
      <site site="v81_centre"/>
    </spatial>
    <spatial name="s255" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v81_centre"/>
      <site site="v117_centre"/>
    </spatial>
    <spatial name="s256" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v51_centre"/>
      <site site="v87_centre"/>
    </spatial>
    <spatial name="s257" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v87_centre"/>
      <site site="v123_centre"/>
    </spatial>
    <spatial name="s258" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v57_centre"/>
      <site site="v93_centre"/>
    </spatial>
    <spatial name="s259" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v93_centre"/>
      <site site="v129_centre"/>
    </spatial>
    <spatial name="s260" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v0_centre"/>
      <site site="v12_centre"/>
    </spatial>
    <spatial name="s261" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v12_centre"/>
      <site site="v28_centre"/>
    </spatial>
    <spatial name="s262" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v28_centre"/>
      <site site="v64_centre"/>
    </spatial>
    <spatial name="s263" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v64_centre"/>
      <site site="v100_centre"/>
    </spatial>
    <spatial name="s264" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v2_centre"/>
      <site site="v14_centre"/>
    </spatial>
    <spatial name="s265" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v14_centre"/>
      <site site="v34_centre"/>
    </spatial>
    <spatial name="s266" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v34_centre"/>
      <site site="v70_centre"/>
    </spatial>
    <spatial name="s267" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v70_centre"/>
      <site site="v106_centre"/>
    </spatial>
    <spatial name="s268" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v40_centre"/>
      <site site="v76_centre"/>
    </spatial>
    <spatial name="s269" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v76_centre"/>
      <site site="v112_centre"/>
    </spatial>
    <spatial name="s270" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v46_centre"/>
      <site site="v82_centre"/>
    </spatial>
    <spatial name="s271" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v82_centre"/>
      <site site="v118_centre"/>
    </spatial>
    <spatial name="s272" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v6_centre"/>
      <site site="v18_centre"/>
    </spatial>
    <spatial name="s273" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v18_centre"/>
      <site site="v52_centre"/>
    </spatial>
    <spatial name="s274" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v52_centre"/>
      <site site="v88_centre"/>
    </spatial>
    <spatial name="s275" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v88_centre"/>
      <site site="v124_centre"/>
    </spatial>
    <spatial name="s276" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v10_centre"/>
      <site site="v22_centre"/>
    </spatial>
    <spatial name="s277" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v22_centre"/>
      <site site="v58_centre"/>
    </spatial>
    <spatial name="s278" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v58_centre"/>
      <site site="v94_centre"/>
    </spatial>
    <spatial name="s279" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v94_centre"/>
      <site site="v130_centre"/>
    </spatial>
    <spatial name="s280" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v1_centre"/>
      <site site="v13_centre"/>
    </spatial>
    <spatial name="s281" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v13_centre"/>
      <site site="v29_centre"/>
    </spatial>
    <spatial name="s282" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v29_centre"/>
      <site site="v65_centre"/>
    </spatial>
    <spatial name="s283" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v65_centre"/>
      <site site="v101_centre"/>
    </spatial>
    <spatial name="s284" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v3_centre"/>
      <site site="v15_centre"/>
    </spatial>
    <spatial name="s285" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v15_centre"/>
      <site site="v35_centre"/>
    </spatial>
    <spatial name="s286" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v35_centre"/>
      <site site="v71_centre"/>
    </spatial>
    <spatial name="s287" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v71_centre"/>
      <site site="v107_centre"/>
    </spatial>
    <spatial name="s288" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v41_centre"/>
      <site site="v77_centre"/>
    </spatial>
    <spatial name="s289" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v77_centre"/>
      <site site="v113_centre"/>
    </spatial>
    <spatial name="s290" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v47_centre"/>
      <site site="v83_centre"/>
    </spatial>
    <spatial name="s291" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v83_centre"/>
      <site site="v119_centre"/>
    </spatial>
    <spatial name="s292" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v7_centre"/>
      <site site="v19_centre"/>
    </spatial>
    <spatial name="s293" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v19_centre"/>
      <site site="v53_centre"/>
    </spatial>
    <spatial name="s294" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v53_centre"/>
      <site site="v89_centre"/>
    </spatial>
    <spatial name="s295" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v89_centre"/>
      <site site="v125_centre"/>
    </spatial>
    <spatial name="s296" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v11_centre"/>
      <site site="v23_centre"/>
    </spatial>
    <spatial name="s297" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v23_centre"/>
      <site site="v59_centre"/>
    </spatial>
    <spatial name="s298" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v59_centre"/>
      <site site="v95_centre"/>
    </spatial>
    <spatial name="s299" stiffness="100000" damping="223.607" springlength="0.01">
      <site site="v95_centre"/>
      <site site="v131_centre"/>
    </spatial>
    <spatial name="s300" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v24_centre"/>
      <site site="v31_centre"/>
    </spatial>
    <spatial name="s301" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v60_centre"/>
      <site site="v67_centre"/>
    </spatial>
    <spatial name="s302" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v96_centre"/>
      <site site="v103_centre"/>
    </spatial>
    <spatial name="s303" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v30_centre"/>
      <site site="v37_centre"/>
    </spatial>
    <spatial name="s304" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v66_centre"/>
      <site site="v73_centre"/>
    </spatial>
    <spatial name="s305" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v102_centre"/>
      <site site="v109_centre"/>
    </spatial>
    <spatial name="s306" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v36_centre"/>
      <site site="v43_centre"/>
    </spatial>
    <spatial name="s307" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v72_centre"/>
      <site site="v79_centre"/>
    </spatial>
    <spatial name="s308" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v108_centre"/>
      <site site="v115_centre"/>
    </spatial>
    <spatial name="s309" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v42_centre"/>
      <site site="v49_centre"/>
    </spatial>
    <spatial name="s310" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v78_centre"/>
      <site site="v85_centre"/>
    </spatial>
    <spatial name="s311" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v114_centre"/>
      <site site="v121_centre"/>
    </spatial>
    <spatial name="s312" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v4_centre"/>
      <site site="v9_centre"/>
    </spatial>
    <spatial name="s313" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v16_centre"/>
      <site site="v21_centre"/>
    </spatial>
    <spatial name="s314" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v48_centre"/>
      <site site="v55_centre"/>
    </spatial>
    <spatial name="s315" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v84_centre"/>
      <site site="v91_centre"/>
    </spatial>
    <spatial name="s316" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v120_centre"/>
      <site site="v127_centre"/>
    </spatial>
    <spatial name="s317" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v25_centre"/>
      <site site="v32_centre"/>
    </spatial>
    <spatial name="s318" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v61_centre"/>
      <site site="v68_centre"/>
    </spatial>
    <spatial name="s319" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v97_centre"/>
      <site site="v104_centre"/>
    </spatial>
    <spatial name="s320" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v31_centre"/>
      <site site="v38_centre"/>
    </spatial>
    <spatial name="s321" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v67_centre"/>
      <site site="v74_centre"/>
    </spatial>
    <spatial name="s322" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v103_centre"/>
      <site site="v110_centre"/>
    </spatial>
    <spatial name="s323" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v37_centre"/>
      <site site="v44_centre"/>
    </spatial>
    <spatial name="s324" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v73_centre"/>
      <site site="v80_centre"/>
    </spatial>
    <spatial name="s325" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v109_centre"/>
      <site site="v116_centre"/>
    </spatial>
    <spatial name="s326" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v43_centre"/>
      <site site="v50_centre"/>
    </spatial>
    <spatial name="s327" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v79_centre"/>
      <site site="v86_centre"/>
    </spatial>
    <spatial name="s328" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v115_centre"/>
      <site site="v122_centre"/>
    </spatial>
    <spatial name="s329" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v49_centre"/>
      <site site="v56_centre"/>
    </spatial>
    <spatial name="s330" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v85_centre"/>
      <site site="v92_centre"/>
    </spatial>
    <spatial name="s331" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v121_centre"/>
      <site site="v128_centre"/>
    </spatial>
    <spatial name="s332" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v26_centre"/>
      <site site="v33_centre"/>
    </spatial>
    <spatial name="s333" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v62_centre"/>
      <site site="v69_centre"/>
    </spatial>
    <spatial name="s334" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v98_centre"/>
      <site site="v105_centre"/>
    </spatial>
    <spatial name="s335" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v32_centre"/>
      <site site="v39_centre"/>
    </spatial>
    <spatial name="s336" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v68_centre"/>
      <site site="v75_centre"/>
    </spatial>
    <spatial name="s337" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v104_centre"/>
      <site site="v111_centre"/>
    </spatial>
    <spatial name="s338" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v38_centre"/>
      <site site="v45_centre"/>
    </spatial>
    <spatial name="s339" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v74_centre"/>
      <site site="v81_centre"/>
    </spatial>
    <spatial name="s340" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v110_centre"/>
      <site site="v117_centre"/>
    </spatial>
    <spatial name="s341" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v44_centre"/>
      <site site="v51_centre"/>
    </spatial>
    <spatial name="s342" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v80_centre"/>
      <site site="v87_centre"/>
    </spatial>
    <spatial name="s343" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v116_centre"/>
      <site site="v123_centre"/>
    </spatial>
    <spatial name="s344" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v50_centre"/>
      <site site="v57_centre"/>
    </spatial>
    <spatial name="s345" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v86_centre"/>
      <site site="v93_centre"/>
    </spatial>
    <spatial name="s346" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v122_centre"/>
      <site site="v129_centre"/>
    </spatial>
    <spatial name="s347" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v27_centre"/>
      <site site="v34_centre"/>
    </spatial>
    <spatial name="s348" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v63_centre"/>
      <site site="v70_centre"/>
    </spatial>
    <spatial name="s349" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v99_centre"/>
      <site site="v106_centre"/>
    </spatial>
    <spatial name="s350" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v33_centre"/>
      <site site="v40_centre"/>
    </spatial>
    <spatial name="s351" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v69_centre"/>
      <site site="v76_centre"/>
    </spatial>
    <spatial name="s352" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v105_centre"/>
      <site site="v112_centre"/>
    </spatial>
    <spatial name="s353" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v39_centre"/>
      <site site="v46_centre"/>
    </spatial>
    <spatial name="s354" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v75_centre"/>
      <site site="v82_centre"/>
    </spatial>
    <spatial name="s355" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v111_centre"/>
      <site site="v118_centre"/>
    </spatial>
    <spatial name="s356" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v45_centre"/>
      <site site="v52_centre"/>
    </spatial>
    <spatial name="s357" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v81_centre"/>
      <site site="v88_centre"/>
    </spatial>
    <spatial name="s358" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v117_centre"/>
      <site site="v124_centre"/>
    </spatial>
    <spatial name="s359" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v51_centre"/>
      <site site="v58_centre"/>
    </spatial>
    <spatial name="s360" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v87_centre"/>
      <site site="v94_centre"/>
    </spatial>
    <spatial name="s361" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v123_centre"/>
      <site site="v130_centre"/>
    </spatial>
    <spatial name="s362" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v0_centre"/>
      <site site="v3_centre"/>
    </spatial>
    <spatial name="s363" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v12_centre"/>
      <site site="v15_centre"/>
    </spatial>
    <spatial name="s364" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v28_centre"/>
      <site site="v35_centre"/>
    </spatial>
    <spatial name="s365" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v64_centre"/>
      <site site="v71_centre"/>
    </spatial>
    <spatial name="s366" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v100_centre"/>
      <site site="v107_centre"/>
    </spatial>
    <spatial name="s367" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v34_centre"/>
      <site site="v41_centre"/>
    </spatial>
    <spatial name="s368" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v70_centre"/>
      <site site="v77_centre"/>
    </spatial>
    <spatial name="s369" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v106_centre"/>
      <site site="v113_centre"/>
    </spatial>
    <spatial name="s370" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v40_centre"/>
      <site site="v47_centre"/>
    </spatial>
    <spatial name="s371" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v76_centre"/>
      <site site="v83_centre"/>
    </spatial>
    <spatial name="s372" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v112_centre"/>
      <site site="v119_centre"/>
    </spatial>
    <spatial name="s373" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v46_centre"/>
      <site site="v53_centre"/>
    </spatial>
    <spatial name="s374" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v82_centre"/>
      <site site="v89_centre"/>
    </spatial>
    <spatial name="s375" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v118_centre"/>
      <site site="v125_centre"/>
    </spatial>
    <spatial name="s376" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v6_centre"/>
      <site site="v11_centre"/>
    </spatial>
    <spatial name="s377" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v18_centre"/>
      <site site="v23_centre"/>
    </spatial>
    <spatial name="s378" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v52_centre"/>
      <site site="v59_centre"/>
    </spatial>
    <spatial name="s379" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v88_centre"/>
      <site site="v95_centre"/>
    </spatial>
    <spatial name="s380" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v124_centre"/>
      <site site="v131_centre"/>
    </spatial>
    <spatial name="s381" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v25_centre"/>
      <site site="v30_centre"/>
    </spatial>
    <spatial name="s382" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v61_centre"/>
      <site site="v66_centre"/>
    </spatial>
    <spatial name="s383" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v97_centre"/>
      <site site="v102_centre"/>
    </spatial>
    <spatial name="s384" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v31_centre"/>
      <site site="v36_centre"/>
    </spatial>
    <spatial name="s385" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v67_centre"/>
      <site site="v72_centre"/>
    </spatial>
    <spatial name="s386" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v103_centre"/>
      <site site="v108_centre"/>
    </spatial>
    <spatial name="s387" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v37_centre"/>
      <site site="v42_centre"/>
    </spatial>
    <spatial name="s388" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v73_centre"/>
      <site site="v78_centre"/>
    </spatial>
    <spatial name="s389" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v109_centre"/>
      <site site="v114_centre"/>
    </spatial>
    <spatial name="s390" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v43_centre"/>
      <site site="v48_centre"/>
    </spatial>
    <spatial name="s391" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v79_centre"/>
      <site site="v84_centre"/>
    </spatial>
    <spatial name="s392" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v115_centre"/>
      <site site="v120_centre"/>
    </spatial>
    <spatial name="s393" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v5_centre"/>
      <site site="v8_centre"/>
    </spatial>
    <spatial name="s394" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v17_centre"/>
      <site site="v20_centre"/>
    </spatial>
    <spatial name="s395" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v49_centre"/>
      <site site="v54_centre"/>
    </spatial>
    <spatial name="s396" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v85_centre"/>
      <site site="v90_centre"/>
    </spatial>
    <spatial name="s397" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v121_centre"/>
      <site site="v126_centre"/>
    </spatial>
    <spatial name="s398" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v26_centre"/>
      <site site="v31_centre"/>
    </spatial>
    <spatial name="s399" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v62_centre"/>
      <site site="v67_centre"/>
    </spatial>
    <spatial name="s400" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v98_centre"/>
      <site site="v103_centre"/>
    </spatial>
    <spatial name="s401" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v32_centre"/>
      <site site="v37_centre"/>
    </spatial>
    <spatial name="s402" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v68_centre"/>
      <site site="v73_centre"/>
    </spatial>
    <spatial name="s403" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v104_centre"/>
      <site site="v109_centre"/>
    </spatial>
    <spatial name="s404" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v38_centre"/>
      <site site="v43_centre"/>
    </spatial>
    <spatial name="s405" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v74_centre"/>
      <site site="v79_centre"/>
    </spatial>
    <spatial name="s406" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v110_centre"/>
      <site site="v115_centre"/>
    </spatial>
    <spatial name="s407" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v44_centre"/>
      <site site="v49_centre"/>
    </spatial>
    <spatial name="s408" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v80_centre"/>
      <site site="v85_centre"/>
    </spatial>
    <spatial name="s409" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v116_centre"/>
      <site site="v121_centre"/>
    </spatial>
    <spatial name="s410" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v50_centre"/>
      <site site="v55_centre"/>
    </spatial>
    <spatial name="s411" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v86_centre"/>
      <site site="v91_centre"/>
    </spatial>
    <spatial name="s412" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v122_centre"/>
      <site site="v127_centre"/>
    </spatial>
    <spatial name="s413" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v27_centre"/>
      <site site="v32_centre"/>
    </spatial>
    <spatial name="s414" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v63_centre"/>
      <site site="v68_centre"/>
    </spatial>
    <spatial name="s415" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v99_centre"/>
      <site site="v104_centre"/>
    </spatial>
    <spatial name="s416" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v33_centre"/>
      <site site="v38_centre"/>
    </spatial>
    <spatial name="s417" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v69_centre"/>
      <site site="v74_centre"/>
    </spatial>
    <spatial name="s418" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v105_centre"/>
      <site site="v110_centre"/>
    </spatial>
    <spatial name="s419" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v39_centre"/>
      <site site="v44_centre"/>
    </spatial>
    <spatial name="s420" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v75_centre"/>
      <site site="v80_centre"/>
    </spatial>
    <spatial name="s421" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v111_centre"/>
      <site site="v116_centre"/>
    </spatial>
    <spatial name="s422" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v45_centre"/>
      <site site="v50_centre"/>
    </spatial>
    <spatial name="s423" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v81_centre"/>
      <site site="v86_centre"/>
    </spatial>
    <spatial name="s424" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v117_centre"/>
      <site site="v122_centre"/>
    </spatial>
    <spatial name="s425" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v51_centre"/>
      <site site="v56_centre"/>
    </spatial>
    <spatial name="s426" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v87_centre"/>
      <site site="v92_centre"/>
    </spatial>
    <spatial name="s427" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v123_centre"/>
      <site site="v128_centre"/>
    </spatial>
    <spatial name="s428" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v28_centre"/>
      <site site="v33_centre"/>
    </spatial>
    <spatial name="s429" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v64_centre"/>
      <site site="v69_centre"/>
    </spatial>
    <spatial name="s430" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v100_centre"/>
      <site site="v105_centre"/>
    </spatial>
    <spatial name="s431" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v34_centre"/>
      <site site="v39_centre"/>
    </spatial>
    <spatial name="s432" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v70_centre"/>
      <site site="v75_centre"/>
    </spatial>
    <spatial name="s433" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v106_centre"/>
      <site site="v111_centre"/>
    </spatial>
    <spatial name="s434" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v40_centre"/>
      <site site="v45_centre"/>
    </spatial>
    <spatial name="s435" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v76_centre"/>
      <site site="v81_centre"/>
    </spatial>
    <spatial name="s436" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v112_centre"/>
      <site site="v117_centre"/>
    </spatial>
    <spatial name="s437" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v46_centre"/>
      <site site="v51_centre"/>
    </spatial>
    <spatial name="s438" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v82_centre"/>
      <site site="v87_centre"/>
    </spatial>
    <spatial name="s439" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v118_centre"/>
      <site site="v123_centre"/>
    </spatial>
    <spatial name="s440" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v52_centre"/>
      <site site="v57_centre"/>
    </spatial>
    <spatial name="s441" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v88_centre"/>
      <site site="v93_centre"/>
    </spatial>
    <spatial name="s442" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v124_centre"/>
      <site site="v129_centre"/>
    </spatial>
    <spatial name="s443" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v1_centre"/>
      <site site="v2_centre"/>
    </spatial>
    <spatial name="s444" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v13_centre"/>
      <site site="v14_centre"/>
    </spatial>
    <spatial name="s445" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v29_centre"/>
      <site site="v34_centre"/>
    </spatial>
    <spatial name="s446" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v65_centre"/>
      <site site="v70_centre"/>
    </spatial>
    <spatial name="s447" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v101_centre"/>
      <site site="v106_centre"/>
    </spatial>
    <spatial name="s448" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v35_centre"/>
      <site site="v40_centre"/>
    </spatial>
    <spatial name="s449" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v71_centre"/>
      <site site="v76_centre"/>
    </spatial>
    <spatial name="s450" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v107_centre"/>
      <site site="v112_centre"/>
    </spatial>
    <spatial name="s451" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v41_centre"/>
      <site site="v46_centre"/>
    </spatial>
    <spatial name="s452" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v77_centre"/>
      <site site="v82_centre"/>
    </spatial>
    <spatial name="s453" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v113_centre"/>
      <site site="v118_centre"/>
    </spatial>
    <spatial name="s454" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v47_centre"/>
      <site site="v52_centre"/>
    </spatial>
    <spatial name="s455" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v83_centre"/>
      <site site="v88_centre"/>
    </spatial>
    <spatial name="s456" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v119_centre"/>
      <site site="v124_centre"/>
    </spatial>
    <spatial name="s457" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v7_centre"/>
      <site site="v10_centre"/>
    </spatial>
    <spatial name="s458" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v19_centre"/>
      <site site="v22_centre"/>
    </spatial>
    <spatial name="s459" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v53_centre"/>
      <site site="v58_centre"/>
    </spatial>
    <spatial name="s460" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v89_centre"/>
      <site site="v94_centre"/>
    </spatial>
    <spatial name="s461" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v125_centre"/>
      <site site="v130_centre"/>
    </spatial>
    <spatial name="s462" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v24_centre"/>
      <site site="v61_centre"/>
    </spatial>
    <spatial name="s463" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v60_centre"/>
      <site site="v97_centre"/>
    </spatial>
    <spatial name="s464" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v30_centre"/>
      <site site="v67_centre"/>
    </spatial>
    <spatial name="s465" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v66_centre"/>
      <site site="v103_centre"/>
    </spatial>
    <spatial name="s466" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v36_centre"/>
      <site site="v73_centre"/>
    </spatial>
    <spatial name="s467" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v72_centre"/>
      <site site="v109_centre"/>
    </spatial>
    <spatial name="s468" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v42_centre"/>
      <site site="v79_centre"/>
    </spatial>
    <spatial name="s469" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v78_centre"/>
      <site site="v115_centre"/>
    </spatial>
    <spatial name="s470" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v4_centre"/>
      <site site="v17_centre"/>
    </spatial>
    <spatial name="s471" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v16_centre"/>
      <site site="v49_centre"/>
    </spatial>
    <spatial name="s472" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v48_centre"/>
      <site site="v85_centre"/>
    </spatial>
    <spatial name="s473" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v84_centre"/>
      <site site="v121_centre"/>
    </spatial>
    <spatial name="s474" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v8_centre"/>
      <site site="v21_centre"/>
    </spatial>
    <spatial name="s475" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v20_centre"/>
      <site site="v55_centre"/>
    </spatial>
    <spatial name="s476" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v54_centre"/>
      <site site="v91_centre"/>
    </spatial>
    <spatial name="s477" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v90_centre"/>
      <site site="v127_centre"/>
    </spatial>
    <spatial name="s478" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v25_centre"/>
      <site site="v62_centre"/>
    </spatial>
    <spatial name="s479" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v61_centre"/>
      <site site="v98_centre"/>
    </spatial>
    <spatial name="s480" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v31_centre"/>
      <site site="v68_centre"/>
    </spatial>
    <spatial name="s481" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v67_centre"/>
      <site site="v104_centre"/>
    </spatial>
    <spatial name="s482" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v37_centre"/>
      <site site="v74_centre"/>
    </spatial>
    <spatial name="s483" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v73_centre"/>
      <site site="v110_centre"/>
    </spatial>
    <spatial name="s484" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v43_centre"/>
      <site site="v80_centre"/>
    </spatial>
    <spatial name="s485" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v79_centre"/>
      <site site="v116_centre"/>
    </spatial>
    <spatial name="s486" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v17_centre"/>
      <site site="v50_centre"/>
    </spatial>
    <spatial name="s487" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v49_centre"/>
      <site site="v86_centre"/>
    </spatial>
    <spatial name="s488" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v85_centre"/>
      <site site="v122_centre"/>
    </spatial>
    <spatial name="s489" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v21_centre"/>
      <site site="v56_centre"/>
    </spatial>
    <spatial name="s490" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v55_centre"/>
      <site site="v92_centre"/>
    </spatial>
    <spatial name="s491" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v91_centre"/>
      <site site="v128_centre"/>
    </spatial>
    <spatial name="s492" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v26_centre"/>
      <site site="v63_centre"/>
    </spatial>
    <spatial name="s493" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v62_centre"/>
      <site site="v99_centre"/>
    </spatial>
    <spatial name="s494" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v32_centre"/>
      <site site="v69_centre"/>
    </spatial>
    <spatial name="s495" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v68_centre"/>
      <site site="v105_centre"/>
    </spatial>
    <spatial name="s496" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v38_centre"/>
      <site site="v75_centre"/>
    </spatial>
    <spatial name="s497" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v74_centre"/>
      <site site="v111_centre"/>
    </spatial>
    <spatial name="s498" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v44_centre"/>
      <site site="v81_centre"/>
    </spatial>
    <spatial name="s499" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v80_centre"/>
      <site site="v117_centre"/>
    </spatial>
    <spatial name="s500" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v50_centre"/>
      <site site="v87_centre"/>
    </spatial>
    <spatial name="s501" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v86_centre"/>
      <site site="v123_centre"/>
    </spatial>
    <spatial name="s502" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v56_centre"/>
      <site site="v93_centre"/>
    </spatial>
    <spatial name="s503" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v92_centre"/>
      <site site="v129_centre"/>
    </spatial>
    <spatial name="s504" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v27_centre"/>
      <site site="v64_centre"/>
    </spatial>
    <spatial name="s505" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v63_centre"/>
      <site site="v100_centre"/>
    </spatial>
    <spatial name="s506" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v33_centre"/>
      <site site="v70_centre"/>
    </spatial>
    <spatial name="s507" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v69_centre"/>
      <site site="v106_centre"/>
    </spatial>
    <spatial name="s508" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v39_centre"/>
      <site site="v76_centre"/>
    </spatial>
    <spatial name="s509" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v75_centre"/>
      <site site="v112_centre"/>
    </spatial>
    <spatial name="s510" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v45_centre"/>
      <site site="v82_centre"/>
    </spatial>
    <spatial name="s511" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v81_centre"/>
      <site site="v118_centre"/>
    </spatial>
    <spatial name="s512" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v51_centre"/>
      <site site="v88_centre"/>
    </spatial>
    <spatial name="s513" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v87_centre"/>
      <site site="v124_centre"/>
    </spatial>
    <spatial name="s514" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v57_centre"/>
      <site site="v94_centre"/>
    </spatial>
    <spatial name="s515" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v93_centre"/>
      <site site="v130_centre"/>
    </spatial>
    <spatial name="s516" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v0_centre"/>
      <site site="v13_centre"/>
    </spatial>
    <spatial name="s517" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v12_centre"/>
      <site site="v29_centre"/>
    </spatial>
    <spatial name="s518" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v28_centre"/>
      <site site="v65_centre"/>
    </spatial>
    <spatial name="s519" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v64_centre"/>
      <site site="v101_centre"/>
    </spatial>
    <spatial name="s520" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v2_centre"/>
      <site site="v15_centre"/>
    </spatial>
    <spatial name="s521" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v14_centre"/>
      <site site="v35_centre"/>
    </spatial>
    <spatial name="s522" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v34_centre"/>
      <site site="v71_centre"/>
    </spatial>
    <spatial name="s523" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v70_centre"/>
      <site site="v107_centre"/>
    </spatial>
    <spatial name="s524" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v40_centre"/>
      <site site="v77_centre"/>
    </spatial>
    <spatial name="s525" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v76_centre"/>
      <site site="v113_centre"/>
    </spatial>
    <spatial name="s526" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v46_centre"/>
      <site site="v83_centre"/>
    </spatial>
    <spatial name="s527" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v82_centre"/>
      <site site="v119_centre"/>
    </spatial>
    <spatial name="s528" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v6_centre"/>
      <site site="v19_centre"/>
    </spatial>
    <spatial name="s529" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v18_centre"/>
      <site site="v53_centre"/>
    </spatial>
    <spatial name="s530" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v52_centre"/>
      <site site="v89_centre"/>
    </spatial>
    <spatial name="s531" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v88_centre"/>
      <site site="v125_centre"/>
    </spatial>
    <spatial name="s532" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v10_centre"/>
      <site site="v23_centre"/>
    </spatial>
    <spatial name="s533" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v22_centre"/>
      <site site="v59_centre"/>
    </spatial>
    <spatial name="s534" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v58_centre"/>
      <site site="v95_centre"/>
    </spatial>
    <spatial name="s535" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v94_centre"/>
      <site site="v131_centre"/>
    </spatial>
    <spatial name="s536" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v25_centre"/>
      <site site="v60_centre"/>
    </spatial>
    <spatial name="s537" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v61_centre"/>
      <site site="v96_centre"/>
    </spatial>
    <spatial name="s538" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v31_centre"/>
      <site site="v66_centre"/>
    </spatial>
    <spatial name="s539" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v67_centre"/>
      <site site="v102_centre"/>
    </spatial>
    <spatial name="s540" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v37_centre"/>
      <site site="v72_centre"/>
    </spatial>
    <spatial name="s541" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v73_centre"/>
      <site site="v108_centre"/>
    </spatial>
    <spatial name="s542" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v43_centre"/>
      <site site="v78_centre"/>
    </spatial>
    <spatial name="s543" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v79_centre"/>
      <site site="v114_centre"/>
    </spatial>
    <spatial name="s544" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v5_centre"/>
      <site site="v16_centre"/>
    </spatial>
    <spatial name="s545" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v17_centre"/>
      <site site="v48_centre"/>
    </spatial>
    <spatial name="s546" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v49_centre"/>
      <site site="v84_centre"/>
    </spatial>
    <spatial name="s547" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v85_centre"/>
      <site site="v120_centre"/>
    </spatial>
    <spatial name="s548" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v9_centre"/>
      <site site="v20_centre"/>
    </spatial>
    <spatial name="s549" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v21_centre"/>
      <site site="v54_centre"/>
    </spatial>
    <spatial name="s550" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v55_centre"/>
      <site site="v90_centre"/>
    </spatial>
    <spatial name="s551" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v91_centre"/>
      <site site="v126_centre"/>
    </spatial>
    <spatial name="s552" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v26_centre"/>
      <site site="v61_centre"/>
    </spatial>
    <spatial name="s553" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v62_centre"/>
      <site site="v97_centre"/>
    </spatial>
    <spatial name="s554" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v32_centre"/>
      <site site="v67_centre"/>
    </spatial>
    <spatial name="s555" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v68_centre"/>
      <site site="v103_centre"/>
    </spatial>
    <spatial name="s556" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v38_centre"/>
      <site site="v73_centre"/>
    </spatial>
    <spatial name="s557" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v74_centre"/>
      <site site="v109_centre"/>
    </spatial>
    <spatial name="s558" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v44_centre"/>
      <site site="v79_centre"/>
    </spatial>
    <spatial name="s559" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v80_centre"/>
      <site site="v115_centre"/>
    </spatial>
    <spatial name="s560" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v50_centre"/>
      <site site="v85_centre"/>
    </spatial>
    <spatial name="s561" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v86_centre"/>
      <site site="v121_centre"/>
    </spatial>
    <spatial name="s562" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v56_centre"/>
      <site site="v91_centre"/>
    </spatial>
    <spatial name="s563" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v92_centre"/>
      <site site="v127_centre"/>
    </spatial>
    <spatial name="s564" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v27_centre"/>
      <site site="v62_centre"/>
    </spatial>
    <spatial name="s565" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v63_centre"/>
      <site site="v98_centre"/>
    </spatial>
    <spatial name="s566" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v33_centre"/>
      <site site="v68_centre"/>
    </spatial>
    <spatial name="s567" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v69_centre"/>
      <site site="v104_centre"/>
    </spatial>
    <spatial name="s568" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v39_centre"/>
      <site site="v74_centre"/>
    </spatial>
    <spatial name="s569" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v75_centre"/>
      <site site="v110_centre"/>
    </spatial>
    <spatial name="s570" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v45_centre"/>
      <site site="v80_centre"/>
    </spatial>
    <spatial name="s571" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v81_centre"/>
      <site site="v116_centre"/>
    </spatial>
    <spatial name="s572" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v51_centre"/>
      <site site="v86_centre"/>
    </spatial>
    <spatial name="s573" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v87_centre"/>
      <site site="v122_centre"/>
    </spatial>
    <spatial name="s574" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v57_centre"/>
      <site site="v92_centre"/>
    </spatial>
    <spatial name="s575" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v93_centre"/>
      <site site="v128_centre"/>
    </spatial>
    <spatial name="s576" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v12_centre"/>
      <site site="v27_centre"/>
    </spatial>
    <spatial name="s577" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v28_centre"/>
      <site site="v63_centre"/>
    </spatial>
    <spatial name="s578" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v64_centre"/>
      <site site="v99_centre"/>
    </spatial>
    <spatial name="s579" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v14_centre"/>
      <site site="v33_centre"/>
    </spatial>
    <spatial name="s580" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v34_centre"/>
      <site site="v69_centre"/>
    </spatial>
    <spatial name="s581" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v70_centre"/>
      <site site="v105_centre"/>
    </spatial>
    <spatial name="s582" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v40_centre"/>
      <site site="v75_centre"/>
    </spatial>
    <spatial name="s583" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v76_centre"/>
      <site site="v111_centre"/>
    </spatial>
    <spatial name="s584" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v46_centre"/>
      <site site="v81_centre"/>
    </spatial>
    <spatial name="s585" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v82_centre"/>
      <site site="v117_centre"/>
    </spatial>
    <spatial name="s586" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v18_centre"/>
      <site site="v51_centre"/>
    </spatial>
    <spatial name="s587" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v52_centre"/>
      <site site="v87_centre"/>
    </spatial>
    <spatial name="s588" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v88_centre"/>
      <site site="v123_centre"/>
    </spatial>
    <spatial name="s589" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v22_centre"/>
      <site site="v57_centre"/>
    </spatial>
    <spatial name="s590" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v58_centre"/>
      <site site="v93_centre"/>
    </spatial>
    <spatial name="s591" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v94_centre"/>
      <site site="v129_centre"/>
    </spatial>
    <spatial name="s592" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v1_centre"/>
      <site site="v12_centre"/>
    </spatial>
    <spatial name="s593" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v13_centre"/>
      <site site="v28_centre"/>
    </spatial>
    <spatial name="s594" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v29_centre"/>
      <site site="v64_centre"/>
    </spatial>
    <spatial name="s595" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v65_centre"/>
      <site site="v100_centre"/>
    </spatial>
    <spatial name="s596" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v3_centre"/>
      <site site="v14_centre"/>
    </spatial>
    <spatial name="s597" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v15_centre"/>
      <site site="v34_centre"/>
    </spatial>
    <spatial name="s598" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v35_centre"/>
      <site site="v70_centre"/>
    </spatial>
    <spatial name="s599" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v71_centre"/>
      <site site="v106_centre"/>
    </spatial>
    <spatial name="s600" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v41_centre"/>
      <site site="v76_centre"/>
    </spatial>
    <spatial name="s601" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v77_centre"/>
      <site site="v112_centre"/>
    </spatial>
    <spatial name="s602" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v47_centre"/>
      <site site="v82_centre"/>
    </spatial>
    <spatial name="s603" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v83_centre"/>
      <site site="v118_centre"/>
    </spatial>
    <spatial name="s604" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v7_centre"/>
      <site site="v18_centre"/>
    </spatial>
    <spatial name="s605" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v19_centre"/>
      <site site="v52_centre"/>
    </spatial>
    <spatial name="s606" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v53_centre"/>
      <site site="v88_centre"/>
    </spatial>
    <spatial name="s607" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v89_centre"/>
      <site site="v124_centre"/>
    </spatial>
    <spatial name="s608" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v11_centre"/>
      <site site="v22_centre"/>
    </spatial>
    <spatial name="s609" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v23_centre"/>
      <site site="v58_centre"/>
    </spatial>
    <spatial name="s610" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v59_centre"/>
      <site site="v94_centre"/>
    </spatial>
    <spatial name="s611" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v95_centre"/>
      <site site="v130_centre"/>
    </spatial>
    <spatial name="s612" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v24_centre"/>
      <site site="v66_centre"/>
    </spatial>
    <spatial name="s613" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v60_centre"/>
      <site site="v102_centre"/>
    </spatial>
    <spatial name="s614" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v30_centre"/>
      <site site="v72_centre"/>
    </spatial>
    <spatial name="s615" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v66_centre"/>
      <site site="v108_centre"/>
    </spatial>
    <spatial name="s616" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v36_centre"/>
      <site site="v78_centre"/>
    </spatial>
    <spatial name="s617" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v72_centre"/>
      <site site="v114_centre"/>
    </spatial>
    <spatial name="s618" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v42_centre"/>
      <site site="v84_centre"/>
    </spatial>
    <spatial name="s619" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v78_centre"/>
      <site site="v120_centre"/>
    </spatial>
    <spatial name="s620" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v4_centre"/>
      <site site="v20_centre"/>
    </spatial>
    <spatial name="s621" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v16_centre"/>
      <site site="v54_centre"/>
    </spatial>
    <spatial name="s622" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v48_centre"/>
      <site site="v90_centre"/>
    </spatial>
    <spatial name="s623" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v84_centre"/>
      <site site="v126_centre"/>
    </spatial>
    <spatial name="s624" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v25_centre"/>
      <site site="v67_centre"/>
    </spatial>
    <spatial name="s625" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v61_centre"/>
      <site site="v103_centre"/>
    </spatial>
    <spatial name="s626" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v31_centre"/>
      <site site="v73_centre"/>
    </spatial>
    <spatial name="s627" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v67_centre"/>
      <site site="v109_centre"/>
    </spatial>
    <spatial name="s628" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v37_centre"/>
      <site site="v79_centre"/>
    </spatial>
    <spatial name="s629" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v73_centre"/>
      <site site="v115_centre"/>
    </spatial>
    <spatial name="s630" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v43_centre"/>
      <site site="v85_centre"/>
    </spatial>
    <spatial name="s631" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v79_centre"/>
      <site site="v121_centre"/>
    </spatial>
    <spatial name="s632" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v5_centre"/>
      <site site="v21_centre"/>
    </spatial>
    <spatial name="s633" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v17_centre"/>
      <site site="v55_centre"/>
    </spatial>
    <spatial name="s634" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v49_centre"/>
      <site site="v91_centre"/>
    </spatial>
    <spatial name="s635" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v85_centre"/>
      <site site="v127_centre"/>
    </spatial>
    <spatial name="s636" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v26_centre"/>
      <site site="v68_centre"/>
    </spatial>
    <spatial name="s637" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v62_centre"/>
      <site site="v104_centre"/>
    </spatial>
    <spatial name="s638" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v32_centre"/>
      <site site="v74_centre"/>
    </spatial>
    <spatial name="s639" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v68_centre"/>
      <site site="v110_centre"/>
    </spatial>
    <spatial name="s640" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v38_centre"/>
      <site site="v80_centre"/>
    </spatial>
    <spatial name="s641" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v74_centre"/>
      <site site="v116_centre"/>
    </spatial>
    <spatial name="s642" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v44_centre"/>
      <site site="v86_centre"/>
    </spatial>
    <spatial name="s643" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v80_centre"/>
      <site site="v122_centre"/>
    </spatial>
    <spatial name="s644" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v50_centre"/>
      <site site="v92_centre"/>
    </spatial>
    <spatial name="s645" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v86_centre"/>
      <site site="v128_centre"/>
    </spatial>
    <spatial name="s646" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v27_centre"/>
      <site site="v69_centre"/>
    </spatial>
    <spatial name="s647" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v63_centre"/>
      <site site="v105_centre"/>
    </spatial>
    <spatial name="s648" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v33_centre"/>
      <site site="v75_centre"/>
    </spatial>
    <spatial name="s649" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v69_centre"/>
      <site site="v111_centre"/>
    </spatial>
    <spatial name="s650" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v39_centre"/>
      <site site="v81_centre"/>
    </spatial>
    <spatial name="s651" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v75_centre"/>
      <site site="v117_centre"/>
    </spatial>
    <spatial name="s652" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v45_centre"/>
      <site site="v87_centre"/>
    </spatial>
    <spatial name="s653" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v81_centre"/>
      <site site="v123_centre"/>
    </spatial>
    <spatial name="s654" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v51_centre"/>
      <site site="v93_centre"/>
    </spatial>
    <spatial name="s655" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v87_centre"/>
      <site site="v129_centre"/>
    </spatial>
    <spatial name="s656" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v0_centre"/>
      <site site="v14_centre"/>
    </spatial>
    <spatial name="s657" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v12_centre"/>
      <site site="v34_centre"/>
    </spatial>
    <spatial name="s658" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v28_centre"/>
      <site site="v70_centre"/>
    </spatial>
    <spatial name="s659" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v64_centre"/>
      <site site="v106_centre"/>
    </spatial>
    <spatial name="s660" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v14_centre"/>
      <site site="v40_centre"/>
    </spatial>
    <spatial name="s661" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v34_centre"/>
      <site site="v76_centre"/>
    </spatial>
    <spatial name="s662" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v70_centre"/>
      <site site="v112_centre"/>
    </spatial>
    <spatial name="s663" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v40_centre"/>
      <site site="v82_centre"/>
    </spatial>
    <spatial name="s664" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v76_centre"/>
      <site site="v118_centre"/>
    </spatial>
    <spatial name="s665" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v46_centre"/>
      <site site="v88_centre"/>
    </spatial>
    <spatial name="s666" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v82_centre"/>
      <site site="v124_centre"/>
    </spatial>
    <spatial name="s667" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v6_centre"/>
      <site site="v22_centre"/>
    </spatial>
    <spatial name="s668" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v18_centre"/>
      <site site="v58_centre"/>
    </spatial>
    <spatial name="s669" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v52_centre"/>
      <site site="v94_centre"/>
    </spatial>
    <spatial name="s670" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v88_centre"/>
      <site site="v130_centre"/>
    </spatial>
    <spatial name="s671" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v1_centre"/>
      <site site="v15_centre"/>
    </spatial>
    <spatial name="s672" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v13_centre"/>
      <site site="v35_centre"/>
    </spatial>
    <spatial name="s673" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v29_centre"/>
      <site site="v71_centre"/>
    </spatial>
    <spatial name="s674" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v65_centre"/>
      <site site="v107_centre"/>
    </spatial>
    <spatial name="s675" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v15_centre"/>
      <site site="v41_centre"/>
    </spatial>
    <spatial name="s676" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v35_centre"/>
      <site site="v77_centre"/>
    </spatial>
    <spatial name="s677" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v71_centre"/>
      <site site="v113_centre"/>
    </spatial>
    <spatial name="s678" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v41_centre"/>
      <site site="v83_centre"/>
    </spatial>
    <spatial name="s679" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v77_centre"/>
      <site site="v119_centre"/>
    </spatial>
    <spatial name="s680" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v47_centre"/>
      <site site="v89_centre"/>
    </spatial>
    <spatial name="s681" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v83_centre"/>
      <site site="v125_centre"/>
    </spatial>
    <spatial name="s682" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v7_centre"/>
      <site site="v23_centre"/>
    </spatial>
    <spatial name="s683" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v19_centre"/>
      <site site="v59_centre"/>
    </spatial>
    <spatial name="s684" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v53_centre"/>
      <site site="v95_centre"/>
    </spatial>
    <spatial name="s685" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v89_centre"/>
      <site site="v131_centre"/>
    </spatial>
    <spatial name="s686" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v30_centre"/>
      <site site="v60_centre"/>
    </spatial>
    <spatial name="s687" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v66_centre"/>
      <site site="v96_centre"/>
    </spatial>
    <spatial name="s688" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v36_centre"/>
      <site site="v66_centre"/>
    </spatial>
    <spatial name="s689" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v72_centre"/>
      <site site="v102_centre"/>
    </spatial>
    <spatial name="s690" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v42_centre"/>
      <site site="v72_centre"/>
    </spatial>
    <spatial name="s691" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v78_centre"/>
      <site site="v108_centre"/>
    </spatial>
    <spatial name="s692" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v16_centre"/>
      <site site="v42_centre"/>
    </spatial>
    <spatial name="s693" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v48_centre"/>
      <site site="v78_centre"/>
    </spatial>
    <spatial name="s694" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v84_centre"/>
      <site site="v114_centre"/>
    </spatial>
    <spatial name="s695" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v8_centre"/>
      <site site="v16_centre"/>
    </spatial>
    <spatial name="s696" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v20_centre"/>
      <site site="v48_centre"/>
    </spatial>
    <spatial name="s697" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v54_centre"/>
      <site site="v84_centre"/>
    </spatial>
    <spatial name="s698" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v90_centre"/>
      <site site="v120_centre"/>
    </spatial>
    <spatial name="s699" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v31_centre"/>
      <site site="v61_centre"/>
    </spatial>
    <spatial name="s700" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v67_centre"/>
      <site site="v97_centre"/>
    </spatial>
    <spatial name="s701" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v37_centre"/>
      <site site="v67_centre"/>
    </spatial>
    <spatial name="s702" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v73_centre"/>
      <site site="v103_centre"/>
    </spatial>
    <spatial name="s703" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v43_centre"/>
      <site site="v73_centre"/>
    </spatial>
    <spatial name="s704" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v79_centre"/>
      <site site="v109_centre"/>
    </spatial>
    <spatial name="s705" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v17_centre"/>
      <site site="v43_centre"/>
    </spatial>
    <spatial name="s706" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v49_centre"/>
      <site site="v79_centre"/>
    </spatial>
    <spatial name="s707" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v85_centre"/>
      <site site="v115_centre"/>
    </spatial>
    <spatial name="s708" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v9_centre"/>
      <site site="v17_centre"/>
    </spatial>
    <spatial name="s709" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v21_centre"/>
      <site site="v49_centre"/>
    </spatial>
    <spatial name="s710" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v55_centre"/>
      <site site="v85_centre"/>
    </spatial>
    <spatial name="s711" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v91_centre"/>
      <site site="v121_centre"/>
    </spatial>
    <spatial name="s712" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v32_centre"/>
      <site site="v62_centre"/>
    </spatial>
    <spatial name="s713" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v68_centre"/>
      <site site="v98_centre"/>
    </spatial>
    <spatial name="s714" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v38_centre"/>
      <site site="v68_centre"/>
    </spatial>
    <spatial name="s715" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v74_centre"/>
      <site site="v104_centre"/>
    </spatial>
    <spatial name="s716" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v44_centre"/>
      <site site="v74_centre"/>
    </spatial>
    <spatial name="s717" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v80_centre"/>
      <site site="v110_centre"/>
    </spatial>
    <spatial name="s718" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v50_centre"/>
      <site site="v80_centre"/>
    </spatial>
    <spatial name="s719" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v86_centre"/>
      <site site="v116_centre"/>
    </spatial>
    <spatial name="s720" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v56_centre"/>
      <site site="v86_centre"/>
    </spatial>
    <spatial name="s721" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v92_centre"/>
      <site site="v122_centre"/>
    </spatial>
    <spatial name="s722" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v33_centre"/>
      <site site="v63_centre"/>
    </spatial>
    <spatial name="s723" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v69_centre"/>
      <site site="v99_centre"/>
    </spatial>
    <spatial name="s724" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v39_centre"/>
      <site site="v69_centre"/>
    </spatial>
    <spatial name="s725" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v75_centre"/>
      <site site="v105_centre"/>
    </spatial>
    <spatial name="s726" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v45_centre"/>
      <site site="v75_centre"/>
    </spatial>
    <spatial name="s727" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v81_centre"/>
      <site site="v111_centre"/>
    </spatial>
    <spatial name="s728" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v51_centre"/>
      <site site="v81_centre"/>
    </spatial>
    <spatial name="s729" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v87_centre"/>
      <site site="v117_centre"/>
    </spatial>
    <spatial name="s730" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v57_centre"/>
      <site site="v87_centre"/>
    </spatial>
    <spatial name="s731" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v93_centre"/>
      <site site="v123_centre"/>
    </spatial>
    <spatial name="s732" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v2_centre"/>
      <site site="v12_centre"/>
    </spatial>
    <spatial name="s733" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v14_centre"/>
      <site site="v28_centre"/>
    </spatial>
    <spatial name="s734" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v34_centre"/>
      <site site="v64_centre"/>
    </spatial>
    <spatial name="s735" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v70_centre"/>
      <site site="v100_centre"/>
    </spatial>
    <spatial name="s736" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v40_centre"/>
      <site site="v70_centre"/>
    </spatial>
    <spatial name="s737" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v76_centre"/>
      <site site="v106_centre"/>
    </spatial>
    <spatial name="s738" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v46_centre"/>
      <site site="v76_centre"/>
    </spatial>
    <spatial name="s739" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v82_centre"/>
      <site site="v112_centre"/>
    </spatial>
    <spatial name="s740" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v18_centre"/>
      <site site="v46_centre"/>
    </spatial>
    <spatial name="s741" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v52_centre"/>
      <site site="v82_centre"/>
    </spatial>
    <spatial name="s742" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v88_centre"/>
      <site site="v118_centre"/>
    </spatial>
    <spatial name="s743" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v10_centre"/>
      <site site="v18_centre"/>
    </spatial>
    <spatial name="s744" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v22_centre"/>
      <site site="v52_centre"/>
    </spatial>
    <spatial name="s745" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v58_centre"/>
      <site site="v88_centre"/>
    </spatial>
    <spatial name="s746" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v94_centre"/>
      <site site="v124_centre"/>
    </spatial>
    <spatial name="s747" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v3_centre"/>
      <site site="v13_centre"/>
    </spatial>
    <spatial name="s748" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v15_centre"/>
      <site site="v29_centre"/>
    </spatial>
    <spatial name="s749" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v35_centre"/>
      <site site="v65_centre"/>
    </spatial>
    <spatial name="s750" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v71_centre"/>
      <site site="v101_centre"/>
    </spatial>
    <spatial name="s751" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v41_centre"/>
      <site site="v71_centre"/>
    </spatial>
    <spatial name="s752" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v77_centre"/>
      <site site="v107_centre"/>
    </spatial>
    <spatial name="s753" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v47_centre"/>
      <site site="v77_centre"/>
    </spatial>
    <spatial name="s754" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v83_centre"/>
      <site site="v113_centre"/>
    </spatial>
    <spatial name="s755" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v19_centre"/>
      <site site="v47_centre"/>
    </spatial>
    <spatial name="s756" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v53_centre"/>
      <site site="v83_centre"/>
    </spatial>
    <spatial name="s757" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v89_centre"/>
      <site site="v119_centre"/>
    </spatial>
    <spatial name="s758" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v11_centre"/>
      <site site="v19_centre"/>
    </spatial>
    <spatial name="s759" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v23_centre"/>
      <site site="v53_centre"/>
    </spatial>
    <spatial name="s760" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v59_centre"/>
      <site site="v89_centre"/>
    </spatial>
    <spatial name="s761" stiffness="100000" damping="223.607" springlength="0.0141421">
      <site site="v95_centre"/>
      <site site="v125_centre"/>
    </spatial>
  </tendon>
</mujoco>
