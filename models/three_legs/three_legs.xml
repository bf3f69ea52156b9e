<mujoco model="three_legs">
  <!-- three_legs: one actuator per voxel, v0_size etc., control -1..1 shrinks or grows the voxel by the paper's drive amplitude. Written by mjshift export-mjcf. -->
  <compiler angle="radian" />
  <option timestep="0.0005" impratio="1000000" cone="elliptic" iterations="4" />
  <size memory="4M" />
  <worldbody>
    <body name="v0" pos="0.045 0.045 0.005">
      <joint name="v0_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v0_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v0_z" type="slide" damping="6.32456" />
      <geom name="v0_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v0_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v0_centre" />
    </body>
    <body name="v1" pos="0.055 0.045 0.005">
      <joint name="v1_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v1_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v1_z" type="slide" damping="6.32456" />
      <geom name="v1_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v1_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v1_centre" />
    </body>
    <body name="v2" pos="0.045 0.055 0.005">
      <joint name="v2_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v2_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v2_z" type="slide" damping="6.32456" />
      <geom name="v2_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v2_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v2_centre" />
    </body>
    <body name="v3" pos="0.055 0.055 0.005">
      <joint name="v3_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v3_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v3_z" type="slide" damping="6.32456" />
      <geom name="v3_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v3_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v3_centre" />
    </body>
    <body name="v4" pos="0.045 0.045 0.015">
      <joint name="v4_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v4_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v4_z" type="slide" damping="6.32456" />
      <geom name="v4_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v4_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v4_centre" />
    </body>
    <body name="v5" pos="0.055 0.045 0.015">
      <joint name="v5_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v5_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v5_z" type="slide" damping="6.32456" />
      <geom name="v5_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v5_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v5_centre" />
    </body>
    <body name="v6" pos="0.045 0.055 0.015">
      <joint name="v6_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v6_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v6_z" type="slide" damping="6.32456" />
      <geom name="v6_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v6_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v6_centre" />
    </body>
    <body name="v7" pos="0.055 0.055 0.015">
      <joint name="v7_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v7_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v7_z" type="slide" damping="6.32456" />
      <geom name="v7_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v7_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v7_centre" />
    </body>
    <body name="v8" pos="0.005 0.005 0.025">
      <joint name="v8_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v8_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v8_z" type="slide" damping="6.32456" />
      <geom name="v8_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v8_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v8_centre" />
    </body>
    <body name="v9" pos="0.015 0.005 0.025">
      <joint name="v9_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v9_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v9_z" type="slide" damping="6.32456" />
      <geom name="v9_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v9_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v9_centre" />
    </body>
    <body name="v10" pos="0.025 0.005 0.025">
      <joint name="v10_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v10_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v10_z" type="slide" damping="6.32456" />
      <geom name="v10_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v10_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v10_centre" />
    </body>
    <body name="v11" pos="0.035 0.005 0.025">
      <joint name="v11_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v11_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v11_z" type="slide" damping="6.32456" />
      <geom name="v11_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v11_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v11_centre" />
    </body>
    <body name="v12" pos="0.045 0.005 0.025">
      <joint name="v12_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v12_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v12_z" type="slide" damping="6.32456" />
      <geom name="v12_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v12_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v12_centre" />
    </body>
    <body name="v13" pos="0.055 0.005 0.025">
      <joint name="v13_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v13_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v13_z" type="slide" damping="6.32456" />
      <geom name="v13_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v13_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v13_centre" />
    </body>
    <body name="v14" pos="0.005 0.015 0.025">
      <joint name="v14_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v14_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v14_z" type="slide" damping="6.32456" />
      <geom name="v14_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v14_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v14_centre" />
    </body>
    <body name="v15" pos="0.015 0.015 0.025">
      <joint name="v15_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v15_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v15_z" type="slide" damping="6.32456" />
      <geom name="v15_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v15_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v15_centre" />
    </body>
    <body name="v16" pos="0.025 0.015 0.025">
      <joint name="v16_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v16_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v16_z" type="slide" damping="6.32456" />
      <geom name="v16_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v16_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v16_centre" />
    </body>
    <body name="v17" pos="0.035 0.015 0.025">
      <joint name="v17_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v17_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v17_z" type="slide" damping="6.32456" />
      <geom name="v17_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v17_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v17_centre" />
    </body>
    <body name="v18" pos="0.045 0.015 0.025">
      <joint name="v18_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v18_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v18_z" type="slide" damping="6.32456" />
      <geom name="v18_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v18_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v18_centre" />
    </body>
    <body name="v19" pos="0.055 0.015 0.025">
      <joint name="v19_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v19_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v19_z" type="slide" damping="6.32456" />
      <geom name="v19_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v19_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v19_centre" />
    </body>
    <body name="v20" pos="0.005 0.025 0.025">
      <joint name="v20_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v20_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v20_z" type="slide" damping="6.32456" />
      <geom name="v20_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v20_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v20_centre" />
    </body>
    <body name="v21" pos="0.015 0.025 0.025">
      <joint name="v21_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v21_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v21_z" type="slide" damping="6.32456" />
      <geom name="v21_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v21_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v21_centre" />
    </body>
    <body name="v22" pos="0.025 0.025 0.025">
      <joint name="v22_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v22_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v22_z" type="slide" damping="6.32456" />
      <geom name="v22_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v22_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v22_centre" />
    </body>
    <body name="v23" pos="0.035 0.025 0.025">
      <joint name="v23_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v23_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v23_z" type="slide" damping="6.32456" />
      <geom name="v23_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v23_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v23_centre" />
    </body>
    <body name="v24" pos="0.045 0.025 0.025">
      <joint name="v24_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v24_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v24_z" type="slide" damping="6.32456" />
      <geom name="v24_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v24_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v24_centre" />
    </body>
    <body name="v25" pos="0.055 0.025 0.025">
      <joint name="v25_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v25_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v25_z" type="slide" damping="6.32456" />
      <geom name="v25_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v25_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v25_centre" />
    </body>
    <body name="v26" pos="0.005 0.035 0.025">
      <joint name="v26_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v26_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v26_z" type="slide" damping="6.32456" />
      <geom name="v26_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v26_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v26_centre" />
    </body>
    <body name="v27" pos="0.015 0.035 0.025">
      <joint name="v27_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v27_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v27_z" type="slide" damping="6.32456" />
      <geom name="v27_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v27_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v27_centre" />
    </body>
    <body name="v28" pos="0.025 0.035 0.025">
      <joint name="v28_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v28_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v28_z" type="slide" damping="6.32456" />
      <geom name="v28_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v28_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v28_centre" />
    </body>
    <body name="v29" pos="0.035 0.035 0.025">
      <joint name="v29_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v29_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v29_z" type="slide" damping="6.32456" />
      <geom name="v29_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v29_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v29_centre" />
    </body>
    <body name="v30" pos="0.045 0.035 0.025">
      <joint name="v30_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v30_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v30_z" type="slide" damping="6.32456" />
      <geom name="v30_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v30_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v30_centre" />
    </body>
    <body name="v31" pos="0.055 0.035 0.025">
      <joint name="v31_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v31_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v31_z" type="slide" damping="6.32456" />
      <geom name="v31_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v31_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v31_centre" />
    </body>
    <body name="v32" pos="0.005 0.045 0.025">
      <joint name="v32_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v32_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v32_z" type="slide" damping="6.32456" />
      <geom name="v32_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v32_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v32_centre" />
    </body>
    <body name="v33" pos="0.015 0.045 0.025">
      <joint name="v33_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v33_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v33_z" type="slide" damping="6.32456" />
      <geom name="v33_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v33_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v33_centre" />
    </body>
    <body name="v34" pos="0.025 0.045 0.025">
      <joint name="v34_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v34_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v34_z" type="slide" damping="6.32456" />
      <geom name="v34_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v34_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v34_centre" />
    </body>
    <body name="v35" pos="0.035 0.045 0.025">
      <joint name="v35_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v35_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v35_z" type="slide" damping="6.32456" />
      <geom name="v35_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v35_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v35_centre" />
    </body>
    <body name="v36" pos="0.045 0.045 0.025">
      <joint name="v36_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v36_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v36_z" type="slide" damping="6.32456" />
      <geom name="v36_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v36_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v36_centre" />
    </body>
    <body name="v37" pos="0.055 0.045 0.025">
      <joint name="v37_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v37_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v37_z" type="slide" damping="6.32456" />
      <geom name="v37_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v37_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v37_centre" />
    </body>
    <body name="v38" pos="0.005 0.055 0.025">
      <joint name="v38_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v38_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v38_z" type="slide" damping="6.32456" />
      <geom name="v38_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v38_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v38_centre" />
    </body>
    <body name="v39" pos="0.015 0.055 0.025">
      <joint name="v39_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v39_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v39_z" type="slide" damping="6.32456" />
      <geom name="v39_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v39_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v39_centre" />
    </body>
    <body name="v40" pos="0.025 0.055 0.025">
      <joint name="v40_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v40_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v40_z" type="slide" damping="6.32456" />
      <geom name="v40_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v40_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v40_centre" />
    </body>
    <body name="v41" pos="0.035 0.055 0.025">
      <joint name="v41_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v41_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v41_z" type="slide" damping="6.32456" />
      <geom name="v41_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v41_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v41_centre" />
    </body>
    <body name="v42" pos="0.045 0.055 0.025">
      <joint name="v42_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v42_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v42_z" type="slide" damping="6.32456" />
      <geom name="v42_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v42_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v42_centre" />
    </body>
    <body name="v43" pos="0.055 0.055 0.025">
      <joint name="v43_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v43_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v43_z" type="slide" damping="6.32456" />
      <geom name="v43_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v43_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v43_centre" />
    </body>
    <body name="v44" pos="0.005 0.005 0.035">
      <joint name="v44_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v44_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v44_z" type="slide" damping="6.32456" />
      <geom name="v44_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v44_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v44_centre" />
    </body>
    <body name="v45" pos="0.015 0.005 0.035">
      <joint name="v45_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v45_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v45_z" type="slide" damping="6.32456" />
      <geom name="v45_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v45_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v45_centre" />
    </body>
    <body name="v46" pos="0.025 0.005 0.035">
      <joint name="v46_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v46_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v46_z" type="slide" damping="6.32456" />
      <geom name="v46_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v46_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v46_centre" />
    </body>
    <body name="v47" pos="0.035 0.005 0.035">
      <joint name="v47_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v47_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v47_z" type="slide" damping="6.32456" />
      <geom name="v47_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v47_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v47_centre" />
    </body>
    <body name="v48" pos="0.045 0.005 0.035">
      <joint name="v48_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v48_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v48_z" type="slide" damping="6.32456" />
      <geom name="v48_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v48_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v48_centre" />
    </body>
    <body name="v49" pos="0.055 0.005 0.035">
      <joint name="v49_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v49_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v49_z" type="slide" damping="6.32456" />
      <geom name="v49_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v49_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v49_centre" />
    </body>
    <body name="v50" pos="0.005 0.015 0.035">
      <joint name="v50_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v50_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v50_z" type="slide" damping="6.32456" />
      <geom name="v50_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v50_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v50_centre" />
    </body>
    <body name="v51" pos="0.015 0.015 0.035">
      <joint name="v51_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v51_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v51_z" type="slide" damping="6.32456" />
      <geom name="v51_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v51_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v51_centre" />
    </body>
    <body name="v52" pos="0.025 0.015 0.035">
      <joint name="v52_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v52_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v52_z" type="slide" damping="6.32456" />
      <geom name="v52_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v52_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v52_centre" />
    </body>
    <body name="v53" pos="0.035 0.015 0.035">
      <joint name="v53_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v53_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v53_z" type="slide" damping="6.32456" />
      <geom name="v53_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v53_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v53_centre" />
    </body>
    <body name="v54" pos="0.045 0.015 0.035">
      <joint name="v54_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v54_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v54_z" type="slide" damping="6.32456" />
      <geom name="v54_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v54_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v54_centre" />
    </body>
    <body name="v55" pos="0.055 0.015 0.035">
      <joint name="v55_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v55_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v55_z" type="slide" damping="6.32456" />
      <geom name="v55_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v55_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v55_centre" />
    </body>
    <body name="v56" pos="0.005 0.025 0.035">
      <joint name="v56_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v56_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v56_z" type="slide" damping="6.32456" />
      <geom name="v56_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v56_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v56_centre" />
    </body>
    <body name="v57" pos="0.015 0.025 0.035">
      <joint name="v57_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v57_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v57_z" type="slide" damping="6.32456" />
      <geom name="v57_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v57_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v57_centre" />
    </body>
    <body name="v58" pos="0.025 0.025 0.035">
      <joint name="v58_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v58_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v58_z" type="slide" damping="6.32456" />
      <geom name="v58_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v58_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v58_centre" />
    </body>
    <body name="v59" pos="0.035 0.025 0.035">
      <joint name="v59_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v59_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v59_z" type="slide" damping="6.32456" />
      <geom name="v59_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v59_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v59_centre" />
    </body>
    <body name="v60" pos="0.045 0.025 0.035">
      <joint name="v60_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v60_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v60_z" type="slide" damping="6.32456" />
      <geom name="v60_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v60_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v60_centre" />
    </body>
    <body name="v61" pos="0.055 0.025 0.035">
      <joint name="v61_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v61_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v61_z" type="slide" damping="6.32456" />
      <geom name="v61_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v61_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v61_centre" />
    </body>
    <body name="v62" pos="0.005 0.035 0.035">
      <joint name="v62_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v62_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v62_z" type="slide" damping="6.32456" />
      <geom name="v62_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v62_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v62_centre" />
    </body>
    <body name="v63" pos="0.015 0.035 0.035">
      <joint name="v63_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v63_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v63_z" type="slide" damping="6.32456" />
      <geom name="v63_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v63_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v63_centre" />
    </body>
    <body name="v64" pos="0.025 0.035 0.035">
      <joint name="v64_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v64_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v64_z" type="slide" damping="6.32456" />
      <geom name="v64_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v64_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v64_centre" />
    </body>
    <body name="v65" pos="0.035 0.035 0.035">
      <joint name="v65_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v65_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v65_z" type="slide" damping="6.32456" />
      <geom name="v65_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v65_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v65_centre" />
    </body>
    <body name="v66" pos="0.045 0.035 0.035">
      <joint name="v66_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v66_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v66_z" type="slide" damping="6.32456" />
      <geom name="v66_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v66_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v66_centre" />
    </body>
    <body name="v67" pos="0.055 0.035 0.035">
      <joint name="v67_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v67_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v67_z" type="slide" damping="6.32456" />
      <geom name="v67_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v67_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v67_centre" />
    </body>
    <body name="v68" pos="0.005 0.045 0.035">
      <joint name="v68_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v68_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v68_z" type="slide" damping="6.32456" />
      <geom name="v68_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v68_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v68_centre" />
    </body>
    <body name="v69" pos="0.015 0.045 0.035">
      <joint name="v69_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v69_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v69_z" type="slide" damping="6.32456" />
      <geom name="v69_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v69_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v69_centre" />
    </body>
    <body name="v70" pos="0.025 0.045 0.035">
      <joint name="v70_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v70_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v70_z" type="slide" damping="6.32456" />
      <geom name="v70_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v70_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v70_centre" />
    </body>
    <body name="v71" pos="0.035 0.045 0.035">
      <joint name="v71_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v71_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v71_z" type="slide" damping="6.32456" />
      <geom name="v71_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v71_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v71_centre" />
    </body>
    <body name="v72" pos="0.045 0.045 0.035">
      <joint name="v72_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v72_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v72_z" type="slide" damping="6.32456" />
      <geom name="v72_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v72_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v72_centre" />
    </body>
    <body name="v73" pos="0.055 0.045 0.035">
      <joint name="v73_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v73_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v73_z" type="slide" damping="6.32456" />
      <geom name="v73_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v73_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v73_centre" />
    </body>
    <body name="v74" pos="0.005 0.055 0.035">
      <joint name="v74_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v74_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v74_z" type="slide" damping="6.32456" />
      <geom name="v74_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v74_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v74_centre" />
    </body>
    <body name="v75" pos="0.015 0.055 0.035">
      <joint name="v75_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v75_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v75_z" type="slide" damping="6.32456" />
      <geom name="v75_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v75_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v75_centre" />
    </body>
    <body name="v76" pos="0.025 0.055 0.035">
      <joint name="v76_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v76_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v76_z" type="slide" damping="6.32456" />
      <geom name="v76_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v76_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v76_centre" />
    </body>
    <body name="v77" pos="0.035 0.055 0.035">
      <joint name="v77_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v77_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v77_z" type="slide" damping="6.32456" />
      <geom name="v77_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v77_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v77_centre" />
    </body>
    <body name="v78" pos="0.045 0.055 0.035">
      <joint name="v78_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v78_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v78_z" type="slide" damping="6.32456" />
      <geom name="v78_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v78_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v78_centre" />
    </body>
    <body name="v79" pos="0.055 0.055 0.035">
      <joint name="v79_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v79_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v79_z" type="slide" damping="6.32456" />
      <geom name="v79_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v79_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v79_centre" />
    </body>
    <body name="v80" pos="0.005 0.005 0.045">
      <joint name="v80_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v80_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v80_z" type="slide" damping="6.32456" />
      <geom name="v80_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v80_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v80_centre" />
    </body>
    <body name="v81" pos="0.015 0.005 0.045">
      <joint name="v81_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v81_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v81_z" type="slide" damping="6.32456" />
      <geom name="v81_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v81_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v81_centre" />
    </body>
    <body name="v82" pos="0.025 0.005 0.045">
      <joint name="v82_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v82_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v82_z" type="slide" damping="6.32456" />
      <geom name="v82_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v82_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v82_centre" />
    </body>
    <body name="v83" pos="0.035 0.005 0.045">
      <joint name="v83_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v83_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v83_z" type="slide" damping="6.32456" />
      <geom name="v83_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v83_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v83_centre" />
    </body>
    <body name="v84" pos="0.045 0.005 0.045">
      <joint name="v84_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v84_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v84_z" type="slide" damping="6.32456" />
      <geom name="v84_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v84_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v84_centre" />
    </body>
    <body name="v85" pos="0.055 0.005 0.045">
      <joint name="v85_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v85_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v85_z" type="slide" damping="6.32456" />
      <geom name="v85_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v85_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v85_centre" />
    </body>
    <body name="v86" pos="0.005 0.015 0.045">
      <joint name="v86_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v86_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v86_z" type="slide" damping="6.32456" />
      <geom name="v86_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v86_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v86_centre" />
    </body>
    <body name="v87" pos="0.015 0.015 0.045">
      <joint name="v87_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v87_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v87_z" type="slide" damping="6.32456" />
      <geom name="v87_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v87_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v87_centre" />
    </body>
    <body name="v88" pos="0.025 0.015 0.045">
      <joint name="v88_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v88_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v88_z" type="slide" damping="6.32456" />
      <geom name="v88_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v88_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v88_centre" />
    </body>
    <body name="v89" pos="0.035 0.015 0.045">
      <joint name="v89_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v89_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v89_z" type="slide" damping="6.32456" />
      <geom name="v89_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v89_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v89_centre" />
    </body>
    <body name="v90" pos="0.045 0.015 0.045">
      <joint name="v90_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v90_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v90_z" type="slide" damping="6.32456" />
      <geom name="v90_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v90_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v90_centre" />
    </body>
    <body name="v91" pos="0.055 0.015 0.045">
      <joint name="v91_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v91_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v91_z" type="slide" damping="6.32456" />
      <geom name="v91_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v91_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v91_centre" />
    </body>
    <body name="v92" pos="0.005 0.025 0.045">
      <joint name="v92_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v92_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v92_z" type="slide" damping="6.32456" />
      <geom name="v92_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v92_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v92_centre" />
    </body>
    <body name="v93" pos="0.015 0.025 0.045">
      <joint name="v93_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v93_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v93_z" type="slide" damping="6.32456" />
      <geom name="v93_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v93_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v93_centre" />
    </body>
    <body name="v94" pos="0.025 0.025 0.045">
      <joint name="v94_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v94_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v94_z" type="slide" damping="6.32456" />
      <geom name="v94_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v94_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v94_centre" />
    </body>
    <body name="v95" pos="0.035 0.025 0.045">
      <joint name="v95_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v95_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v95_z" type="slide" damping="6.32456" />
      <geom name="v95_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v95_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v95_centre" />
    </body>
    <body name="v96" pos="0.045 0.025 0.045">
      <joint name="v96_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v96_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v96_z" type="slide" damping="6.32456" />
      <geom name="v96_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v96_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v96_centre" />
    </body>
    <body name="v97" pos="0.055 0.025 0.045">
      <joint name="v97_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v97_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v97_z" type="slide" damping="6.32456" />
      <geom name="v97_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v97_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v97_centre" />
    </body>
    <body name="v98" pos="0.005 0.035 0.045">
      <joint name="v98_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v98_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v98_z" type="slide" damping="6.32456" />
      <geom name="v98_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v98_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v98_centre" />
    </body>
    <body name="v99" pos="0.015 0.035 0.045">
      <joint name="v99_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v99_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v99_z" type="slide" damping="6.32456" />
      <geom name="v99_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v99_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v99_centre" />
    </body>
    <body name="v100" pos="0.025 0.035 0.045">
      <joint name="v100_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v100_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v100_z" type="slide" damping="6.32456" />
      <geom name="v100_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v100_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v100_centre" />
    </body>
    <body name="v101" pos="0.035 0.035 0.045">
      <joint name="v101_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v101_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v101_z" type="slide" damping="6.32456" />
      <geom name="v101_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v101_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v101_centre" />
    </body>
    <body name="v102" pos="0.045 0.035 0.045">
      <joint name="v102_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v102_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v102_z" type="slide" damping="6.32456" />
      <geom name="v102_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v102_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v102_centre" />
    </body>
    <body name="v103" pos="0.055 0.035 0.045">
      <joint name="v103_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v103_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v103_z" type="slide" damping="6.32456" />
      <geom name="v103_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v103_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v103_centre" />
    </body>
    <body name="v104" pos="0.005 0.045 0.045">
      <joint name="v104_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v104_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v104_z" type="slide" damping="6.32456" />
      <geom name="v104_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v104_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v104_centre" />
    </body>
    <body name="v105" pos="0.015 0.045 0.045">
      <joint name="v105_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v105_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v105_z" type="slide" damping="6.32456" />
      <geom name="v105_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v105_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v105_centre" />
    </body>
    <body name="v106" pos="0.025 0.045 0.045">
      <joint name="v106_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v106_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v106_z" type="slide" damping="6.32456" />
      <geom name="v106_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v106_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v106_centre" />
    </body>
    <body name="v107" pos="0.035 0.045 0.045">
      <joint name="v107_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v107_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v107_z" type="slide" damping="6.32456" />
      <geom name="v107_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v107_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v107_centre" />
    </body>
    <body name="v108" pos="0.045 0.045 0.045">
      <joint name="v108_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v108_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v108_z" type="slide" damping="6.32456" />
      <geom name="v108_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v108_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v108_centre" />
    </body>
    <body name="v109" pos="0.055 0.045 0.045">
      <joint name="v109_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v109_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v109_z" type="slide" damping="6.32456" />
      <geom name="v109_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v109_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v109_centre" />
    </body>
    <body name="v110" pos="0.005 0.055 0.045">
      <joint name="v110_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v110_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v110_z" type="slide" damping="6.32456" />
      <geom name="v110_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v110_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v110_centre" />
    </body>
    <body name="v111" pos="0.015 0.055 0.045">
      <joint name="v111_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v111_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v111_z" type="slide" damping="6.32456" />
      <geom name="v111_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v111_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v111_centre" />
    </body>
    <body name="v112" pos="0.025 0.055 0.045">
      <joint name="v112_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v112_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v112_z" type="slide" damping="6.32456" />
      <geom name="v112_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v112_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v112_centre" />
    </body>
    <body name="v113" pos="0.035 0.055 0.045">
      <joint name="v113_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v113_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v113_z" type="slide" damping="6.32456" />
      <geom name="v113_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v113_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v113_centre" />
    </body>
    <body name="v114" pos="0.045 0.055 0.045">
      <joint name="v114_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v114_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v114_z" type="slide" damping="6.32456" />
      <geom name="v114_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v114_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v114_centre" />
    </body>
    <body name="v115" pos="0.055 0.055 0.045">
      <joint name="v115_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v115_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v115_z" type="slide" damping="6.32456" />
      <geom name="v115_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v115_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v115_centre" />
    </body>
  </worldbody>
  <tendon>
    <spatial name="s0" stiffness="100000" springlength="0.01">
      <site site="v8_centre" />
      <site site="v9_centre" />
    </spatial>
    <spatial name="s1" stiffness="100000" springlength="0.01">
      <site site="v44_centre" />
      <site site="v45_centre" />
    </spatial>
    <spatial name="s2" stiffness="100000" springlength="0.01">
      <site site="v80_centre" />
      <site site="v81_centre" />
    </spatial>
    <spatial name="s3" stiffness="100000" springlength="0.01">
      <site site="v14_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="s4" stiffness="100000" springlength="0.01">
      <site site="v50_centre" />
      <site site="v51_centre" />
    </spatial>
    <spatial name="s5" stiffness="100000" springlength="0.01">
      <site site="v86_centre" />
      <site site="v87_centre" />
    </spatial>
    <spatial name="s6" stiffness="100000" springlength="0.01">
      <site site="v20_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s7" stiffness="100000" springlength="0.01">
      <site site="v56_centre" />
      <site site="v57_centre" />
    </spatial>
    <spatial name="s8" stiffness="100000" springlength="0.01">
      <site site="v92_centre" />
      <site site="v93_centre" />
    </spatial>
    <spatial name="s9" stiffness="100000" springlength="0.01">
      <site site="v26_centre" />
      <site site="v27_centre" />
    </spatial>
    <spatial name="s10" stiffness="100000" springlength="0.01">
      <site site="v62_centre" />
      <site site="v63_centre" />
    </spatial>
    <spatial name="s11" stiffness="100000" springlength="0.01">
      <site site="v98_centre" />
      <site site="v99_centre" />
    </spatial>
    <spatial name="s12" stiffness="100000" springlength="0.01">
      <site site="v32_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="s13" stiffness="100000" springlength="0.01">
      <site site="v68_centre" />
      <site site="v69_centre" />
    </spatial>
    <spatial name="s14" stiffness="100000" springlength="0.01">
      <site site="v104_centre" />
      <site site="v105_centre" />
    </spatial>
    <spatial name="s15" stiffness="100000" springlength="0.01">
      <site site="v38_centre" />
      <site site="v39_centre" />
    </spatial>
    <spatial name="s16" stiffness="100000" springlength="0.01">
      <site site="v74_centre" />
      <site site="v75_centre" />
    </spatial>
    <spatial name="s17" stiffness="100000" springlength="0.01">
      <site site="v110_centre" />
      <site site="v111_centre" />
    </spatial>
    <spatial name="s18" stiffness="100000" springlength="0.01">
      <site site="v9_centre" />
      <site site="v10_centre" />
    </spatial>
    <spatial name="s19" stiffness="100000" springlength="0.01">
      <site site="v45_centre" />
      <site site="v46_centre" />
    </spatial>
    <spatial name="s20" stiffness="100000" springlength="0.01">
      <site site="v81_centre" />
      <site site="v82_centre" />
    </spatial>
    <spatial name="s21" stiffness="100000" springlength="0.01">
      <site site="v15_centre" />
      <site site="v16_centre" />
    </spatial>
    <spatial name="s22" stiffness="100000" springlength="0.01">
      <site site="v51_centre" />
      <site site="v52_centre" />
    </spatial>
    <spatial name="s23" stiffness="100000" springlength="0.01">
      <site site="v87_centre" />
      <site site="v88_centre" />
    </spatial>
    <spatial name="s24" stiffness="100000" springlength="0.01">
      <site site="v21_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="s25" stiffness="100000" springlength="0.01">
      <site site="v57_centre" />
      <site site="v58_centre" />
    </spatial>
    <spatial name="s26" stiffness="100000" springlength="0.01">
      <site site="v93_centre" />
      <site site="v94_centre" />
    </spatial>
    <spatial name="s27" stiffness="100000" springlength="0.01">
      <site site="v27_centre" />
      <site site="v28_centre" />
    </spatial>
    <spatial name="s28" stiffness="100000" springlength="0.01">
      <site site="v63_centre" />
      <site site="v64_centre" />
    </spatial>
    <spatial name="s29" stiffness="100000" springlength="0.01">
      <site site="v99_centre" />
      <site site="v100_centre" />
    </spatial>
    <spatial name="s30" stiffness="100000" springlength="0.01">
      <site site="v33_centre" />
      <site site="v34_centre" />
    </spatial>
    <spatial name="s31" stiffness="100000" springlength="0.01">
      <site site="v69_centre" />
      <site site="v70_centre" />
    </spatial>
    <spatial name="s32" stiffness="100000" springlength="0.01">
      <site site="v105_centre" />
      <site site="v106_centre" />
    </spatial>
    <spatial name="s33" stiffness="100000" springlength="0.01">
      <site site="v39_centre" />
      <site site="v40_centre" />
    </spatial>
    <spatial name="s34" stiffness="100000" springlength="0.01">
      <site site="v75_centre" />
      <site site="v76_centre" />
    </spatial>
    <spatial name="s35" stiffness="100000" springlength="0.01">
      <site site="v111_centre" />
      <site site="v112_centre" />
    </spatial>
    <spatial name="s36" stiffness="100000" springlength="0.01">
      <site site="v10_centre" />
      <site site="v11_centre" />
    </spatial>
    <spatial name="s37" stiffness="100000" springlength="0.01">
      <site site="v46_centre" />
      <site site="v47_centre" />
    </spatial>
    <spatial name="s38" stiffness="100000" springlength="0.01">
      <site site="v82_centre" />
      <site site="v83_centre" />
    </spatial>
    <spatial name="s39" stiffness="100000" springlength="0.01">
      <site site="v16_centre" />
      <site site="v17_centre" />
    </spatial>
    <spatial name="s40" stiffness="100000" springlength="0.01">
      <site site="v52_centre" />
      <site site="v53_centre" />
    </spatial>
    <spatial name="s41" stiffness="100000" springlength="0.01">
      <site site="v88_centre" />
      <site site="v89_centre" />
    </spatial>
    <spatial name="s42" stiffness="100000" springlength="0.01">
      <site site="v22_centre" />
      <site site="v23_centre" />
    </spatial>
    <spatial name="s43" stiffness="100000" springlength="0.01">
      <site site="v58_centre" />
      <site site="v59_centre" />
    </spatial>
    <spatial name="s44" stiffness="100000" springlength="0.01">
      <site site="v94_centre" />
      <site site="v95_centre" />
    </spatial>
    <spatial name="s45" stiffness="100000" springlength="0.01">
      <site site="v28_centre" />
      <site site="v29_centre" />
    </spatial>
    <spatial name="s46" stiffness="100000" springlength="0.01">
      <site site="v64_centre" />
      <site site="v65_centre" />
    </spatial>
    <spatial name="s47" stiffness="100000" springlength="0.01">
      <site site="v100_centre" />
      <site site="v101_centre" />
    </spatial>
    <spatial name="s48" stiffness="100000" springlength="0.01">
      <site site="v34_centre" />
      <site site="v35_centre" />
    </spatial>
    <spatial name="s49" stiffness="100000" springlength="0.01">
      <site site="v70_centre" />
      <site site="v71_centre" />
    </spatial>
    <spatial name="s50" stiffness="100000" springlength="0.01">
      <site site="v106_centre" />
      <site site="v107_centre" />
    </spatial>
    <spatial name="s51" stiffness="100000" springlength="0.01">
      <site site="v40_centre" />
      <site site="v41_centre" />
    </spatial>
    <spatial name="s52" stiffness="100000" springlength="0.01">
      <site site="v76_centre" />
      <site site="v77_centre" />
    </spatial>
    <spatial name="s53" stiffness="100000" springlength="0.01">
      <site site="v112_centre" />
      <site site="v113_centre" />
    </spatial>
    <spatial name="s54" stiffness="100000" springlength="0.01">
      <site site="v11_centre" />
      <site site="v12_centre" />
    </spatial>
    <spatial name="s55" stiffness="100000" springlength="0.01">
      <site site="v47_centre" />
      <site site="v48_centre" />
    </spatial>
    <spatial name="s56" stiffness="100000" springlength="0.01">
      <site site="v83_centre" />
      <site site="v84_centre" />
    </spatial>
    <spatial name="s57" stiffness="100000" springlength="0.01">
      <site site="v17_centre" />
      <site site="v18_centre" />
    </spatial>
    <spatial name="s58" stiffness="100000" springlength="0.01">
      <site site="v53_centre" />
      <site site="v54_centre" />
    </spatial>
    <spatial name="s59" stiffness="100000" springlength="0.01">
      <site site="v89_centre" />
      <site site="v90_centre" />
    </spatial>
    <spatial name="s60" stiffness="100000" springlength="0.01">
      <site site="v23_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="s61" stiffness="100000" springlength="0.01">
      <site site="v59_centre" />
      <site site="v60_centre" />
    </spatial>
    <spatial name="s62" stiffness="100000" springlength="0.01">
      <site site="v95_centre" />
      <site site="v96_centre" />
    </spatial>
    <spatial name="s63" stiffness="100000" springlength="0.01">
      <site site="v29_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s64" stiffness="100000" springlength="0.01">
      <site site="v65_centre" />
      <site site="v66_centre" />
    </spatial>
    <spatial name="s65" stiffness="100000" springlength="0.01">
      <site site="v101_centre" />
      <site site="v102_centre" />
    </spatial>
    <spatial name="s66" stiffness="100000" springlength="0.01">
      <site site="v35_centre" />
      <site site="v36_centre" />
    </spatial>
    <spatial name="s67" stiffness="100000" springlength="0.01">
      <site site="v71_centre" />
      <site site="v72_centre" />
    </spatial>
    <spatial name="s68" stiffness="100000" springlength="0.01">
      <site site="v107_centre" />
      <site site="v108_centre" />
    </spatial>
    <spatial name="s69" stiffness="100000" springlength="0.01">
      <site site="v41_centre" />
      <site site="v42_centre" />
    </spatial>
    <spatial name="s70" stiffness="100000" springlength="0.01">
      <site site="v77_centre" />
      <site site="v78_centre" />
    </spatial>
    <spatial name="s71" stiffness="100000" springlength="0.01">
      <site site="v113_centre" />
      <site site="v114_centre" />
    </spatial>
    <spatial name="s72" stiffness="100000" springlength="0.01">
      <site site="v12_centre" />
      <site site="v13_centre" />
    </spatial>
    <spatial name="s73" stiffness="100000" springlength="0.01">
      <site site="v48_centre" />
      <site site="v49_centre" />
    </spatial>
    <spatial name="s74" stiffness="100000" springlength="0.01">
      <site site="v84_centre" />
      <site site="v85_centre" />
    </spatial>
    <spatial name="s75" stiffness="100000" springlength="0.01">
      <site site="v18_centre" />
      <site site="v19_centre" />
    </spatial>
    <spatial name="s76" stiffness="100000" springlength="0.01">
      <site site="v54_centre" />
      <site site="v55_centre" />
    </spatial>
    <spatial name="s77" stiffness="100000" springlength="0.01">
      <site site="v90_centre" />
      <site site="v91_centre" />
    </spatial>
    <spatial name="s78" stiffness="100000" springlength="0.01">
      <site site="v24_centre" />
      <site site="v25_centre" />
    </spatial>
    <spatial name="s79" stiffness="100000" springlength="0.01">
      <site site="v60_centre" />
      <site site="v61_centre" />
    </spatial>
    <spatial name="s80" stiffness="100000" springlength="0.01">
      <site site="v96_centre" />
      <site site="v97_centre" />
    </spatial>
    <spatial name="s81" stiffness="100000" springlength="0.01">
      <site site="v30_centre" />
      <site site="v31_centre" />
    </spatial>
    <spatial name="s82" stiffness="100000" springlength="0.01">
      <site site="v66_centre" />
      <site site="v67_centre" />
    </spatial>
    <spatial name="s83" stiffness="100000" springlength="0.01">
      <site site="v102_centre" />
      <site site="v103_centre" />
    </spatial>
    <spatial name="s84" stiffness="100000" springlength="0.01">
      <site site="v0_centre" />
      <site site="v1_centre" />
    </spatial>
    <spatial name="s85" stiffness="100000" springlength="0.01">
      <site site="v4_centre" />
      <site site="v5_centre" />
    </spatial>
    <spatial name="s86" stiffness="100000" springlength="0.01">
      <site site="v36_centre" />
      <site site="v37_centre" />
    </spatial>
    <spatial name="s87" stiffness="100000" springlength="0.01">
      <site site="v72_centre" />
      <site site="v73_centre" />
    </spatial>
    <spatial name="s88" stiffness="100000" springlength="0.01">
      <site site="v108_centre" />
      <site site="v109_centre" />
    </spatial>
    <spatial name="s89" stiffness="100000" springlength="0.01">
      <site site="v2_centre" />
      <site site="v3_centre" />
    </spatial>
    <spatial name="s90" stiffness="100000" springlength="0.01">
      <site site="v6_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="s91" stiffness="100000" springlength="0.01">
      <site site="v42_centre" />
      <site site="v43_centre" />
    </spatial>
    <spatial name="s92" stiffness="100000" springlength="0.01">
      <site site="v78_centre" />
      <site site="v79_centre" />
    </spatial>
    <spatial name="s93" stiffness="100000" springlength="0.01">
      <site site="v114_centre" />
      <site site="v115_centre" />
    </spatial>
    <spatial name="s94" stiffness="100000" springlength="0.01">
      <site site="v8_centre" />
      <site site="v14_centre" />
    </spatial>
    <spatial name="s95" stiffness="100000" springlength="0.01">
      <site site="v44_centre" />
      <site site="v50_centre" />
    </spatial>
    <spatial name="s96" stiffness="100000" springlength="0.01">
      <site site="v80_centre" />
      <site site="v86_centre" />
    </spatial>
    <spatial name="s97" stiffness="100000" springlength="0.01">
      <site site="v14_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="s98" stiffness="100000" springlength="0.01">
      <site site="v50_centre" />
      <site site="v56_centre" />
    </spatial>
    <spatial name="s99" stiffness="100000" springlength="0.01">
      <site site="v86_centre" />
      <site site="v92_centre" />
    </spatial>
    <spatial name="s100" stiffness="100000" springlength="0.01">
      <site site="v20_centre" />
      <site site="v26_centre" />
    </spatial>
    <spatial name="s101" stiffness="100000" springlength="0.01">
      <site site="v56_centre" />
      <site site="v62_centre" />
    </spatial>
    <spatial name="s102" stiffness="100000" springlength="0.01">
      <site site="v92_centre" />
      <site site="v98_centre" />
    </spatial>
    <spatial name="s103" stiffness="100000" springlength="0.01">
      <site site="v26_centre" />
      <site site="v32_centre" />
    </spatial>
    <spatial name="s104" stiffness="100000" springlength="0.01">
      <site site="v62_centre" />
      <site site="v68_centre" />
    </spatial>
    <spatial name="s105" stiffness="100000" springlength="0.01">
      <site site="v98_centre" />
      <site site="v104_centre" />
    </spatial>
    <spatial name="s106" stiffness="100000" springlength="0.01">
      <site site="v32_centre" />
      <site site="v38_centre" />
    </spatial>
    <spatial name="s107" stiffness="100000" springlength="0.01">
      <site site="v68_centre" />
      <site site="v74_centre" />
    </spatial>
    <spatial name="s108" stiffness="100000" springlength="0.01">
      <site site="v104_centre" />
      <site site="v110_centre" />
    </spatial>
    <spatial name="s109" stiffness="100000" springlength="0.01">
      <site site="v9_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="s110" stiffness="100000" springlength="0.01">
      <site site="v45_centre" />
      <site site="v51_centre" />
    </spatial>
    <spatial name="s111" stiffness="100000" springlength="0.01">
      <site site="v81_centre" />
      <site site="v87_centre" />
    </spatial>
    <spatial name="s112" stiffness="100000" springlength="0.01">
      <site site="v15_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s113" stiffness="100000" springlength="0.01">
      <site site="v51_centre" />
      <site site="v57_centre" />
    </spatial>
    <spatial name="s114" stiffness="100000" springlength="0.01">
      <site site="v87_centre" />
      <site site="v93_centre" />
    </spatial>
    <spatial name="s115" stiffness="100000" springlength="0.01">
      <site site="v21_centre" />
      <site site="v27_centre" />
    </spatial>
    <spatial name="s116" stiffness="100000" springlength="0.01">
      <site site="v57_centre" />
      <site site="v63_centre" />
    </spatial>
    <spatial name="s117" stiffness="100000" springlength="0.01">
      <site site="v93_centre" />
      <site site="v99_centre" />
    </spatial>
    <spatial name="s118" stiffness="100000" springlength="0.01">
      <site site="v27_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="s119" stiffness="100000" springlength="0.01">
      <site site="v63_centre" />
      <site site="v69_centre" />
    </spatial>
    <spatial name="s120" stiffness="100000" springlength="0.01">
      <site site="v99_centre" />
      <site site="v105_centre" />
    </spatial>
    <spatial name="s121" stiffness="100000" springlength="0.01">
      <site site="v33_centre" />
      <site site="v39_centre" />
    </spatial>
    <spatial name="s122" stiffness="100000" springlength="0.01">
      <site site="v69_centre" />
      <site site="v75_centre" />
    </spatial>
    <spatial name="s123" stiffness="100000" springlength="0.01">
      <site site="v105_centre" />
      <site site="v111_centre" />
    </spatial>
    <spatial name="s124" stiffness="100000" springlength="0.01">
      <site site="v10_centre" />
      <site site="v16_centre" />
    </spatial>
    <spatial name="s125" stiffness="100000" springlength="0.01">
      <site site="v46_centre" />
      <site site="v52_centre" />
    </spatial>
    <spatial name="s126" stiffness="100000" springlength="0.01">
      <site site="v82_centre" />
      <site site="v88_centre" />
    </spatial>
    <spatial name="s127" stiffness="100000" springlength="0.01">
      <site site="v16_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="s128" stiffness="100000" springlength="0.01">
      <site site="v52_centre" />
      <site site="v58_centre" />
    </spatial>
    <spatial name="s129" stiffness="100000" springlength="0.01">
      <site site="v88_centre" />
      <site site="v94_centre" />
    </spatial>
    <spatial name="s130" stiffness="100000" springlength="0.01">
      <site site="v22_centre" />
      <site site="v28_centre" />
    </spatial>
    <spatial name="s131" stiffness="100000" springlength="0.01">
      <site site="v58_centre" />
      <site site="v64_centre" />
    </spatial>
    <spatial name="s132" stiffness="100000" springlength="0.01">
      <site site="v94_centre" />
      <site site="v100_centre" />
    </spatial>
    <spatial name="s133" stiffness="100000" springlength="0.01">
      <site site="v28_centre" />
      <site site="v34_centre" />
    </spatial>
    <spatial name="s134" stiffness="100000" springlength="0.01">
      <site site="v64_centre" />
      <site site="v70_centre" />
    </spatial>
    <spatial name="s135" stiffness="100000" springlength="0.01">
      <site site="v100_centre" />
      <site site="v106_centre" />
    </spatial>
    <spatial name="s136" stiffness="100000" springlength="0.01">
      <site site="v34_centre" />
      <site site="v40_centre" />
    </spatial>
    <spatial name="s137" stiffness="100000" springlength="0.01">
      <site site="v70_centre" />
      <site site="v76_centre" />
    </spatial>
    <spatial name="s138" stiffness="100000" springlength="0.01">
      <site site="v106_centre" />
      <site site="v112_centre" />
    </spatial>
    <spatial name="s139" stiffness="100000" springlength="0.01">
      <site site="v11_centre" />
      <site site="v17_centre" />
    </spatial>
    <spatial name="s140" stiffness="100000" springlength="0.01">
      <site site="v47_centre" />
      <site site="v53_centre" />
    </spatial>
    <spatial name="s141" stiffness="100000" springlength="0.01">
      <site site="v83_centre" />
      <site site="v89_centre" />
    </spatial>
    <spatial name="s142" stiffness="100000" springlength="0.01">
      <site site="v17_centre" />
      <site site="v23_centre" />
    </spatial>
    <spatial name="s143" stiffness="100000" springlength="0.01">
      <site site="v53_centre" />
      <site site="v59_centre" />
    </spatial>
    <spatial name="s144" stiffness="100000" springlength="0.01">
      <site site="v89_centre" />
      <site site="v95_centre" />
    </spatial>
    <spatial name="s145" stiffness="100000" springlength="0.01">
      <site site="v23_centre" />
      <site site="v29_centre" />
    </spatial>
    <spatial name="s146" stiffness="100000" springlength="0.01">
      <site site="v59_centre" />
      <site site="v65_centre" />
    </spatial>
    <spatial name="s147" stiffness="100000" springlength="0.01">
      <site site="v95_centre" />
      <site site="v101_centre" />
    </spatial>
    <spatial name="s148" stiffness="100000" springlength="0.01">
      <site site="v29_centre" />
      <site site="v35_centre" />
    </spatial>
    <spatial name="s149" stiffness="100000" springlength="0.01">
      <site site="v65_centre" />
      <site site="v71_centre" />
    </spatial>
    <spatial name="s150" stiffness="100000" springlength="0.01">
      <site site="v101_centre" />
      <site site="v107_centre" />
    </spatial>
    <spatial name="s151" stiffness="100000" springlength="0.01">
      <site site="v35_centre" />
      <site site="v41_centre" />
    </spatial>
    <spatial name="s152" stiffness="100000" springlength="0.01">
      <site site="v71_centre" />
      <site site="v77_centre" />
    </spatial>
    <spatial name="s153" stiffness="100000" springlength="0.01">
      <site site="v107_centre" />
      <site site="v113_centre" />
    </spatial>
    <spatial name="s154" stiffness="100000" springlength="0.01">
      <site site="v12_centre" />
      <site site="v18_centre" />
    </spatial>
    <spatial name="s155" stiffness="100000" springlength="0.01">
      <site site="v48_centre" />
      <site site="v54_centre" />
    </spatial>
    <spatial name="s156" stiffness="100000" springlength="0.01">
      <site site="v84_centre" />
      <site site="v90_centre" />
    </spatial>
    <spatial name="s157" stiffness="100000" springlength="0.01">
      <site site="v18_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="s158" stiffness="100000" springlength="0.01">
      <site site="v54_centre" />
      <site site="v60_centre" />
    </spatial>
    <spatial name="s159" stiffness="100000" springlength="0.01">
      <site site="v90_centre" />
      <site site="v96_centre" />
    </spatial>
    <spatial name="s160" stiffness="100000" springlength="0.01">
      <site site="v24_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s161" stiffness="100000" springlength="0.01">
      <site site="v60_centre" />
      <site site="v66_centre" />
    </spatial>
    <spatial name="s162" stiffness="100000" springlength="0.01">
      <site site="v96_centre" />
      <site site="v102_centre" />
    </spatial>
    <spatial name="s163" stiffness="100000" springlength="0.01">
      <site site="v30_centre" />
      <site site="v36_centre" />
    </spatial>
    <spatial name="s164" stiffness="100000" springlength="0.01">
      <site site="v66_centre" />
      <site site="v72_centre" />
    </spatial>
    <spatial name="s165" stiffness="100000" springlength="0.01">
      <site site="v102_centre" />
      <site site="v108_centre" />
    </spatial>
    <spatial name="s166" stiffness="100000" springlength="0.01">
      <site site="v0_centre" />
      <site site="v2_centre" />
    </spatial>
    <spatial name="s167" stiffness="100000" springlength="0.01">
      <site site="v4_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="s168" stiffness="100000" springlength="0.01">
      <site site="v36_centre" />
      <site site="v42_centre" />
    </spatial>
    <spatial name="s169" stiffness="100000" springlength="0.01">
      <site site="v72_centre" />
      <site site="v78_centre" />
    </spatial>
    <spatial name="s170" stiffness="100000" springlength="0.01">
      <site site="v108_centre" />
      <site site="v114_centre" />
    </spatial>
    <spatial name="s171" stiffness="100000" springlength="0.01">
      <site site="v13_centre" />
      <site site="v19_centre" />
    </spatial>
    <spatial name="s172" stiffness="100000" springlength="0.01">
      <site site="v49_centre" />
      <site site="v55_centre" />
    </spatial>
    <spatial name="s173" stiffness="100000" springlength="0.01">
      <site site="v85_centre" />
      <site site="v91_centre" />
    </spatial>
    <spatial name="s174" stiffness="100000" springlength="0.01">
      <site site="v19_centre" />
      <site site="v25_centre" />
    </spatial>
    <spatial name="s175" stiffness="100000" springlength="0.01">
      <site site="v55_centre" />
      <site site="v61_centre" />
    </spatial>
    <spatial name="s176" stiffness="100000" springlength="0.01">
      <site site="v91_centre" />
      <site site="v97_centre" />
    </spatial>
    <spatial name="s177" stiffness="100000" springlength="0.01">
      <site site="v25_centre" />
      <site site="v31_centre" />
    </spatial>
    <spatial name="s178" stiffness="100000" springlength="0.01">
      <site site="v61_centre" />
      <site site="v67_centre" />
    </spatial>
    <spatial name="s179" stiffness="100000" springlength="0.01">
      <site site="v97_centre" />
      <site site="v103_centre" />
    </spatial>
    <spatial name="s180" stiffness="100000" springlength="0.01">
      <site site="v31_centre" />
      <site site="v37_centre" />
    </spatial>
    <spatial name="s181" stiffness="100000" springlength="0.01">
      <site site="v67_centre" />
      <site site="v73_centre" />
    </spatial>
    <spatial name="s182" stiffness="100000" springlength="0.01">
      <site site="v103_centre" />
      <site site="v109_centre" />
    </spatial>
    <spatial name="s183" stiffness="100000" springlength="0.01">
      <site site="v1_centre" />
      <site site="v3_centre" />
    </spatial>
    <spatial name="s184" stiffness="100000" springlength="0.01">
      <site site="v5_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="s185" stiffness="100000" springlength="0.01">
      <site site="v37_centre" />
      <site site="v43_centre" />
    </spatial>
    <spatial name="s186" stiffness="100000" springlength="0.01">
      <site site="v73_centre" />
      <site site="v79_centre" />
    </spatial>
    <spatial name="s187" stiffness="100000" springlength="0.01">
      <site site="v109_centre" />
      <site site="v115_centre" />
    </spatial>
    <spatial name="s188" stiffness="100000" springlength="0.01">
      <site site="v8_centre" />
      <site site="v44_centre" />
    </spatial>
    <spatial name="s189" stiffness="100000" springlength="0.01">
      <site site="v44_centre" />
      <site site="v80_centre" />
    </spatial>
    <spatial name="s190" stiffness="100000" springlength="0.01">
      <site site="v14_centre" />
      <site site="v50_centre" />
    </spatial>
    <spatial name="s191" stiffness="100000" springlength="0.01">
      <site site="v50_centre" />
      <site site="v86_centre" />
    </spatial>
    <spatial name="s192" stiffness="100000" springlength="0.01">
      <site site="v20_centre" />
      <site site="v56_centre" />
    </spatial>
    <spatial name="s193" stiffness="100000" springlength="0.01">
      <site site="v56_centre" />
      <site site="v92_centre" />
    </spatial>
    <spatial name="s194" stiffness="100000" springlength="0.01">
      <site site="v26_centre" />
      <site site="v62_centre" />
    </spatial>
    <spatial name="s195" stiffness="100000" springlength="0.01">
      <site site="v62_centre" />
      <site site="v98_centre" />
    </spatial>
    <spatial name="s196" stiffness="100000" springlength="0.01">
      <site site="v32_centre" />
      <site site="v68_centre" />
    </spatial>
    <spatial name="s197" stiffness="100000" springlength="0.01">
      <site site="v68_centre" />
      <site site="v104_centre" />
    </spatial>
    <spatial name="s198" stiffness="100000" springlength="0.01">
      <site site="v38_centre" />
      <site site="v74_centre" />
    </spatial>
    <spatial name="s199" stiffness="100000" springlength="0.01">
      <site site="v74_centre" />
      <site site="v110_centre" />
    </spatial>
    <spatial name="s200" stiffness="100000" springlength="0.01">
      <site site="v9_centre" />
      <site site="v45_centre" />
    </spatial>
    <spatial name="s201" stiffness="100000" springlength="0.01">
      <site site="v45_centre" />
      <site site="v81_centre" />
    </spatial>
    <spatial name="s202" stiffness="100000" springlength="0.01">
      <site site="v15_centre" />
      <site site="v51_centre" />
    </spatial>
    <spatial name="s203" stiffness="100000" springlength="0.01">
      <site site="v51_centre" />
      <site site="v87_centre" />
    </spatial>
    <spatial name="s204" stiffness="100000" springlength="0.01">
      <site site="v21_centre" />
      <site site="v57_centre" />
    </spatial>
    <spatial name="s205" stiffness="100000" springlength="0.01">
      <site site="v57_centre" />
      <site site="v93_centre" />
    </spatial>
    <spatial name="s206" stiffness="100000" springlength="0.01">
      <site site="v27_centre" />
      <site site="v63_centre" />
    </spatial>
    <spatial name="s207" stiffness="100000" springlength="0.01">
      <site site="v63_centre" />
      <site site="v99_centre" />
    </spatial>
    <spatial name="s208" stiffness="100000" springlength="0.01">
      <site site="v33_centre" />
      <site site="v69_centre" />
    </spatial>
    <spatial name="s209" stiffness="100000" springlength="0.01">
      <site site="v69_centre" />
      <site site="v105_centre" />
    </spatial>
    <spatial name="s210" stiffness="100000" springlength="0.01">
      <site site="v39_centre" />
      <site site="v75_centre" />
    </spatial>
    <spatial name="s211" stiffness="100000" springlength="0.01">
      <site site="v75_centre" />
      <site site="v111_centre" />
    </spatial>
    <spatial name="s212" stiffness="100000" springlength="0.01">
      <site site="v10_centre" />
      <site site="v46_centre" />
    </spatial>
    <spatial name="s213" stiffness="100000" springlength="0.01">
      <site site="v46_centre" />
      <site site="v82_centre" />
    </spatial>
    <spatial name="s214" stiffness="100000" springlength="0.01">
      <site site="v16_centre" />
      <site site="v52_centre" />
    </spatial>
    <spatial name="s215" stiffness="100000" springlength="0.01">
      <site site="v52_centre" />
      <site site="v88_centre" />
    </spatial>
    <spatial name="s216" stiffness="100000" springlength="0.01">
      <site site="v22_centre" />
      <site site="v58_centre" />
    </spatial>
    <spatial name="s217" stiffness="100000" springlength="0.01">
      <site site="v58_centre" />
      <site site="v94_centre" />
    </spatial>
    <spatial name="s218" stiffness="100000" springlength="0.01">
      <site site="v28_centre" />
      <site site="v64_centre" />
    </spatial>
    <spatial name="s219" stiffness="100000" springlength="0.01">
      <site site="v64_centre" />
      <site site="v100_centre" />
    </spatial>
    <spatial name="s220" stiffness="100000" springlength="0.01">
      <site site="v34_centre" />
      <site site="v70_centre" />
    </spatial>
    <spatial name="s221" stiffness="100000" springlength="0.01">
      <site site="v70_centre" />
      <site site="v106_centre" />
    </spatial>
    <spatial name="s222" stiffness="100000" springlength="0.01">
      <site site="v40_centre" />
      <site site="v76_centre" />
    </spatial>
    <spatial name="s223" stiffness="100000" springlength="0.01">
      <site site="v76_centre" />
      <site site="v112_centre" />
    </spatial>
    <spatial name="s224" stiffness="100000" springlength="0.01">
      <site site="v11_centre" />
      <site site="v47_centre" />
    </spatial>
    <spatial name="s225" stiffness="100000" springlength="0.01">
      <site site="v47_centre" />
      <site site="v83_centre" />
    </spatial>
    <spatial name="s226" stiffness="100000" springlength="0.01">
      <site site="v17_centre" />
      <site site="v53_centre" />
    </spatial>
    <spatial name="s227" stiffness="100000" springlength="0.01">
      <site site="v53_centre" />
      <site site="v89_centre" />
    </spatial>
    <spatial name="s228" stiffness="100000" springlength="0.01">
      <site site="v23_centre" />
      <site site="v59_centre" />
    </spatial>
    <spatial name="s229" stiffness="100000" springlength="0.01">
      <site site="v59_centre" />
      <site site="v95_centre" />
    </spatial>
    <spatial name="s230" stiffness="100000" springlength="0.01">
      <site site="v29_centre" />
      <site site="v65_centre" />
    </spatial>
    <spatial name="s231" stiffness="100000" springlength="0.01">
      <site site="v65_centre" />
      <site site="v101_centre" />
    </spatial>
    <spatial name="s232" stiffness="100000" springlength="0.01">
      <site site="v35_centre" />
      <site site="v71_centre" />
    </spatial>
    <spatial name="s233" stiffness="100000" springlength="0.01">
      <site site="v71_centre" />
      <site site="v107_centre" />
    </spatial>
    <spatial name="s234" stiffness="100000" springlength="0.01">
      <site site="v41_centre" />
      <site site="v77_centre" />
    </spatial>
    <spatial name="s235" stiffness="100000" springlength="0.01">
      <site site="v77_centre" />
      <site site="v113_centre" />
    </spatial>
    <spatial name="s236" stiffness="100000" springlength="0.01">
      <site site="v12_centre" />
      <site site="v48_centre" />
    </spatial>
    <spatial name="s237" stiffness="100000" springlength="0.01">
      <site site="v48_centre" />
      <site site="v84_centre" />
    </spatial>
    <spatial name="s238" stiffness="100000" springlength="0.01">
      <site site="v18_centre" />
      <site site="v54_centre" />
    </spatial>
    <spatial name="s239" stiffness="100000" springlength="0.01">
      <site site="v54_centre" />
      <site site="v90_centre" />
    </spatial>
    <spatial name="s240" stiffness="100000" springlength="0.01">
      <site site="v24_centre" />
      <site site="v60_centre" />
    </spatial>
    <spatial name="s241" stiffness="100000" springlength="0.01">
      <site site="v60_centre" />
      <site site="v96_centre" />
    </spatial>
    <spatial name="s242" stiffness="100000" springlength="0.01">
      <site site="v30_centre" />
      <site site="v66_centre" />
    </spatial>
    <spatial name="s243" stiffness="100000" springlength="0.01">
      <site site="v66_centre" />
      <site site="v102_centre" />
    </spatial>
    <spatial name="s244" stiffness="100000" springlength="0.01">
      <site site="v0_centre" />
      <site site="v4_centre" />
    </spatial>
    <spatial name="s245" stiffness="100000" springlength="0.01">
      <site site="v4_centre" />
      <site site="v36_centre" />
    </spatial>
    <spatial name="s246" stiffness="100000" springlength="0.01">
      <site site="v36_centre" />
      <site site="v72_centre" />
    </spatial>
    <spatial name="s247" stiffness="100000" springlength="0.01">
      <site site="v72_centre" />
      <site site="v108_centre" />
    </spatial>
    <spatial name="s248" stiffness="100000" springlength="0.01">
      <site site="v2_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="s249" stiffness="100000" springlength="0.01">
      <site site="v6_centre" />
      <site site="v42_centre" />
    </spatial>
    <spatial name="s250" stiffness="100000" springlength="0.01">
      <site site="v42_centre" />
      <site site="v78_centre" />
    </spatial>
    <spatial name="s251" stiffness="100000" springlength="0.01">
      <site site="v78_centre" />
      <site site="v114_centre" />
    </spatial>
    <spatial name="s252" stiffness="100000" springlength="0.01">
      <site site="v13_centre" />
      <site site="v49_centre" />
    </spatial>
    <spatial name="s253" stiffness="100000" springlength="0.01">
      <site site="v49_centre" />
      <site site="v85_centre" />
    </spatial>
    <spatial name="s254" stiffness="100000" springlength="0.01">
      <site site="v19_centre" />
      <site site="v55_centre" />
    </spatial>
    <spatial name="s255" stiffness="100000" springlength="0.01">
      <site site="v55_centre" />
      <site site="v91_centre" />
    </spatial>
    <spatial name="s256" stiffness="100000" springlength="0.01">
      <site site="v25_centre" />
      <site site="v61_centre" />
    </spatial>
    <spatial name="s257" stiffness="100000" springlength="0.01">
      <site site="v61_centre" />
      <site site="v97_centre" />
    </spatial>
    <spatial name="s258" stiffness="100000" springlength="0.01">
      <site site="v31_centre" />
      <site site="v67_centre" />
    </spatial>
    <spatial name="s259" stiffness="100000" springlength="0.01">
      <site site="v67_centre" />
      <site site="v103_centre" />
    </spatial>
    <spatial name="s260" stiffness="100000" springlength="0.01">
      <site site="v1_centre" />
      <site site="v5_centre" />
    </spatial>
    <spatial name="s261" stiffness="100000" springlength="0.01">
      <site site="v5_centre" />
      <site site="v37_centre" />
    </spatial>
    <spatial name="s262" stiffness="100000" springlength="0.01">
      <site site="v37_centre" />
      <site site="v73_centre" />
    </spatial>
    <spatial name="s263" stiffness="100000" springlength="0.01">
      <site site="v73_centre" />
      <site site="v109_centre" />
    </spatial>
    <spatial name="s264" stiffness="100000" springlength="0.01">
      <site site="v3_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="s265" stiffness="100000" springlength="0.01">
      <site site="v7_centre" />
      <site site="v43_centre" />
    </spatial>
    <spatial name="s266" stiffness="100000" springlength="0.01">
      <site site="v43_centre" />
      <site site="v79_centre" />
    </spatial>
    <spatial name="s267" stiffness="100000" springlength="0.01">
      <site site="v79_centre" />
      <site site="v115_centre" />
    </spatial>
    <spatial name="s268" stiffness="50000" springlength="0.0141421">
      <site site="v8_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="s269" stiffness="50000" springlength="0.0141421">
      <site site="v44_centre" />
      <site site="v51_centre" />
    </spatial>
    <spatial name="s270" stiffness="50000" springlength="0.0141421">
      <site site="v80_centre" />
      <site site="v87_centre" />
    </spatial>
    <spatial name="s271" stiffness="50000" springlength="0.0141421">
      <site site="v14_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s272" stiffness="50000" springlength="0.0141421">
      <site site="v50_centre" />
      <site site="v57_centre" />
    </spatial>
    <spatial name="s273" stiffness="50000" springlength="0.0141421">
      <site site="v86_centre" />
      <site site="v93_centre" />
    </spatial>
    <spatial name="s274" stiffness="50000" springlength="0.0141421">
      <site site="v20_centre" />
      <site site="v27_centre" />
    </spatial>
    <spatial name="s275" stiffness="50000" springlength="0.0141421">
      <site site="v56_centre" />
      <site site="v63_centre" />
    </spatial>
    <spatial name="s276" stiffness="50000" springlength="0.0141421">
      <site site="v92_centre" />
      <site site="v99_centre" />
    </spatial>
    <spatial name="s277" stiffness="50000" springlength="0.0141421">
      <site site="v26_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="s278" stiffness="50000" springlength="0.0141421">
      <site site="v62_centre" />
      <site site="v69_centre" />
    </spatial>
    <spatial name="s279" stiffness="50000" springlength="0.0141421">
      <site site="v98_centre" />
      <site site="v105_centre" />
    </spatial>
    <spatial name="s280" stiffness="50000" springlength="0.0141421">
      <site site="v32_centre" />
      <site site="v39_centre" />
    </spatial>
    <spatial name="s281" stiffness="50000" springlength="0.0141421">
      <site site="v68_centre" />
      <site site="v75_centre" />
    </spatial>
    <spatial name="s282" stiffness="50000" springlength="0.0141421">
      <site site="v104_centre" />
      <site site="v111_centre" />
    </spatial>
    <spatial name="s283" stiffness="50000" springlength="0.0141421">
      <site site="v9_centre" />
      <site site="v16_centre" />
    </spatial>
    <spatial name="s284" stiffness="50000" springlength="0.0141421">
      <site site="v45_centre" />
      <site site="v52_centre" />
    </spatial>
    <spatial name="s285" stiffness="50000" springlength="0.0141421">
      <site site="v81_centre" />
      <site site="v88_centre" />
    </spatial>
    <spatial name="s286" stiffness="50000" springlength="0.0141421">
      <site site="v15_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="s287" stiffness="50000" springlength="0.0141421">
      <site site="v51_centre" />
      <site site="v58_centre" />
    </spatial>
    <spatial name="s288" stiffness="50000" springlength="0.0141421">
      <site site="v87_centre" />
      <site site="v94_centre" />
    </spatial>
    <spatial name="s289" stiffness="50000" springlength="0.0141421">
      <site site="v21_centre" />
      <site site="v28_centre" />
    </spatial>
    <spatial name="s290" stiffness="50000" springlength="0.0141421">
      <site site="v57_centre" />
      <site site="v64_centre" />
    </spatial>
    <spatial name="s291" stiffness="50000" springlength="0.0141421">
      <site site="v93_centre" />
      <site site="v100_centre" />
    </spatial>
    <spatial name="s292" stiffness="50000" springlength="0.0141421">
      <site site="v27_centre" />
      <site site="v34_centre" />
    </spatial>
    <spatial name="s293" stiffness="50000" springlength="0.0141421">
      <site site="v63_centre" />
      <site site="v70_centre" />
    </spatial>
    <spatial name="s294" stiffness="50000" springlength="0.0141421">
      <site site="v99_centre" />
      <site site="v106_centre" />
    </spatial>
    <spatial name="s295" stiffness="50000" springlength="0.0141421">
      <site site="v33_centre" />
      <site site="v40_centre" />
    </spatial>
    <spatial name="s296" stiffness="50000" springlength="0.0141421">
      <site site="v69_centre" />
      <site site="v76_centre" />
    </spatial>
    <spatial name="s297" stiffness="50000" springlength="0.0141421">
      <site site="v105_centre" />
      <site site="v112_centre" />
    </spatial>
    <spatial name="s298" stiffness="50000" springlength="0.0141421">
      <site site="v10_centre" />
      <site site="v17_centre" />
    </spatial>
    <spatial name="s299" stiffness="50000" springlength="0.0141421">
      <site site="v46_centre" />
      <site site="v53_centre" />
    </spatial>
    <spatial name="s300" stiffness="50000" springlength="0.0141421">
      <site site="v82_centre" />
      <site site="v89_centre" />
    </spatial>
    <spatial name="s301" stiffness="50000" springlength="0.0141421">
      <site site="v16_centre" />
      <site site="v23_centre" />
    </spatial>
    <spatial name="s302" stiffness="50000" springlength="0.0141421">
      <site site="v52_centre" />
      <site site="v59_centre" />
    </spatial>
    <spatial name="s303" stiffness="50000" springlength="0.0141421">
      <site site="v88_centre" />
      <site site="v95_centre" />
    </spatial>
    <spatial name="s304" stiffness="50000" springlength="0.0141421">
      <site site="v22_centre" />
      <site site="v29_centre" />
    </spatial>
    <spatial name="s305" stiffness="50000" springlength="0.0141421">
      <site site="v58_centre" />
      <site site="v65_centre" />
    </spatial>
    <spatial name="s306" stiffness="50000" springlength="0.0141421">
      <site site="v94_centre" />
      <site site="v101_centre" />
    </spatial>
    <spatial name="s307" stiffness="50000" springlength="0.0141421">
      <site site="v28_centre" />
      <site site="v35_centre" />
    </spatial>
    <spatial name="s308" stiffness="50000" springlength="0.0141421">
      <site site="v64_centre" />
      <site site="v71_centre" />
    </spatial>
    <spatial name="s309" stiffness="50000" springlength="0.0141421">
      <site site="v100_centre" />
      <site site="v107_centre" />
    </spatial>
    <spatial name="s310" stiffness="50000" springlength="0.0141421">
      <site site="v34_centre" />
      <site site="v41_centre" />
    </spatial>
    <spatial name="s311" stiffness="50000" springlength="0.0141421">
      <site site="v70_centre" />
      <site site="v77_centre" />
    </spatial>
    <spatial name="s312" stiffness="50000" springlength="0.0141421">
      <site site="v106_centre" />
      <site site="v113_centre" />
    </spatial>
    <spatial name="s313" stiffness="50000" springlength="0.0141421">
      <site site="v11_centre" />
      <site site="v18_centre" />
    </spatial>
    <spatial name="s314" stiffness="50000" springlength="0.0141421">
      <site site="v47_centre" />
      <site site="v54_centre" />
    </spatial>
    <spatial name="s315" stiffness="50000" springlength="0.0141421">
      <site site="v83_centre" />
      <site site="v90_centre" />
    </spatial>
    <spatial name="s316" stiffness="50000" springlength="0.0141421">
      <site site="v17_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="s317" stiffness="50000" springlength="0.0141421">
      <site site="v53_centre" />
      <site site="v60_centre" />
    </spatial>
    <spatial name="s318" stiffness="50000" springlength="0.0141421">
      <site site="v89_centre" />
      <site site="v96_centre" />
    </spatial>
    <spatial name="s319" stiffness="50000" springlength="0.0141421">
      <site site="v23_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s320" stiffness="50000" springlength="0.0141421">
      <site site="v59_centre" />
      <site site="v66_centre" />
    </spatial>
    <spatial name="s321" stiffness="50000" springlength="0.0141421">
      <site site="v95_centre" />
      <site site="v102_centre" />
    </spatial>
    <spatial name="s322" stiffness="50000" springlength="0.0141421">
      <site site="v29_centre" />
      <site site="v36_centre" />
    </spatial>
    <spatial name="s323" stiffness="50000" springlength="0.0141421">
      <site site="v65_centre" />
      <site site="v72_centre" />
    </spatial>
    <spatial name="s324" stiffness="50000" springlength="0.0141421">
      <site site="v101_centre" />
      <site site="v108_centre" />
    </spatial>
    <spatial name="s325" stiffness="50000" springlength="0.0141421">
      <site site="v35_centre" />
      <site site="v42_centre" />
    </spatial>
    <spatial name="s326" stiffness="50000" springlength="0.0141421">
      <site site="v71_centre" />
      <site site="v78_centre" />
    </spatial>
    <spatial name="s327" stiffness="50000" springlength="0.0141421">
      <site site="v107_centre" />
      <site site="v114_centre" />
    </spatial>
    <spatial name="s328" stiffness="50000" springlength="0.0141421">
      <site site="v12_centre" />
      <site site="v19_centre" />
    </spatial>
    <spatial name="s329" stiffness="50000" springlength="0.0141421">
      <site site="v48_centre" />
      <site site="v55_centre" />
    </spatial>
    <spatial name="s330" stiffness="50000" springlength="0.0141421">
      <site site="v84_centre" />
      <site site="v91_centre" />
    </spatial>
    <spatial name="s331" stiffness="50000" springlength="0.0141421">
      <site site="v18_centre" />
      <site site="v25_centre" />
    </spatial>
    <spatial name="s332" stiffness="50000" springlength="0.0141421">
      <site site="v54_centre" />
      <site site="v61_centre" />
    </spatial>
    <spatial name="s333" stiffness="50000" springlength="0.0141421">
      <site site="v90_centre" />
      <site site="v97_centre" />
    </spatial>
    <spatial name="s334" stiffness="50000" springlength="0.0141421">
      <site site="v24_centre" />
      <site site="v31_centre" />
    </spatial>
    <spatial name="s335" stiffness="50000" springlength="0.0141421">
      <site site="v60_centre" />
      <site site="v67_centre" />
    </spatial>
    <spatial name="s336" stiffness="50000" springlength="0.0141421">
      <site site="v96_centre" />
      <site site="v103_centre" />
    </spatial>
    <spatial name="s337" stiffness="50000" springlength="0.0141421">
      <site site="v30_centre" />
      <site site="v37_centre" />
    </spatial>
    <spatial name="s338" stiffness="50000" springlength="0.0141421">
      <site site="v66_centre" />
      <site site="v73_centre" />
    </spatial>
    <spatial name="s339" stiffness="50000" springlength="0.0141421">
      <site site="v102_centre" />
      <site site="v109_centre" />
    </spatial>
    <spatial name="s340" stiffness="50000" springlength="0.0141421">
      <site site="v0_centre" />
      <site site="v3_centre" />
    </spatial>
    <spatial name="s341" stiffness="50000" springlength="0.0141421">
      <site site="v4_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="s342" stiffness="50000" springlength="0.0141421">
      <site site="v36_centre" />
      <site site="v43_centre" />
    </spatial>
    <spatial name="s343" stiffness="50000" springlength="0.0141421">
      <site site="v72_centre" />
      <site site="v79_centre" />
    </spatial>
    <spatial name="s344" stiffness="50000" springlength="0.0141421">
      <site site="v108_centre" />
      <site site="v115_centre" />
    </spatial>
    <spatial name="s345" stiffness="50000" springlength="0.0141421">
      <site site="v9_centre" />
      <site site="v14_centre" />
    </spatial>
    <spatial name="s346" stiffness="50000" springlength="0.0141421">
      <site site="v45_centre" />
      <site site="v50_centre" />
    </spatial>
    <spatial name="s347" stiffness="50000" springlength="0.0141421">
      <site site="v81_centre" />
      <site site="v86_centre" />
    </spatial>
    <spatial name="s348" stiffness="50000" springlength="0.0141421">
      <site site="v15_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="s349" stiffness="50000" springlength="0.0141421">
      <site site="v51_centre" />
      <site site="v56_centre" />
    </spatial>
    <spatial name="s350" stiffness="50000" springlength="0.0141421">
      <site site="v87_centre" />
      <site site="v92_centre" />
    </spatial>
    <spatial name="s351" stiffness="50000" springlength="0.0141421">
      <site site="v21_centre" />
      <site site="v26_centre" />
    </spatial>
    <spatial name="s352" stiffness="50000" springlength="0.0141421">
      <site site="v57_centre" />
      <site site="v62_centre" />
    </spatial>
    <spatial name="s353" stiffness="50000" springlength="0.0141421">
      <site site="v93_centre" />
      <site site="v98_centre" />
    </spatial>
    <spatial name="s354" stiffness="50000" springlength="0.0141421">
      <site site="v27_centre" />
      <site site="v32_centre" />
    </spatial>
    <spatial name="s355" stiffness="50000" springlength="0.0141421">
      <site site="v63_centre" />
      <site site="v68_centre" />
    </spatial>
    <spatial name="s356" stiffness="50000" springlength="0.0141421">
      <site site="v99_centre" />
      <site site="v104_centre" />
    </spatial>
    <spatial name="s357" stiffness="50000" springlength="0.0141421">
      <site site="v33_centre" />
      <site site="v38_centre" />
    </spatial>
    <spatial name="s358" stiffness="50000" springlength="0.0141421">
      <site site="v69_centre" />
      <site site="v74_centre" />
    </spatial>
    <spatial name="s359" stiffness="50000" springlength="0.0141421">
      <site site="v105_centre" />
      <site site="v110_centre" />
    </spatial>
    <spatial name="s360" stiffness="50000" springlength="0.0141421">
      <site site="v10_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="s361" stiffness="50000" springlength="0.0141421">
      <site site="v46_centre" />
      <site site="v51_centre" />
    </spatial>
    <spatial name="s362" stiffness="50000" springlength="0.0141421">
      <site site="v82_centre" />
      <site site="v87_centre" />
    </spatial>
    <spatial name="s363" stiffness="50000" springlength="0.0141421">
      <site site="v16_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s364" stiffness="50000" springlength="0.0141421">
      <site site="v52_centre" />
      <site site="v57_centre" />
    </spatial>
    <spatial name="s365" stiffness="50000" springlength="0.0141421">
      <site site="v88_centre" />
      <site site="v93_centre" />
    </spatial>
    <spatial name="s366" stiffness="50000" springlength="0.0141421">
      <site site="v22_centre" />
      <site site="v27_centre" />
    </spatial>
    <spatial name="s367" stiffness="50000" springlength="0.0141421">
      <site site="v58_centre" />
      <site site="v63_centre" />
    </spatial>
    <spatial name="s368" stiffness="50000" springlength="0.0141421">
      <site site="v94_centre" />
      <site site="v99_centre" />
    </spatial>
    <spatial name="s369" stiffness="50000" springlength="0.0141421">
      <site site="v28_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="s370" stiffness="50000" springlength="0.0141421">
      <site site="v64_centre" />
      <site site="v69_centre" />
    </spatial>
    <spatial name="s371" stiffness="50000" springlength="0.0141421">
      <site site="v100_centre" />
      <site site="v105_centre" />
    </spatial>
    <spatial name="s372" stiffness="50000" springlength="0.0141421">
      <site site="v34_centre" />
      <site site="v39_centre" />
    </spatial>
    <spatial name="s373" stiffness="50000" springlength="0.0141421">
      <site site="v70_centre" />
      <site site="v75_centre" />
    </spatial>
    <spatial name="s374" stiffness="50000" springlength="0.0141421">
      <site site="v106_centre" />
      <site site="v111_centre" />
    </spatial>
    <spatial name="s375" stiffness="50000" springlength="0.0141421">
      <site site="v11_centre" />
      <site site="v16_centre" />
    </spatial>
    <spatial name="s376" stiffness="50000" springlength="0.0141421">
      <site site="v47_centre" />
      <site site="v52_centre" />
    </spatial>
    <spatial name="s377" stiffness="50000" springlength="0.0141421">
      <site site="v83_centre" />
      <site site="v88_centre" />
    </spatial>
    <spatial name="s378" stiffness="50000" springlength="0.0141421">
      <site site="v17_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="s379" stiffness="50000" springlength="0.0141421">
      <site site="v53_centre" />
      <site site="v58_centre" />
    </spatial>
    <spatial name="s380" stiffness="50000" springlength="0.0141421">
      <site site="v89_centre" />
      <site site="v94_centre" />
    </spatial>
    <spatial name="s381" stiffness="50000" springlength="0.0141421">
      <site site="v23_centre" />
      <site site="v28_centre" />
    </spatial>
    <spatial name="s382" stiffness="50000" springlength="0.0141421">
      <site site="v59_centre" />
      <site site="v64_centre" />
    </spatial>
    <spatial name="s383" stiffness="50000" springlength="0.0141421">
      <site site="v95_centre" />
      <site site="v100_centre" />
    </spatial>
    <spatial name="s384" stiffness="50000" springlength="0.0141421">
      <site site="v29_centre" />
      <site site="v34_centre" />
    </spatial>
    <spatial name="s385" stiffness="50000" springlength="0.0141421">
      <site site="v65_centre" />
      <site site="v70_centre" />
    </spatial>
    <spatial name="s386" stiffness="50000" springlength="0.0141421">
      <site site="v101_centre" />
      <site site="v106_centre" />
    </spatial>
    <spatial name="s387" stiffness="50000" springlength="0.0141421">
      <site site="v35_centre" />
      <site site="v40_centre" />
    </spatial>
    <spatial name="s388" stiffness="50000" springlength="0.0141421">
      <site site="v71_centre" />
      <site site="v76_centre" />
    </spatial>
    <spatial name="s389" stiffness="50000" springlength="0.0141421">
      <site site="v107_centre" />
      <site site="v112_centre" />
    </spatial>
    <spatial name="s390" stiffness="50000" springlength="0.0141421">
      <site site="v12_centre" />
      <site site="v17_centre" />
    </spatial>
    <spatial name="s391" stiffness="50000" springlength="0.0141421">
      <site site="v48_centre" />
      <site site="v53_centre" />
    </spatial>
    <spatial name="s392" stiffness="50000" springlength="0.0141421">
      <site site="v84_centre" />
      <site site="v89_centre" />
    </spatial>
    <spatial name="s393" stiffness="50000" springlength="0.0141421">
      <site site="v18_centre" />
      <site site="v23_centre" />
    </spatial>
    <spatial name="s394" stiffness="50000" springlength="0.0141421">
      <site site="v54_centre" />
      <site site="v59_centre" />
    </spatial>
    <spatial name="s395" stiffness="50000" springlength="0.0141421">
      <site site="v90_centre" />
      <site site="v95_centre" />
    </spatial>
    <spatial name="s396" stiffness="50000" springlength="0.0141421">
      <site site="v24_centre" />
      <site site="v29_centre" />
    </spatial>
    <spatial name="s397" stiffness="50000" springlength="0.0141421">
      <site site="v60_centre" />
      <site site="v65_centre" />
    </spatial>
    <spatial name="s398" stiffness="50000" springlength="0.0141421">
      <site site="v96_centre" />
      <site site="v101_centre" />
    </spatial>
    <spatial name="s399" stiffness="50000" springlength="0.0141421">
      <site site="v30_centre" />
      <site site="v35_centre" />
    </spatial>
    <spatial name="s400" stiffness="50000" springlength="0.0141421">
      <site site="v66_centre" />
      <site site="v71_centre" />
    </spatial>
    <spatial name="s401" stiffness="50000" springlength="0.0141421">
      <site site="v102_centre" />
      <site site="v107_centre" />
    </spatial>
    <spatial name="s402" stiffness="50000" springlength="0.0141421">
      <site site="v36_centre" />
      <site site="v41_centre" />
    </spatial>
    <spatial name="s403" stiffness="50000" springlength="0.0141421">
      <site site="v72_centre" />
      <site site="v77_centre" />
    </spatial>
    <spatial name="s404" stiffness="50000" springlength="0.0141421">
      <site site="v108_centre" />
      <site site="v113_centre" />
    </spatial>
    <spatial name="s405" stiffness="50000" springlength="0.0141421">
      <site site="v13_centre" />
      <site site="v18_centre" />
    </spatial>
    <spatial name="s406" stiffness="50000" springlength="0.0141421">
      <site site="v49_centre" />
      <site site="v54_centre" />
    </spatial>
    <spatial name="s407" stiffness="50000" springlength="0.0141421">
      <site site="v85_centre" />
      <site site="v90_centre" />
    </spatial>
    <spatial name="s408" stiffness="50000" springlength="0.0141421">
      <site site="v19_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="s409" stiffness="50000" springlength="0.0141421">
      <site site="v55_centre" />
      <site site="v60_centre" />
    </spatial>
    <spatial name="s410" stiffness="50000" springlength="0.0141421">
      <site site="v91_centre" />
      <site site="v96_centre" />
    </spatial>
    <spatial name="s411" stiffness="50000" springlength="0.0141421">
      <site site="v25_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s412" stiffness="50000" springlength="0.0141421">
      <site site="v61_centre" />
      <site site="v66_centre" />
    </spatial>
    <spatial name="s413" stiffness="50000" springlength="0.0141421">
      <site site="v97_centre" />
      <site site="v102_centre" />
    </spatial>
    <spatial name="s414" stiffness="50000" springlength="0.0141421">
      <site site="v31_centre" />
      <site site="v36_centre" />
    </spatial>
    <spatial name="s415" stiffness="50000" springlength="0.0141421">
      <site site="v67_centre" />
      <site site="v72_centre" />
    </spatial>
    <spatial name="s416" stiffness="50000" springlength="0.0141421">
      <site site="v103_centre" />
      <site site="v108_centre" />
    </spatial>
    <spatial name="s417" stiffness="50000" springlength="0.0141421">
      <site site="v1_centre" />
      <site site="v2_centre" />
    </spatial>
    <spatial name="s418" stiffness="50000" springlength="0.0141421">
      <site site="v5_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="s419" stiffness="50000" springlength="0.0141421">
      <site site="v37_centre" />
      <site site="v42_centre" />
    </spatial>
    <spatial name="s420" stiffness="50000" springlength="0.0141421">
      <site site="v73_centre" />
      <site site="v78_centre" />
    </spatial>
    <spatial name="s421" stiffness="50000" springlength="0.0141421">
      <site site="v109_centre" />
      <site site="v114_centre" />
    </spatial>
    <spatial name="s422" stiffness="50000" springlength="0.0141421">
      <site site="v8_centre" />
      <site site="v45_centre" />
    </spatial>
    <spatial name="s423" stiffness="50000" springlength="0.0141421">
      <site site="v44_centre" />
      <site site="v81_centre" />
    </spatial>
    <spatial name="s424" stiffness="50000" springlength="0.0141421">
      <site site="v14_centre" />
      <site site="v51_centre" />
    </spatial>
    <spatial name="s425" stiffness="50000" springlength="0.0141421">
      <site site="v50_centre" />
      <site site="v87_centre" />
    </spatial>
    <spatial name="s426" stiffness="50000" springlength="0.0141421">
      <site site="v20_centre" />
      <site site="v57_centre" />
    </spatial>
    <spatial name="s427" stiffness="50000" springlength="0.0141421">
      <site site="v56_centre" />
      <site site="v93_centre" />
    </spatial>
    <spatial name="s428" stiffness="50000" springlength="0.0141421">
      <site site="v26_centre" />
      <site site="v63_centre" />
    </spatial>
    <spatial name="s429" stiffness="50000" springlength="0.0141421">
      <site site="v62_centre" />
      <site site="v99_centre" />
    </spatial>
    <spatial name="s430" stiffness="50000" springlength="0.0141421">
      <site site="v32_centre" />
      <site site="v69_centre" />
    </spatial>
    <spatial name="s431" stiffness="50000" springlength="0.0141421">
      <site site="v68_centre" />
      <site site="v105_centre" />
    </spatial>
    <spatial name="s432" stiffness="50000" springlength="0.0141421">
      <site site="v38_centre" />
      <site site="v75_centre" />
    </spatial>
    <spatial name="s433" stiffness="50000" springlength="0.0141421">
      <site site="v74_centre" />
      <site site="v111_centre" />
    </spatial>
    <spatial name="s434" stiffness="50000" springlength="0.0141421">
      <site site="v9_centre" />
      <site site="v46_centre" />
    </spatial>
    <spatial name="s435" stiffness="50000" springlength="0.0141421">
      <site site="v45_centre" />
      <site site="v82_centre" />
    </spatial>
    <spatial name="s436" stiffness="50000" springlength="0.0141421">
      <site site="v15_centre" />
      <site site="v52_centre" />
    </spatial>
    <spatial name="s437" stiffness="50000" springlength="0.0141421">
      <site site="v51_centre" />
      <site site="v88_centre" />
    </spatial>
    <spatial name="s438" stiffness="50000" springlength="0.0141421">
      <site site="v21_centre" />
      <site site="v58_centre" />
    </spatial>
    <spatial name="s439" stiffness="50000" springlength="0.0141421">
      <site site="v57_centre" />
      <site site="v94_centre" />
    </spatial>
    <spatial name="s440" stiffness="50000" springlength="0.0141421">
      <site site="v27_centre" />
      <site site="v64_centre" />
    </spatial>
    <spatial name="s441" stiffness="50000" springlength="0.0141421">
      <site site="v63_centre" />
      <site site="v100_centre" />
    </spatial>
    <spatial name="s442" stiffness="50000" springlength="0.0141421">
      <site site="v33_centre" />
      <site site="v70_centre" />
    </spatial>
    <spatial name="s443" stiffness="50000" springlength="0.0141421">
      <site site="v69_centre" />
      <site site="v106_centre" />
    </spatial>
    <spatial name="s444" stiffness="50000" springlength="0.0141421">
      <site site="v39_centre" />
      <site site="v76_centre" />
    </spatial>
    <spatial name="s445" stiffness="50000" springlength="0.0141421">
      <site site="v75_centre" />
      <site site="v112_centre" />
    </spatial>
    <spatial name="s446" stiffness="50000" springlength="0.0141421">
      <site site="v10_centre" />
      <site site="v47_centre" />
    </spatial>
    <spatial name="s447" stiffness="50000" springlength="0.0141421">
      <site site="v46_centre" />
      <site site="v83_centre" />
    </spatial>
    <spatial name="s448" stiffness="50000" springlength="0.0141421">
      <site site="v16_centre" />
      <site site="v53_centre" />
    </spatial>
    <spatial name="s449" stiffness="50000" springlength="0.0141421">
      <site site="v52_centre" />
      <site site="v89_centre" />
    </spatial>
    <spatial name="s450" stiffness="50000" springlength="0.0141421">
      <site site="v22_centre" />
      <site site="v59_centre" />
    </spatial>
    <spatial name="s451" stiffness="50000" springlength="0.0141421">
      <site site="v58_centre" />
      <site site="v95_centre" />
    </spatial>
    <spatial name="s452" stiffness="50000" springlength="0.0141421">
      <site site="v28_centre" />
      <site site="v65_centre" />
    </spatial>
    <spatial name="s453" stiffness="50000" springlength="0.0141421">
      <site site="v64_centre" />
      <site site="v101_centre" />
    </spatial>
    <spatial name="s454" stiffness="50000" springlength="0.0141421">
      <site site="v34_centre" />
      <site site="v71_centre" />
    </spatial>
    <spatial name="s455" stiffness="50000" springlength="0.0141421">
      <site site="v70_centre" />
      <site site="v107_centre" />
    </spatial>
    <spatial name="s456" stiffness="50000" springlength="0.0141421">
      <site site="v40_centre" />
      <site site="v77_centre" />
    </spatial>
    <spatial name="s457" stiffness="50000" springlength="0.0141421">
      <site site="v76_centre" />
      <site site="v113_centre" />
    </spatial>
    <spatial name="s458" stiffness="50000" springlength="0.0141421">
      <site site="v11_centre" />
      <site site="v48_centre" />
    </spatial>
    <spatial name="s459" stiffness="50000" springlength="0.0141421">
      <site site="v47_centre" />
      <site site="v84_centre" />
    </spatial>
    <spatial name="s460" stiffness="50000" springlength="0.0141421">
      <site site="v17_centre" />
      <site site="v54_centre" />
    </spatial>
    <spatial name="s461" stiffness="50000" springlength="0.0141421">
      <site site="v53_centre" />
      <site site="v90_centre" />
    </spatial>
    <spatial name="s462" stiffness="50000" springlength="0.0141421">
      <site site="v23_centre" />
      <site site="v60_centre" />
    </spatial>
    <spatial name="s463" stiffness="50000" springlength="0.0141421">
      <site site="v59_centre" />
      <site site="v96_centre" />
    </spatial>
    <spatial name="s464" stiffness="50000" springlength="0.0141421">
      <site site="v29_centre" />
      <site site="v66_centre" />
    </spatial>
    <spatial name="s465" stiffness="50000" springlength="0.0141421">
      <site site="v65_centre" />
      <site site="v102_centre" />
    </spatial>
    <spatial name="s466" stiffness="50000" springlength="0.0141421">
      <site site="v35_centre" />
      <site site="v72_centre" />
    </spatial>
    <spatial name="s467" stiffness="50000" springlength="0.0141421">
      <site site="v71_centre" />
      <site site="v108_centre" />
    </spatial>
    <spatial name="s468" stiffness="50000" springlength="0.0141421">
      <site site="v41_centre" />
      <site site="v78_centre" />
    </spatial>
    <spatial name="s469" stiffness="50000" springlength="0.0141421">
      <site site="v77_centre" />
      <site site="v114_centre" />
    </spatial>
    <spatial name="s470" stiffness="50000" springlength="0.0141421">
      <site site="v12_centre" />
      <site site="v49_centre" />
    </spatial>
    <spatial name="s471" stiffness="50000" springlength="0.0141421">
      <site site="v48_centre" />
      <site site="v85_centre" />
    </spatial>
    <spatial name="s472" stiffness="50000" springlength="0.0141421">
      <site site="v18_centre" />
      <site site="v55_centre" />
    </spatial>
    <spatial name="s473" stiffness="50000" springlength="0.0141421">
      <site site="v54_centre" />
      <site site="v91_centre" />
    </spatial>
    <spatial name="s474" stiffness="50000" springlength="0.0141421">
      <site site="v24_centre" />
      <site site="v61_centre" />
    </spatial>
    <spatial name="s475" stiffness="50000" springlength="0.0141421">
      <site site="v60_centre" />
      <site site="v97_centre" />
    </spatial>
    <spatial name="s476" stiffness="50000" springlength="0.0141421">
      <site site="v30_centre" />
      <site site="v67_centre" />
    </spatial>
    <spatial name="s477" stiffness="50000" springlength="0.0141421">
      <site site="v66_centre" />
      <site site="v103_centre" />
    </spatial>
    <spatial name="s478" stiffness="50000" springlength="0.0141421">
      <site site="v0_centre" />
      <site site="v5_centre" />
    </spatial>
    <spatial name="s479" stiffness="50000" springlength="0.0141421">
      <site site="v4_centre" />
      <site site="v37_centre" />
    </spatial>
    <spatial name="s480" stiffness="50000" springlength="0.0141421">
      <site site="v36_centre" />
      <site site="v73_centre" />
    </spatial>
    <spatial name="s481" stiffness="50000" springlength="0.0141421">
      <site site="v72_centre" />
      <site site="v109_centre" />
    </spatial>
    <spatial name="s482" stiffness="50000" springlength="0.0141421">
      <site site="v2_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="s483" stiffness="50000" springlength="0.0141421">
      <site site="v6_centre" />
      <site site="v43_centre" />
    </spatial>
    <spatial name="s484" stiffness="50000" springlength="0.0141421">
      <site site="v42_centre" />
      <site site="v79_centre" />
    </spatial>
    <spatial name="s485" stiffness="50000" springlength="0.0141421">
      <site site="v78_centre" />
      <site site="v115_centre" />
    </spatial>
    <spatial name="s486" stiffness="50000" springlength="0.0141421">
      <site site="v9_centre" />
      <site site="v44_centre" />
    </spatial>
    <spatial name="s487" stiffness="50000" springlength="0.0141421">
      <site site="v45_centre" />
      <site site="v80_centre" />
    </spatial>
    <spatial name="s488" stiffness="50000" springlength="0.0141421">
      <site site="v15_centre" />
      <site site="v50_centre" />
    </spatial>
    <spatial name="s489" stiffness="50000" springlength="0.0141421">
      <site site="v51_centre" />
      <site site="v86_centre" />
    </spatial>
    <spatial name="s490" stiffness="50000" springlength="0.0141421">
      <site site="v21_centre" />
      <site site="v56_centre" />
    </spatial>
    <spatial name="s491" stiffness="50000" springlength="0.0141421">
      <site site="v57_centre" />
      <site site="v92_centre" />
    </spatial>
    <spatial name="s492" stiffness="50000" springlength="0.0141421">
      <site site="v27_centre" />
      <site site="v62_centre" />
    </spatial>
    <spatial name="s493" stiffness="50000" springlength="0.0141421">
      <site site="v63_centre" />
      <site site="v98_centre" />
    </spatial>
    <spatial name="s494" stiffness="50000" springlength="0.0141421">
      <site site="v33_centre" />
      <site site="v68_centre" />
    </spatial>
    <spatial name="s495" stiffness="50000" springlength="0.0141421">
      <site site="v69_centre" />
      <site site="v104_centre" />
    </spatial>
    <spatial name="s496" stiffness="50000" springlength="0.0141421">
      <site site="v39_centre" />
      <site site="v74_centre" />
    </spatial>
    <spatial name="s497" stiffness="50000" springlength="0.0141421">
      <site site="v75_centre" />
      <site site="v110_centre" />
    </spatial>
    <spatial name="s498" stiffness="50000" springlength="0.0141421">
      <site site="v10_centre" />
      <site site="v45_centre" />
    </spatial>
    <spatial name="s499" stiffness="50000" springlength="0.0141421">
      <site site="v46_centre" />
      <site site="v81_centre" />
    </spatial>
    <spatial name="s500" stiffness="50000" springlength="0.0141421">
      <site site="v16_centre" />
      <site site="v51_centre" />
    </spatial>
    <spatial name="s501" stiffness="50000" springlength="0.0141421">
      <site site="v52_centre" />
      <site site="v87_centre" />
    </spatial>
    <spatial name="s502" stiffness="50000" springlength="0.0141421">
      <site site="v22_centre" />
      <site site="v57_centre" />
    </spatial>
    <spatial name="s503" stiffness="50000" springlength="0.0141421">
      <site site="v58_centre" />
      <site site="v93_centre" />
    </spatial>
    <spatial name="s504" stiffness="50000" springlength="0.0141421">
      <site site="v28_centre" />
      <site site="v63_centre" />
    </spatial>
    <spatial name="s505" stiffness="50000" springlength="0.0141421">
      <site site="v64_centre" />
      <site site="v99_centre" />
    </spatial>
    <spatial name="s506" stiffness="50000" springlength="0.0141421">
      <site site="v34_centre" />
      <site site="v69_centre" />
    </spatial>
    <spatial name="s507" stiffness="50000" springlength="0.0141421">
      <site site="v70_centre" />
      <site site="v105_centre" />
    </spatial>
    <spatial name="s508" stiffness="50000" springlength="0.0141421">
      <site site="v40_centre" />
      <site site="v75_centre" />
    </spatial>
    <spatial name="s509" stiffness="50000" springlength="0.0141421">
      <site site="v76_centre" />
      <site site="v111_centre" />
    </spatial>
    <spatial name="s510" stiffness="50000" springlength="0.0141421">
      <site site="v11_centre" />
      <site site="v46_centre" />
    </spatial>
    <spatial name="s511" stiffness="50000" springlength="0.0141421">
      <site site="v47_centre" />
      <site site="v82_centre" />
    </spatial>
    <spatial name="s512" stiffness="50000" springlength="0.0141421">
      <site site="v17_centre" />
      <site site="v52_centre" />
    </spatial>
    <spatial name="s513" stiffness="50000" springlength="0.0141421">
      <site site="v53_centre" />
      <site site="v88_centre" />
    </spatial>
    <spatial name="s514" stiffness="50000" springlength="0.0141421">
      <site site="v23_centre" />
      <site site="v58_centre" />
    </spatial>
    <spatial name="s515" stiffness="50000" springlength="0.0141421">
      <site site="v59_centre" />
      <site site="v94_centre" />
    </spatial>
    <spatial name="s516" stiffness="50000" springlength="0.0141421">
      <site site="v29_centre" />
      <site site="v64_centre" />
    </spatial>
    <spatial name="s517" stiffness="50000" springlength="0.0141421">
      <site site="v65_centre" />
      <site site="v100_centre" />
    </spatial>
    <spatial name="s518" stiffness="50000" springlength="0.0141421">
      <site site="v35_centre" />
      <site site="v70_centre" />
    </spatial>
    <spatial name="s519" stiffness="50000" springlength="0.0141421">
      <site site="v71_centre" />
      <site site="v106_centre" />
    </spatial>
    <spatial name="s520" stiffness="50000" springlength="0.0141421">
      <site site="v41_centre" />
      <site site="v76_centre" />
    </spatial>
    <spatial name="s521" stiffness="50000" springlength="0.0141421">
      <site site="v77_centre" />
      <site site="v112_centre" />
    </spatial>
    <spatial name="s522" stiffness="50000" springlength="0.0141421">
      <site site="v12_centre" />
      <site site="v47_centre" />
    </spatial>
    <spatial name="s523" stiffness="50000" springlength="0.0141421">
      <site site="v48_centre" />
      <site site="v83_centre" />
    </spatial>
    <spatial name="s524" stiffness="50000" springlength="0.0141421">
      <site site="v18_centre" />
      <site site="v53_centre" />
    </spatial>
    <spatial name="s525" stiffness="50000" springlength="0.0141421">
      <site site="v54_centre" />
      <site site="v89_centre" />
    </spatial>
    <spatial name="s526" stiffness="50000" springlength="0.0141421">
      <site site="v24_centre" />
      <site site="v59_centre" />
    </spatial>
    <spatial name="s527" stiffness="50000" springlength="0.0141421">
      <site site="v60_centre" />
      <site site="v95_centre" />
    </spatial>
    <spatial name="s528" stiffness="50000" springlength="0.0141421">
      <site site="v30_centre" />
      <site site="v65_centre" />
    </spatial>
    <spatial name="s529" stiffness="50000" springlength="0.0141421">
      <site site="v66_centre" />
      <site site="v101_centre" />
    </spatial>
    <spatial name="s530" stiffness="50000" springlength="0.0141421">
      <site site="v4_centre" />
      <site site="v35_centre" />
    </spatial>
    <spatial name="s531" stiffness="50000" springlength="0.0141421">
      <site site="v36_centre" />
      <site site="v71_centre" />
    </spatial>
    <spatial name="s532" stiffness="50000" springlength="0.0141421">
      <site site="v72_centre" />
      <site site="v107_centre" />
    </spatial>
    <spatial name="s533" stiffness="50000" springlength="0.0141421">
      <site site="v6_centre" />
      <site site="v41_centre" />
    </spatial>
    <spatial name="s534" stiffness="50000" springlength="0.0141421">
      <site site="v42_centre" />
      <site site="v77_centre" />
    </spatial>
    <spatial name="s535" stiffness="50000" springlength="0.0141421">
      <site site="v78_centre" />
      <site site="v113_centre" />
    </spatial>
    <spatial name="s536" stiffness="50000" springlength="0.0141421">
      <site site="v13_centre" />
      <site site="v48_centre" />
    </spatial>
    <spatial name="s537" stiffness="50000" springlength="0.0141421">
      <site site="v49_centre" />
      <site site="v84_centre" />
    </spatial>
    <spatial name="s538" stiffness="50000" springlength="0.0141421">
      <site site="v19_centre" />
      <site site="v54_centre" />
    </spatial>
    <spatial name="s539" stiffness="50000" springlength="0.0141421">
      <site site="v55_centre" />
      <site site="v90_centre" />
    </spatial>
    <spatial name="s540" stiffness="50000" springlength="0.0141421">
      <site site="v25_centre" />
      <site site="v60_centre" />
    </spatial>
    <spatial name="s541" stiffness="50000" springlength="0.0141421">
      <site site="v61_centre" />
      <site site="v96_centre" />
    </spatial>
    <spatial name="s542" stiffness="50000" springlength="0.0141421">
      <site site="v31_centre" />
      <site site="v66_centre" />
    </spatial>
    <spatial name="s543" stiffness="50000" springlength="0.0141421">
      <site site="v67_centre" />
      <site site="v102_centre" />
    </spatial>
    <spatial name="s544" stiffness="50000" springlength="0.0141421">
      <site site="v1_centre" />
      <site site="v4_centre" />
    </spatial>
    <spatial name="s545" stiffness="50000" springlength="0.0141421">
      <site site="v5_centre" />
      <site site="v36_centre" />
    </spatial>
    <spatial name="s546" stiffness="50000" springlength="0.0141421">
      <site site="v37_centre" />
      <site site="v72_centre" />
    </spatial>
    <spatial name="s547" stiffness="50000" springlength="0.0141421">
      <site site="v73_centre" />
      <site site="v108_centre" />
    </spatial>
    <spatial name="s548" stiffness="50000" springlength="0.0141421">
      <site site="v3_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="s549" stiffness="50000" springlength="0.0141421">
      <site site="v7_centre" />
      <site site="v42_centre" />
    </spatial>
    <spatial name="s550" stiffness="50000" springlength="0.0141421">
      <site site="v43_centre" />
      <site site="v78_centre" />
    </spatial>
    <spatial name="s551" stiffness="50000" springlength="0.0141421">
      <site site="v79_centre" />
      <site site="v114_centre" />
    </spatial>
    <spatial name="s552" stiffness="50000" springlength="0.0141421">
      <site site="v8_centre" />
      <site site="v50_centre" />
    </spatial>
    <spatial name="s553" stiffness="50000" springlength="0.0141421">
      <site site="v44_centre" />
      <site site="v86_centre" />
    </spatial>
    <spatial name="s554" stiffness="50000" springlength="0.0141421">
      <site site="v14_centre" />
      <site site="v56_centre" />
    </spatial>
    <spatial name="s555" stiffness="50000" springlength="0.0141421">
      <site site="v50_centre" />
      <site site="v92_centre" />
    </spatial>
    <spatial name="s556" stiffness="50000" springlength="0.0141421">
      <site site="v20_centre" />
      <site site="v62_centre" />
    </spatial>
    <spatial name="s557" stiffness="50000" springlength="0.0141421">
      <site site="v56_centre" />
      <site site="v98_centre" />
    </spatial>
    <spatial name="s558" stiffness="50000" springlength="0.0141421">
      <site site="v26_centre" />
      <site site="v68_centre" />
    </spatial>
    <spatial name="s559" stiffness="50000" springlength="0.0141421">
      <site site="v62_centre" />
      <site site="v104_centre" />
    </spatial>
    <spatial name="s560" stiffness="50000" springlength="0.0141421">
      <site site="v32_centre" />
      <site site="v74_centre" />
    </spatial>
    <spatial name="s561" stiffness="50000" springlength="0.0141421">
      <site site="v68_centre" />
      <site site="v110_centre" />
    </spatial>
    <spatial name="s562" stiffness="50000" springlength="0.0141421">
      <site site="v9_centre" />
      <site site="v51_centre" />
    </spatial>
    <spatial name="s563" stiffness="50000" springlength="0.0141421">
      <site site="v45_centre" />
      <site site="v87_centre" />
    </spatial>
    <spatial name="s564" stiffness="50000" springlength="0.0141421">
      <site site="v15_centre" />
      <site site="v57_centre" />
    </spatial>
    <spatial name="s565" stiffness="50000" springlength="0.0141421">
      <site site="v51_centre" />
      <site site="v93_centre" />
    </spatial>
    <spatial name="s566" stiffness="50000" springlength="0.0141421">
      <site site="v21_centre" />
      <site site="v63_centre" />
    </spatial>
    <spatial name="s567" stiffness="50000" springlength="0.0141421">
      <site site="v57_centre" />
      <site site="v99_centre" />
    </spatial>
    <spatial name="s568" stiffness="50000" springlength="0.0141421">
      <site site="v27_centre" />
      <site site="v69_centre" />
    </spatial>
    <spatial name="s569" stiffness="50000" springlength="0.0141421">
      <site site="v63_centre" />
      <site site="v105_centre" />
    </spatial>
    <spatial name="s570" stiffness="50000" springlength="0.0141421">
      <site site="v33_centre" />
      <site site="v75_centre" />
    </spatial>
    <spatial name="s571" stiffness="50000" springlength="0.0141421">
      <site site="v69_centre" />
      <site site="v111_centre" />
    </spatial>
    <spatial name="s572" stiffness="50000" springlength="0.0141421">
      <site site="v10_centre" />
      <site site="v52_centre" />
    </spatial>
    <spatial name="s573" stiffness="50000" springlength="0.0141421">
      <site site="v46_centre" />
      <site site="v88_centre" />
    </spatial>
    <spatial name="s574" stiffness="50000" springlength="0.0141421">
      <site site="v16_centre" />
      <site site="v58_centre" />
    </spatial>
    <spatial name="s575" stiffness="50000" springlength="0.0141421">
      <site site="v52_centre" />
      <site site="v94_centre" />
    </spatial>
    <spatial name="s576" stiffness="50000" springlength="0.0141421">
      <site site="v22_centre" />
      <site site="v64_centre" />
    </spatial>
    <spatial name="s577" stiffness="50000" springlength="0.0141421">
      <site site="v58_centre" />
      <site site="v100_centre" />
    </spatial>
    <spatial name="s578" stiffness="50000" springlength="0.0141421">
      <site site="v28_centre" />
      <site site="v70_centre" />
    </spatial>
    <spatial name="s579" stiffness="50000" springlength="0.0141421">
      <site site="v64_centre" />
      <site site="v106_centre" />
    </spatial>
    <spatial name="s580" stiffness="50000" springlength="0.0141421">
      <site site="v34_centre" />
      <site site="v76_centre" />
    </spatial>
    <spatial name="s581" stiffness="50000" springlength="0.0141421">
      <site site="v70_centre" />
      <site site="v112_centre" />
    </spatial>
    <spatial name="s582" stiffness="50000" springlength="0.0141421">
      <site site="v11_centre" />
      <site site="v53_centre" />
    </spatial>
    <spatial name="s583" stiffness="50000" springlength="0.0141421">
      <site site="v47_centre" />
      <site site="v89_centre" />
    </spatial>
    <spatial name="s584" stiffness="50000" springlength="0.0141421">
      <site site="v17_centre" />
      <site site="v59_centre" />
    </spatial>
    <spatial name="s585" stiffness="50000" springlength="0.0141421">
      <site site="v53_centre" />
      <site site="v95_centre" />
    </spatial>
    <spatial name="s586" stiffness="50000" springlength="0.0141421">
      <site site="v23_centre" />
      <site site="v65_centre" />
    </spatial>
    <spatial name="s587" stiffness="50000" springlength="0.0141421">
      <site site="v59_centre" />
      <site site="v101_centre" />
    </spatial>
    <spatial name="s588" stiffness="50000" springlength="0.0141421">
      <site site="v29_centre" />
      <site site="v71_centre" />
    </spatial>
    <spatial name="s589" stiffness="50000" springlength="0.0141421">
      <site site="v65_centre" />
      <site site="v107_centre" />
    </spatial>
    <spatial name="s590" stiffness="50000" springlength="0.0141421">
      <site site="v35_centre" />
      <site site="v77_centre" />
    </spatial>
    <spatial name="s591" stiffness="50000" springlength="0.0141421">
      <site site="v71_centre" />
      <site site="v113_centre" />
    </spatial>
    <spatial name="s592" stiffness="50000" springlength="0.0141421">
      <site site="v12_centre" />
      <site site="v54_centre" />
    </spatial>
    <spatial name="s593" stiffness="50000" springlength="0.0141421">
      <site site="v48_centre" />
      <site site="v90_centre" />
    </spatial>
    <spatial name="s594" stiffness="50000" springlength="0.0141421">
      <site site="v18_centre" />
      <site site="v60_centre" />
    </spatial>
    <spatial name="s595" stiffness="50000" springlength="0.0141421">
      <site site="v54_centre" />
      <site site="v96_centre" />
    </spatial>
    <spatial name="s596" stiffness="50000" springlength="0.0141421">
      <site site="v24_centre" />
      <site site="v66_centre" />
    </spatial>
    <spatial name="s597" stiffness="50000" springlength="0.0141421">
      <site site="v60_centre" />
      <site site="v102_centre" />
    </spatial>
    <spatial name="s598" stiffness="50000" springlength="0.0141421">
      <site site="v30_centre" />
      <site site="v72_centre" />
    </spatial>
    <spatial name="s599" stiffness="50000" springlength="0.0141421">
      <site site="v66_centre" />
      <site site="v108_centre" />
    </spatial>
    <spatial name="s600" stiffness="50000" springlength="0.0141421">
      <site site="v0_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="s601" stiffness="50000" springlength="0.0141421">
      <site site="v4_centre" />
      <site site="v42_centre" />
    </spatial>
    <spatial name="s602" stiffness="50000" springlength="0.0141421">
      <site site="v36_centre" />
      <site site="v78_centre" />
    </spatial>
    <spatial name="s603" stiffness="50000" springlength="0.0141421">
      <site site="v72_centre" />
      <site site="v114_centre" />
    </spatial>
    <spatial name="s604" stiffness="50000" springlength="0.0141421">
      <site site="v13_centre" />
      <site site="v55_centre" />
    </spatial>
    <spatial name="s605" stiffness="50000" springlength="0.0141421">
      <site site="v49_centre" />
      <site site="v91_centre" />
    </spatial>
    <spatial name="s606" stiffness="50000" springlength="0.0141421">
      <site site="v19_centre" />
      <site site="v61_centre" />
    </spatial>
    <spatial name="s607" stiffness="50000" springlength="0.0141421">
      <site site="v55_centre" />
      <site site="v97_centre" />
    </spatial>
    <spatial name="s608" stiffness="50000" springlength="0.0141421">
      <site site="v25_centre" />
      <site site="v67_centre" />
    </spatial>
    <spatial name="s609" stiffness="50000" springlength="0.0141421">
      <site site="v61_centre" />
      <site site="v103_centre" />
    </spatial>
    <spatial name="s610" stiffness="50000" springlength="0.0141421">
      <site site="v31_centre" />
      <site site="v73_centre" />
    </spatial>
    <spatial name="s611" stiffness="50000" springlength="0.0141421">
      <site site="v67_centre" />
      <site site="v109_centre" />
    </spatial>
    <spatial name="s612" stiffness="50000" springlength="0.0141421">
      <site site="v1_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="s613" stiffness="50000" springlength="0.0141421">
      <site site="v5_centre" />
      <site site="v43_centre" />
    </spatial>
    <spatial name="s614" stiffness="50000" springlength="0.0141421">
      <site site="v37_centre" />
      <site site="v79_centre" />
    </spatial>
    <spatial name="s615" stiffness="50000" springlength="0.0141421">
      <site site="v73_centre" />
      <site site="v115_centre" />
    </spatial>
    <spatial name="s616" stiffness="50000" springlength="0.0141421">
      <site site="v14_centre" />
      <site site="v44_centre" />
    </spatial>
    <spatial name="s617" stiffness="50000" springlength="0.0141421">
      <site site="v50_centre" />
      <site site="v80_centre" />
    </spatial>
    <spatial name="s618" stiffness="50000" springlength="0.0141421">
      <site site="v20_centre" />
      <site site="v50_centre" />
    </spatial>
    <spatial name="s619" stiffness="50000" springlength="0.0141421">
      <site site="v56_centre" />
      <site site="v86_centre" />
    </spatial>
    <spatial name="s620" stiffness="50000" springlength="0.0141421">
      <site site="v26_centre" />
      <site site="v56_centre" />
    </spatial>
    <spatial name="s621" stiffness="50000" springlength="0.0141421">
      <site site="v62_centre" />
      <site site="v92_centre" />
    </spatial>
    <spatial name="s622" stiffness="50000" springlength="0.0141421">
      <site site="v32_centre" />
      <site site="v62_centre" />
    </spatial>
    <spatial name="s623" stiffness="50000" springlength="0.0141421">
      <site site="v68_centre" />
      <site site="v98_centre" />
    </spatial>
    <spatial name="s624" stiffness="50000" springlength="0.0141421">
      <site site="v38_centre" />
      <site site="v68_centre" />
    </spatial>
    <spatial name="s625" stiffness="50000" springlength="0.0141421">
      <site site="v74_centre" />
      <site site="v104_centre" />
    </spatial>
    <spatial name="s626" stiffness="50000" springlength="0.0141421">
      <site site="v15_centre" />
      <site site="v45_centre" />
    </spatial>
    <spatial name="s627" stiffness="50000" springlength="0.0141421">
      <site site="v51_centre" />
      <site site="v81_centre" />
    </spatial>
    <spatial name="s628" stiffness="50000" springlength="0.0141421">
      <site site="v21_centre" />
      <site site="v51_centre" />
    </spatial>
    <spatial name="s629" stiffness="50000" springlength="0.0141421">
      <site site="v57_centre" />
      <site site="v87_centre" />
    </spatial>
    <spatial name="s630" stiffness="50000" springlength="0.0141421">
      <site site="v27_centre" />
      <site site="v57_centre" />
    </spatial>
    <spatial name="s631" stiffness="50000" springlength="0.0141421">
      <site site="v63_centre" />
      <site site="v93_centre" />
    </spatial>
    <spatial name="s632" stiffness="50000" springlength="0.0141421">
      <site site="v33_centre" />
      <site site="v63_centre" />
    </spatial>
    <spatial name="s633" stiffness="50000" springlength="0.0141421">
      <site site="v69_centre" />
      <site site="v99_centre" />
    </spatial>
    <spatial name="s634" stiffness="50000" springlength="0.0141421">
      <site site="v39_centre" />
      <site site="v69_centre" />
    </spatial>
    <spatial name="s635" stiffness="50000" springlength="0.0141421">
      <site site="v75_centre" />
      <site site="v105_centre" />
    </spatial>
    <spatial name="s636" stiffness="50000" springlength="0.0141421">
      <site site="v16_centre" />
      <site site="v46_centre" />
    </spatial>
    <spatial name="s637" stiffness="50000" springlength="0.0141421">
      <site site="v52_centre" />
      <site site="v82_centre" />
    </spatial>
    <spatial name="s638" stiffness="50000" springlength="0.0141421">
      <site site="v22_centre" />
      <site site="v52_centre" />
    </spatial>
    <spatial name="s639" stiffness="50000" springlength="0.0141421">
      <site site="v58_centre" />
      <site site="v88_centre" />
    </spatial>
    <spatial name="s640" stiffness="50000" springlength="0.0141421">
      <site site="v28_centre" />
      <site site="v58_centre" />
    </spatial>
    <spatial name="s641" stiffness="50000" springlength="0.0141421">
      <site site="v64_centre" />
      <site site="v94_centre" />
    </spatial>
    <spatial name="s642" stiffness="50000" springlength="0.0141421">
      <site site="v34_centre" />
      <site site="v64_centre" />
    </spatial>
    <spatial name="s643" stiffness="50000" springlength="0.0141421">
      <site site="v70_centre" />
      <site site="v100_centre" />
    </spatial>
    <spatial name="s644" stiffness="50000" springlength="0.0141421">
      <site site="v40_centre" />
      <site site="v70_centre" />
    </spatial>
    <spatial name="s645" stiffness="50000" springlength="0.0141421">
      <site site="v76_centre" />
      <site site="v106_centre" />
    </spatial>
    <spatial name="s646" stiffness="50000" springlength="0.0141421">
      <site site="v17_centre" />
      <site site="v47_centre" />
    </spatial>
    <spatial name="s647" stiffness="50000" springlength="0.0141421">
      <site site="v53_centre" />
      <site site="v83_centre" />
    </spatial>
    <spatial name="s648" stiffness="50000" springlength="0.0141421">
      <site site="v23_centre" />
      <site site="v53_centre" />
    </spatial>
    <spatial name="s649" stiffness="50000" springlength="0.0141421">
      <site site="v59_centre" />
      <site site="v89_centre" />
    </spatial>
    <spatial name="s650" stiffness="50000" springlength="0.0141421">
      <site site="v29_centre" />
      <site site="v59_centre" />
    </spatial>
    <spatial name="s651" stiffness="50000" springlength="0.0141421">
      <site site="v65_centre" />
      <site site="v95_centre" />
    </spatial>
    <spatial name="s652" stiffness="50000" springlength="0.0141421">
      <site site="v35_centre" />
      <site site="v65_centre" />
    </spatial>
    <spatial name="s653" stiffness="50000" springlength="0.0141421">
      <site site="v71_centre" />
      <site site="v101_centre" />
    </spatial>
    <spatial name="s654" stiffness="50000" springlength="0.0141421">
      <site site="v41_centre" />
      <site site="v71_centre" />
    </spatial>
    <spatial name="s655" stiffness="50000" springlength="0.0141421">
      <site site="v77_centre" />
      <site site="v107_centre" />
    </spatial>
    <spatial name="s656" stiffness="50000" springlength="0.0141421">
      <site site="v18_centre" />
      <site site="v48_centre" />
    </spatial>
    <spatial name="s657" stiffness="50000" springlength="0.0141421">
      <site site="v54_centre" />
      <site site="v84_centre" />
    </spatial>
    <spatial name="s658" stiffness="50000" springlength="0.0141421">
      <site site="v24_centre" />
      <site site="v54_centre" />
    </spatial>
    <spatial name="s659" stiffness="50000" springlength="0.0141421">
      <site site="v60_centre" />
      <site site="v90_centre" />
    </spatial>
    <spatial name="s660" stiffness="50000" springlength="0.0141421">
      <site site="v30_centre" />
      <site site="v60_centre" />
    </spatial>
    <spatial name="s661" stiffness="50000" springlength="0.0141421">
      <site site="v66_centre" />
      <site site="v96_centre" />
    </spatial>
    <spatial name="s662" stiffness="50000" springlength="0.0141421">
      <site site="v4_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s663" stiffness="50000" springlength="0.0141421">
      <site site="v36_centre" />
      <site site="v66_centre" />
    </spatial>
    <spatial name="s664" stiffness="50000" springlength="0.0141421">
      <site site="v72_centre" />
      <site site="v102_centre" />
    </spatial>
    <spatial name="s665" stiffness="50000" springlength="0.0141421">
      <site site="v2_centre" />
      <site site="v4_centre" />
    </spatial>
    <spatial name="s666" stiffness="50000" springlength="0.0141421">
      <site site="v6_centre" />
      <site site="v36_centre" />
    </spatial>
    <spatial name="s667" stiffness="50000" springlength="0.0141421">
      <site site="v42_centre" />
      <site site="v72_centre" />
    </spatial>
    <spatial name="s668" stiffness="50000" springlength="0.0141421">
      <site site="v78_centre" />
      <site site="v108_centre" />
    </spatial>
    <spatial name="s669" stiffness="50000" springlength="0.0141421">
      <site site="v19_centre" />
      <site site="v49_centre" />
    </spatial>
    <spatial name="s670" stiffness="50000" springlength="0.0141421">
      <site site="v55_centre" />
      <site site="v85_centre" />
    </spatial>
    <spatial name="s671" stiffness="50000" springlength="0.0141421">
      <site site="v25_centre" />
      <site site="v55_centre" />
    </spatial>
    <spatial name="s672" stiffness="50000" springlength="0.0141421">
      <site site="v61_centre" />
      <site site="v91_centre" />
    </spatial>
    <spatial name="s673" stiffness="50000" springlength="0.0141421">
      <site site="v31_centre" />
      <site site="v61_centre" />
    </spatial>
    <spatial name="s674" stiffness="50000" springlength="0.0141421">
      <site site="v67_centre" />
      <site site="v97_centre" />
    </spatial>
    <spatial name="s675" stiffness="50000" springlength="0.0141421">
      <site site="v5_centre" />
      <site site="v31_centre" />
    </spatial>
    <spatial name="s676" stiffness="50000" springlength="0.0141421">
      <site site="v37_centre" />
      <site site="v67_centre" />
    </spatial>
    <spatial name="s677" stiffness="50000" springlength="0.0141421">
      <site site="v73_centre" />
      <site site="v103_centre" />
    </spatial>
    <spatial name="s678" stiffness="50000" springlength="0.0141421">
      <site site="v3_centre" />
      <site site="v5_centre" />
    </spatial>
    <spatial name="s679" stiffness="50000" springlength="0.0141421">
      <site site="v7_centre" />
      <site site="v37_centre" />
    </spatial>
    <spatial name="s680" stiffness="50000" springlength="0.0141421">
      <site site="v43_centre" />
      <site site="v73_centre" />
    </spatial>
    <spatial name="s681" stiffness="50000" springlength="0.0141421">
      <site site="v79_centre" />
      <site site="v109_centre" />
    </spatial>
    <fixed name="d0x" damping="316.228" springlength="0">
      <joint joint="v8_x" coef="-1" />
      <joint joint="v9_x" coef="1" />
    </fixed>
    <fixed name="d0y" damping="316.228" springlength="0">
      <joint joint="v8_y" coef="-1" />
      <joint joint="v9_y" coef="1" />
    </fixed>
    <fixed name="d0z" damping="316.228" springlength="0">
      <joint joint="v8_z" coef="-1" />
      <joint joint="v9_z" coef="1" />
    </fixed>
    <fixed name="d1x" damping="316.228" springlength="0">
      <joint joint="v44_x" coef="-1" />
      <joint joint="v45_x" coef="1" />
    </fixed>
    <fixed name="d1y" damping="316.228" springlength="0">
      <joint joint="v44_y" coef="-1" />
      <joint joint="v45_y" coef="1" />
    </fixed>
    <fixed name="d1z" damping="316.228" springlength="0">
      <joint joint="v44_z" coef="-1" />
      <joint joint="v45_z" coef="1" />
    </fixed>
    <fixed name="d2x" damping="316.228" springlength="0">
      <joint joint="v80_x" coef="-1" />
      <joint joint="v81_x" coef="1" />
    </fixed>
    <fixed name="d2y" damping="316.228" springlength="0">
      <joint joint="v80_y" coef="-1" />
      <joint joint="v81_y" coef="1" />
    </fixed>
    <fixed name="d2z" damping="316.228" springlength="0">
      <joint joint="v80_z" coef="-1" />
      <joint joint="v81_z" coef="1" />
    </fixed>
    <fixed name="d3x" damping="316.228" springlength="0">
      <joint joint="v14_x" coef="-1" />
      <joint joint="v15_x" coef="1" />
    </fixed>
    <fixed name="d3y" damping="316.228" springlength="0">
      <joint joint="v14_y" coef="-1" />
      <joint joint="v15_y" coef="1" />
    </fixed>
    <fixed name="d3z" damping="316.228" springlength="0">
      <joint joint="v14_z" coef="-1" />
      <joint joint="v15_z" coef="1" />
    </fixed>
    <fixed name="d4x" damping="316.228" springlength="0">
      <joint joint="v50_x" coef="-1" />
      <joint joint="v51_x" coef="1" />
    </fixed>
    <fixed name="d4y" damping="316.228" springlength="0">
      <joint joint="v50_y" coef="-1" />
      <joint joint="v51_y" coef="1" />
    </fixed>
    <fixed name="d4z" damping="316.228" springlength="0">
      <joint joint="v50_z" coef="-1" />
      <joint joint="v51_z" coef="1" />
    </fixed>
    <fixed name="d5x" damping="316.228" springlength="0">
      <joint joint="v86_x" coef="-1" />
      <joint joint="v87_x" coef="1" />
    </fixed>
    <fixed name="d5y" damping="316.228" springlength="0">
      <joint joint="v86_y" coef="-1" />
      <joint joint="v87_y" coef="1" />
    </fixed>
    <fixed name="d5z" damping="316.228" springlength="0">
      <joint joint="v86_z" coef="-1" />
      <joint joint="v87_z" coef="1" />
    </fixed>
    <fixed name="d6x" damping="316.228" springlength="0">
      <joint joint="v20_x" coef="-1" />
      <joint joint="v21_x" coef="1" />
    </fixed>
    <fixed name="d6y" damping="316.228" springlength="0">
      <joint joint="v20_y" coef="-1" />
      <joint joint="v21_y" coef="1" />
    </fixed>
    <fixed name="d6z" damping="316.228" springlength="0">
      <joint joint="v20_z" coef="-1" />
      <joint joint="v21_z" coef="1" />
    </fixed>
    <fixed name="d7x" damping="316.228" springlength="0">
      <joint joint="v56_x" coef="-1" />
      <joint joint="v57_x" coef="1" />
    </fixed>
    <fixed name="d7y" damping="316.228" springlength="0">
      <joint joint="v56_y" coef="-1" />
      <joint joint="v57_y" coef="1" />
    </fixed>
    <fixed name="d7z" damping="316.228" springlength="0">
      <joint joint="v56_z" coef="-1" />
      <joint joint="v57_z" coef="1" />
    </fixed>
    <fixed name="d8x" damping="316.228" springlength="0">
      <joint joint="v92_x" coef="-1" />
      <joint joint="v93_x" coef="1" />
    </fixed>
    <fixed name="d8y" damping="316.228" springlength="0">
      <joint joint="v92_y" coef="-1" />
      <joint joint="v93_y" coef="1" />
    </fixed>
    <fixed name="d8z" damping="316.228" springlength="0">
      <joint joint="v92_z" coef="-1" />
      <joint joint="v93_z" coef="1" />
    </fixed>
    <fixed name="d9x" damping="316.228" springlength="0">
      <joint joint="v26_x" coef="-1" />
      <joint joint="v27_x" coef="1" />
    </fixed>
    <fixed name="d9y" damping="316.228" springlength="0">
      <joint joint="v26_y" coef="-1" />
      <joint joint="v27_y" coef="1" />
    </fixed>
    <fixed name="d9z" damping="316.228" springlength="0">
      <joint joint="v26_z" coef="-1" />
      <joint joint="v27_z" coef="1" />
    </fixed>
    <fixed name="d10x" damping="316.228" springlength="0">
      <joint joint="v62_x" coef="-1" />
      <joint joint="v63_x" coef="1" />
    </fixed>
    <fixed name="d10y" damping="316.228" springlength="0">
      <joint joint="v62_y" coef="-1" />
      <joint joint="v63_y" coef="1" />
    </fixed>
    <fixed name="d10z" damping="316.228" springlength="0">
      <joint joint="v62_z" coef="-1" />
      <joint joint="v63_z" coef="1" />
    </fixed>
    <fixed name="d11x" damping="316.228" springlength="0">
      <joint joint="v98_x" coef="-1" />
      <joint joint="v99_x" coef="1" />
    </fixed>
    <fixed name="d11y" damping="316.228" springlength="0">
      <joint joint="v98_y" coef="-1" />
      <joint joint="v99_y" coef="1" />
    </fixed>
    <fixed name="d11z" damping="316.228" springlength="0">
      <joint joint="v98_z" coef="-1" />
      <joint joint="v99_z" coef="1" />
    </fixed>
    <fixed name="d12x" damping="316.228" springlength="0">
      <joint joint="v32_x" coef="-1" />
      <joint joint="v33_x" coef="1" />
    </fixed>
    <fixed name="d12y" damping="316.228" springlength="0">
      <joint joint="v32_y" coef="-1" />
      <joint joint="v33_y" coef="1" />
    </fixed>
    <fixed name="d12z" damping="316.228" springlength="0">
      <joint joint="v32_z" coef="-1" />
      <joint joint="v33_z" coef="1" />
    </fixed>
    <fixed name="d13x" damping="316.228" springlength="0">
      <joint joint="v68_x" coef="-1" />
      <joint joint="v69_x" coef="1" />
    </fixed>
    <fixed name="d13y" damping="316.228" springlength="0">
      <joint joint="v68_y" coef="-1" />
      <joint joint="v69_y" coef="1" />
    </fixed>
    <fixed name="d13z" damping="316.228" springlength="0">
      <joint joint="v68_z" coef="-1" />
      <joint joint="v69_z" coef="1" />
    </fixed>
    <fixed name="d14x" damping="316.228" springlength="0">
      <joint joint="v104_x" coef="-1" />
      <joint joint="v105_x" coef="1" />
    </fixed>
    <fixed name="d14y" damping="316.228" springlength="0">
      <joint joint="v104_y" coef="-1" />
      <joint joint="v105_y" coef="1" />
    </fixed>
    <fixed name="d14z" damping="316.228" springlength="0">
      <joint joint="v104_z" coef="-1" />
      <joint joint="v105_z" coef="1" />
    </fixed>
    <fixed name="d15x" damping="316.228" springlength="0">
      <joint joint="v38_x" coef="-1" />
      <joint joint="v39_x" coef="1" />
    </fixed>
    <fixed name="d15y" damping="316.228" springlength="0">
      <joint joint="v38_y" coef="-1" />
      <joint joint="v39_y" coef="1" />
    </fixed>
    <fixed name="d15z" damping="316.228" springlength="0">
      <joint joint="v38_z" coef="-1" />
      <joint joint="v39_z" coef="1" />
    </fixed>
    <fixed name="d16x" damping="316.228" springlength="0">
      <joint joint="v74_x" coef="-1" />
      <joint joint="v75_x" coef="1" />
    </fixed>
    <fixed name="d16y" damping="316.228" springlength="0">
      <joint joint="v74_y" coef="-1" />
      <joint joint="v75_y" coef="1" />
    </fixed>
    <fixed name="d16z" damping="316.228" springlength="0">
      <joint joint="v74_z" coef="-1" />
      <joint joint="v75_z" coef="1" />
    </fixed>
    <fixed name="d17x" damping="316.228" springlength="0">
      <joint joint="v110_x" coef="-1" />
      <joint joint="v111_x" coef="1" />
    </fixed>
    <fixed name="d17y" damping="316.228" springlength="0">
      <joint joint="v110_y" coef="-1" />
      <joint joint="v111_y" coef="1" />
    </fixed>
    <fixed name="d17z" damping="316.228" springlength="0">
      <joint joint="v110_z" coef="-1" />
      <joint joint="v111_z" coef="1" />
    </fixed>
    <fixed name="d18x" damping="316.228" springlength="0">
      <joint joint="v9_x" coef="-1" />
      <joint joint="v10_x" coef="1" />
    </fixed>
    <fixed name="d18y" damping="316.228" springlength="0">
      <joint joint="v9_y" coef="-1" />
      <joint joint="v10_y" coef="1" />
    </fixed>
    <fixed name="d18z" damping="316.228" springlength="0">
      <joint joint="v9_z" coef="-1" />
      <joint joint="v10_z" coef="1" />
    </fixed>
    <fixed name="d19x" damping="316.228" springlength="0">
      <joint joint="v45_x" coef="-1" />
      <joint joint="v46_x" coef="1" />
    </fixed>
    <fixed name="d19y" damping="316.228" springlength="0">
      <joint joint="v45_y" coef="-1" />
      <joint joint="v46_y" coef="1" />
    </fixed>
    <fixed name="d19z" damping="316.228" springlength="0">
      <joint joint="v45_z" coef="-1" />
      <joint joint="v46_z" coef="1" />
    </fixed>
    <fixed name="d20x" damping="316.228" springlength="0">
      <joint joint="v81_x" coef="-1" />
      <joint joint="v82_x" coef="1" />
    </fixed>
    <fixed name="d20y" damping="316.228" springlength="0">
      <joint joint="v81_y" coef="-1" />
      <joint joint="v82_y" coef="1" />
    </fixed>
    <fixed name="d20z" damping="316.228" springlength="0">
      <joint joint="v81_z" coef="-1" />
      <joint joint="v82_z" coef="1" />
    </fixed>
    <fixed name="d21x" damping="316.228" springlength="0">
      <joint joint="v15_x" coef="-1" />
      <joint joint="v16_x" coef="1" />
    </fixed>
    <fixed name="d21y" damping="316.228" springlength="0">
      <joint joint="v15_y" coef="-1" />
      <joint joint="v16_y" coef="1" />
    </fixed>
    <fixed name="d21z" damping="316.228" springlength="0">
      <joint joint="v15_z" coef="-1" />
      <joint joint="v16_z" coef="1" />
    </fixed>
    <fixed name="d22x" damping="316.228" springlength="0">
      <joint joint="v51_x" coef="-1" />
      <joint joint="v52_x" coef="1" />
    </fixed>
    <fixed name="d22y" damping="316.228" springlength="0">
      <joint joint="v51_y" coef="-1" />
      <joint joint="v52_y" coef="1" />
    </fixed>
    <fixed name="d22z" damping="316.228" springlength="0">
      <joint joint="v51_z" coef="-1" />
      <joint joint="v52_z" coef="1" />
    </fixed>
    <fixed name="d23x" damping="316.228" springlength="0">
      <joint joint="v87_x" coef="-1" />
      <joint joint="v88_x" coef="1" />
    </fixed>
    <fixed name="d23y" damping="316.228" springlength="0">
      <joint joint="v87_y" coef="-1" />
      <joint joint="v88_y" coef="1" />
    </fixed>
    <fixed name="d23z" damping="316.228" springlength="0">
      <joint joint="v87_z" coef="-1" />
      <joint joint="v88_z" coef="1" />
    </fixed>
    <fixed name="d24x" damping="316.228" springlength="0">
      <joint joint="v21_x" coef="-1" />
      <joint joint="v22_x" coef="1" />
    </fixed>
    <fixed name="d24y" damping="316.228" springlength="0">
      <joint joint="v21_y" coef="-1" />
      <joint joint="v22_y" coef="1" />
    </fixed>
    <fixed name="d24z" damping="316.228" springlength="0">
      <joint joint="v21_z" coef="-1" />
      <joint joint="v22_z" coef="1" />
    </fixed>
    <fixed name="d25x" damping="316.228" springlength="0">
      <joint joint="v57_x" coef="-1" />
      <joint joint="v58_x" coef="1" />
    </fixed>
    <fixed name="d25y" damping="316.228" springlength="0">
      <joint joint="v57_y" coef="-1" />
      <joint joint="v58_y" coef="1" />
    </fixed>
    <fixed name="d25z" damping="316.228" springlength="0">
      <joint joint="v57_z" coef="-1" />
      <joint joint="v58_z" coef="1" />
    </fixed>
    <fixed name="d26x" damping="316.228" springlength="0">
      <joint joint="v93_x" coef="-1" />
      <joint joint="v94_x" coef="1" />
    </fixed>
    <fixed name="d26y" damping="316.228" springlength="0">
      <joint joint="v93_y" coef="-1" />
      <joint joint="v94_y" coef="1" />
    </fixed>
    <fixed name="d26z" damping="316.228" springlength="0">
      <joint joint="v93_z" coef="-1" />
      <joint joint="v94_z" coef="1" />
    </fixed>
    <fixed name="d27x" damping="316.228" springlength="0">
      <joint joint="v27_x" coef="-1" />
      <joint joint="v28_x" coef="1" />
    </fixed>
    <fixed name="d27y" damping="316.228" springlength="0">
      <joint joint="v27_y" coef="-1" />
      <joint joint="v28_y" coef="1" />
    </fixed>
    <fixed name="d27z" damping="316.228" springlength="0">
      <joint joint="v27_z" coef="-1" />
      <joint joint="v28_z" coef="1" />
    </fixed>
    <fixed name="d28x" damping="316.228" springlength="0">
      <joint joint="v63_x" coef="-1" />
      <joint joint="v64_x" coef="1" />
    </fixed>
    <fixed name="d28y" damping="316.228" springlength="0">
      <joint joint="v63_y" coef="-1" />
      <joint joint="v64_y" coef="1" />
    </fixed>
    <fixed name="d28z" damping="316.228" springlength="0">
      <joint joint="v63_z" coef="-1" />
      <joint joint="v64_z" coef="1" />
    </fixed>
    <fixed name="d29x" damping="316.228" springlength="0">
      <joint joint="v99_x" coef="-1" />
      <joint joint="v100_x" coef="1" />
    </fixed>
    <fixed name="d29y" damping="316.228" springlength="0">
      <joint joint="v99_y" coef="-1" />
      <joint joint="v100_y" coef="1" />
    </fixed>
    <fixed name="d29z" damping="316.228" springlength="0">
      <joint joint="v99_z" coef="-1" />
      <joint joint="v100_z" coef="1" />
    </fixed>
    <fixed name="d30x" damping="316.228" springlength="0">
      <joint joint="v33_x" coef="-1" />
      <joint joint="v34_x" coef="1" />
    </fixed>
    <fixed name="d30y" damping="316.228" springlength="0">
      <joint joint="v33_y" coef="-1" />
      <joint joint="v34_y" coef="1" />
    </fixed>
    <fixed name="d30z" damping="316.228" springlength="0">
      <joint joint="v33_z" coef="-1" />
      <joint joint="v34_z" coef="1" />
    </fixed>
    <fixed name="d31x" damping="316.228" springlength="0">
      <joint joint="v69_x" coef="-1" />
      <joint joint="v70_x" coef="1" />
    </fixed>
    <fixed name="d31y" damping="316.228" springlength="0">
      <joint joint="v69_y" coef="-1" />
      <joint joint="v70_y" coef="1" />
    </fixed>
    <fixed name="d31z" damping="316.228" springlength="0">
      <joint joint="v69_z" coef="-1" />
      <joint joint="v70_z" coef="1" />
    </fixed>
    <fixed name="d32x" damping="316.228" springlength="0">
      <joint joint="v105_x" coef="-1" />
      <joint joint="v106_x" coef="1" />
    </fixed>
    <fixed name="d32y" damping="316.228" springlength="0">
      <joint joint="v105_y" coef="-1" />
      <joint joint="v106_y" coef="1" />
    </fixed>
    <fixed name="d32z" damping="316.228" springlength="0">
      <joint joint="v105_z" coef="-1" />
      <joint joint="v106_z" coef="1" />
    </fixed>
    <fixed name="d33x" damping="316.228" springlength="0">
      <joint joint="v39_x" coef="-1" />
      <joint joint="v40_x" coef="1" />
    </fixed>
    <fixed name="d33y" damping="316.228" springlength="0">
      <joint joint="v39_y" coef="-1" />
      <joint joint="v40_y" coef="1" />
    </fixed>
    <fixed name="d33z" damping="316.228" springlength="0">
      <joint joint="v39_z" coef="-1" />
      <joint joint="v40_z" coef="1" />
    </fixed>
    <fixed name="d34x" damping="316.228" springlength="0">
      <joint joint="v75_x" coef="-1" />
      <joint joint="v76_x" coef="1" />
    </fixed>
    <fixed name="d34y" damping="316.228" springlength="0">
      <joint joint="v75_y" coef="-1" />
      <joint joint="v76_y" coef="1" />
    </fixed>
    <fixed name="d34z" damping="316.228" springlength="0">
      <joint joint="v75_z" coef="-1" />
      <joint joint="v76_z" coef="1" />
    </fixed>
    <fixed name="d35x" damping="316.228" springlength="0">
      <joint joint="v111_x" coef="-1" />
      <joint joint="v112_x" coef="1" />
    </fixed>
    <fixed name="d35y" damping="316.228" springlength="0">
      <joint joint="v111_y" coef="-1" />
      <joint joint="v112_y" coef="1" />
    </fixed>
    <fixed name="d35z" damping="316.228" springlength="0">
      <joint joint="v111_z" coef="-1" />
      <joint joint="v112_z" coef="1" />
    </fixed>
    <fixed name="d36x" damping="316.228" springlength="0">
      <joint joint="v10_x" coef="-1" />
      <joint joint="v11_x" coef="1" />
    </fixed>
    <fixed name="d36y" damping="316.228" springlength="0">
      <joint joint="v10_y" coef="-1" />
      <joint joint="v11_y" coef="1" />
    </fixed>
    <fixed name="d36z" damping="316.228" springlength="0">
      <joint joint="v10_z" coef="-1" />
      <joint joint="v11_z" coef="1" />
    </fixed>
    <fixed name="d37x" damping="316.228" springlength="0">
      <joint joint="v46_x" coef="-1" />
      <joint joint="v47_x" coef="1" />
    </fixed>
    <fixed name="d37y" damping="316.228" springlength="0">
      <joint joint="v46_y" coef="-1" />
      <joint joint="v47_y" coef="1" />
    </fixed>
    <fixed name="d37z" damping="316.228" springlength="0">
      <joint joint="v46_z" coef="-1" />
      <joint joint="v47_z" coef="1" />
    </fixed>
    <fixed name="d38x" damping="316.228" springlength="0">
      <joint joint="v82_x" coef="-1" />
      <joint joint="v83_x" coef="1" />
    </fixed>
    <fixed name="d38y" damping="316.228" springlength="0">
      <joint joint="v82_y" coef="-1" />
      <joint joint="v83_y" coef="1" />
    </fixed>
    <fixed name="d38z" damping="316.228" springlength="0">
      <joint joint="v82_z" coef="-1" />
      <joint joint="v83_z" coef="1" />
    </fixed>
    <fixed name="d39x" damping="316.228" springlength="0">
      <joint joint="v16_x" coef="-1" />
      <joint joint="v17_x" coef="1" />
    </fixed>
    <fixed name="d39y" damping="316.228" springlength="0">
      <joint joint="v16_y" coef="-1" />
      <joint joint="v17_y" coef="1" />
    </fixed>
    <fixed name="d39z" damping="316.228" springlength="0">
      <joint joint="v16_z" coef="-1" />
      <joint joint="v17_z" coef="1" />
    </fixed>
    <fixed name="d40x" damping="316.228" springlength="0">
      <joint joint="v52_x" coef="-1" />
      <joint joint="v53_x" coef="1" />
    </fixed>
    <fixed name="d40y" damping="316.228" springlength="0">
      <joint joint="v52_y" coef="-1" />
      <joint joint="v53_y" coef="1" />
    </fixed>
    <fixed name="d40z" damping="316.228" springlength="0">
      <joint joint="v52_z" coef="-1" />
      <joint joint="v53_z" coef="1" />
    </fixed>
    <fixed name="d41x" damping="316.228" springlength="0">
      <joint joint="v88_x" coef="-1" />
      <joint joint="v89_x" coef="1" />
    </fixed>
    <fixed name="d41y" damping="316.228" springlength="0">
      <joint joint="v88_y" coef="-1" />
      <joint joint="v89_y" coef="1" />
    </fixed>
    <fixed name="d41z" damping="316.228" springlength="0">
      <joint joint="v88_z" coef="-1" />
      <joint joint="v89_z" coef="1" />
    </fixed>
    <fixed name="d42x" damping="316.228" springlength="0">
      <joint joint="v22_x" coef="-1" />
      <joint joint="v23_x" coef="1" />
    </fixed>
    <fixed name="d42y" damping="316.228" springlength="0">
      <joint joint="v22_y" coef="-1" />
      <joint joint="v23_y" coef="1" />
    </fixed>
    <fixed name="d42z" damping="316.228" springlength="0">
      <joint joint="v22_z" coef="-1" />
      <joint joint="v23_z" coef="1" />
    </fixed>
    <fixed name="d43x" damping="316.228" springlength="0">
      <joint joint="v58_x" coef="-1" />
      <joint joint="v59_x" coef="1" />
    </fixed>
    <fixed name="d43y" damping="316.228" springlength="0">
      <joint joint="v58_y" coef="-1" />
      <joint joint="v59_y" coef="1" />
    </fixed>
    <fixed name="d43z" damping="316.228" springlength="0">
      <joint joint="v58_z" coef="-1" />
      <joint joint="v59_z" coef="1" />
    </fixed>
    <fixed name="d44x" damping="316.228" springlength="0">
      <joint joint="v94_x" coef="-1" />
      <joint joint="v95_x" coef="1" />
    </fixed>
    <fixed name="d44y" damping="316.228" springlength="0">
      <joint joint="v94_y" coef="-1" />
      <joint joint="v95_y" coef="1" />
    </fixed>
    <fixed name="d44z" damping="316.228" springlength="0">
      <joint joint="v94_z" coef="-1" />
      <joint joint="v95_z" coef="1" />
    </fixed>
    <fixed name="d45x" damping="316.228" springlength="0">
      <joint joint="v28_x" coef="-1" />
      <joint joint="v29_x" coef="1" />
    </fixed>
    <fixed name="d45y" damping="316.228" springlength="0">
      <joint joint="v28_y" coef="-1" />
      <joint joint="v29_y" coef="1" />
    </fixed>
    <fixed name="d45z" damping="316.228" springlength="0">
      <joint joint="v28_z" coef="-1" />
      <joint joint="v29_z" coef="1" />
    </fixed>
    <fixed name="d46x" damping="316.228" springlength="0">
      <joint joint="v64_x" coef="-1" />
      <joint joint="v65_x" coef="1" />
    </fixed>
    <fixed name="d46y" damping="316.228" springlength="0">
      <joint joint="v64_y" coef="-1" />
      <joint joint="v65_y" coef="1" />
    </fixed>
    <fixed name="d46z" damping="316.228" springlength="0">
      <joint joint="v64_z" coef="-1" />
      <joint joint="v65_z" coef="1" />
    </fixed>
    <fixed name="d47x" damping="316.228" springlength="0">
      <joint joint="v100_x" coef="-1" />
      <joint joint="v101_x" coef="1" />
    </fixed>
    <fixed name="d47y" damping="316.228" springlength="0">
      <joint joint="v100_y" coef="-1" />
      <joint joint="v101_y" coef="1" />
    </fixed>
    <fixed name="d47z" damping="316.228" springlength="0">
      <joint joint="v100_z" coef="-1" />
      <joint joint="v101_z" coef="1" />
    </fixed>
    <fixed name="d48x" damping="316.228" springlength="0">
      <joint joint="v34_x" coef="-1" />
      <joint joint="v35_x" coef="1" />
    </fixed>
    <fixed name="d48y" damping="316.228" springlength="0">
      <joint joint="v34_y" coef="-1" />
      <joint joint="v35_y" coef="1" />
    </fixed>
    <fixed name="d48z" damping="316.228" springlength="0">
      <joint joint="v34_z" coef="-1" />
      <joint joint="v35_z" coef="1" />
    </fixed>
    <fixed name="d49x" damping="316.228" springlength="0">
      <joint joint="v70_x" coef="-1" />
      <joint joint="v71_x" coef="1" />
    </fixed>
    <fixed name="d49y" damping="316.228" springlength="0">
      <joint joint="v70_y" coef="-1" />
      <joint joint="v71_y" coef="1" />
    </fixed>
    <fixed name="d49z" damping="316.228" springlength="0">
      <joint joint="v70_z" coef="-1" />
      <joint joint="v71_z" coef="1" />
    </fixed>
    <fixed name="d50x" damping="316.228" springlength="0">
      <joint joint="v106_x" coef="-1" />
      <joint joint="v107_x" coef="1" />
    </fixed>
    <fixed name="d50y" damping="316.228" springlength="0">
      <joint joint="v106_y" coef="-1" />
      <joint joint="v107_y" coef="1" />
    </fixed>
    <fixed name="d50z" damping="316.228" springlength="0">
      <joint joint="v106_z" coef="-1" />
      <joint joint="v107_z" coef="1" />
    </fixed>
    <fixed name="d51x" damping="316.228" springlength="0">
      <joint joint="v40_x" coef="-1" />
      <joint joint="v41_x" coef="1" />
    </fixed>
    <fixed name="d51y" damping="316.228" springlength="0">
      <joint joint="v40_y" coef="-1" />
      <joint joint="v41_y" coef="1" />
    </fixed>
    <fixed name="d51z" damping="316.228" springlength="0">
      <joint joint="v40_z" coef="-1" />
      <joint joint="v41_z" coef="1" />
    </fixed>
    <fixed name="d52x" damping="316.228" springlength="0">
      <joint joint="v76_x" coef="-1" />
      <joint joint="v77_x" coef="1" />
    </fixed>
    <fixed name="d52y" damping="316.228" springlength="0">
      <joint joint="v76_y" coef="-1" />
      <joint joint="v77_y" coef="1" />
    </fixed>
    <fixed name="d52z" damping="316.228" springlength="0">
      <joint joint="v76_z" coef="-1" />
      <joint joint="v77_z" coef="1" />
    </fixed>
    <fixed name="d53x" damping="316.228" springlength="0">
      <joint joint="v112_x" coef="-1" />
      <joint joint="v113_x" coef="1" />
    </fixed>
    <fixed name="d53y" damping="316.228" springlength="0">
      <joint joint="v112_y" coef="-1" />
      <joint joint="v113_y" coef="1" />
    </fixed>
    <fixed name="d53z" damping="316.228" springlength="0">
      <joint joint="v112_z" coef="-1" />
      <joint joint="v113_z" coef="1" />
    </fixed>
    <fixed name="d54x" damping="316.228" springlength="0">
      <joint joint="v11_x" coef="-1" />
      <joint joint="v12_x" coef="1" />
    </fixed>
    <fixed name="d54y" damping="316.228" springlength="0">
      <joint joint="v11_y" coef="-1" />
      <joint joint="v12_y" coef="1" />
    </fixed>
    <fixed name="d54z" damping="316.228" springlength="0">
      <joint joint="v11_z" coef="-1" />
      <joint joint="v12_z" coef="1" />
    </fixed>
    <fixed name="d55x" damping="316.228" springlength="0">
      <joint joint="v47_x" coef="-1" />
      <joint joint="v48_x" coef="1" />
    </fixed>
    <fixed name="d55y" damping="316.228" springlength="0">
      <joint joint="v47_y" coef="-1" />
      <joint joint="v48_y" coef="1" />
    </fixed>
    <fixed name="d55z" damping="316.228" springlength="0">
      <joint joint="v47_z" coef="-1" />
      <joint joint="v48_z" coef="1" />
    </fixed>
    <fixed name="d56x" damping="316.228" springlength="0">
      <joint joint="v83_x" coef="-1" />
      <joint joint="v84_x" coef="1" />
    </fixed>
    <fixed name="d56y" damping="316.228" springlength="0">
      <joint joint="v83_y" coef="-1" />
      <joint joint="v84_y" coef="1" />
    </fixed>
    <fixed name="d56z" damping="316.228" springlength="0">
      <joint joint="v83_z" coef="-1" />
      <joint joint="v84_z" coef="1" />
    </fixed>
    <fixed name="d57x" damping="316.228" springlength="0">
      <joint joint="v17_x" coef="-1" />
      <joint joint="v18_x" coef="1" />
    </fixed>
    <fixed name="d57y" damping="316.228" springlength="0">
      <joint joint="v17_y" coef="-1" />
      <joint joint="v18_y" coef="1" />
    </fixed>
    <fixed name="d57z" damping="316.228" springlength="0">
      <joint joint="v17_z" coef="-1" />
      <joint joint="v18_z" coef="1" />
    </fixed>
    <fixed name="d58x" damping="316.228" springlength="0">
      <joint joint="v53_x" coef="-1" />
      <joint joint="v54_x" coef="1" />
    </fixed>
    <fixed name="d58y" damping="316.228" springlength="0">
      <joint joint="v53_y" coef="-1" />
      <joint joint="v54_y" coef="1" />
    </fixed>
    <fixed name="d58z" damping="316.228" springlength="0">
      <joint joint="v53_z" coef="-1" />
      <joint joint="v54_z" coef="1" />
    </fixed>
    <fixed name="d59x" damping="316.228" springlength="0">
      <joint joint="v89_x" coef="-1" />
      <joint joint="v90_x" coef="1" />
    </fixed>
    <fixed name="d59y" damping="316.228" springlength="0">
      <joint joint="v89_y" coef="-1" />
      <joint joint="v90_y" coef="1" />
    </fixed>
    <fixed name="d59z" damping="316.228" springlength="0">
      <joint joint="v89_z" coef="-1" />
      <joint joint="v90_z" coef="1" />
    </fixed>
    <fixed name="d60x" damping="316.228" springlength="0">
      <joint joint="v23_x" coef="-1" />
      <joint joint="v24_x" coef="1" />
    </fixed>
    <fixed name="d60y" damping="316.228" springlength="0">
      <joint joint="v23_y" coef="-1" />
      <joint joint="v24_y" coef="1" />
    </fixed>
    <fixed name="d60z" damping="316.228" springlength="0">
      <joint joint="v23_z" coef="-1" />
      <joint joint="v24_z" coef="1" />
    </fixed>
    <fixed name="d61x" damping="316.228" springlength="0">
      <joint joint="v59_x" coef="-1" />
      <joint joint="v60_x" coef="1" />
    </fixed>
    <fixed name="d61y" damping="316.228" springlength="0">
      <joint joint="v59_y" coef="-1" />
      <joint joint="v60_y" coef="1" />
    </fixed>
    <fixed name="d61z" damping="316.228" springlength="0">
      <joint joint="v59_z" coef="-1" />
      <joint joint="v60_z" coef="1" />
    </fixed>
    <fixed name="d62x" damping="316.228" springlength="0">
      <joint joint="v95_x" coef="-1" />
      <joint joint="v96_x" coef="1" />
    </fixed>
    <fixed name="d62y" damping="316.228" springlength="0">
      <joint joint="v95_y" coef="-1" />
      <joint joint="v96_y" coef="1" />
    </fixed>
    <fixed name="d62z" damping="316.228" springlength="0">
      <joint joint="v95_z" coef="-1" />
      <joint joint="v96_z" coef="1" />
    </fixed>
    <fixed name="d63x" damping="316.228" springlength="0">
      <joint joint="v29_x" coef="-1" />
      <joint joint="v30_x" coef="1" />
    </fixed>
    <fixed name="d63y" damping="316.228" springlength="0">
      <joint joint="v29_y" coef="-1" />
      <joint joint="v30_y" coef="1" />
    </fixed>
    <fixed name="d63z" damping="316.228" springlength="0">
      <joint joint="v29_z" coef="-1" />
      <joint joint="v30_z" coef="1" />
    </fixed>
    <fixed name="d64x" damping="316.228" springlength="0">
      <joint joint="v65_x" coef="-1" />
      <joint joint="v66_x" coef="1" />
    </fixed>
    <fixed name="d64y" damping="316.228" springlength="0">
      <joint joint="v65_y" coef="-1" />
      <joint joint="v66_y" coef="1" />
    </fixed>
    <fixed name="d64z" damping="316.228" springlength="0">
      <joint joint="v65_z" coef="-1" />
      <joint joint="v66_z" coef="1" />
    </fixed>
    <fixed name="d65x" damping="316.228" springlength="0">
      <joint joint="v101_x" coef="-1" />
      <joint joint="v102_x" coef="1" />
    </fixed>
    <fixed name="d65y" damping="316.228" springlength="0">
      <joint joint="v101_y" coef="-1" />
      <joint joint="v102_y" coef="1" />
    </fixed>
    <fixed name="d65z" damping="316.228" springlength="0">
      <joint joint="v101_z" coef="-1" />
      <joint joint="v102_z" coef="1" />
    </fixed>
    <fixed name="d66x" damping="316.228" springlength="0">
      <joint joint="v35_x" coef="-1" />
      <joint joint="v36_x" coef="1" />
    </fixed>
    <fixed name="d66y" damping="316.228" springlength="0">
      <joint joint="v35_y" coef="-1" />
      <joint joint="v36_y" coef="1" />
    </fixed>
    <fixed name="d66z" damping="316.228" springlength="0">
      <joint joint="v35_z" coef="-1" />
      <joint joint="v36_z" coef="1" />
    </fixed>
    <fixed name="d67x" damping="316.228" springlength="0">
      <joint joint="v71_x" coef="-1" />
      <joint joint="v72_x" coef="1" />
    </fixed>
    <fixed name="d67y" damping="316.228" springlength="0">
      <joint joint="v71_y" coef="-1" />
      <joint joint="v72_y" coef="1" />
    </fixed>
    <fixed name="d67z" damping="316.228" springlength="0">
      <joint joint="v71_z" coef="-1" />
      <joint joint="v72_z" coef="1" />
    </fixed>
    <fixed name="d68x" damping="316.228" springlength="0">
      <joint joint="v107_x" coef="-1" />
      <joint joint="v108_x" coef="1" />
    </fixed>
    <fixed name="d68y" damping="316.228" springlength="0">
      <joint joint="v107_y" coef="-1" />
      <joint joint="v108_y" coef="1" />
    </fixed>
    <fixed name="d68z" damping="316.228" springlength="0">
      <joint joint="v107_z" coef="-1" />
      <joint joint="v108_z" coef="1" />
    </fixed>
    <fixed name="d69x" damping="316.228" springlength="0">
      <joint joint="v41_x" coef="-1" />
      <joint joint="v42_x" coef="1" />
    </fixed>
    <fixed name="d69y" damping="316.228" springlength="0">
      <joint joint="v41_y" coef="-1" />
      <joint joint="v42_y" coef="1" />
    </fixed>
    <fixed name="d69z" damping="316.228" springlength="0">
      <joint joint="v41_z" coef="-1" />
      <joint joint="v42_z" coef="1" />
    </fixed>
    <fixed name="d70x" damping="316.228" springlength="0">
      <joint joint="v77_x" coef="-1" />
      <joint joint="v78_x" coef="1" />
    </fixed>
    <fixed name="d70y" damping="316.228" springlength="0">
      <joint joint="v77_y" coef="-1" />
      <joint joint="v78_y" coef="1" />
    </fixed>
    <fixed name="d70z" damping="316.228" springlength="0">
      <joint joint="v77_z" coef="-1" />
      <joint joint="v78_z" coef="1" />
    </fixed>
    <fixed name="d71x" damping="316.228" springlength="0">
      <joint joint="v113_x" coef="-1" />
      <joint joint="v114_x" coef="1" />
    </fixed>
    <fixed name="d71y" damping="316.228" springlength="0">
      <joint joint="v113_y" coef="-1" />
      <joint joint="v114_y" coef="1" />
    </fixed>
    <fixed name="d71z" damping="316.228" springlength="0">
      <joint joint="v113_z" coef="-1" />
      <joint joint="v114_z" coef="1" />
    </fixed>
    <fixed name="d72x" damping="316.228" springlength="0">
      <joint joint="v12_x" coef="-1" />
      <joint joint="v13_x" coef="1" />
    </fixed>
    <fixed name="d72y" damping="316.228" springlength="0">
      <joint joint="v12_y" coef="-1" />
      <joint joint="v13_y" coef="1" />
    </fixed>
    <fixed name="d72z" damping="316.228" springlength="0">
      <joint joint="v12_z" coef="-1" />
      <joint joint="v13_z" coef="1" />
    </fixed>
    <fixed name="d73x" damping="316.228" springlength="0">
      <joint joint="v48_x" coef="-1" />
      <joint joint="v49_x" coef="1" />
    </fixed>
    <fixed name="d73y" damping="316.228" springlength="0">
      <joint joint="v48_y" coef="-1" />
      <joint joint="v49_y" coef="1" />
    </fixed>
    <fixed name="d73z" damping="316.228" springlength="0">
      <joint joint="v48_z" coef="-1" />
      <joint joint="v49_z" coef="1" />
    </fixed>
    <fixed name="d74x" damping="316.228" springlength="0">
      <joint joint="v84_x" coef="-1" />
      <joint joint="v85_x" coef="1" />
    </fixed>
    <fixed name="d74y" damping="316.228" springlength="0">
      <joint joint="v84_y" coef="-1" />
      <joint joint="v85_y" coef="1" />
    </fixed>
    <fixed name="d74z" damping="316.228" springlength="0">
      <joint joint="v84_z" coef="-1" />
      <joint joint="v85_z" coef="1" />
    </fixed>
    <fixed name="d75x" damping="316.228" springlength="0">
      <joint joint="v18_x" coef="-1" />
      <joint joint="v19_x" coef="1" />
    </fixed>
    <fixed name="d75y" damping="316.228" springlength="0">
      <joint joint="v18_y" coef="-1" />
      <joint joint="v19_y" coef="1" />
    </fixed>
    <fixed name="d75z" damping="316.228" springlength="0">
      <joint joint="v18_z" coef="-1" />
      <joint joint="v19_z" coef="1" />
    </fixed>
    <fixed name="d76x" damping="316.228" springlength="0">
      <joint joint="v54_x" coef="-1" />
      <joint joint="v55_x" coef="1" />
    </fixed>
    <fixed name="d76y" damping="316.228" springlength="0">
      <joint joint="v54_y" coef="-1" />
      <joint joint="v55_y" coef="1" />
    </fixed>
    <fixed name="d76z" damping="316.228" springlength="0">
      <joint joint="v54_z" coef="-1" />
      <joint joint="v55_z" coef="1" />
    </fixed>
    <fixed name="d77x" damping="316.228" springlength="0">
      <joint joint="v90_x" coef="-1" />
      <joint joint="v91_x" coef="1" />
    </fixed>
    <fixed name="d77y" damping="316.228" springlength="0">
      <joint joint="v90_y" coef="-1" />
      <joint joint="v91_y" coef="1" />
    </fixed>
    <fixed name="d77z" damping="316.228" springlength="0">
      <joint joint="v90_z" coef="-1" />
      <joint joint="v91_z" coef="1" />
    </fixed>
    <fixed name="d78x" damping="316.228" springlength="0">
      <joint joint="v24_x" coef="-1" />
      <joint joint="v25_x" coef="1" />
    </fixed>
    <fixed name="d78y" damping="316.228" springlength="0">
      <joint joint="v24_y" coef="-1" />
      <joint joint="v25_y" coef="1" />
    </fixed>
    <fixed name="d78z" damping="316.228" springlength="0">
      <joint joint="v24_z" coef="-1" />
      <joint joint="v25_z" coef="1" />
    </fixed>
    <fixed name="d79x" damping="316.228" springlength="0">
      <joint joint="v60_x" coef="-1" />
      <joint joint="v61_x" coef="1" />
    </fixed>
    <fixed name="d79y" damping="316.228" springlength="0">
      <joint joint="v60_y" coef="-1" />
      <joint joint="v61_y" coef="1" />
    </fixed>
    <fixed name="d79z" damping="316.228" springlength="0">
      <joint joint="v60_z" coef="-1" />
      <joint joint="v61_z" coef="1" />
    </fixed>
    <fixed name="d80x" damping="316.228" springlength="0">
      <joint joint="v96_x" coef="-1" />
      <joint joint="v97_x" coef="1" />
    </fixed>
    <fixed name="d80y" damping="316.228" springlength="0">
      <joint joint="v96_y" coef="-1" />
      <joint joint="v97_y" coef="1" />
    </fixed>
    <fixed name="d80z" damping="316.228" springlength="0">
      <joint joint="v96_z" coef="-1" />
      <joint joint="v97_z" coef="1" />
    </fixed>
    <fixed name="d81x" damping="316.228" springlength="0">
      <joint joint="v30_x" coef="-1" />
      <joint joint="v31_x" coef="1" />
    </fixed>
    <fixed name="d81y" damping="316.228" springlength="0">
      <joint joint="v30_y" coef="-1" />
      <joint joint="v31_y" coef="1" />
    </fixed>
    <fixed name="d81z" damping="316.228" springlength="0">
      <joint joint="v30_z" coef="-1" />
      <joint joint="v31_z" coef="1" />
    </fixed>
    <fixed name="d82x" damping="316.228" springlength="0">
      <joint joint="v66_x" coef="-1" />
      <joint joint="v67_x" coef="1" />
    </fixed>
    <fixed name="d82y" damping="316.228" springlength="0">
      <joint joint="v66_y" coef="-1" />
      <joint joint="v67_y" coef="1" />
    </fixed>
    <fixed name="d82z" damping="316.228" springlength="0">
      <joint joint="v66_z" coef="-1" />
      <joint joint="v67_z" coef="1" />
    </fixed>
    <fixed name="d83x" damping="316.228" springlength="0">
      <joint joint="v102_x" coef="-1" />
      <joint joint="v103_x" coef="1" />
    </fixed>
    <fixed name="d83y" damping="316.228" springlength="0">
      <joint joint="v102_y" coef="-1" />
      <joint joint="v103_y" coef="1" />
    </fixed>
    <fixed name="d83z" damping="316.228" springlength="0">
      <joint joint="v102_z" coef="-1" />
      <joint joint="v103_z" coef="1" />
    </fixed>
    <fixed name="d84x" damping="316.228" springlength="0">
      <joint joint="v0_x" coef="-1" />
      <joint joint="v1_x" coef="1" />
    </fixed>
    <fixed name="d84y" damping="316.228" springlength="0">
      <joint joint="v0_y" coef="-1" />
      <joint joint="v1_y" coef="1" />
    </fixed>
    <fixed name="d84z" damping="316.228" springlength="0">
      <joint joint="v0_z" coef="-1" />
      <joint joint="v1_z" coef="1" />
    </fixed>
    <fixed name="d85x" damping="316.228" springlength="0">
      <joint joint="v4_x" coef="-1" />
      <joint joint="v5_x" coef="1" />
    </fixed>
    <fixed name="d85y" damping="316.228" springlength="0">
      <joint joint="v4_y" coef="-1" />
      <joint joint="v5_y" coef="1" />
    </fixed>
    <fixed name="d85z" damping="316.228" springlength="0">
      <joint joint="v4_z" coef="-1" />
      <joint joint="v5_z" coef="1" />
    </fixed>
    <fixed name="d86x" damping="316.228" springlength="0">
      <joint joint="v36_x" coef="-1" />
      <joint joint="v37_x" coef="1" />
    </fixed>
    <fixed name="d86y" damping="316.228" springlength="0">
      <joint joint="v36_y" coef="-1" />
      <joint joint="v37_y" coef="1" />
    </fixed>
    <fixed name="d86z" damping="316.228" springlength="0">
      <joint joint="v36_z" coef="-1" />
      <joint joint="v37_z" coef="1" />
    </fixed>
    <fixed name="d87x" damping="316.228" springlength="0">
      <joint joint="v72_x" coef="-1" />
      <joint joint="v73_x" coef="1" />
    </fixed>
    <fixed name="d87y" damping="316.228" springlength="0">
      <joint joint="v72_y" coef="-1" />
      <joint joint="v73_y" coef="1" />
    </fixed>
    <fixed name="d87z" damping="316.228" springlength="0">
      <joint joint="v72_z" coef="-1" />
      <joint joint="v73_z" coef="1" />
    </fixed>
    <fixed name="d88x" damping="316.228" springlength="0">
      <joint joint="v108_x" coef="-1" />
      <joint joint="v109_x" coef="1" />
    </fixed>
    <fixed name="d88y" damping="316.228" springlength="0">
      <joint joint="v108_y" coef="-1" />
      <joint joint="v109_y" coef="1" />
    </fixed>
    <fixed name="d88z" damping="316.228" springlength="0">
      <joint joint="v108_z" coef="-1" />
      <joint joint="v109_z" coef="1" />
    </fixed>
    <fixed name="d89x" damping="316.228" springlength="0">
      <joint joint="v2_x" coef="-1" />
      <joint joint="v3_x" coef="1" />
    </fixed>
    <fixed name="d89y" damping="316.228" springlength="0">
      <joint joint="v2_y" coef="-1" />
      <joint joint="v3_y" coef="1" />
    </fixed>
    <fixed name="d89z" damping="316.228" springlength="0">
      <joint joint="v2_z" coef="-1" />
      <joint joint="v3_z" coef="1" />
    </fixed>
    <fixed name="d90x" damping="316.228" springlength="0">
      <joint joint="v6_x" coef="-1" />
      <joint joint="v7_x" coef="1" />
    </fixed>
    <fixed name="d90y" damping="316.228" springlength="0">
      <joint joint="v6_y" coef="-1" />
      <joint joint="v7_y" coef="1" />
    </fixed>
    <fixed name="d90z" damping="316.228" springlength="0">
      <joint joint="v6_z" coef="-1" />
      <joint joint="v7_z" coef="1" />
    </fixed>
    <fixed name="d91x" damping="316.228" springlength="0">
      <joint joint="v42_x" coef="-1" />
      <joint joint="v43_x" coef="1" />
    </fixed>
    <fixed name="d91y" damping="316.228" springlength="0">
      <joint joint="v42_y" coef="-1" />
      <joint joint="v43_y" coef="1" />
    </fixed>
    <fixed name="d91z" damping="316.228" springlength="0">
      <joint joint="v42_z" coef="-1" />
      <joint joint="v43_z" coef="1" />
    </fixed>
    <fixed name="d92x" damping="316.228" springlength="0">
      <joint joint="v78_x" coef="-1" />
      <joint joint="v79_x" coef="1" />
    </fixed>
    <fixed name="d92y" damping="316.228" springlength="0">
      <joint joint="v78_y" coef="-1" />
      <joint joint="v79_y" coef="1" />
    </fixed>
    <fixed name="d92z" damping="316.228" springlength="0">
      <joint joint="v78_z" coef="-1" />
      <joint joint="v79_z" coef="1" />
    </fixed>
    <fixed name="d93x" damping="316.228" springlength="0">
      <joint joint="v114_x" coef="-1" />
      <joint joint="v115_x" coef="1" />
    </fixed>
    <fixed name="d93y" damping="316.228" springlength="0">
      <joint joint="v114_y" coef="-1" />
      <joint joint="v115_y" coef="1" />
    </fixed>
    <fixed name="d93z" damping="316.228" springlength="0">
      <joint joint="v114_z" coef="-1" />
      <joint joint="v115_z" coef="1" />
    </fixed>
    <fixed name="d94x" damping="316.228" springlength="0">
      <joint joint="v8_x" coef="-1" />
      <joint joint="v14_x" coef="1" />
    </fixed>
    <fixed name="d94y" damping="316.228" springlength="0">
      <joint joint="v8_y" coef="-1" />
      <joint joint="v14_y" coef="1" />
    </fixed>
    <fixed name="d94z" damping="316.228" springlength="0">
      <joint joint="v8_z" coef="-1" />
      <joint joint="v14_z" coef="1" />
    </fixed>
    <fixed name="d95x" damping="316.228" springlength="0">
      <joint joint="v44_x" coef="-1" />
      <joint joint="v50_x" coef="1" />
    </fixed>
    <fixed name="d95y" damping="316.228" springlength="0">
      <joint joint="v44_y" coef="-1" />
      <joint joint="v50_y" coef="1" />
    </fixed>
    <fixed name="d95z" damping="316.228" springlength="0">
      <joint joint="v44_z" coef="-1" />
      <joint joint="v50_z" coef="1" />
    </fixed>
    <fixed name="d96x" damping="316.228" springlength="0">
      <joint joint="v80_x" coef="-1" />
      <joint joint="v86_x" coef="1" />
    </fixed>
    <fixed name="d96y" damping="316.228" springlength="0">
      <joint joint="v80_y" coef="-1" />
      <joint joint="v86_y" coef="1" />
    </fixed>
    <fixed name="d96z" damping="316.228" springlength="0">
      <joint joint="v80_z" coef="-1" />
      <joint joint="v86_z" coef="1" />
    </fixed>
    <fixed name="d97x" damping="316.228" springlength="0">
      <joint joint="v14_x" coef="-1" />
      <joint joint="v20_x" coef="1" />
    </fixed>
    <fixed name="d97y" damping="316.228" springlength="0">
      <joint joint="v14_y" coef="-1" />
      <joint joint="v20_y" coef="1" />
    </fixed>
    <fixed name="d97z" damping="316.228" springlength="0">
      <joint joint="v14_z" coef="-1" />
      <joint joint="v20_z" coef="1" />
    </fixed>
    <fixed name="d98x" damping="316.228" springlength="0">
      <joint joint="v50_x" coef="-1" />
      <joint joint="v56_x" coef="1" />
    </fixed>
    <fixed name="d98y" damping="316.228" springlength="0">
      <joint joint="v50_y" coef="-1" />
      <joint joint="v56_y" coef="1" />
    </fixed>
    <fixed name="d98z" damping="316.228" springlength="0">
      <joint joint="v50_z" coef="-1" />
      <joint joint="v56_z" coef="1" />
    </fixed>
    <fixed name="d99x" damping="316.228" springlength="0">
      <joint joint="v86_x" coef="-1" />
      <joint joint="v92_x" coef="1" />
    </fixed>
    <fixed name="d99y" damping="316.228" springlength="0">
      <joint joint="v86_y" coef="-1" />
      <joint joint="v92_y" coef="1" />
    </fixed>
    <fixed name="d99z" damping="316.228" springlength="0">
      <joint joint="v86_z" coef="-1" />
      <joint joint="v92_z" coef="1" />
    </fixed>
    <fixed name="d100x" damping="316.228" springlength="0">
      <joint joint="v20_x" coef="-1" />
      <joint joint="v26_x" coef="1" />
    </fixed>
    <fixed name="d100y" damping="316.228" springlength="0">
      <joint joint="v20_y" coef="-1" />
      <joint joint="v26_y" coef="1" />
    </fixed>
    <fixed name="d100z" damping="316.228" springlength="0">
      <joint joint="v20_z" coef="-1" />
      <joint joint="v26_z" coef="1" />
    </fixed>
    <fixed name="d101x" damping="316.228" springlength="0">
      <joint joint="v56_x" coef="-1" />
      <joint joint="v62_x" coef="1" />
    </fixed>
    <fixed name="d101y" damping="316.228" springlength="0">
      <joint joint="v56_y" coef="-1" />
      <joint joint="v62_y" coef="1" />
    </fixed>
    <fixed name="d101z" damping="316.228" springlength="0">
      <joint joint="v56_z" coef="-1" />
      <joint joint="v62_z" coef="1" />
    </fixed>
    <fixed name="d102x" damping="316.228" springlength="0">
      <joint joint="v92_x" coef="-1" />
      <joint joint="v98_x" coef="1" />
    </fixed>
    <fixed name="d102y" damping="316.228" springlength="0">
      <joint joint="v92_y" coef="-1" />
      <joint joint="v98_y" coef="1" />
    </fixed>
    <fixed name="d102z" damping="316.228" springlength="0">
      <joint joint="v92_z" coef="-1" />
      <joint joint="v98_z" coef="1" />
    </fixed>
    <fixed name="d103x" damping="316.228" springlength="0">
      <joint joint="v26_x" coef="-1" />
      <joint joint="v32_x" coef="1" />
    </fixed>
    <fixed name="d103y" damping="316.228" springlength="0">
      <joint joint="v26_y" coef="-1" />
      <joint joint="v32_y" coef="1" />
    </fixed>
    <fixed name="d103z" damping="316.228" springlength="0">
      <joint joint="v26_z" coef="-1" />
      <joint joint="v32_z" coef="1" />
    </fixed>
    <fixed name="d104x" damping="316.228" springlength="0">
      <joint joint="v62_x" coef="-1" />
      <joint joint="v68_x" coef="1" />
    </fixed>
    <fixed name="d104y" damping="316.228" springlength="0">
      <joint joint="v62_y" coef="-1" />
      <joint joint="v68_y" coef="1" />
    </fixed>
    <fixed name="d104z" damping="316.228" springlength="0">
      <joint joint="v62_z" coef="-1" />
      <joint joint="v68_z" coef="1" />
    </fixed>
    <fixed name="d105x" damping="316.228" springlength="0">
      <joint joint="v98_x" coef="-1" />
      <joint joint="v104_x" coef="1" />
    </fixed>
    <fixed name="d105y" damping="316.228" springlength="0">
      <joint joint="v98_y" coef="-1" />
      <joint joint="v104_y" coef="1" />
    </fixed>
    <fixed name="d105z" damping="316.228" springlength="0">
      <joint joint="v98_z" coef="-1" />
      <joint joint="v104_z" coef="1" />
    </fixed>
    <fixed name="d106x" damping="316.228" springlength="0">
      <joint joint="v32_x" coef="-1" />
      <joint joint="v38_x" coef="1" />
    </fixed>
    <fixed name="d106y" damping="316.228" springlength="0">
      <joint joint="v32_y" coef="-1" />
      <joint joint="v38_y" coef="1" />
    </fixed>
    <fixed name="d106z" damping="316.228" springlength="0">
      <joint joint="v32_z" coef="-1" />
      <joint joint="v38_z" coef="1" />
    </fixed>
    <fixed name="d107x" damping="316.228" springlength="0">
      <joint joint="v68_x" coef="-1" />
      <joint joint="v74_x" coef="1" />
    </fixed>
    <fixed name="d107y" damping="316.228" springlength="0">
      <joint joint="v68_y" coef="-1" />
      <joint joint="v74_y" coef="1" />
    </fixed>
    <fixed name="d107z" damping="316.228" springlength="0">
      <joint joint="v68_z" coef="-1" />
      <joint joint="v74_z" coef="1" />
    </fixed>
    <fixed name="d108x" damping="316.228" springlength="0">
      <joint joint="v104_x" coef="-1" />
      <joint joint="v110_x" coef="1" />
    </fixed>
    <fixed name="d108y" damping="316.228" springlength="0">
      <joint joint="v104_y" coef="-1" />
      <joint joint="v110_y" coef="1" />
    </fixed>
    <fixed name="d108z" damping="316.228" springlength="0">
      <joint joint="v104_z" coef="-1" />
      <joint joint="v110_z" coef="1" />
    </fixed>
    <fixed name="d109x" damping="316.228" springlength="0">
      <joint joint="v9_x" coef="-1" />
      <joint joint="v15_x" coef="1" />
    </fixed>
    <fixed name="d109y" damping="316.228" springlength="0">
      <joint joint="v9_y" coef="-1" />
      <joint joint="v15_y" coef="1" />
    </fixed>
    <fixed name="d109z" damping="316.228" springlength="0">
      <joint joint="v9_z" coef="-1" />
      <joint joint="v15_z" coef="1" />
    </fixed>
    <fixed name="d110x" damping="316.228" springlength="0">
      <joint joint="v45_x" coef="-1" />
      <joint joint="v51_x" coef="1" />
    </fixed>
    <fixed name="d110y" damping="316.228" springlength="0">
      <joint joint="v45_y" coef="-1" />
      <joint joint="v51_y" coef="1" />
    </fixed>
    <fixed name="d110z" damping="316.228" springlength="0">
      <joint joint="v45_z" coef="-1" />
      <joint joint="v51_z" coef="1" />
    </fixed>
    <fixed name="d111x" damping="316.228" springlength="0">
      <joint joint="v81_x" coef="-1" />
      <joint joint="v87_x" coef="1" />
    </fixed>
    <fixed name="d111y" damping="316.228" springlength="0">
      <joint joint="v81_y" coef="-1" />
      <joint joint="v87_y" coef="1" />
    </fixed>
    <fixed name="d111z" damping="316.228" springlength="0">
      <joint joint="v81_z" coef="-1" />
      <joint joint="v87_z" coef="1" />
    </fixed>
    <fixed name="d112x" damping="316.228" springlength="0">
      <joint joint="v15_x" coef="-1" />
      <joint joint="v21_x" coef="1" />
    </fixed>
    <fixed name="d112y" damping="316.228" springlength="0">
      <joint joint="v15_y" coef="-1" />
      <joint joint="v21_y" coef="1" />
    </fixed>
    <fixed name="d112z" damping="316.228" springlength="0">
      <joint joint="v15_z" coef="-1" />
      <joint joint="v21_z" coef="1" />
    </fixed>
    <fixed name="d113x" damping="316.228" springlength="0">
      <joint joint="v51_x" coef="-1" />
      <joint joint="v57_x" coef="1" />
    </fixed>
    <fixed name="d113y" damping="316.228" springlength="0">
      <joint joint="v51_y" coef="-1" />
      <joint joint="v57_y" coef="1" />
    </fixed>
    <fixed name="d113z" damping="316.228" springlength="0">
      <joint joint="v51_z" coef="-1" />
      <joint joint="v57_z" coef="1" />
    </fixed>
    <fixed name="d114x" damping="316.228" springlength="0">
      <joint joint="v87_x" coef="-1" />
      <joint joint="v93_x" coef="1" />
    </fixed>
    <fixed name="d114y" damping="316.228" springlength="0">
      <joint joint="v87_y" coef="-1" />
      <joint joint="v93_y" coef="1" />
    </fixed>
    <fixed name="d114z" damping="316.228" springlength="0">
      <joint joint="v87_z" coef="-1" />
      <joint joint="v93_z" coef="1" />
    </fixed>
    <fixed name="d115x" damping="316.228" springlength="0">
      <joint joint="v21_x" coef="-1" />
      <joint joint="v27_x" coef="1" />
    </fixed>
    <fixed name="d115y" damping="316.228" springlength="0">
      <joint joint="v21_y" coef="-1" />
      <joint joint="v27_y" coef="1" />
    </fixed>
    <fixed name="d115z" damping="316.228" springlength="0">
      <joint joint="v21_z" coef="-1" />
      <joint joint="v27_z" coef="1" />
    </fixed>
    <fixed name="d116x" damping="316.228" springlength="0">
      <joint joint="v57_x" coef="-1" />
      <joint joint="v63_x" coef="1" />
    </fixed>
    <fixed name="d116y" damping="316.228" springlength="0">
      <joint joint="v57_y" coef="-1" />
      <joint joint="v63_y" coef="1" />
    </fixed>
    <fixed name="d116z" damping="316.228" springlength="0">
      <joint joint="v57_z" coef="-1" />
      <joint joint="v63_z" coef="1" />
    </fixed>
    <fixed name="d117x" damping="316.228" springlength="0">
      <joint joint="v93_x" coef="-1" />
      <joint joint="v99_x" coef="1" />
    </fixed>
    <fixed name="d117y" damping="316.228" springlength="0">
      <joint joint="v93_y" coef="-1" />
      <joint joint="v99_y" coef="1" />
    </fixed>
    <fixed name="d117z" damping="316.228" springlength="0">
      <joint joint="v93_z" coef="-1" />
      <joint joint="v99_z" coef="1" />
    </fixed>
    <fixed name="d118x" damping="316.228" springlength="0">
      <joint joint="v27_x" coef="-1" />
      <joint joint="v33_x" coef="1" />
    </fixed>
    <fixed name="d118y" damping="316.228" springlength="0">
      <joint joint="v27_y" coef="-1" />
      <joint joint="v33_y" coef="1" />
    </fixed>
    <fixed name="d118z" damping="316.228" springlength="0">
      <joint joint="v27_z" coef="-1" />
      <joint joint="v33_z" coef="1" />
    </fixed>
    <fixed name="d119x" damping="316.228" springlength="0">
      <joint joint="v63_x" coef="-1" />
      <joint joint="v69_x" coef="1" />
    </fixed>
    <fixed name="d119y" damping="316.228" springlength="0">
      <joint joint="v63_y" coef="-1" />
      <joint joint="v69_y" coef="1" />
    </fixed>
    <fixed name="d119z" damping="316.228" springlength="0">
      <joint joint="v63_z" coef="-1" />
      <joint joint="v69_z" coef="1" />
    </fixed>
    <fixed name="d120x" damping="316.228" springlength="0">
      <joint joint="v99_x" coef="-1" />
      <joint joint="v105_x" coef="1" />
    </fixed>
    <fixed name="d120y" damping="316.228" springlength="0">
      <joint joint="v99_y" coef="-1" />
      <joint joint="v105_y" coef="1" />
    </fixed>
    <fixed name="d120z" damping="316.228" springlength="0">
      <joint joint="v99_z" coef="-1" />
      <joint joint="v105_z" coef="1" />
    </fixed>
    <fixed name="d121x" damping="316.228" springlength="0">
      <joint joint="v33_x" coef="-1" />
      <joint joint="v39_x" coef="1" />
    </fixed>
    <fixed name="d121y" damping="316.228" springlength="0">
      <joint joint="v33_y" coef="-1" />
      <joint joint="v39_y" coef="1" />
    </fixed>
    <fixed name="d121z" damping="316.228" springlength="0">
      <joint joint="v33_z" coef="-1" />
      <joint joint="v39_z" coef="1" />
    </fixed>
    <fixed name="d122x" damping="316.228" springlength="0">
      <joint joint="v69_x" coef="-1" />
      <joint joint="v75_x" coef="1" />
    </fixed>
    <fixed name="d122y" damping="316.228" springlength="0">
      <joint joint="v69_y" coef="-1" />
      <joint joint="v75_y" coef="1" />
    </fixed>
    <fixed name="d122z" damping="316.228" springlength="0">
      <joint joint="v69_z" coef="-1" />
      <joint joint="v75_z" coef="1" />
    </fixed>
    <fixed name="d123x" damping="316.228" springlength="0">
      <joint joint="v105_x" coef="-1" />
      <joint joint="v111_x" coef="1" />
    </fixed>
    <fixed name="d123y" damping="316.228" springlength="0">
      <joint joint="v105_y" coef="-1" />
      <joint joint="v111_y" coef="1" />
    </fixed>
    <fixed name="d123z" damping="316.228" springlength="0">
      <joint joint="v105_z" coef="-1" />
      <joint joint="v111_z" coef="1" />
    </fixed>
    <fixed name="d124x" damping="316.228" springlength="0">
      <joint joint="v10_x" coef="-1" />
      <joint joint="v16_x" coef="1" />
    </fixed>
    <fixed name="d124y" damping="316.228" springlength="0">
      <joint joint="v10_y" coef="-1" />
      <joint joint="v16_y" coef="1" />
    </fixed>
    <fixed name="d124z" damping="316.228" springlength="0">
      <joint joint="v10_z" coef="-1" />
      <joint joint="v16_z" coef="1" />
    </fixed>
    <fixed name="d125x" damping="316.228" springlength="0">
      <joint joint="v46_x" coef="-1" />
      <joint joint="v52_x" coef="1" />
    </fixed>
    <fixed name="d125y" damping="316.228" springlength="0">
      <joint joint="v46_y" coef="-1" />
      <joint joint="v52_y" coef="1" />
    </fixed>
    <fixed name="d125z" damping="316.228" springlength="0">
      <joint joint="v46_z" coef="-1" />
      <joint joint="v52_z" coef="1" />
    </fixed>
    <fixed name="d126x" damping="316.228" springlength="0">
      <joint joint="v82_x" coef="-1" />
      <joint joint="v88_x" coef="1" />
    </fixed>
    <fixed name="d126y" damping="316.228" springlength="0">
      <joint joint="v82_y" coef="-1" />
      <joint joint="v88_y" coef="1" />
    </fixed>
    <fixed name="d126z" damping="316.228" springlength="0">
      <joint joint="v82_z" coef="-1" />
      <joint joint="v88_z" coef="1" />
    </fixed>
    <fixed name="d127x" damping="316.228" springlength="0">
      <joint joint="v16_x" coef="-1" />
      <joint joint="v22_x" coef="1" />
    </fixed>
    <fixed name="d127y" damping="316.228" springlength="0">
      <joint joint="v16_y" coef="-1" />
      <joint joint="v22_y" coef="1" />
    </fixed>
    <fixed name="d127z" damping="316.228" springlength="0">
      <joint joint="v16_z" coef="-1" />
      <joint joint="v22_z" coef="1" />
    </fixed>
    <fixed name="d128x" damping="316.228" springlength="0">
      <joint joint="v52_x" coef="-1" />
      <joint joint="v58_x" coef="1" />
    </fixed>
    <fixed name="d128y" damping="316.228" springlength="0">
      <joint joint="v52_y" coef="-1" />
      <joint joint="v58_y" coef="1" />
    </fixed>
    <fixed name="d128z" damping="316.228" springlength="0">
      <joint joint="v52_z" coef="-1" />
      <joint joint="v58_z" coef="1" />
    </fixed>
    <fixed name="d129x" damping="316.228" springlength="0">
      <joint joint="v88_x" coef="-1" />
      <joint joint="v94_x" coef="1" />
    </fixed>
    <fixed name="d129y" damping="316.228" springlength="0">
      <joint joint="v88_y" coef="-1" />
      <joint joint="v94_y" coef="1" />
    </fixed>
    <fixed name="d129z" damping="316.228" springlength="0">
      <joint joint="v88_z" coef="-1" />
      <joint joint="v94_z" coef="1" />
    </fixed>
    <fixed name="d130x" damping="316.228" springlength="0">
      <joint joint="v22_x" coef="-1" />
      <joint joint="v28_x" coef="1" />
    </fixed>
    <fixed name="d130y" damping="316.228" springlength="0">
      <joint joint="v22_y" coef="-1" />
      <joint joint="v28_y" coef="1" />
    </fixed>
    <fixed name="d130z" damping="316.228" springlength="0">
      <joint joint="v22_z" coef="-1" />
      <joint joint="v28_z" coef="1" />
    </fixed>
    <fixed name="d131x" damping="316.228" springlength="0">
      <joint joint="v58_x" coef="-1" />
      <joint joint="v64_x" coef="1" />
    </fixed>
    <fixed name="d131y" damping="316.228" springlength="0">
      <joint joint="v58_y" coef="-1" />
      <joint joint="v64_y" coef="1" />
    </fixed>
    <fixed name="d131z" damping="316.228" springlength="0">
      <joint joint="v58_z" coef="-1" />
      <joint joint="v64_z" coef="1" />
    </fixed>
    <fixed name="d132x" damping="316.228" springlength="0">
      <joint joint="v94_x" coef="-1" />
      <joint joint="v100_x" coef="1" />
    </fixed>
    <fixed name="d132y" damping="316.228" springlength="0">
      <joint joint="v94_y" coef="-1" />
      <joint joint="v100_y" coef="1" />
    </fixed>
    <fixed name="d132z" damping="316.228" springlength="0">
      <joint joint="v94_z" coef="-1" />
      <joint joint="v100_z" coef="1" />
    </fixed>
    <fixed name="d133x" damping="316.228" springlength="0">
      <joint joint="v28_x" coef="-1" />
      <joint joint="v34_x" coef="1" />
    </fixed>
    <fixed name="d133y" damping="316.228" springlength="0">
      <joint joint="v28_y" coef="-1" />
      <joint joint="v34_y" coef="1" />
    </fixed>
    <fixed name="d133z" damping="316.228" springlength="0">
      <joint joint="v28_z" coef="-1" />
      <joint joint="v34_z" coef="1" />
    </fixed>
    <fixed name="d134x" damping="316.228" springlength="0">
      <joint joint="v64_x" coef="-1" />
      <joint joint="v70_x" coef="1" />
    </fixed>
    <fixed name="d134y" damping="316.228" springlength="0">
      <joint joint="v64_y" coef="-1" />
      <joint joint="v70_y" coef="1" />
    </fixed>
    <fixed name="d134z" damping="316.228" springlength="0">
      <joint joint="v64_z" coef="-1" />
      <joint joint="v70_z" coef="1" />
    </fixed>
    <fixed name="d135x" damping="316.228" springlength="0">
      <joint joint="v100_x" coef="-1" />
      <joint joint="v106_x" coef="1" />
    </fixed>
    <fixed name="d135y" damping="316.228" springlength="0">
      <joint joint="v100_y" coef="-1" />
      <joint joint="v106_y" coef="1" />
    </fixed>
    <fixed name="d135z" damping="316.228" springlength="0">
      <joint joint="v100_z" coef="-1" />
      <joint joint="v106_z" coef="1" />
    </fixed>
    <fixed name="d136x" damping="316.228" springlength="0">
      <joint joint="v34_x" coef="-1" />
      <joint joint="v40_x" coef="1" />
    </fixed>
    <fixed name="d136y" damping="316.228" springlength="0">
      <joint joint="v34_y" coef="-1" />
      <joint joint="v40_y" coef="1" />
    </fixed>
    <fixed name="d136z" damping="316.228" springlength="0">
      <joint joint="v34_z" coef="-1" />
      <joint joint="v40_z" coef="1" />
    </fixed>
    <fixed name="d137x" damping="316.228" springlength="0">
      <joint joint="v70_x" coef="-1" />
      <joint joint="v76_x" coef="1" />
    </fixed>
    <fixed name="d137y" damping="316.228" springlength="0">
      <joint joint="v70_y" coef="-1" />
      <joint joint="v76_y" coef="1" />
    </fixed>
    <fixed name="d137z" damping="316.228" springlength="0">
      <joint joint="v70_z" coef="-1" />
      <joint joint="v76_z" coef="1" />
    </fixed>
    <fixed name="d138x" damping="316.228" springlength="0">
      <joint joint="v106_x" coef="-1" />
      <joint joint="v112_x" coef="1" />
    </fixed>
    <fixed name="d138y" damping="316.228" springlength="0">
      <joint joint="v106_y" coef="-1" />
      <joint joint="v112_y" coef="1" />
    </fixed>
    <fixed name="d138z" damping="316.228" springlength="0">
      <joint joint="v106_z" coef="-1" />
      <joint joint="v112_z" coef="1" />
    </fixed>
    <fixed name="d139x" damping="316.228" springlength="0">
      <joint joint="v11_x" coef="-1" />
      <joint joint="v17_x" coef="1" />
    </fixed>
    <fixed name="d139y" damping="316.228" springlength="0">
      <joint joint="v11_y" coef="-1" />
      <joint joint="v17_y" coef="1" />
    </fixed>
    <fixed name="d139z" damping="316.228" springlength="0">
      <joint joint="v11_z" coef="-1" />
      <joint joint="v17_z" coef="1" />
    </fixed>
    <fixed name="d140x" damping="316.228" springlength="0">
      <joint joint="v47_x" coef="-1" />
      <joint joint="v53_x" coef="1" />
    </fixed>
    <fixed name="d140y" damping="316.228" springlength="0">
      <joint joint="v47_y" coef="-1" />
      <joint joint="v53_y" coef="1" />
    </fixed>
    <fixed name="d140z" damping="316.228" springlength="0">
      <joint joint="v47_z" coef="-1" />
      <joint joint="v53_z" coef="1" />
    </fixed>
    <fixed name="d141x" damping="316.228" springlength="0">
      <joint joint="v83_x" coef="-1" />
      <joint joint="v89_x" coef="1" />
    </fixed>
    <fixed name="d141y" damping="316.228" springlength="0">
      <joint joint="v83_y" coef="-1" />
      <joint joint="v89_y" coef="1" />
    </fixed>
    <fixed name="d141z" damping="316.228" springlength="0">
      <joint joint="v83_z" coef="-1" />
      <joint joint="v89_z" coef="1" />
    </fixed>
    <fixed name="d142x" damping="316.228" springlength="0">
      <joint joint="v17_x" coef="-1" />
      <joint joint="v23_x" coef="1" />
    </fixed>
    <fixed name="d142y" damping="316.228" springlength="0">
      <joint joint="v17_y" coef="-1" />
      <joint joint="v23_y" coef="1" />
    </fixed>
    <fixed name="d142z" damping="316.228" springlength="0">
      <joint joint="v17_z" coef="-1" />
      <joint joint="v23_z" coef="1" />
    </fixed>
    <fixed name="d143x" damping="316.228" springlength="0">
      <joint joint="v53_x" coef="-1" />
      <joint joint="v59_x" coef="1" />
    </fixed>
    <fixed name="d143y" damping="316.228" springlength="0">
      <joint joint="v53_y" coef="-1" />
      <joint joint="v59_y" coef="1" />
    </fixed>
    <fixed name="d143z" damping="316.228" springlength="0">
      <joint joint="v53_z" coef="-1" />
      <joint joint="v59_z" coef="1" />
    </fixed>
    <fixed name="d144x" damping="316.228" springlength="0">
      <joint joint="v89_x" coef="-1" />
      <joint joint="v95_x" coef="1" />
    </fixed>
    <fixed name="d144y" damping="316.228" springlength="0">
      <joint joint="v89_y" coef="-1" />
      <joint joint="v95_y" coef="1" />
    </fixed>
    <fixed name="d144z" damping="316.228" springlength="0">
      <joint joint="v89_z" coef="-1" />
      <joint joint="v95_z" coef="1" />
    </fixed>
    <fixed name="d145x" damping="316.228" springlength="0">
      <joint joint="v23_x" coef="-1" />
      <joint joint="v29_x" coef="1" />
    </fixed>
    <fixed name="d145y" damping="316.228" springlength="0">
      <joint joint="v23_y" coef="-1" />
      <joint joint="v29_y" coef="1" />
    </fixed>
    <fixed name="d145z" damping="316.228" springlength="0">
      <joint joint="v23_z" coef="-1" />
      <joint joint="v29_z" coef="1" />
    </fixed>
    <fixed name="d146x" damping="316.228" springlength="0">
      <joint joint="v59_x" coef="-1" />
      <joint joint="v65_x" coef="1" />
    </fixed>
    <fixed name="d146y" damping="316.228" springlength="0">
      <joint joint="v59_y" coef="-1" />
      <joint joint="v65_y" coef="1" />
    </fixed>
    <fixed name="d146z" damping="316.228" springlength="0">
      <joint joint="v59_z" coef="-1" />
      <joint joint="v65_z" coef="1" />
    </fixed>
    <fixed name="d147x" damping="316.228" springlength="0">
      <joint joint="v95_x" coef="-1" />
      <joint joint="v101_x" coef="1" />
    </fixed>
    <fixed name="d147y" damping="316.228" springlength="0">
      <joint joint="v95_y" coef="-1" />
      <joint joint="v101_y" coef="1" />
    </fixed>
    <fixed name="d147z" damping="316.228" springlength="0">
      <joint joint="v95_z" coef="-1" />
      <joint joint="v101_z" coef="1" />
    </fixed>
    <fixed name="d148x" damping="316.228" springlength="0">
      <joint joint="v29_x" coef="-1" />
      <joint joint="v35_x" coef="1" />
    </fixed>
    <fixed name="d148y" damping="316.228" springlength="0">
      <joint joint="v29_y" coef="-1" />
      <joint joint="v35_y" coef="1" />
    </fixed>
    <fixed name="d148z" damping="316.228" springlength="0">
      <joint joint="v29_z" coef="-1" />
      <joint joint="v35_z" coef="1" />
    </fixed>
    <fixed name="d149x" damping="316.228" springlength="0">
      <joint joint="v65_x" coef="-1" />
      <joint joint="v71_x" coef="1" />
    </fixed>
    <fixed name="d149y" damping="316.228" springlength="0">
      <joint joint="v65_y" coef="-1" />
      <joint joint="v71_y" coef="1" />
    </fixed>
    <fixed name="d149z" damping="316.228" springlength="0">
      <joint joint="v65_z" coef="-1" />
      <joint joint="v71_z" coef="1" />
    </fixed>
    <fixed name="d150x" damping="316.228" springlength="0">
      <joint joint="v101_x" coef="-1" />
      <joint joint="v107_x" coef="1" />
    </fixed>
    <fixed name="d150y" damping="316.228" springlength="0">
      <joint joint="v101_y" coef="-1" />
      <joint joint="v107_y" coef="1" />
    </fixed>
    <fixed name="d150z" damping="316.228" springlength="0">
      <joint joint="v101_z" coef="-1" />
      <joint joint="v107_z" coef="1" />
    </fixed>
    <fixed name="d151x" damping="316.228" springlength="0">
      <joint joint="v35_x" coef="-1" />
      <joint joint="v41_x" coef="1" />
    </fixed>
    <fixed name="d151y" damping="316.228" springlength="0">
      <joint joint="v35_y" coef="-1" />
      <joint joint="v41_y" coef="1" />
    </fixed>
    <fixed name="d151z" damping="316.228" springlength="0">
      <joint joint="v35_z" coef="-1" />
      <joint joint="v41_z" coef="1" />
    </fixed>
    <fixed name="d152x" damping="316.228" springlength="0">
      <joint joint="v71_x" coef="-1" />
      <joint joint="v77_x" coef="1" />
    </fixed>
    <fixed name="d152y" damping="316.228" springlength="0">
      <joint joint="v71_y" coef="-1" />
      <joint joint="v77_y" coef="1" />
    </fixed>
    <fixed name="d152z" damping="316.228" springlength="0">
      <joint joint="v71_z" coef="-1" />
      <joint joint="v77_z" coef="1" />
    </fixed>
    <fixed name="d153x" damping="316.228" springlength="0">
      <joint joint="v107_x" coef="-1" />
      <joint joint="v113_x" coef="1" />
    </fixed>
    <fixed name="d153y" damping="316.228" springlength="0">
      <joint joint="v107_y" coef="-1" />
      <joint joint="v113_y" coef="1" />
    </fixed>
    <fixed name="d153z" damping="316.228" springlength="0">
      <joint joint="v107_z" coef="-1" />
      <joint joint="v113_z" coef="1" />
    </fixed>
    <fixed name="d154x" damping="316.228" springlength="0">
      <joint joint="v12_x" coef="-1" />
      <joint joint="v18_x" coef="1" />
    </fixed>
    <fixed name="d154y" damping="316.228" springlength="0">
      <joint joint="v12_y" coef="-1" />
      <joint joint="v18_y" coef="1" />
    </fixed>
    <fixed name="d154z" damping="316.228" springlength="0">
      <joint joint="v12_z" coef="-1" />
      <joint joint="v18_z" coef="1" />
    </fixed>
    <fixed name="d155x" damping="316.228" springlength="0">
      <joint joint="v48_x" coef="-1" />
      <joint joint="v54_x" coef="1" />
    </fixed>
    <fixed name="d155y" damping="316.228" springlength="0">
      <joint joint="v48_y" coef="-1" />
      <joint joint="v54_y" coef="1" />
    </fixed>
    <fixed name="d155z" damping="316.228" springlength="0">
      <joint joint="v48_z" coef="-1" />
      <joint joint="v54_z" coef="1" />
    </fixed>
    <fixed name="d156x" damping="316.228" springlength="0">
      <joint joint="v84_x" coef="-1" />
      <joint joint="v90_x" coef="1" />
    </fixed>
    <fixed name="d156y" damping="316.228" springlength="0">
      <joint joint="v84_y" coef="-1" />
      <joint joint="v90_y" coef="1" />
    </fixed>
    <fixed name="d156z" damping="316.228" springlength="0">
      <joint joint="v84_z" coef="-1" />
      <joint joint="v90_z" coef="1" />
    </fixed>
    <fixed name="d157x" damping="316.228" springlength="0">
      <joint joint="v18_x" coef="-1" />
      <joint joint="v24_x" coef="1" />
    </fixed>
    <fixed name="d157y" damping="316.228" springlength="0">
      <joint joint="v18_y" coef="-1" />
      <joint joint="v24_y" coef="1" />
    </fixed>
    <fixed name="d157z" damping="316.228" springlength="0">
      <joint joint="v18_z" coef="-1" />
      <joint joint="v24_z" coef="1" />
    </fixed>
    <fixed name="d158x" damping="316.228" springlength="0">
      <joint joint="v54_x" coef="-1" />
      <joint joint="v60_x" coef="1" />
    </fixed>
    <fixed name="d158y" damping="316.228" springlength="0">
      <joint joint="v54_y" coef="-1" />
      <joint joint="v60_y" coef="1" />
    </fixed>
    <fixed name="d158z" damping="316.228" springlength="0">
      <joint joint="v54_z" coef="-1" />
      <joint joint="v60_z" coef="1" />
    </fixed>
    <fixed name="d159x" damping="316.228" springlength="0">
      <joint joint="v90_x" coef="-1" />
      <joint joint="v96_x" coef="1" />
    </fixed>
    <fixed name="d159y" damping="316.228" springlength="0">
      <joint joint="v90_y" coef="-1" />
      <joint joint="v96_y" coef="1" />
    </fixed>
    <fixed name="d159z" damping="316.228" springlength="0">
      <joint joint="v90_z" coef="-1" />
      <joint joint="v96_z" coef="1" />
    </fixed>
    <fixed name="d160x" damping="316.228" springlength="0">
      <joint joint="v24_x" coef="-1" />
      <joint joint="v30_x" coef="1" />
    </fixed>
    <fixed name="d160y" damping="316.228" springlength="0">
      <joint joint="v24_y" coef="-1" />
      <joint joint="v30_y" coef="1" />
    </fixed>
    <fixed name="d160z" damping="316.228" springlength="0">
      <joint joint="v24_z" coef="-1" />
      <joint joint="v30_z" coef="1" />
    </fixed>
    <fixed name="d161x" damping="316.228" springlength="0">
      <joint joint="v60_x" coef="-1" />
      <joint joint="v66_x" coef="1" />
    </fixed>
    <fixed name="d161y" damping="316.228" springlength="0">
      <joint joint="v60_y" coef="-1" />
      <joint joint="v66_y" coef="1" />
    </fixed>
    <fixed name="d161z" damping="316.228" springlength="0">
      <joint joint="v60_z" coef="-1" />
      <joint joint="v66_z" coef="1" />
    </fixed>
    <fixed name="d162x" damping="316.228" springlength="0">
      <joint joint="v96_x" coef="-1" />
      <joint joint="v102_x" coef="1" />
    </fixed>
    <fixed name="d162y" damping="316.228" springlength="0">
      <joint joint="v96_y" coef="-1" />
      <joint joint="v102_y" coef="1" />
    </fixed>
    <fixed name="d162z" damping="316.228" springlength="0">
      <joint joint="v96_z" coef="-1" />
      <joint joint="v102_z" coef="1" />
    </fixed>
    <fixed name="d163x" damping="316.228" springlength="0">
      <joint joint="v30_x" coef="-1" />
      <joint joint="v36_x" coef="1" />
    </fixed>
    <fixed name="d163y" damping="316.228" springlength="0">
      <joint joint="v30_y" coef="-1" />
      <joint joint="v36_y" coef="1" />
    </fixed>
    <fixed name="d163z" damping="316.228" springlength="0">
      <joint joint="v30_z" coef="-1" />
      <joint joint="v36_z" coef="1" />
    </fixed>
    <fixed name="d164x" damping="316.228" springlength="0">
      <joint joint="v66_x" coef="-1" />
      <joint joint="v72_x" coef="1" />
    </fixed>
    <fixed name="d164y" damping="316.228" springlength="0">
      <joint joint="v66_y" coef="-1" />
      <joint joint="v72_y" coef="1" />
    </fixed>
    <fixed name="d164z" damping="316.228" springlength="0">
      <joint joint="v66_z" coef="-1" />
      <joint joint="v72_z" coef="1" />
    </fixed>
    <fixed name="d165x" damping="316.228" springlength="0">
      <joint joint="v102_x" coef="-1" />
      <joint joint="v108_x" coef="1" />
    </fixed>
    <fixed name="d165y" damping="316.228" springlength="0">
      <joint joint="v102_y" coef="-1" />
      <joint joint="v108_y" coef="1" />
    </fixed>
    <fixed name="d165z" damping="316.228" springlength="0">
      <joint joint="v102_z" coef="-1" />
      <joint joint="v108_z" coef="1" />
    </fixed>
    <fixed name="d166x" damping="316.228" springlength="0">
      <joint joint="v0_x" coef="-1" />
      <joint joint="v2_x" coef="1" />
    </fixed>
    <fixed name="d166y" damping="316.228" springlength="0">
      <joint joint="v0_y" coef="-1" />
      <joint joint="v2_y" coef="1" />
    </fixed>
    <fixed name="d166z" damping="316.228" springlength="0">
      <joint joint="v0_z" coef="-1" />
      <joint joint="v2_z" coef="1" />
    </fixed>
    <fixed name="d167x" damping="316.228" springlength="0">
      <joint joint="v4_x" coef="-1" />
      <joint joint="v6_x" coef="1" />
    </fixed>
    <fixed name="d167y" damping="316.228" springlength="0">
      <joint joint="v4_y" coef="-1" />
      <joint joint="v6_y" coef="1" />
    </fixed>
    <fixed name="d167z" damping="316.228" springlength="0">
      <joint joint="v4_z" coef="-1" />
      <joint joint="v6_z" coef="1" />
    </fixed>
    <fixed name="d168x" damping="316.228" springlength="0">
      <joint joint="v36_x" coef="-1" />
      <joint joint="v42_x" coef="1" />
    </fixed>
    <fixed name="d168y" damping="316.228" springlength="0">
      <joint joint="v36_y" coef="-1" />
      <joint joint="v42_y" coef="1" />
    </fixed>
    <fixed name="d168z" damping="316.228" springlength="0">
      <joint joint="v36_z" coef="-1" />
      <joint joint="v42_z" coef="1" />
    </fixed>
    <fixed name="d169x" damping="316.228" springlength="0">
      <joint joint="v72_x" coef="-1" />
      <joint joint="v78_x" coef="1" />
    </fixed>
    <fixed name="d169y" damping="316.228" springlength="0">
      <joint joint="v72_y" coef="-1" />
      <joint joint="v78_y" coef="1" />
    </fixed>
    <fixed name="d169z" damping="316.228" springlength="0">
      <joint joint="v72_z" coef="-1" />
      <joint joint="v78_z" coef="1" />
    </fixed>
    <fixed name="d170x" damping="316.228" springlength="0">
      <joint joint="v108_x" coef="-1" />
      <joint joint="v114_x" coef="1" />
    </fixed>
    <fixed name="d170y" damping="316.228" springlength="0">
      <joint joint="v108_y" coef="-1" />
      <joint joint="v114_y" coef="1" />
    </fixed>
    <fixed name="d170z" damping="316.228" springlength="0">
      <joint joint="v108_z" coef="-1" />
      <joint joint="v114_z" coef="1" />
    </fixed>
    <fixed name="d171x" damping="316.228" springlength="0">
      <joint joint="v13_x" coef="-1" />
      <joint joint="v19_x" coef="1" />
    </fixed>
    <fixed name="d171y" damping="316.228" springlength="0">
      <joint joint="v13_y" coef="-1" />
      <joint joint="v19_y" coef="1" />
    </fixed>
    <fixed name="d171z" damping="316.228" springlength="0">
      <joint joint="v13_z" coef="-1" />
      <joint joint="v19_z" coef="1" />
    </fixed>
    <fixed name="d172x" damping="316.228" springlength="0">
      <joint joint="v49_x" coef="-1" />
      <joint joint="v55_x" coef="1" />
    </fixed>
    <fixed name="d172y" damping="316.228" springlength="0">
      <joint joint="v49_y" coef="-1" />
      <joint joint="v55_y" coef="1" />
    </fixed>
    <fixed name="d172z" damping="316.228" springlength="0">
      <joint joint="v49_z" coef="-1" />
      <joint joint="v55_z" coef="1" />
    </fixed>
    <fixed name="d173x" damping="316.228" springlength="0">
      <joint joint="v85_x" coef="-1" />
      <joint joint="v91_x" coef="1" />
    </fixed>
    <fixed name="d173y" damping="316.228" springlength="0">
      <joint joint="v85_y" coef="-1" />
      <joint joint="v91_y" coef="1" />
    </fixed>
    <fixed name="d173z" damping="316.228" springlength="0">
      <joint joint="v85_z" coef="-1" />
      <joint joint="v91_z" coef="1" />
    </fixed>
    <fixed name="d174x" damping="316.228" springlength="0">
      <joint joint="v19_x" coef="-1" />
      <joint joint="v25_x" coef="1" />
    </fixed>
    <fixed name="d174y" damping="316.228" springlength="0">
      <joint joint="v19_y" coef="-1" />
      <joint joint="v25_y" coef="1" />
    </fixed>
    <fixed name="d174z" damping="316.228" springlength="0">
      <joint joint="v19_z" coef="-1" />
      <joint joint="v25_z" coef="1" />
    </fixed>
    <fixed name="d175x" damping="316.228" springlength="0">
      <joint joint="v55_x" coef="-1" />
      <joint joint="v61_x" coef="1" />
    </fixed>
    <fixed name="d175y" damping="316.228" springlength="0">
      <joint joint="v55_y" coef="-1" />
      <joint joint="v61_y" coef="1" />
    </fixed>
    <fixed name="d175z" damping="316.228" springlength="0">
      <joint joint="v55_z" coef="-1" />
      <joint joint="v61_z" coef="1" />
    </fixed>
    <fixed name="d176x" damping="316.228" springlength="0">
      <joint joint="v91_x" coef="-1" />
      <joint joint="v97_x" coef="1" />
    </fixed>
    <fixed name="d176y" damping="316.228" springlength="0">
      <joint joint="v91_y" coef="-1" />
      <joint joint="v97_y" coef="1" />
    </fixed>
    <fixed name="d176z" damping="316.228" springlength="0">
      <joint joint="v91_z" coef="-1" />
      <joint joint="v97_z" coef="1" />
    </fixed>
    <fixed name="d177x" damping="316.228" springlength="0">
      <joint joint="v25_x" coef="-1" />
      <joint joint="v31_x" coef="1" />
    </fixed>
    <fixed name="d177y" damping="316.228" springlength="0">
      <joint joint="v25_y" coef="-1" />
      <joint joint="v31_y" coef="1" />
    </fixed>
    <fixed name="d177z" damping="316.228" springlength="0">
      <joint joint="v25_z" coef="-1" />
      <joint joint="v31_z" coef="1" />
    </fixed>
    <fixed name="d178x" damping="316.228" springlength="0">
      <joint joint="v61_x" coef="-1" />
      <joint joint="v67_x" coef="1" />
    </fixed>
    <fixed name="d178y" damping="316.228" springlength="0">
      <joint joint="v61_y" coef="-1" />
      <joint joint="v67_y" coef="1" />
    </fixed>
    <fixed name="d178z" damping="316.228" springlength="0">
      <joint joint="v61_z" coef="-1" />
      <joint joint="v67_z" coef="1" />
    </fixed>
    <fixed name="d179x" damping="316.228" springlength="0">
      <joint joint="v97_x" coef="-1" />
      <joint joint="v103_x" coef="1" />
    </fixed>
    <fixed name="d179y" damping="316.228" springlength="0">
      <joint joint="v97_y" coef="-1" />
      <joint joint="v103_y" coef="1" />
    </fixed>
    <fixed name="d179z" damping="316.228" springlength="0">
      <joint joint="v97_z" coef="-1" />
      <joint joint="v103_z" coef="1" />
    </fixed>
    <fixed name="d180x" damping="316.228" springlength="0">
      <joint joint="v31_x" coef="-1" />
      <joint joint="v37_x" coef="1" />
    </fixed>
    <fixed name="d180y" damping="316.228" springlength="0">
      <joint joint="v31_y" coef="-1" />
      <joint joint="v37_y" coef="1" />
    </fixed>
    <fixed name="d180z" damping="316.228" springlength="0">
      <joint joint="v31_z" coef="-1" />
      <joint joint="v37_z" coef="1" />
    </fixed>
    <fixed name="d181x" damping="316.228" springlength="0">
      <joint joint="v67_x" coef="-1" />
      <joint joint="v73_x" coef="1" />
    </fixed>
    <fixed name="d181y" damping="316.228" springlength="0">
      <joint joint="v67_y" coef="-1" />
      <joint joint="v73_y" coef="1" />
    </fixed>
    <fixed name="d181z" damping="316.228" springlength="0">
      <joint joint="v67_z" coef="-1" />
      <joint joint="v73_z" coef="1" />
    </fixed>
    <fixed name="d182x" damping="316.228" springlength="0">
      <joint joint="v103_x" coef="-1" />
      <joint joint="v109_x" coef="1" />
    </fixed>
    <fixed name="d182y" damping="316.228" springlength="0">
      <joint joint="v103_y" coef="-1" />
      <joint joint="v109_y" coef="1" />
    </fixed>
    <fixed name="d182z" damping="316.228" springlength="0">
      <joint joint="v103_z" coef="-1" />
      <joint joint="v109_z" coef="1" />
    </fixed>
    <fixed name="d183x" damping="316.228" springlength="0">
      <joint joint="v1_x" coef="-1" />
      <joint joint="v3_x" coef="1" />
    </fixed>
    <fixed name="d183y" damping="316.228" springlength="0">
      <joint joint="v1_y" coef="-1" />
      <joint joint="v3_y" coef="1" />
    </fixed>
    <fixed name="d183z" damping="316.228" springlength="0">
      <joint joint="v1_z" coef="-1" />
      <joint joint="v3_z" coef="1" />
    </fixed>
    <fixed name="d184x" damping="316.228" springlength="0">
      <joint joint="v5_x" coef="-1" />
      <joint joint="v7_x" coef="1" />
    </fixed>
    <fixed name="d184y" damping="316.228" springlength="0">
      <joint joint="v5_y" coef="-1" />
      <joint joint="v7_y" coef="1" />
    </fixed>
    <fixed name="d184z" damping="316.228" springlength="0">
      <joint joint="v5_z" coef="-1" />
      <joint joint="v7_z" coef="1" />
    </fixed>
    <fixed name="d185x" damping="316.228" springlength="0">
      <joint joint="v37_x" coef="-1" />
      <joint joint="v43_x" coef="1" />
    </fixed>
    <fixed name="d185y" damping="316.228" springlength="0">
      <joint joint="v37_y" coef="-1" />
      <joint joint="v43_y" coef="1" />
    </fixed>
    <fixed name="d185z" damping="316.228" springlength="0">
      <joint joint="v37_z" coef="-1" />
      <joint joint="v43_z" coef="1" />
    </fixed>
    <fixed name="d186x" damping="316.228" springlength="0">
      <joint joint="v73_x" coef="-1" />
      <joint joint="v79_x" coef="1" />
    </fixed>
    <fixed name="d186y" damping="316.228" springlength="0">
      <joint joint="v73_y" coef="-1" />
      <joint joint="v79_y" coef="1" />
    </fixed>
    <fixed name="d186z" damping="316.228" springlength="0">
      <joint joint="v73_z" coef="-1" />
      <joint joint="v79_z" coef="1" />
    </fixed>
    <fixed name="d187x" damping="316.228" springlength="0">
      <joint joint="v109_x" coef="-1" />
      <joint joint="v115_x" coef="1" />
    </fixed>
    <fixed name="d187y" damping="316.228" springlength="0">
      <joint joint="v109_y" coef="-1" />
      <joint joint="v115_y" coef="1" />
    </fixed>
    <fixed name="d187z" damping="316.228" springlength="0">
      <joint joint="v109_z" coef="-1" />
      <joint joint="v115_z" coef="1" />
    </fixed>
    <fixed name="d188x" damping="316.228" springlength="0">
      <joint joint="v8_x" coef="-1" />
      <joint joint="v44_x" coef="1" />
    </fixed>
    <fixed name="d188y" damping="316.228" springlength="0">
      <joint joint="v8_y" coef="-1" />
      <joint joint="v44_y" coef="1" />
    </fixed>
    <fixed name="d188z" damping="316.228" springlength="0">
      <joint joint="v8_z" coef="-1" />
      <joint joint="v44_z" coef="1" />
    </fixed>
    <fixed name="d189x" damping="316.228" springlength="0">
      <joint joint="v44_x" coef="-1" />
      <joint joint="v80_x" coef="1" />
    </fixed>
    <fixed name="d189y" damping="316.228" springlength="0">
      <joint joint="v44_y" coef="-1" />
      <joint joint="v80_y" coef="1" />
    </fixed>
    <fixed name="d189z" damping="316.228" springlength="0">
      <joint joint="v44_z" coef="-1" />
      <joint joint="v80_z" coef="1" />
    </fixed>
    <fixed name="d190x" damping="316.228" springlength="0">
      <joint joint="v14_x" coef="-1" />
      <joint joint="v50_x" coef="1" />
    </fixed>
    <fixed name="d190y" damping="316.228" springlength="0">
      <joint joint="v14_y" coef="-1" />
      <joint joint="v50_y" coef="1" />
    </fixed>
    <fixed name="d190z" damping="316.228" springlength="0">
      <joint joint="v14_z" coef="-1" />
      <joint joint="v50_z" coef="1" />
    </fixed>
    <fixed name="d191x" damping="316.228" springlength="0">
      <joint joint="v50_x" coef="-1" />
      <joint joint="v86_x" coef="1" />
    </fixed>
    <fixed name="d191y" damping="316.228" springlength="0">
      <joint joint="v50_y" coef="-1" />
      <joint joint="v86_y" coef="1" />
    </fixed>
    <fixed name="d191z" damping="316.228" springlength="0">
      <joint joint="v50_z" coef="-1" />
      <joint joint="v86_z" coef="1" />
    </fixed>
    <fixed name="d192x" damping="316.228" springlength="0">
      <joint joint="v20_x" coef="-1" />
      <joint joint="v56_x" coef="1" />
    </fixed>
    <fixed name="d192y" damping="316.228" springlength="0">
      <joint joint="v20_y" coef="-1" />
      <joint joint="v56_y" coef="1" />
    </fixed>
    <fixed name="d192z" damping="316.228" springlength="0">
      <joint joint="v20_z" coef="-1" />
      <joint joint="v56_z" coef="1" />
    </fixed>
    <fixed name="d193x" damping="316.228" springlength="0">
      <joint joint="v56_x" coef="-1" />
      <joint joint="v92_x" coef="1" />
    </fixed>
    <fixed name="d193y" damping="316.228" springlength="0">
      <joint joint="v56_y" coef="-1" />
      <joint joint="v92_y" coef="1" />
    </fixed>
    <fixed name="d193z" damping="316.228" springlength="0">
      <joint joint="v56_z" coef="-1" />
      <joint joint="v92_z" coef="1" />
    </fixed>
    <fixed name="d194x" damping="316.228" springlength="0">
      <joint joint="v26_x" coef="-1" />
      <joint joint="v62_x" coef="1" />
    </fixed>
    <fixed name="d194y" damping="316.228" springlength="0">
      <joint joint="v26_y" coef="-1" />
      <joint joint="v62_y" coef="1" />
    </fixed>
    <fixed name="d194z" damping="316.228" springlength="0">
      <joint joint="v26_z" coef="-1" />
      <joint joint="v62_z" coef="1" />
    </fixed>
    <fixed name="d195x" damping="316.228" springlength="0">
      <joint joint="v62_x" coef="-1" />
      <joint joint="v98_x" coef="1" />
    </fixed>
    <fixed name="d195y" damping="316.228" springlength="0">
      <joint joint="v62_y" coef="-1" />
      <joint joint="v98_y" coef="1" />
    </fixed>
    <fixed name="d195z" damping="316.228" springlength="0">
      <joint joint="v62_z" coef="-1" />
      <joint joint="v98_z" coef="1" />
    </fixed>
    <fixed name="d196x" damping="316.228" springlength="0">
      <joint joint="v32_x" coef="-1" />
      <joint joint="v68_x" coef="1" />
    </fixed>
    <fixed name="d196y" damping="316.228" springlength="0">
      <joint joint="v32_y" coef="-1" />
      <joint joint="v68_y" coef="1" />
    </fixed>
    <fixed name="d196z" damping="316.228" springlength="0">
      <joint joint="v32_z" coef="-1" />
      <joint joint="v68_z" coef="1" />
    </fixed>
    <fixed name="d197x" damping="316.228" springlength="0">
      <joint joint="v68_x" coef="-1" />
      <joint joint="v104_x" coef="1" />
    </fixed>
    <fixed name="d197y" damping="316.228" springlength="0">
      <joint joint="v68_y" coef="-1" />
      <joint joint="v104_y" coef="1" />
    </fixed>
    <fixed name="d197z" damping="316.228" springlength="0">
      <joint joint="v68_z" coef="-1" />
      <joint joint="v104_z" coef="1" />
    </fixed>
    <fixed name="d198x" damping="316.228" springlength="0">
      <joint joint="v38_x" coef="-1" />
      <joint joint="v74_x" coef="1" />
    </fixed>
    <fixed name="d198y" damping="316.228" springlength="0">
      <joint joint="v38_y" coef="-1" />
      <joint joint="v74_y" coef="1" />
    </fixed>
    <fixed name="d198z" damping="316.228" springlength="0">
      <joint joint="v38_z" coef="-1" />
      <joint joint="v74_z" coef="1" />
    </fixed>
    <fixed name="d199x" damping="316.228" springlength="0">
      <joint joint="v74_x" coef="-1" />
      <joint joint="v110_x" coef="1" />
    </fixed>
    <fixed name="d199y" damping="316.228" springlength="0">
      <joint joint="v74_y" coef="-1" />
      <joint joint="v110_y" coef="1" />
    </fixed>
    <fixed name="d199z" damping="316.228" springlength="0">
      <joint joint="v74_z" coef="-1" />
      <joint joint="v110_z" coef="1" />
    </fixed>
    <fixed name="d200x" damping="316.228" springlength="0">
      <joint joint="v9_x" coef="-1" />
      <joint joint="v45_x" coef="1" />
    </fixed>
    <fixed name="d200y" damping="316.228" springlength="0">
      <joint joint="v9_y" coef="-1" />
      <joint joint="v45_y" coef="1" />
    </fixed>
    <fixed name="d200z" damping="316.228" springlength="0">
      <joint joint="v9_z" coef="-1" />
      <joint joint="v45_z" coef="1" />
    </fixed>
    <fixed name="d201x" damping="316.228" springlength="0">
      <joint joint="v45_x" coef="-1" />
      <joint joint="v81_x" coef="1" />
    </fixed>
    <fixed name="d201y" damping="316.228" springlength="0">
      <joint joint="v45_y" coef="-1" />
      <joint joint="v81_y" coef="1" />
    </fixed>
    <fixed name="d201z" damping="316.228" springlength="0">
      <joint joint="v45_z" coef="-1" />
      <joint joint="v81_z" coef="1" />
    </fixed>
    <fixed name="d202x" damping="316.228" springlength="0">
      <joint joint="v15_x" coef="-1" />
      <joint joint="v51_x" coef="1" />
    </fixed>
    <fixed name="d202y" damping="316.228" springlength="0">
      <joint joint="v15_y" coef="-1" />
      <joint joint="v51_y" coef="1" />
    </fixed>
    <fixed name="d202z" damping="316.228" springlength="0">
      <joint joint="v15_z" coef="-1" />
      <joint joint="v51_z" coef="1" />
    </fixed>
    <fixed name="d203x" damping="316.228" springlength="0">
      <joint joint="v51_x" coef="-1" />
      <joint joint="v87_x" coef="1" />
    </fixed>
    <fixed name="d203y" damping="316.228" springlength="0">
      <joint joint="v51_y" coef="-1" />
      <joint joint="v87_y" coef="1" />
    </fixed>
    <fixed name="d203z" damping="316.228" springlength="0">
      <joint joint="v51_z" coef="-1" />
      <joint joint="v87_z" coef="1" />
    </fixed>
    <fixed name="d204x" damping="316.228" springlength="0">
      <joint joint="v21_x" coef="-1" />
      <joint joint="v57_x" coef="1" />
    </fixed>
    <fixed name="d204y" damping="316.228" springlength="0">
      <joint joint="v21_y" coef="-1" />
      <joint joint="v57_y" coef="1" />
    </fixed>
    <fixed name="d204z" damping="316.228" springlength="0">
      <joint joint="v21_z" coef="-1" />
      <joint joint="v57_z" coef="1" />
    </fixed>
    <fixed name="d205x" damping="316.228" springlength="0">
      <joint joint="v57_x" coef="-1" />
      <joint joint="v93_x" coef="1" />
    </fixed>
    <fixed name="d205y" damping="316.228" springlength="0">
      <joint joint="v57_y" coef="-1" />
      <joint joint="v93_y" coef="1" />
    </fixed>
    <fixed name="d205z" damping="316.228" springlength="0">
      <joint joint="v57_z" coef="-1" />
      <joint joint="v93_z" coef="1" />
    </fixed>
    <fixed name="d206x" damping="316.228" springlength="0">
      <joint joint="v27_x" coef="-1" />
      <joint joint="v63_x" coef="1" />
    </fixed>
    <fixed name="d206y" damping="316.228" springlength="0">
      <joint joint="v27_y" coef="-1" />
      <joint joint="v63_y" coef="1" />
    </fixed>
    <fixed name="d206z" damping="316.228" springlength="0">
      <joint joint="v27_z" coef="-1" />
      <joint joint="v63_z" coef="1" />
    </fixed>
    <fixed name="d207x" damping="316.228" springlength="0">
      <joint joint="v63_x" coef="-1" />
      <joint joint="v99_x" coef="1" />
    </fixed>
    <fixed name="d207y" damping="316.228" springlength="0">
      <joint joint="v63_y" coef="-1" />
      <joint joint="v99_y" coef="1" />
    </fixed>
    <fixed name="d207z" damping="316.228" springlength="0">
      <joint joint="v63_z" coef="-1" />
      <joint joint="v99_z" coef="1" />
    </fixed>
    <fixed name="d208x" damping="316.228" springlength="0">
      <joint joint="v33_x" coef="-1" />
      <joint joint="v69_x" coef="1" />
    </fixed>
    <fixed name="d208y" damping="316.228" springlength="0">
      <joint joint="v33_y" coef="-1" />
      <joint joint="v69_y" coef="1" />
    </fixed>
    <fixed name="d208z" damping="316.228" springlength="0">
      <joint joint="v33_z" coef="-1" />
      <joint joint="v69_z" coef="1" />
    </fixed>
    <fixed name="d209x" damping="316.228" springlength="0">
      <joint joint="v69_x" coef="-1" />
      <joint joint="v105_x" coef="1" />
    </fixed>
    <fixed name="d209y" damping="316.228" springlength="0">
      <joint joint="v69_y" coef="-1" />
      <joint joint="v105_y" coef="1" />
    </fixed>
    <fixed name="d209z" damping="316.228" springlength="0">
      <joint joint="v69_z" coef="-1" />
      <joint joint="v105_z" coef="1" />
    </fixed>
    <fixed name="d210x" damping="316.228" springlength="0">
      <joint joint="v39_x" coef="-1" />
      <joint joint="v75_x" coef="1" />
    </fixed>
    <fixed name="d210y" damping="316.228" springlength="0">
      <joint joint="v39_y" coef="-1" />
      <joint joint="v75_y" coef="1" />
    </fixed>
    <fixed name="d210z" damping="316.228" springlength="0">
      <joint joint="v39_z" coef="-1" />
      <joint joint="v75_z" coef="1" />
    </fixed>
    <fixed name="d211x" damping="316.228" springlength="0">
      <joint joint="v75_x" coef="-1" />
      <joint joint="v111_x" coef="1" />
    </fixed>
    <fixed name="d211y" damping="316.228" springlength="0">
      <joint joint="v75_y" coef="-1" />
      <joint joint="v111_y" coef="1" />
    </fixed>
    <fixed name="d211z" damping="316.228" springlength="0">
      <joint joint="v75_z" coef="-1" />
      <joint joint="v111_z" coef="1" />
    </fixed>
    <fixed name="d212x" damping="316.228" springlength="0">
      <joint joint="v10_x" coef="-1" />
      <joint joint="v46_x" coef="1" />
    </fixed>
    <fixed name="d212y" damping="316.228" springlength="0">
      <joint joint="v10_y" coef="-1" />
      <joint joint="v46_y" coef="1" />
    </fixed>
    <fixed name="d212z" damping="316.228" springlength="0">
      <joint joint="v10_z" coef="-1" />
      <joint joint="v46_z" coef="1" />
    </fixed>
    <fixed name="d213x" damping="316.228" springlength="0">
      <joint joint="v46_x" coef="-1" />
      <joint joint="v82_x" coef="1" />
    </fixed>
    <fixed name="d213y" damping="316.228" springlength="0">
      <joint joint="v46_y" coef="-1" />
      <joint joint="v82_y" coef="1" />
    </fixed>
    <fixed name="d213z" damping="316.228" springlength="0">
      <joint joint="v46_z" coef="-1" />
      <joint joint="v82_z" coef="1" />
    </fixed>
    <fixed name="d214x" damping="316.228" springlength="0">
      <joint joint="v16_x" coef="-1" />
      <joint joint="v52_x" coef="1" />
    </fixed>
    <fixed name="d214y" damping="316.228" springlength="0">
      <joint joint="v16_y" coef="-1" />
      <joint joint="v52_y" coef="1" />
    </fixed>
    <fixed name="d214z" damping="316.228" springlength="0">
      <joint joint="v16_z" coef="-1" />
      <joint joint="v52_z" coef="1" />
    </fixed>
    <fixed name="d215x" damping="316.228" springlength="0">
      <joint joint="v52_x" coef="-1" />
      <joint joint="v88_x" coef="1" />
    </fixed>
    <fixed name="d215y" damping="316.228" springlength="0">
      <joint joint="v52_y" coef="-1" />
      <joint joint="v88_y" coef="1" />
    </fixed>
    <fixed name="d215z" damping="316.228" springlength="0">
      <joint joint="v52_z" coef="-1" />
      <joint joint="v88_z" coef="1" />
    </fixed>
    <fixed name="d216x" damping="316.228" springlength="0">
      <joint joint="v22_x" coef="-1" />
      <joint joint="v58_x" coef="1" />
    </fixed>
    <fixed name="d216y" damping="316.228" springlength="0">
      <joint joint="v22_y" coef="-1" />
      <joint joint="v58_y" coef="1" />
    </fixed>
    <fixed name="d216z" damping="316.228" springlength="0">
      <joint joint="v22_z" coef="-1" />
      <joint joint="v58_z" coef="1" />
    </fixed>
    <fixed name="d217x" damping="316.228" springlength="0">
      <joint joint="v58_x" coef="-1" />
      <joint joint="v94_x" coef="1" />
    </fixed>
    <fixed name="d217y" damping="316.228" springlength="0">
      <joint joint="v58_y" coef="-1" />
      <joint joint="v94_y" coef="1" />
    </fixed>
    <fixed name="d217z" damping="316.228" springlength="0">
      <joint joint="v58_z" coef="-1" />
      <joint joint="v94_z" coef="1" />
    </fixed>
    <fixed name="d218x" damping="316.228" springlength="0">
      <joint joint="v28_x" coef="-1" />
      <joint joint="v64_x" coef="1" />
    </fixed>
    <fixed name="d218y" damping="316.228" springlength="0">
      <joint joint="v28_y" coef="-1" />
      <joint joint="v64_y" coef="1" />
    </fixed>
    <fixed name="d218z" damping="316.228" springlength="0">
      <joint joint="v28_z" coef="-1" />
      <joint joint="v64_z" coef="1" />
    </fixed>
    <fixed name="d219x" damping="316.228" springlength="0">
      <joint joint="v64_x" coef="-1" />
      <joint joint="v100_x" coef="1" />
    </fixed>
    <fixed name="d219y" damping="316.228" springlength="0">
      <joint joint="v64_y" coef="-1" />
      <joint joint="v100_y" coef="1" />
    </fixed>
    <fixed name="d219z" damping="316.228" springlength="0">
      <joint joint="v64_z" coef="-1" />
      <joint joint="v100_z" coef="1" />
    </fixed>
    <fixed name="d220x" damping="316.228" springlength="0">
      <joint joint="v34_x" coef="-1" />
      <joint joint="v70_x" coef="1" />
    </fixed>
    <fixed name="d220y" damping="316.228" springlength="0">
      <joint joint="v34_y" coef="-1" />
      <joint joint="v70_y" coef="1" />
    </fixed>
    <fixed name="d220z" damping="316.228" springlength="0">
      <joint joint="v34_z" coef="-1" />
      <joint joint="v70_z" coef="1" />
    </fixed>
    <fixed name="d221x" damping="316.228" springlength="0">
      <joint joint="v70_x" coef="-1" />
      <joint joint="v106_x" coef="1" />
    </fixed>
    <fixed name="d221y" damping="316.228" springlength="0">
      <joint joint="v70_y" coef="-1" />
      <joint joint="v106_y" coef="1" />
    </fixed>
    <fixed name="d221z" damping="316.228" springlength="0">
      <joint joint="v70_z" coef="-1" />
      <joint joint="v106_z" coef="1" />
    </fixed>
    <fixed name="d222x" damping="316.228" springlength="0">
      <joint joint="v40_x" coef="-1" />
      <joint joint="v76_x" coef="1" />
    </fixed>
    <fixed name="d222y" damping="316.228" springlength="0">
      <joint joint="v40_y" coef="-1" />
      <joint joint="v76_y" coef="1" />
    </fixed>
    <fixed name="d222z" damping="316.228" springlength="0">
      <joint joint="v40_z" coef="-1" />
      <joint joint="v76_z" coef="1" />
    </fixed>
    <fixed name="d223x" damping="316.228" springlength="0">
      <joint joint="v76_x" coef="-1" />
      <joint joint="v112_x" coef="1" />
    </fixed>
    <fixed name="d223y" damping="316.228" springlength="0">
      <joint joint="v76_y" coef="-1" />
      <joint joint="v112_y" coef="1" />
    </fixed>
    <fixed name="d223z" damping="316.228" springlength="0">
      <joint joint="v76_z" coef="-1" />
      <joint joint="v112_z" coef="1" />
    </fixed>
    <fixed name="d224x" damping="316.228" springlength="0">
      <joint joint="v11_x" coef="-1" />
      <joint joint="v47_x" coef="1" />
    </fixed>
    <fixed name="d224y" damping="316.228" springlength="0">
      <joint joint="v11_y" coef="-1" />
      <joint joint="v47_y" coef="1" />
    </fixed>
    <fixed name="d224z" damping="316.228" springlength="0">
      <joint joint="v11_z" coef="-1" />
      <joint joint="v47_z" coef="1" />
    </fixed>
    <fixed name="d225x" damping="316.228" springlength="0">
      <joint joint="v47_x" coef="-1" />
      <joint joint="v83_x" coef="1" />
    </fixed>
    <fixed name="d225y" damping="316.228" springlength="0">
      <joint joint="v47_y" coef="-1" />
      <joint joint="v83_y" coef="1" />
    </fixed>
    <fixed name="d225z" damping="316.228" springlength="0">
      <joint joint="v47_z" coef="-1" />
      <joint joint="v83_z" coef="1" />
    </fixed>
    <fixed name="d226x" damping="316.228" springlength="0">
      <joint joint="v17_x" coef="-1" />
      <joint joint="v53_x" coef="1" />
    </fixed>
    <fixed name="d226y" damping="316.228" springlength="0">
      <joint joint="v17_y" coef="-1" />
      <joint joint="v53_y" coef="1" />
    </fixed>
    <fixed name="d226z" damping="316.228" springlength="0">
      <joint joint="v17_z" coef="-1" />
      <joint joint="v53_z" coef="1" />
    </fixed>
    <fixed name="d227x" damping="316.228" springlength="0">
      <joint joint="v53_x" coef="-1" />
      <joint joint="v89_x" coef="1" />
    </fixed>
    <fixed name="d227y" damping="316.228" springlength="0">
      <joint joint="v53_y" coef="-1" />
      <joint joint="v89_y" coef="1" />
    </fixed>
    <fixed name="d227z" damping="316.228" springlength="0">
      <joint joint="v53_z" coef="-1" />
      <joint joint="v89_z" coef="1" />
    </fixed>
    <fixed name="d228x" damping="316.228" springlength="0">
      <joint joint="v23_x" coef="-1" />
      <joint joint="v59_x" coef="1" />
    </fixed>
    <fixed name="d228y" damping="316.228" springlength="0">
      <joint joint="v23_y" coef="-1" />
      <joint joint="v59_y" coef="1" />
    </fixed>
    <fixed name="d228z" damping="316.228" springlength="0">
      <joint joint="v23_z" coef="-1" />
      <joint joint="v59_z" coef="1" />
    </fixed>
    <fixed name="d229x" damping="316.228" springlength="0">
      <joint joint="v59_x" coef="-1" />
      <joint joint="v95_x" coef="1" />
    </fixed>
    <fixed name="d229y" damping="316.228" springlength="0">
      <joint joint="v59_y" coef="-1" />
      <joint joint="v95_y" coef="1" />
    </fixed>
    <fixed name="d229z" damping="316.228" springlength="0">
      <joint joint="v59_z" coef="-1" />
      <joint joint="v95_z" coef="1" />
    </fixed>
    <fixed name="d230x" damping="316.228" springlength="0">
      <joint joint="v29_x" coef="-1" />
      <joint joint="v65_x" coef="1" />
    </fixed>
    <fixed name="d230y" damping="316.228" springlength="0">
      <joint joint="v29_y" coef="-1" />
      <joint joint="v65_y" coef="1" />
    </fixed>
    <fixed name="d230z" damping="316.228" springlength="0">
      <joint joint="v29_z" coef="-1" />
      <joint joint="v65_z" coef="1" />
    </fixed>
    <fixed name="d231x" damping="316.228" springlength="0">
      <joint joint="v65_x" coef="-1" />
      <joint joint="v101_x" coef="1" />
    </fixed>
    <fixed name="d231y" damping="316.228" springlength="0">
      <joint joint="v65_y" coef="-1" />
      <joint joint="v101_y" coef="1" />
    </fixed>
    <fixed name="d231z" damping="316.228" springlength="0">
      <joint joint="v65_z" coef="-1" />
      <joint joint="v101_z" coef="1" />
    </fixed>
    <fixed name="d232x" damping="316.228" springlength="0">
      <joint joint="v35_x" coef="-1" />
      <joint joint="v71_x" coef="1" />
    </fixed>
    <fixed name="d232y" damping="316.228" springlength="0">
      <joint joint="v35_y" coef="-1" />
      <joint joint="v71_y" coef="1" />
    </fixed>
    <fixed name="d232z" damping="316.228" springlength="0">
      <joint joint="v35_z" coef="-1" />
      <joint joint="v71_z" coef="1" />
    </fixed>
    <fixed name="d233x" damping="316.228" springlength="0">
      <joint joint="v71_x" coef="-1" />
      <joint joint="v107_x" coef="1" />
    </fixed>
    <fixed name="d233y" damping="316.228" springlength="0">
      <joint joint="v71_y" coef="-1" />
      <joint joint="v107_y" coef="1" />
    </fixed>
    <fixed name="d233z" damping="316.228" springlength="0">
      <joint joint="v71_z" coef="-1" />
      <joint joint="v107_z" coef="1" />
    </fixed>
    <fixed name="d234x" damping="316.228" springlength="0">
      <joint joint="v41_x" coef="-1" />
      <joint joint="v77_x" coef="1" />
    </fixed>
    <fixed name="d234y" damping="316.228" springlength="0">
      <joint joint="v41_y" coef="-1" />
      <joint joint="v77_y" coef="1" />
    </fixed>
    <fixed name="d234z" damping="316.228" springlength="0">
      <joint joint="v41_z" coef="-1" />
      <joint joint="v77_z" coef="1" />
    </fixed>
    <fixed name="d235x" damping="316.228" springlength="0">
      <joint joint="v77_x" coef="-1" />
      <joint joint="v113_x" coef="1" />
    </fixed>
    <fixed name="d235y" damping="316.228" springlength="0">
      <joint joint="v77_y" coef="-1" />
      <joint joint="v113_y" coef="1" />
    </fixed>
    <fixed name="d235z" damping="316.228" springlength="0">
      <joint joint="v77_z" coef="-1" />
      <joint joint="v113_z" coef="1" />
    </fixed>
    <fixed name="d236x" damping="316.228" springlength="0">
      <joint joint="v12_x" coef="-1" />
      <joint joint="v48_x" coef="1" />
    </fixed>
    <fixed name="d236y" damping="316.228" springlength="0">
      <joint joint="v12_y" coef="-1" />
      <joint joint="v48_y" coef="1" />
    </fixed>
    <fixed name="d236z" damping="316.228" springlength="0">
      <joint joint="v12_z" coef="-1" />
      <joint joint="v48_z" coef="1" />
    </fixed>
    <fixed name="d237x" damping="316.228" springlength="0">
      <joint joint="v48_x" coef="-1" />
      <joint joint="v84_x" coef="1" />
    </fixed>
    <fixed name="d237y" damping="316.228" springlength="0">
      <joint joint="v48_y" coef="-1" />
      <joint joint="v84_y" coef="1" />
    </fixed>
    <fixed name="d237z" damping="316.228" springlength="0">
      <joint joint="v48_z" coef="-1" />
      <joint joint="v84_z" coef="1" />
    </fixed>
    <fixed name="d238x" damping="316.228" springlength="0">
      <joint joint="v18_x" coef="-1" />
      <joint joint="v54_x" coef="1" />
    </fixed>
    <fixed name="d238y" damping="316.228" springlength="0">
      <joint joint="v18_y" coef="-1" />
      <joint joint="v54_y" coef="1" />
    </fixed>
    <fixed name="d238z" damping="316.228" springlength="0">
      <joint joint="v18_z" coef="-1" />
      <joint joint="v54_z" coef="1" />
    </fixed>
    <fixed name="d239x" damping="316.228" springlength="0">
      <joint joint="v54_x" coef="-1" />
      <joint joint="v90_x" coef="1" />
    </fixed>
    <fixed name="d239y" damping="316.228" springlength="0">
      <joint joint="v54_y" coef="-1" />
      <joint joint="v90_y" coef="1" />
    </fixed>
    <fixed name="d239z" damping="316.228" springlength="0">
      <joint joint="v54_z" coef="-1" />
      <joint joint="v90_z" coef="1" />
    </fixed>
    <fixed name="d240x" damping="316.228" springlength="0">
      <joint joint="v24_x" coef="-1" />
      <joint joint="v60_x" coef="1" />
    </fixed>
    <fixed name="d240y" damping="316.228" springlength="0">
      <joint joint="v24_y" coef="-1" />
      <joint joint="v60_y" coef="1" />
    </fixed>
    <fixed name="d240z" damping="316.228" springlength="0">
      <joint joint="v24_z" coef="-1" />
      <joint joint="v60_z" coef="1" />
    </fixed>
    <fixed name="d241x" damping="316.228" springlength="0">
      <joint joint="v60_x" coef="-1" />
      <joint joint="v96_x" coef="1" />
    </fixed>
    <fixed name="d241y" damping="316.228" springlength="0">
      <joint joint="v60_y" coef="-1" />
      <joint joint="v96_y" coef="1" />
    </fixed>
    <fixed name="d241z" damping="316.228" springlength="0">
      <joint joint="v60_z" coef="-1" />
      <joint joint="v96_z" coef="1" />
    </fixed>
    <fixed name="d242x" damping="316.228" springlength="0">
      <joint joint="v30_x" coef="-1" />
      <joint joint="v66_x" coef="1" />
    </fixed>
    <fixed name="d242y" damping="316.228" springlength="0">
      <joint joint="v30_y" coef="-1" />
      <joint joint="v66_y" coef="1" />
    </fixed>
    <fixed name="d242z" damping="316.228" springlength="0">
      <joint joint="v30_z" coef="-1" />
      <joint joint="v66_z" coef="1" />
    </fixed>
    <fixed name="d243x" damping="316.228" springlength="0">
      <joint joint="v66_x" coef="-1" />
      <joint joint="v102_x" coef="1" />
    </fixed>
    <fixed name="d243y" damping="316.228" springlength="0">
      <joint joint="v66_y" coef="-1" />
      <joint joint="v102_y" coef="1" />
    </fixed>
    <fixed name="d243z" damping="316.228" springlength="0">
      <joint joint="v66_z" coef="-1" />
      <joint joint="v102_z" coef="1" />
    </fixed>
    <fixed name="d244x" damping="316.228" springlength="0">
      <joint joint="v0_x" coef="-1" />
      <joint joint="v4_x" coef="1" />
    </fixed>
    <fixed name="d244y" damping="316.228" springlength="0">
      <joint joint="v0_y" coef="-1" />
      <joint joint="v4_y" coef="1" />
    </fixed>
    <fixed name="d244z" damping="316.228" springlength="0">
      <joint joint="v0_z" coef="-1" />
      <joint joint="v4_z" coef="1" />
    </fixed>
    <fixed name="d245x" damping="316.228" springlength="0">
      <joint joint="v4_x" coef="-1" />
      <joint joint="v36_x" coef="1" />
    </fixed>
    <fixed name="d245y" damping="316.228" springlength="0">
      <joint joint="v4_y" coef="-1" />
      <joint joint="v36_y" coef="1" />
    </fixed>
    <fixed name="d245z" damping="316.228" springlength="0">
      <joint joint="v4_z" coef="-1" />
      <joint joint="v36_z" coef="1" />
    </fixed>
    <fixed name="d246x" damping="316.228" springlength="0">
      <joint joint="v36_x" coef="-1" />
      <joint joint="v72_x" coef="1" />
    </fixed>
    <fixed name="d246y" damping="316.228" springlength="0">
      <joint joint="v36_y" coef="-1" />
      <joint joint="v72_y" coef="1" />
    </fixed>
    <fixed name="d246z" damping="316.228" springlength="0">
      <joint joint="v36_z" coef="-1" />
      <joint joint="v72_z" coef="1" />
    </fixed>
    <fixed name="d247x" damping="316.228" springlength="0">
      <joint joint="v72_x" coef="-1" />
      <joint joint="v108_x" coef="1" />
    </fixed>
    <fixed name="d247y" damping="316.228" springlength="0">
      <joint joint="v72_y" coef="-1" />
      <joint joint="v108_y" coef="1" />
    </fixed>
    <fixed name="d247z" damping="316.228" springlength="0">
      <joint joint="v72_z" coef="-1" />
      <joint joint="v108_z" coef="1" />
    </fixed>
    <fixed name="d248x" damping="316.228" springlength="0">
      <joint joint="v2_x" coef="-1" />
      <joint joint="v6_x" coef="1" />
    </fixed>
    <fixed name="d248y" damping="316.228" springlength="0">
      <joint joint="v2_y" coef="-1" />
      <joint joint="v6_y" coef="1" />
    </fixed>
    <fixed name="d248z" damping="316.228" springlength="0">
      <joint joint="v2_z" coef="-1" />
      <joint joint="v6_z" coef="1" />
    </fixed>
    <fixed name="d249x" damping="316.228" springlength="0">
      <joint joint="v6_x" coef="-1" />
      <joint joint="v42_x" coef="1" />
    </fixed>
    <fixed name="d249y" damping="316.228" springlength="0">
      <joint joint="v6_y" coef="-1" />
      <joint joint="v42_y" coef="1" />
    </fixed>
    <fixed name="d249z" damping="316.228" springlength="0">
      <joint joint="v6_z" coef="-1" />
      <joint joint="v42_z" coef="1" />
    </fixed>
    <fixed name="d250x" damping="316.228" springlength="0">
      <joint joint="v42_x" coef="-1" />
      <joint joint="v78_x" coef="1" />
    </fixed>
    <fixed name="d250y" damping="316.228" springlength="0">
      <joint joint="v42_y" coef="-1" />
      <joint joint="v78_y" coef="1" />
    </fixed>
    <fixed name="d250z" damping="316.228" springlength="0">
      <joint joint="v42_z" coef="-1" />
      <joint joint="v78_z" coef="1" />
    </fixed>
    <fixed name="d251x" damping="316.228" springlength="0">
      <joint joint="v78_x" coef="-1" />
      <joint joint="v114_x" coef="1" />
    </fixed>
    <fixed name="d251y" damping="316.228" springlength="0">
      <joint joint="v78_y" coef="-1" />
      <joint joint="v114_y" coef="1" />
    </fixed>
    <fixed name="d251z" damping="316.228" springlength="0">
      <joint joint="v78_z" coef="-1" />
      <joint joint="v114_z" coef="1" />
    </fixed>
    <fixed name="d252x" damping="316.228" springlength="0">
      <joint joint="v13_x" coef="-1" />
      <joint joint="v49_x" coef="1" />
    </fixed>
    <fixed name="d252y" damping="316.228" springlength="0">
      <joint joint="v13_y" coef="-1" />
      <joint joint="v49_y" coef="1" />
    </fixed>
    <fixed name="d252z" damping="316.228" springlength="0">
      <joint joint="v13_z" coef="-1" />
      <joint joint="v49_z" coef="1" />
    </fixed>
    <fixed name="d253x" damping="316.228" springlength="0">
      <joint joint="v49_x" coef="-1" />
      <joint joint="v85_x" coef="1" />
    </fixed>
    <fixed name="d253y" damping="316.228" springlength="0">
      <joint joint="v49_y" coef="-1" />
      <joint joint="v85_y" coef="1" />
    </fixed>
    <fixed name="d253z" damping="316.228" springlength="0">
      <joint joint="v49_z" coef="-1" />
      <joint joint="v85_z" coef="1" />
    </fixed>
    <fixed name="d254x" damping="316.228" springlength="0">
      <joint joint="v19_x" coef="-1" />
      <joint joint="v55_x" coef="1" />
    </fixed>
    <fixed name="d254y" damping="316.228" springlength="0">
      <joint joint="v19_y" coef="-1" />
      <joint joint="v55_y" coef="1" />
    </fixed>
    <fixed name="d254z" damping="316.228" springlength="0">
      <joint joint="v19_z" coef="-1" />
      <joint joint="v55_z" coef="1" />
    </fixed>
    <fixed name="d255x" damping="316.228" springlength="0">
      <joint joint="v55_x" coef="-1" />
      <joint joint="v91_x" coef="1" />
    </fixed>
    <fixed name="d255y" damping="316.228" springlength="0">
      <joint joint="v55_y" coef="-1" />
      <joint joint="v91_y" coef="1" />
    </fixed>
    <fixed name="d255z" damping="316.228" springlength="0">
      <joint joint="v55_z" coef="-1" />
      <joint joint="v91_z" coef="1" />
    </fixed>
    <fixed name="d256x" damping="316.228" springlength="0">
      <joint joint="v25_x" coef="-1" />
      <joint joint="v61_x" coef="1" />
    </fixed>
    <fixed name="d256y" damping="316.228" springlength="0">
      <joint joint="v25_y" coef="-1" />
      <joint joint="v61_y" coef="1" />
    </fixed>
    <fixed name="d256z" damping="316.228" springlength="0">
      <joint joint="v25_z" coef="-1" />
      <joint joint="v61_z" coef="1" />
    </fixed>
    <fixed name="d257x" damping="316.228" springlength="0">
      <joint joint="v61_x" coef="-1" />
      <joint joint="v97_x" coef="1" />
    </fixed>
    <fixed name="d257y" damping="316.228" springlength="0">
      <joint joint="v61_y" coef="-1" />
      <joint joint="v97_y" coef="1" />
    </fixed>
    <fixed name="d257z" damping="316.228" springlength="0">
      <joint joint="v61_z" coef="-1" />
      <joint joint="v97_z" coef="1" />
    </fixed>
    <fixed name="d258x" damping="316.228" springlength="0">
      <joint joint="v31_x" coef="-1" />
      <joint joint="v67_x" coef="1" />
    </fixed>
    <fixed name="d258y" damping="316.228" springlength="0">
      <joint joint="v31_y" coef="-1" />
      <joint joint="v67_y" coef="1" />
    </fixed>
    <fixed name="d258z" damping="316.228" springlength="0">
      <joint joint="v31_z" coef="-1" />
      <joint joint="v67_z" coef="1" />
    </fixed>
    <fixed name="d259x" damping="316.228" springlength="0">
      <joint joint="v67_x" coef="-1" />
      <joint joint="v103_x" coef="1" />
    </fixed>
    <fixed name="d259y" damping="316.228" springlength="0">
      <joint joint="v67_y" coef="-1" />
      <joint joint="v103_y" coef="1" />
    </fixed>
    <fixed name="d259z" damping="316.228" springlength="0">
      <joint joint="v67_z" coef="-1" />
      <joint joint="v103_z" coef="1" />
    </fixed>
    <fixed name="d260x" damping="316.228" springlength="0">
      <joint joint="v1_x" coef="-1" />
      <joint joint="v5_x" coef="1" />
    </fixed>
    <fixed name="d260y" damping="316.228" springlength="0">
      <joint joint="v1_y" coef="-1" />
      <joint joint="v5_y" coef="1" />
    </fixed>
    <fixed name="d260z" damping="316.228" springlength="0">
      <joint joint="v1_z" coef="-1" />
      <joint joint="v5_z" coef="1" />
    </fixed>
    <fixed name="d261x" damping="316.228" springlength="0">
      <joint joint="v5_x" coef="-1" />
      <joint joint="v37_x" coef="1" />
    </fixed>
    <fixed name="d261y" damping="316.228" springlength="0">
      <joint joint="v5_y" coef="-1" />
      <joint joint="v37_y" coef="1" />
    </fixed>
    <fixed name="d261z" damping="316.228" springlength="0">
      <joint joint="v5_z" coef="-1" />
      <joint joint="v37_z" coef="1" />
    </fixed>
    <fixed name="d262x" damping="316.228" springlength="0">
      <joint joint="v37_x" coef="-1" />
      <joint joint="v73_x" coef="1" />
    </fixed>
    <fixed name="d262y" damping="316.228" springlength="0">
      <joint joint="v37_y" coef="-1" />
      <joint joint="v73_y" coef="1" />
    </fixed>
    <fixed name="d262z" damping="316.228" springlength="0">
      <joint joint="v37_z" coef="-1" />
      <joint joint="v73_z" coef="1" />
    </fixed>
    <fixed name="d263x" damping="316.228" springlength="0">
      <joint joint="v73_x" coef="-1" />
      <joint joint="v109_x" coef="1" />
    </fixed>
    <fixed name="d263y" damping="316.228" springlength="0">
      <joint joint="v73_y" coef="-1" />
      <joint joint="v109_y" coef="1" />
    </fixed>
    <fixed name="d263z" damping="316.228" springlength="0">
      <joint joint="v73_z" coef="-1" />
      <joint joint="v109_z" coef="1" />
    </fixed>
    <fixed name="d264x" damping="316.228" springlength="0">
      <joint joint="v3_x" coef="-1" />
      <joint joint="v7_x" coef="1" />
    </fixed>
    <fixed name="d264y" damping="316.228" springlength="0">
      <joint joint="v3_y" coef="-1" />
      <joint joint="v7_y" coef="1" />
    </fixed>
    <fixed name="d264z" damping="316.228" springlength="0">
      <joint joint="v3_z" coef="-1" />
      <joint joint="v7_z" coef="1" />
    </fixed>
    <fixed name="d265x" damping="316.228" springlength="0">
      <joint joint="v7_x" coef="-1" />
      <joint joint="v43_x" coef="1" />
    </fixed>
    <fixed name="d265y" damping="316.228" springlength="0">
      <joint joint="v7_y" coef="-1" />
      <joint joint="v43_y" coef="1" />
    </fixed>
    <fixed name="d265z" damping="316.228" springlength="0">
      <joint joint="v7_z" coef="-1" />
      <joint joint="v43_z" coef="1" />
    </fixed>
    <fixed name="d266x" damping="316.228" springlength="0">
      <joint joint="v43_x" coef="-1" />
      <joint joint="v79_x" coef="1" />
    </fixed>
    <fixed name="d266y" damping="316.228" springlength="0">
      <joint joint="v43_y" coef="-1" />
      <joint joint="v79_y" coef="1" />
    </fixed>
    <fixed name="d266z" damping="316.228" springlength="0">
      <joint joint="v43_z" coef="-1" />
      <joint joint="v79_z" coef="1" />
    </fixed>
    <fixed name="d267x" damping="316.228" springlength="0">
      <joint joint="v79_x" coef="-1" />
      <joint joint="v115_x" coef="1" />
    </fixed>
    <fixed name="d267y" damping="316.228" springlength="0">
      <joint joint="v79_y" coef="-1" />
      <joint joint="v115_y" coef="1" />
    </fixed>
    <fixed name="d267z" damping="316.228" springlength="0">
      <joint joint="v79_z" coef="-1" />
      <joint joint="v115_z" coef="1" />
    </fixed>
    <spatial name="v0_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v0_centre" />
      <site site="v1_centre" />
      <pulley divisor="1" />
      <site site="v0_centre" />
      <site site="v2_centre" />
      <pulley divisor="1" />
      <site site="v0_centre" />
      <site site="v4_centre" />
      <pulley divisor="1.41421" />
      <site site="v0_centre" />
      <site site="v3_centre" />
      <pulley divisor="1.41421" />
      <site site="v0_centre" />
      <site site="v5_centre" />
      <pulley divisor="1.41421" />
      <site site="v0_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="v1_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v1_centre" />
      <site site="v0_centre" />
      <pulley divisor="1" />
      <site site="v1_centre" />
      <site site="v3_centre" />
      <pulley divisor="1" />
      <site site="v1_centre" />
      <site site="v5_centre" />
      <pulley divisor="1.41421" />
      <site site="v1_centre" />
      <site site="v2_centre" />
      <pulley divisor="1.41421" />
      <site site="v1_centre" />
      <site site="v4_centre" />
      <pulley divisor="1.41421" />
      <site site="v1_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="v2_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v2_centre" />
      <site site="v3_centre" />
      <pulley divisor="1" />
      <site site="v2_centre" />
      <site site="v0_centre" />
      <pulley divisor="1" />
      <site site="v2_centre" />
      <site site="v6_centre" />
      <pulley divisor="1.41421" />
      <site site="v2_centre" />
      <site site="v1_centre" />
      <pulley divisor="1.41421" />
      <site site="v2_centre" />
      <site site="v7_centre" />
      <pulley divisor="1.41421" />
      <site site="v2_centre" />
      <site site="v4_centre" />
    </spatial>
    <spatial name="v3_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v3_centre" />
      <site site="v2_centre" />
      <pulley divisor="1" />
      <site site="v3_centre" />
      <site site="v1_centre" />
      <pulley divisor="1" />
      <site site="v3_centre" />
      <site site="v7_centre" />
      <pulley divisor="1.41421" />
      <site site="v3_centre" />
      <site site="v0_centre" />
      <pulley divisor="1.41421" />
      <site site="v3_centre" />
      <site site="v6_centre" />
      <pulley divisor="1.41421" />
      <site site="v3_centre" />
      <site site="v5_centre" />
    </spatial>
    <spatial name="v4_size" group="3" springlength="0.11">
      <pulley divisor="1" />
      <site site="v4_centre" />
      <site site="v5_centre" />
      <pulley divisor="1" />
      <site site="v4_centre" />
      <site site="v6_centre" />
      <pulley divisor="1" />
      <site site="v4_centre" />
      <site site="v0_centre" />
      <pulley divisor="1" />
      <site site="v4_centre" />
      <site site="v36_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v7_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v37_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v35_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v1_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v42_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v2_centre" />
    </spatial>
    <spatial name="v5_size" group="3" springlength="0.1">
      <pulley divisor="1" />
      <site site="v5_centre" />
      <site site="v4_centre" />
      <pulley divisor="1" />
      <site site="v5_centre" />
      <site site="v7_centre" />
      <pulley divisor="1" />
      <site site="v5_centre" />
      <site site="v1_centre" />
      <pulley divisor="1" />
      <site site="v5_centre" />
      <site site="v37_centre" />
      <pulley divisor="1.41421" />
      <site site="v5_centre" />
      <site site="v6_centre" />
      <pulley divisor="1.41421" />
      <site site="v5_centre" />
      <site site="v0_centre" />
      <pulley divisor="1.41421" />
      <site site="v5_centre" />
      <site site="v36_centre" />
      <pulley divisor="1.41421" />
      <site site="v5_centre" />
      <site site="v43_centre" />
      <pulley divisor="1.41421" />
      <site site="v5_centre" />
      <site site="v31_centre" />
      <pulley divisor="1.41421" />
      <site site="v5_centre" />
      <site site="v3_centre" />
    </spatial>
    <spatial name="v6_size" group="3" springlength="0.1">
      <pulley divisor="1" />
      <site site="v6_centre" />
      <site site="v7_centre" />
      <pulley divisor="1" />
      <site site="v6_centre" />
      <site site="v4_centre" />
      <pulley divisor="1" />
      <site site="v6_centre" />
      <site site="v2_centre" />
      <pulley divisor="1" />
      <site site="v6_centre" />
      <site site="v42_centre" />
      <pulley divisor="1.41421" />
      <site site="v6_centre" />
      <site site="v5_centre" />
      <pulley divisor="1.41421" />
      <site site="v6_centre" />
      <site site="v43_centre" />
      <pulley divisor="1.41421" />
      <site site="v6_centre" />
      <site site="v41_centre" />
      <pulley divisor="1.41421" />
      <site site="v6_centre" />
      <site site="v3_centre" />
      <pulley divisor="1.41421" />
      <site site="v6_centre" />
      <site site="v0_centre" />
      <pulley divisor="1.41421" />
      <site site="v6_centre" />
      <site site="v36_centre" />
    </spatial>
    <spatial name="v7_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v7_centre" />
      <site site="v6_centre" />
      <pulley divisor="1" />
      <site site="v7_centre" />
      <site site="v5_centre" />
      <pulley divisor="1" />
      <site site="v7_centre" />
      <site site="v3_centre" />
      <pulley divisor="1" />
      <site site="v7_centre" />
      <site site="v43_centre" />
      <pulley divisor="1.41421" />
      <site site="v7_centre" />
      <site site="v4_centre" />
      <pulley divisor="1.41421" />
      <site site="v7_centre" />
      <site site="v2_centre" />
      <pulley divisor="1.41421" />
      <site site="v7_centre" />
      <site site="v42_centre" />
      <pulley divisor="1.41421" />
      <site site="v7_centre" />
      <site site="v1_centre" />
      <pulley divisor="1.41421" />
      <site site="v7_centre" />
      <site site="v37_centre" />
    </spatial>
    <spatial name="v8_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v8_centre" />
      <site site="v9_centre" />
      <pulley divisor="1" />
      <site site="v8_centre" />
      <site site="v14_centre" />
      <pulley divisor="1" />
      <site site="v8_centre" />
      <site site="v44_centre" />
      <pulley divisor="1.41421" />
      <site site="v8_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v8_centre" />
      <site site="v45_centre" />
      <pulley divisor="1.41421" />
      <site site="v8_centre" />
      <site site="v50_centre" />
    </spatial>
    <spatial name="v9_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v9_centre" />
      <site site="v8_centre" />
      <pulley divisor="1" />
      <site site="v9_centre" />
      <site site="v10_centre" />
      <pulley divisor="1" />
      <site site="v9_centre" />
      <site site="v15_centre" />
      <pulley divisor="1" />
      <site site="v9_centre" />
      <site site="v45_centre" />
      <pulley divisor="1.41421" />
      <site site="v9_centre" />
      <site site="v16_centre" />
      <pulley divisor="1.41421" />
      <site site="v9_centre" />
      <site site="v14_centre" />
      <pulley divisor="1.41421" />
      <site site="v9_centre" />
      <site site="v46_centre" />
      <pulley divisor="1.41421" />
      <site site="v9_centre" />
      <site site="v44_centre" />
      <pulley divisor="1.41421" />
      <site site="v9_centre" />
      <site site="v51_centre" />
    </spatial>
    <spatial name="v10_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v10_centre" />
      <site site="v9_centre" />
      <pulley divisor="1" />
      <site site="v10_centre" />
      <site site="v11_centre" />
      <pulley divisor="1" />
      <site site="v10_centre" />
      <site site="v16_centre" />
      <pulley divisor="1" />
      <site site="v10_centre" />
      <site site="v46_centre" />
      <pulley divisor="1.41421" />
      <site site="v10_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v10_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v10_centre" />
      <site site="v47_centre" />
      <pulley divisor="1.41421" />
      <site site="v10_centre" />
      <site site="v45_centre" />
      <pulley divisor="1.41421" />
      <site site="v10_centre" />
      <site site="v52_centre" />
    </spatial>
    <spatial name="v11_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v11_centre" />
      <site site="v10_centre" />
      <pulley divisor="1" />
      <site site="v11_centre" />
      <site site="v12_centre" />
      <pulley divisor="1" />
      <site site="v11_centre" />
      <site site="v17_centre" />
      <pulley divisor="1" />
      <site site="v11_centre" />
      <site site="v47_centre" />
      <pulley divisor="1.41421" />
      <site site="v11_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v11_centre" />
      <site site="v16_centre" />
      <pulley divisor="1.41421" />
      <site site="v11_centre" />
      <site site="v48_centre" />
      <pulley divisor="1.41421" />
      <site site="v11_centre" />
      <site site="v46_centre" />
      <pulley divisor="1.41421" />
      <site site="v11_centre" />
      <site site="v53_centre" />
    </spatial>
    <spatial name="v12_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v12_centre" />
      <site site="v11_centre" />
      <pulley divisor="1" />
      <site site="v12_centre" />
      <site site="v13_centre" />
      <pulley divisor="1" />
      <site site="v12_centre" />
      <site site="v18_centre" />
      <pulley divisor="1" />
      <site site="v12_centre" />
      <site site="v48_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v19_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v49_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v47_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v54_centre" />
    </spatial>
    <spatial name="v13_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v13_centre" />
      <site site="v12_centre" />
      <pulley divisor="1" />
      <site site="v13_centre" />
      <site site="v19_centre" />
      <pulley divisor="1" />
      <site site="v13_centre" />
      <site site="v49_centre" />
      <pulley divisor="1.41421" />
      <site site="v13_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v13_centre" />
      <site site="v48_centre" />
      <pulley divisor="1.41421" />
      <site site="v13_centre" />
      <site site="v55_centre" />
    </spatial>
    <spatial name="v14_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v14_centre" />
      <site site="v15_centre" />
      <pulley divisor="1" />
      <site site="v14_centre" />
      <site site="v8_centre" />
      <pulley divisor="1" />
      <site site="v14_centre" />
      <site site="v20_centre" />
      <pulley divisor="1" />
      <site site="v14_centre" />
      <site site="v50_centre" />
      <pulley divisor="1.41421" />
      <site site="v14_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v14_centre" />
      <site site="v9_centre" />
      <pulley divisor="1.41421" />
      <site site="v14_centre" />
      <site site="v51_centre" />
      <pulley divisor="1.41421" />
      <site site="v14_centre" />
      <site site="v56_centre" />
      <pulley divisor="1.41421" />
      <site site="v14_centre" />
      <site site="v44_centre" />
    </spatial>
    <spatial name="v15_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v15_centre" />
      <site site="v14_centre" />
      <pulley divisor="1" />
      <site site="v15_centre" />
      <site site="v16_centre" />
      <pulley divisor="1" />
      <site site="v15_centre" />
      <site site="v9_centre" />
      <pulley divisor="1" />
      <site site="v15_centre" />
      <site site="v21_centre" />
      <pulley divisor="1" />
      <site site="v15_centre" />
      <site site="v51_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v8_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v20_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v10_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v52_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v50_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v57_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v45_centre" />
    </spatial>
    <spatial name="v16_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v16_centre" />
      <site site="v15_centre" />
      <pulley divisor="1" />
      <site site="v16_centre" />
      <site site="v17_centre" />
      <pulley divisor="1" />
      <site site="v16_centre" />
      <site site="v10_centre" />
      <pulley divisor="1" />
      <site site="v16_centre" />
      <site site="v22_centre" />
      <pulley divisor="1" />
      <site site="v16_centre" />
      <site site="v52_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v9_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v11_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v53_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v51_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v58_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v46_centre" />
    </spatial>
    <spatial name="v17_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v17_centre" />
      <site site="v16_centre" />
      <pulley divisor="1" />
      <site site="v17_centre" />
      <site site="v18_centre" />
      <pulley divisor="1" />
      <site site="v17_centre" />
      <site site="v11_centre" />
      <pulley divisor="1" />
      <site site="v17_centre" />
      <site site="v23_centre" />
      <pulley divisor="1" />
      <site site="v17_centre" />
      <site site="v53_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v10_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v54_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v52_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v59_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v47_centre" />
    </spatial>
    <spatial name="v18_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v18_centre" />
      <site site="v17_centre" />
      <pulley divisor="1" />
      <site site="v18_centre" />
      <site site="v19_centre" />
      <pulley divisor="1" />
      <site site="v18_centre" />
      <site site="v12_centre" />
      <pulley divisor="1" />
      <site site="v18_centre" />
      <site site="v24_centre" />
      <pulley divisor="1" />
      <site site="v18_centre" />
      <site site="v54_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v11_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v25_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v13_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v55_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v53_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v48_centre" />
    </spatial>
    <spatial name="v19_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v19_centre" />
      <site site="v18_centre" />
      <pulley divisor="1" />
      <site site="v19_centre" />
      <site site="v13_centre" />
      <pulley divisor="1" />
      <site site="v19_centre" />
      <site site="v25_centre" />
      <pulley divisor="1" />
      <site site="v19_centre" />
      <site site="v55_centre" />
      <pulley divisor="1.41421" />
      <site site="v19_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v19_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v19_centre" />
      <site site="v54_centre" />
      <pulley divisor="1.41421" />
      <site site="v19_centre" />
      <site site="v61_centre" />
      <pulley divisor="1.41421" />
      <site site="v19_centre" />
      <site site="v49_centre" />
    </spatial>
    <spatial name="v20_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v20_centre" />
      <site site="v21_centre" />
      <pulley divisor="1" />
      <site site="v20_centre" />
      <site site="v14_centre" />
      <pulley divisor="1" />
      <site site="v20_centre" />
      <site site="v26_centre" />
      <pulley divisor="1" />
      <site site="v20_centre" />
      <site site="v56_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v57_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v62_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v50_centre" />
    </spatial>
    <spatial name="v21_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v21_centre" />
      <site site="v20_centre" />
      <pulley divisor="1" />
      <site site="v21_centre" />
      <site site="v22_centre" />
      <pulley divisor="1" />
      <site site="v21_centre" />
      <site site="v15_centre" />
      <pulley divisor="1" />
      <site site="v21_centre" />
      <site site="v27_centre" />
      <pulley divisor="1" />
      <site site="v21_centre" />
      <site site="v57_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v14_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v28_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v26_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v16_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v58_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v56_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v63_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v51_centre" />
    </spatial>
    <spatial name="v22_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v22_centre" />
      <site site="v21_centre" />
      <pulley divisor="1" />
      <site site="v22_centre" />
      <site site="v23_centre" />
      <pulley divisor="1" />
      <site site="v22_centre" />
      <site site="v16_centre" />
      <pulley divisor="1" />
      <site site="v22_centre" />
      <site site="v28_centre" />
      <pulley divisor="1" />
      <site site="v22_centre" />
      <site site="v58_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v29_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v59_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v57_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v64_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v52_centre" />
    </spatial>
    <spatial name="v23_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v23_centre" />
      <site site="v22_centre" />
      <pulley divisor="1" />
      <site site="v23_centre" />
      <site site="v24_centre" />
      <pulley divisor="1" />
      <site site="v23_centre" />
      <site site="v17_centre" />
      <pulley divisor="1" />
      <site site="v23_centre" />
      <site site="v29_centre" />
      <pulley divisor="1" />
      <site site="v23_centre" />
      <site site="v59_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v16_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v28_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v58_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v65_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v53_centre" />
    </spatial>
    <spatial name="v24_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v24_centre" />
      <site site="v23_centre" />
      <pulley divisor="1" />
      <site site="v24_centre" />
      <site site="v25_centre" />
      <pulley divisor="1" />
      <site site="v24_centre" />
      <site site="v18_centre" />
      <pulley divisor="1" />
      <site site="v24_centre" />
      <site site="v30_centre" />
      <pulley divisor="1" />
      <site site="v24_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v31_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v29_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v19_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v61_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v59_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v54_centre" />
    </spatial>
    <spatial name="v25_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v25_centre" />
      <site site="v24_centre" />
      <pulley divisor="1" />
      <site site="v25_centre" />
      <site site="v19_centre" />
      <pulley divisor="1" />
      <site site="v25_centre" />
      <site site="v31_centre" />
      <pulley divisor="1" />
      <site site="v25_centre" />
      <site site="v61_centre" />
      <pulley divisor="1.41421" />
      <site site="v25_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v25_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v25_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v25_centre" />
      <site site="v67_centre" />
      <pulley divisor="1.41421" />
      <site site="v25_centre" />
      <site site="v55_centre" />
    </spatial>
    <spatial name="v26_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v26_centre" />
      <site site="v27_centre" />
      <pulley divisor="1" />
      <site site="v26_centre" />
      <site site="v20_centre" />
      <pulley divisor="1" />
      <site site="v26_centre" />
      <site site="v32_centre" />
      <pulley divisor="1" />
      <site site="v26_centre" />
      <site site="v62_centre" />
      <pulley divisor="1.41421" />
      <site site="v26_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v26_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v26_centre" />
      <site site="v63_centre" />
      <pulley divisor="1.41421" />
      <site site="v26_centre" />
      <site site="v68_centre" />
      <pulley divisor="1.41421" />
      <site site="v26_centre" />
      <site site="v56_centre" />
    </spatial>
    <spatial name="v27_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v27_centre" />
      <site site="v26_centre" />
      <pulley divisor="1" />
      <site site="v27_centre" />
      <site site="v28_centre" />
      <pulley divisor="1" />
      <site site="v27_centre" />
      <site site="v21_centre" />
      <pulley divisor="1" />
      <site site="v27_centre" />
      <site site="v33_centre" />
      <pulley divisor="1" />
      <site site="v27_centre" />
      <site site="v63_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v20_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v34_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v32_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v64_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v62_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v69_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v57_centre" />
    </spatial>
    <spatial name="v28_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v28_centre" />
      <site site="v27_centre" />
      <pulley divisor="1" />
      <site site="v28_centre" />
      <site site="v29_centre" />
      <pulley divisor="1" />
      <site site="v28_centre" />
      <site site="v22_centre" />
      <pulley divisor="1" />
      <site site="v28_centre" />
      <site site="v34_centre" />
      <pulley divisor="1" />
      <site site="v28_centre" />
      <site site="v64_centre" />
      <pulley divisor="1.41421" />
      <site site="v28_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v28_centre" />
      <site site="v35_centre" />
      <pulley divisor="1.41421" />
      <site site="v28_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v28_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v28_centre" />
      <site site="v65_centre" />
      <pulley divisor="1.41421" />
      <site site="v28_centre" />
      <site site="v63_centre" />
      <pulley divisor="1.41421" />
      <site site="v28_centre" />
      <site site="v70_centre" />
      <pulley divisor="1.41421" />
      <site site="v28_centre" />
      <site site="v58_centre" />
    </spatial>
    <spatial name="v29_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v29_centre" />
      <site site="v28_centre" />
      <pulley divisor="1" />
      <site site="v29_centre" />
      <site site="v30_centre" />
      <pulley divisor="1" />
      <site site="v29_centre" />
      <site site="v23_centre" />
      <pulley divisor="1" />
      <site site="v29_centre" />
      <site site="v35_centre" />
      <pulley divisor="1" />
      <site site="v29_centre" />
      <site site="v65_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v36_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v34_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v64_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v71_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v59_centre" />
    </spatial>
    <spatial name="v30_size" group="3" springlength="0.14">
      <pulley divisor="1" />
      <site site="v30_centre" />
      <site site="v29_centre" />
      <pulley divisor="1" />
      <site site="v30_centre" />
      <site site="v31_centre" />
      <pulley divisor="1" />
      <site site="v30_centre" />
      <site site="v24_centre" />
      <pulley divisor="1" />
      <site site="v30_centre" />
      <site site="v36_centre" />
      <pulley divisor="1" />
      <site site="v30_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v37_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v35_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v25_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v67_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v65_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v72_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v4_centre" />
    </spatial>
    <spatial name="v31_size" group="3" springlength="0.1">
      <pulley divisor="1" />
      <site site="v31_centre" />
      <site site="v30_centre" />
      <pulley divisor="1" />
      <site site="v31_centre" />
      <site site="v25_centre" />
      <pulley divisor="1" />
      <site site="v31_centre" />
      <site site="v37_centre" />
      <pulley divisor="1" />
      <site site="v31_centre" />
      <site site="v67_centre" />
      <pulley divisor="1.41421" />
      <site site="v31_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v31_centre" />
      <site site="v36_centre" />
      <pulley divisor="1.41421" />
      <site site="v31_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v31_centre" />
      <site site="v73_centre" />
      <pulley divisor="1.41421" />
      <site site="v31_centre" />
      <site site="v61_centre" />
      <pulley divisor="1.41421" />
      <site site="v31_centre" />
      <site site="v5_centre" />
    </spatial>
    <spatial name="v32_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v32_centre" />
      <site site="v33_centre" />
      <pulley divisor="1" />
      <site site="v32_centre" />
      <site site="v26_centre" />
      <pulley divisor="1" />
      <site site="v32_centre" />
      <site site="v38_centre" />
      <pulley divisor="1" />
      <site site="v32_centre" />
      <site site="v68_centre" />
      <pulley divisor="1.41421" />
      <site site="v32_centre" />
      <site site="v39_centre" />
      <pulley divisor="1.41421" />
      <site site="v32_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v32_centre" />
      <site site="v69_centre" />
      <pulley divisor="1.41421" />
      <site site="v32_centre" />
      <site site="v74_centre" />
      <pulley divisor="1.41421" />
      <site site="v32_centre" />
      <site site="v62_centre" />
    </spatial>
    <spatial name="v33_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v33_centre" />
      <site site="v32_centre" />
      <pulley divisor="1" />
      <site site="v33_centre" />
      <site site="v34_centre" />
      <pulley divisor="1" />
      <site site="v33_centre" />
      <site site="v27_centre" />
      <pulley divisor="1" />
      <site site="v33_centre" />
      <site site="v39_centre" />
      <pulley divisor="1" />
      <site site="v33_centre" />
      <site site="v69_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v26_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v40_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v38_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v28_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v70_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v68_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v75_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v63_centre" />
    </spatial>
    <spatial name="v34_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v34_centre" />
      <site site="v33_centre" />
      <pulley divisor="1" />
      <site site="v34_centre" />
      <site site="v35_centre" />
      <pulley divisor="1" />
      <site site="v34_centre" />
      <site site="v28_centre" />
      <pulley divisor="1" />
      <site site="v34_centre" />
      <site site="v40_centre" />
      <pulley divisor="1" />
      <site site="v34_centre" />
      <site site="v70_centre" />
      <pulley divisor="1.41421" />
      <site site="v34_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v34_centre" />
      <site site="v41_centre" />
      <pulley divisor="1.41421" />
      <site site="v34_centre" />
      <site site="v39_centre" />
      <pulley divisor="1.41421" />
      <site site="v34_centre" />
      <site site="v29_centre" />
      <pulley divisor="1.41421" />
      <site site="v34_centre" />
      <site site="v71_centre" />
      <pulley divisor="1.41421" />
      <site site="v34_centre" />
      <site site="v69_centre" />
      <pulley divisor="1.41421" />
      <site site="v34_centre" />
      <site site="v76_centre" />
      <pulley divisor="1.41421" />
      <site site="v34_centre" />
      <site site="v64_centre" />
    </spatial>
    <spatial name="v35_size" group="3" springlength="0.14">
      <pulley divisor="1" />
      <site site="v35_centre" />
      <site site="v34_centre" />
      <pulley divisor="1" />
      <site site="v35_centre" />
      <site site="v36_centre" />
      <pulley divisor="1" />
      <site site="v35_centre" />
      <site site="v29_centre" />
      <pulley divisor="1" />
      <site site="v35_centre" />
      <site site="v41_centre" />
      <pulley divisor="1" />
      <site site="v35_centre" />
      <site site="v71_centre" />
      <pulley divisor="1.41421" />
      <site site="v35_centre" />
      <site site="v28_centre" />
      <pulley divisor="1.41421" />
      <site site="v35_centre" />
      <site site="v42_centre" />
      <pulley divisor="1.41421" />
      <site site="v35_centre" />
      <site site="v40_centre" />
      <pulley divisor="1.41421" />
      <site site="v35_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v35_centre" />
      <site site="v72_centre" />
      <pulley divisor="1.41421" />
      <site site="v35_centre" />
      <site site="v70_centre" />
      <pulley divisor="1.41421" />
      <site site="v35_centre" />
      <site site="v4_centre" />
      <pulley divisor="1.41421" />
      <site site="v35_centre" />
      <site site="v77_centre" />
      <pulley divisor="1.41421" />
      <site site="v35_centre" />
      <site site="v65_centre" />
    </spatial>
    <spatial name="v36_size" group="3" springlength="0.16">
      <pulley divisor="1" />
      <site site="v36_centre" />
      <site site="v35_centre" />
      <pulley divisor="1" />
      <site site="v36_centre" />
      <site site="v37_centre" />
      <pulley divisor="1" />
      <site site="v36_centre" />
      <site site="v30_centre" />
      <pulley divisor="1" />
      <site site="v36_centre" />
      <site site="v42_centre" />
      <pulley divisor="1" />
      <site site="v36_centre" />
      <site site="v4_centre" />
      <pulley divisor="1" />
      <site site="v36_centre" />
      <site site="v72_centre" />
      <pulley divisor="1.41421" />
      <site site="v36_centre" />
      <site site="v29_centre" />
      <pulley divisor="1.41421" />
      <site site="v36_centre" />
      <site site="v43_centre" />
      <pulley divisor="1.41421" />
      <site site="v36_centre" />
      <site site="v41_centre" />
      <pulley divisor="1.41421" />
      <site site="v36_centre" />
      <site site="v31_centre" />
      <pulley divisor="1.41421" />
      <site site="v36_centre" />
      <site site="v73_centre" />
      <pulley divisor="1.41421" />
      <site site="v36_centre" />
      <site site="v71_centre" />
      <pulley divisor="1.41421" />
      <site site="v36_centre" />
      <site site="v5_centre" />
      <pulley divisor="1.41421" />
      <site site="v36_centre" />
      <site site="v78_centre" />
      <pulley divisor="1.41421" />
      <site site="v36_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v36_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="v37_size" group="3" springlength="0.12">
      <pulley divisor="1" />
      <site site="v37_centre" />
      <site site="v36_centre" />
      <pulley divisor="1" />
      <site site="v37_centre" />
      <site site="v31_centre" />
      <pulley divisor="1" />
      <site site="v37_centre" />
      <site site="v43_centre" />
      <pulley divisor="1" />
      <site site="v37_centre" />
      <site site="v5_centre" />
      <pulley divisor="1" />
      <site site="v37_centre" />
      <site site="v73_centre" />
      <pulley divisor="1.41421" />
      <site site="v37_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v37_centre" />
      <site site="v42_centre" />
      <pulley divisor="1.41421" />
      <site site="v37_centre" />
      <site site="v4_centre" />
      <pulley divisor="1.41421" />
      <site site="v37_centre" />
      <site site="v72_centre" />
      <pulley divisor="1.41421" />
      <site site="v37_centre" />
      <site site="v79_centre" />
      <pulley divisor="1.41421" />
      <site site="v37_centre" />
      <site site="v67_centre" />
      <pulley divisor="1.41421" />
      <site site="v37_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="v38_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v38_centre" />
      <site site="v39_centre" />
      <pulley divisor="1" />
      <site site="v38_centre" />
      <site site="v32_centre" />
      <pulley divisor="1" />
      <site site="v38_centre" />
      <site site="v74_centre" />
      <pulley divisor="1.41421" />
      <site site="v38_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v38_centre" />
      <site site="v75_centre" />
      <pulley divisor="1.41421" />
      <site site="v38_centre" />
      <site site="v68_centre" />
    </spatial>
    <spatial name="v39_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v39_centre" />
      <site site="v38_centre" />
      <pulley divisor="1" />
      <site site="v39_centre" />
      <site site="v40_centre" />
      <pulley divisor="1" />
      <site site="v39_centre" />
      <site site="v33_centre" />
      <pulley divisor="1" />
      <site site="v39_centre" />
      <site site="v75_centre" />
      <pulley divisor="1.41421" />
      <site site="v39_centre" />
      <site site="v32_centre" />
      <pulley divisor="1.41421" />
      <site site="v39_centre" />
      <site site="v34_centre" />
      <pulley divisor="1.41421" />
      <site site="v39_centre" />
      <site site="v76_centre" />
      <pulley divisor="1.41421" />
      <site site="v39_centre" />
      <site site="v74_centre" />
      <pulley divisor="1.41421" />
      <site site="v39_centre" />
      <site site="v69_centre" />
    </spatial>
    <spatial name="v40_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v40_centre" />
      <site site="v39_centre" />
      <pulley divisor="1" />
      <site site="v40_centre" />
      <site site="v41_centre" />
      <pulley divisor="1" />
      <site site="v40_centre" />
      <site site="v34_centre" />
      <pulley divisor="1" />
      <site site="v40_centre" />
      <site site="v76_centre" />
      <pulley divisor="1.41421" />
      <site site="v40_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v40_centre" />
      <site site="v35_centre" />
      <pulley divisor="1.41421" />
      <site site="v40_centre" />
      <site site="v77_centre" />
      <pulley divisor="1.41421" />
      <site site="v40_centre" />
      <site site="v75_centre" />
      <pulley divisor="1.41421" />
      <site site="v40_centre" />
      <site site="v70_centre" />
    </spatial>
    <spatial name="v41_size" group="3" springlength="0.1">
      <pulley divisor="1" />
      <site site="v41_centre" />
      <site site="v40_centre" />
      <pulley divisor="1" />
      <site site="v41_centre" />
      <site site="v42_centre" />
      <pulley divisor="1" />
      <site site="v41_centre" />
      <site site="v35_centre" />
      <pulley divisor="1" />
      <site site="v41_centre" />
      <site site="v77_centre" />
      <pulley divisor="1.41421" />
      <site site="v41_centre" />
      <site site="v34_centre" />
      <pulley divisor="1.41421" />
      <site site="v41_centre" />
      <site site="v36_centre" />
      <pulley divisor="1.41421" />
      <site site="v41_centre" />
      <site site="v78_centre" />
      <pulley divisor="1.41421" />
      <site site="v41_centre" />
      <site site="v76_centre" />
      <pulley divisor="1.41421" />
      <site site="v41_centre" />
      <site site="v6_centre" />
      <pulley divisor="1.41421" />
      <site site="v41_centre" />
      <site site="v71_centre" />
    </spatial>
    <spatial name="v42_size" group="3" springlength="0.12">
      <pulley divisor="1" />
      <site site="v42_centre" />
      <site site="v41_centre" />
      <pulley divisor="1" />
      <site site="v42_centre" />
      <site site="v43_centre" />
      <pulley divisor="1" />
      <site site="v42_centre" />
      <site site="v36_centre" />
      <pulley divisor="1" />
      <site site="v42_centre" />
      <site site="v6_centre" />
      <pulley divisor="1" />
      <site site="v42_centre" />
      <site site="v78_centre" />
      <pulley divisor="1.41421" />
      <site site="v42_centre" />
      <site site="v35_centre" />
      <pulley divisor="1.41421" />
      <site site="v42_centre" />
      <site site="v37_centre" />
      <pulley divisor="1.41421" />
      <site site="v42_centre" />
      <site site="v79_centre" />
      <pulley divisor="1.41421" />
      <site site="v42_centre" />
      <site site="v77_centre" />
      <pulley divisor="1.41421" />
      <site site="v42_centre" />
      <site site="v7_centre" />
      <pulley divisor="1.41421" />
      <site site="v42_centre" />
      <site site="v4_centre" />
      <pulley divisor="1.41421" />
      <site site="v42_centre" />
      <site site="v72_centre" />
    </spatial>
    <spatial name="v43_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v43_centre" />
      <site site="v42_centre" />
      <pulley divisor="1" />
      <site site="v43_centre" />
      <site site="v37_centre" />
      <pulley divisor="1" />
      <site site="v43_centre" />
      <site site="v7_centre" />
      <pulley divisor="1" />
      <site site="v43_centre" />
      <site site="v79_centre" />
      <pulley divisor="1.41421" />
      <site site="v43_centre" />
      <site site="v36_centre" />
      <pulley divisor="1.41421" />
      <site site="v43_centre" />
      <site site="v6_centre" />
      <pulley divisor="1.41421" />
      <site site="v43_centre" />
      <site site="v78_centre" />
      <pulley divisor="1.41421" />
      <site site="v43_centre" />
      <site site="v5_centre" />
      <pulley divisor="1.41421" />
      <site site="v43_centre" />
      <site site="v73_centre" />
    </spatial>
    <spatial name="v44_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v44_centre" />
      <site site="v45_centre" />
      <pulley divisor="1" />
      <site site="v44_centre" />
      <site site="v50_centre" />
      <pulley divisor="1" />
      <site site="v44_centre" />
      <site site="v8_centre" />
      <pulley divisor="1" />
      <site site="v44_centre" />
      <site site="v80_centre" />
      <pulley divisor="1.41421" />
      <site site="v44_centre" />
      <site site="v51_centre" />
      <pulley divisor="1.41421" />
      <site site="v44_centre" />
      <site site="v81_centre" />
      <pulley divisor="1.41421" />
      <site site="v44_centre" />
      <site site="v9_centre" />
      <pulley divisor="1.41421" />
      <site site="v44_centre" />
      <site site="v86_centre" />
      <pulley divisor="1.41421" />
      <site site="v44_centre" />
      <site site="v14_centre" />
    </spatial>
    <spatial name="v45_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v45_centre" />
      <site site="v44_centre" />
      <pulley divisor="1" />
      <site site="v45_centre" />
      <site site="v46_centre" />
      <pulley divisor="1" />
      <site site="v45_centre" />
      <site site="v51_centre" />
      <pulley divisor="1" />
      <site site="v45_centre" />
      <site site="v9_centre" />
      <pulley divisor="1" />
      <site site="v45_centre" />
      <site site="v81_centre" />
      <pulley divisor="1.41421" />
      <site site="v45_centre" />
      <site site="v52_centre" />
      <pulley divisor="1.41421" />
      <site site="v45_centre" />
      <site site="v50_centre" />
      <pulley divisor="1.41421" />
      <site site="v45_centre" />
      <site site="v8_centre" />
      <pulley divisor="1.41421" />
      <site site="v45_centre" />
      <site site="v82_centre" />
      <pulley divisor="1.41421" />
      <site site="v45_centre" />
      <site site="v80_centre" />
      <pulley divisor="1.41421" />
      <site site="v45_centre" />
      <site site="v10_centre" />
      <pulley divisor="1.41421" />
      <site site="v45_centre" />
      <site site="v87_centre" />
      <pulley divisor="1.41421" />
      <site site="v45_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="v46_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v46_centre" />
      <site site="v45_centre" />
      <pulley divisor="1" />
      <site site="v46_centre" />
      <site site="v47_centre" />
      <pulley divisor="1" />
      <site site="v46_centre" />
      <site site="v52_centre" />
      <pulley divisor="1" />
      <site site="v46_centre" />
      <site site="v10_centre" />
      <pulley divisor="1" />
      <site site="v46_centre" />
      <site site="v82_centre" />
      <pulley divisor="1.41421" />
      <site site="v46_centre" />
      <site site="v53_centre" />
      <pulley divisor="1.41421" />
      <site site="v46_centre" />
      <site site="v51_centre" />
      <pulley divisor="1.41421" />
      <site site="v46_centre" />
      <site site="v9_centre" />
      <pulley divisor="1.41421" />
      <site site="v46_centre" />
      <site site="v83_centre" />
      <pulley divisor="1.41421" />
      <site site="v46_centre" />
      <site site="v81_centre" />
      <pulley divisor="1.41421" />
      <site site="v46_centre" />
      <site site="v11_centre" />
      <pulley divisor="1.41421" />
      <site site="v46_centre" />
      <site site="v88_centre" />
      <pulley divisor="1.41421" />
      <site site="v46_centre" />
      <site site="v16_centre" />
    </spatial>
    <spatial name="v47_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v47_centre" />
      <site site="v46_centre" />
      <pulley divisor="1" />
      <site site="v47_centre" />
      <site site="v48_centre" />
      <pulley divisor="1" />
      <site site="v47_centre" />
      <site site="v53_centre" />
      <pulley divisor="1" />
      <site site="v47_centre" />
      <site site="v11_centre" />
      <pulley divisor="1" />
      <site site="v47_centre" />
      <site site="v83_centre" />
      <pulley divisor="1.41421" />
      <site site="v47_centre" />
      <site site="v54_centre" />
      <pulley divisor="1.41421" />
      <site site="v47_centre" />
      <site site="v52_centre" />
      <pulley divisor="1.41421" />
      <site site="v47_centre" />
      <site site="v10_centre" />
      <pulley divisor="1.41421" />
      <site site="v47_centre" />
      <site site="v84_centre" />
      <pulley divisor="1.41421" />
      <site site="v47_centre" />
      <site site="v82_centre" />
      <pulley divisor="1.41421" />
      <site site="v47_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v47_centre" />
      <site site="v89_centre" />
      <pulley divisor="1.41421" />
      <site site="v47_centre" />
      <site site="v17_centre" />
    </spatial>
    <spatial name="v48_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v48_centre" />
      <site site="v47_centre" />
      <pulley divisor="1" />
      <site site="v48_centre" />
      <site site="v49_centre" />
      <pulley divisor="1" />
      <site site="v48_centre" />
      <site site="v54_centre" />
      <pulley divisor="1" />
      <site site="v48_centre" />
      <site site="v12_centre" />
      <pulley divisor="1" />
      <site site="v48_centre" />
      <site site="v84_centre" />
      <pulley divisor="1.41421" />
      <site site="v48_centre" />
      <site site="v55_centre" />
      <pulley divisor="1.41421" />
      <site site="v48_centre" />
      <site site="v53_centre" />
      <pulley divisor="1.41421" />
      <site site="v48_centre" />
      <site site="v11_centre" />
      <pulley divisor="1.41421" />
      <site site="v48_centre" />
      <site site="v85_centre" />
      <pulley divisor="1.41421" />
      <site site="v48_centre" />
      <site site="v83_centre" />
      <pulley divisor="1.41421" />
      <site site="v48_centre" />
      <site site="v13_centre" />
      <pulley divisor="1.41421" />
      <site site="v48_centre" />
      <site site="v90_centre" />
      <pulley divisor="1.41421" />
      <site site="v48_centre" />
      <site site="v18_centre" />
    </spatial>
    <spatial name="v49_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v49_centre" />
      <site site="v48_centre" />
      <pulley divisor="1" />
      <site site="v49_centre" />
      <site site="v55_centre" />
      <pulley divisor="1" />
      <site site="v49_centre" />
      <site site="v13_centre" />
      <pulley divisor="1" />
      <site site="v49_centre" />
      <site site="v85_centre" />
      <pulley divisor="1.41421" />
      <site site="v49_centre" />
      <site site="v54_centre" />
      <pulley divisor="1.41421" />
      <site site="v49_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v49_centre" />
      <site site="v84_centre" />
      <pulley divisor="1.41421" />
      <site site="v49_centre" />
      <site site="v91_centre" />
      <pulley divisor="1.41421" />
      <site site="v49_centre" />
      <site site="v19_centre" />
    </spatial>
    <spatial name="v50_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v50_centre" />
      <site site="v51_centre" />
      <pulley divisor="1" />
      <site site="v50_centre" />
      <site site="v44_centre" />
      <pulley divisor="1" />
      <site site="v50_centre" />
      <site site="v56_centre" />
      <pulley divisor="1" />
      <site site="v50_centre" />
      <site site="v14_centre" />
      <pulley divisor="1" />
      <site site="v50_centre" />
      <site site="v86_centre" />
      <pulley divisor="1.41421" />
      <site site="v50_centre" />
      <site site="v57_centre" />
      <pulley divisor="1.41421" />
      <site site="v50_centre" />
      <site site="v45_centre" />
      <pulley divisor="1.41421" />
      <site site="v50_centre" />
      <site site="v87_centre" />
      <pulley divisor="1.41421" />
      <site site="v50_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v50_centre" />
      <site site="v8_centre" />
      <pulley divisor="1.41421" />
      <site site="v50_centre" />
      <site site="v92_centre" />
      <pulley divisor="1.41421" />
      <site site="v50_centre" />
      <site site="v80_centre" />
      <pulley divisor="1.41421" />
      <site site="v50_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="v51_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v51_centre" />
      <site site="v50_centre" />
      <pulley divisor="1" />
      <site site="v51_centre" />
      <site site="v52_centre" />
      <pulley divisor="1" />
      <site site="v51_centre" />
      <site site="v45_centre" />
      <pulley divisor="1" />
      <site site="v51_centre" />
      <site site="v57_centre" />
      <pulley divisor="1" />
      <site site="v51_centre" />
      <site site="v15_centre" />
      <pulley divisor="1" />
      <site site="v51_centre" />
      <site site="v87_centre" />
      <pulley divisor="1.41421" />
      <site site="v51_centre" />
      <site site="v44_centre" />
      <pulley divisor="1.41421" />
      <site site="v51_centre" />
      <site site="v58_centre" />
      <pulley divisor="1.41421" />
      <site site="v51_centre" />
      <site site="v56_centre" />
      <pulley divisor="1.41421" />
      <site site="v51_centre" />
      <site site="v46_centre" />
      <pulley divisor="1.41421" />
      <site site="v51_centre" />
      <site site="v14_centre" />
      <pulley divisor="1.41421" />
      <site site="v51_centre" />
      <site site="v88_centre" />
      <pulley divisor="1.41421" />
      <site site="v51_centre" />
      <site site="v86_centre" />
      <pulley divisor="1.41421" />
      <site site="v51_centre" />
      <site site="v16_centre" />
      <pulley divisor="1.41421" />
      <site site="v51_centre" />
      <site site="v9_centre" />
      <pulley divisor="1.41421" />
      <site site="v51_centre" />
      <site site="v93_centre" />
      <pulley divisor="1.41421" />
      <site site="v51_centre" />
      <site site="v81_centre" />
      <pulley divisor="1.41421" />
      <site site="v51_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="v52_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v52_centre" />
      <site site="v51_centre" />
      <pulley divisor="1" />
      <site site="v52_centre" />
      <site site="v53_centre" />
      <pulley divisor="1" />
      <site site="v52_centre" />
      <site site="v46_centre" />
      <pulley divisor="1" />
      <site site="v52_centre" />
      <site site="v58_centre" />
      <pulley divisor="1" />
      <site site="v52_centre" />
      <site site="v16_centre" />
      <pulley divisor="1" />
      <site site="v52_centre" />
      <site site="v88_centre" />
      <pulley divisor="1.41421" />
      <site site="v52_centre" />
      <site site="v45_centre" />
      <pulley divisor="1.41421" />
      <site site="v52_centre" />
      <site site="v59_centre" />
      <pulley divisor="1.41421" />
      <site site="v52_centre" />
      <site site="v57_centre" />
      <pulley divisor="1.41421" />
      <site site="v52_centre" />
      <site site="v47_centre" />
      <pulley divisor="1.41421" />
      <site site="v52_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v52_centre" />
      <site site="v89_centre" />
      <pulley divisor="1.41421" />
      <site site="v52_centre" />
      <site site="v87_centre" />
      <pulley divisor="1.41421" />
      <site site="v52_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v52_centre" />
      <site site="v10_centre" />
      <pulley divisor="1.41421" />
      <site site="v52_centre" />
      <site site="v94_centre" />
      <pulley divisor="1.41421" />
      <site site="v52_centre" />
      <site site="v82_centre" />
      <pulley divisor="1.41421" />
      <site site="v52_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="v53_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v53_centre" />
      <site site="v52_centre" />
      <pulley divisor="1" />
      <site site="v53_centre" />
      <site site="v54_centre" />
      <pulley divisor="1" />
      <site site="v53_centre" />
      <site site="v47_centre" />
      <pulley divisor="1" />
      <site site="v53_centre" />
      <site site="v59_centre" />
      <pulley divisor="1" />
      <site site="v53_centre" />
      <site site="v17_centre" />
      <pulley divisor="1" />
      <site site="v53_centre" />
      <site site="v89_centre" />
      <pulley divisor="1.41421" />
      <site site="v53_centre" />
      <site site="v46_centre" />
      <pulley divisor="1.41421" />
      <site site="v53_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v53_centre" />
      <site site="v58_centre" />
      <pulley divisor="1.41421" />
      <site site="v53_centre" />
      <site site="v48_centre" />
      <pulley divisor="1.41421" />
      <site site="v53_centre" />
      <site site="v16_centre" />
      <pulley divisor="1.41421" />
      <site site="v53_centre" />
      <site site="v90_centre" />
      <pulley divisor="1.41421" />
      <site site="v53_centre" />
      <site site="v88_centre" />
      <pulley divisor="1.41421" />
      <site site="v53_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v53_centre" />
      <site site="v11_centre" />
      <pulley divisor="1.41421" />
      <site site="v53_centre" />
      <site site="v95_centre" />
      <pulley divisor="1.41421" />
      <site site="v53_centre" />
      <site site="v83_centre" />
      <pulley divisor="1.41421" />
      <site site="v53_centre" />
      <site site="v23_centre" />
    </spatial>
    <spatial name="v54_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v54_centre" />
      <site site="v53_centre" />
      <pulley divisor="1" />
      <site site="v54_centre" />
      <site site="v55_centre" />
      <pulley divisor="1" />
      <site site="v54_centre" />
      <site site="v48_centre" />
      <pulley divisor="1" />
      <site site="v54_centre" />
      <site site="v60_centre" />
      <pulley divisor="1" />
      <site site="v54_centre" />
      <site site="v18_centre" />
      <pulley divisor="1" />
      <site site="v54_centre" />
      <site site="v90_centre" />
      <pulley divisor="1.41421" />
      <site site="v54_centre" />
      <site site="v47_centre" />
      <pulley divisor="1.41421" />
      <site site="v54_centre" />
      <site site="v61_centre" />
      <pulley divisor="1.41421" />
      <site site="v54_centre" />
      <site site="v59_centre" />
      <pulley divisor="1.41421" />
      <site site="v54_centre" />
      <site site="v49_centre" />
      <pulley divisor="1.41421" />
      <site site="v54_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v54_centre" />
      <site site="v91_centre" />
      <pulley divisor="1.41421" />
      <site site="v54_centre" />
      <site site="v89_centre" />
      <pulley divisor="1.41421" />
      <site site="v54_centre" />
      <site site="v19_centre" />
      <pulley divisor="1.41421" />
      <site site="v54_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v54_centre" />
      <site site="v96_centre" />
      <pulley divisor="1.41421" />
      <site site="v54_centre" />
      <site site="v84_centre" />
      <pulley divisor="1.41421" />
      <site site="v54_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="v55_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v55_centre" />
      <site site="v54_centre" />
      <pulley divisor="1" />
      <site site="v55_centre" />
      <site site="v49_centre" />
      <pulley divisor="1" />
      <site site="v55_centre" />
      <site site="v61_centre" />
      <pulley divisor="1" />
      <site site="v55_centre" />
      <site site="v19_centre" />
      <pulley divisor="1" />
      <site site="v55_centre" />
      <site site="v91_centre" />
      <pulley divisor="1.41421" />
      <site site="v55_centre" />
      <site site="v48_centre" />
      <pulley divisor="1.41421" />
      <site site="v55_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v55_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v55_centre" />
      <site site="v90_centre" />
      <pulley divisor="1.41421" />
      <site site="v55_centre" />
      <site site="v13_centre" />
      <pulley divisor="1.41421" />
      <site site="v55_centre" />
      <site site="v97_centre" />
      <pulley divisor="1.41421" />
      <site site="v55_centre" />
      <site site="v85_centre" />
      <pulley divisor="1.41421" />
      <site site="v55_centre" />
      <site site="v25_centre" />
    </spatial>
    <spatial name="v56_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v56_centre" />
      <site site="v57_centre" />
      <pulley divisor="1" />
      <site site="v56_centre" />
      <site site="v50_centre" />
      <pulley divisor="1" />
      <site site="v56_centre" />
      <site site="v62_centre" />
      <pulley divisor="1" />
      <site site="v56_centre" />
      <site site="v20_centre" />
      <pulley divisor="1" />
      <site site="v56_centre" />
      <site site="v92_centre" />
      <pulley divisor="1.41421" />
      <site site="v56_centre" />
      <site site="v63_centre" />
      <pulley divisor="1.41421" />
      <site site="v56_centre" />
      <site site="v51_centre" />
      <pulley divisor="1.41421" />
      <site site="v56_centre" />
      <site site="v93_centre" />
      <pulley divisor="1.41421" />
      <site site="v56_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v56_centre" />
      <site site="v14_centre" />
      <pulley divisor="1.41421" />
      <site site="v56_centre" />
      <site site="v98_centre" />
      <pulley divisor="1.41421" />
      <site site="v56_centre" />
      <site site="v86_centre" />
      <pulley divisor="1.41421" />
      <site site="v56_centre" />
      <site site="v26_centre" />
    </spatial>
    <spatial name="v57_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v57_centre" />
      <site site="v56_centre" />
      <pulley divisor="1" />
      <site site="v57_centre" />
      <site site="v58_centre" />
      <pulley divisor="1" />
      <site site="v57_centre" />
      <site site="v51_centre" />
      <pulley divisor="1" />
      <site site="v57_centre" />
      <site site="v63_centre" />
      <pulley divisor="1" />
      <site site="v57_centre" />
      <site site="v21_centre" />
      <pulley divisor="1" />
      <site site="v57_centre" />
      <site site="v93_centre" />
      <pulley divisor="1.41421" />
      <site site="v57_centre" />
      <site site="v50_centre" />
      <pulley divisor="1.41421" />
      <site site="v57_centre" />
      <site site="v64_centre" />
      <pulley divisor="1.41421" />
      <site site="v57_centre" />
      <site site="v62_centre" />
      <pulley divisor="1.41421" />
      <site site="v57_centre" />
      <site site="v52_centre" />
      <pulley divisor="1.41421" />
      <site site="v57_centre" />
      <site site="v20_centre" />
      <pulley divisor="1.41421" />
      <site site="v57_centre" />
      <site site="v94_centre" />
      <pulley divisor="1.41421" />
      <site site="v57_centre" />
      <site site="v92_centre" />
      <pulley divisor="1.41421" />
      <site site="v57_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v57_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v57_centre" />
      <site site="v99_centre" />
      <pulley divisor="1.41421" />
      <site site="v57_centre" />
      <site site="v87_centre" />
      <pulley divisor="1.41421" />
      <site site="v57_centre" />
      <site site="v27_centre" />
    </spatial>
    <spatial name="v58_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v58_centre" />
      <site site="v57_centre" />
      <pulley divisor="1" />
      <site site="v58_centre" />
      <site site="v59_centre" />
      <pulley divisor="1" />
      <site site="v58_centre" />
      <site site="v52_centre" />
      <pulley divisor="1" />
      <site site="v58_centre" />
      <site site="v64_centre" />
      <pulley divisor="1" />
      <site site="v58_centre" />
      <site site="v22_centre" />
      <pulley divisor="1" />
      <site site="v58_centre" />
      <site site="v94_centre" />
      <pulley divisor="1.41421" />
      <site site="v58_centre" />
      <site site="v51_centre" />
      <pulley divisor="1.41421" />
      <site site="v58_centre" />
      <site site="v65_centre" />
      <pulley divisor="1.41421" />
      <site site="v58_centre" />
      <site site="v63_centre" />
      <pulley divisor="1.41421" />
      <site site="v58_centre" />
      <site site="v53_centre" />
      <pulley divisor="1.41421" />
      <site site="v58_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v58_centre" />
      <site site="v95_centre" />
      <pulley divisor="1.41421" />
      <site site="v58_centre" />
      <site site="v93_centre" />
      <pulley divisor="1.41421" />
      <site site="v58_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v58_centre" />
      <site site="v16_centre" />
      <pulley divisor="1.41421" />
      <site site="v58_centre" />
      <site site="v100_centre" />
      <pulley divisor="1.41421" />
      <site site="v58_centre" />
      <site site="v88_centre" />
      <pulley divisor="1.41421" />
      <site site="v58_centre" />
      <site site="v28_centre" />
    </spatial>
    <spatial name="v59_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v59_centre" />
      <site site="v58_centre" />
      <pulley divisor="1" />
      <site site="v59_centre" />
      <site site="v60_centre" />
      <pulley divisor="1" />
      <site site="v59_centre" />
      <site site="v53_centre" />
      <pulley divisor="1" />
      <site site="v59_centre" />
      <site site="v65_centre" />
      <pulley divisor="1" />
      <site site="v59_centre" />
      <site site="v23_centre" />
      <pulley divisor="1" />
      <site site="v59_centre" />
      <site site="v95_centre" />
      <pulley divisor="1.41421" />
      <site site="v59_centre" />
      <site site="v52_centre" />
      <pulley divisor="1.41421" />
      <site site="v59_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v59_centre" />
      <site site="v64_centre" />
      <pulley divisor="1.41421" />
      <site site="v59_centre" />
      <site site="v54_centre" />
      <pulley divisor="1.41421" />
      <site site="v59_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v59_centre" />
      <site site="v96_centre" />
      <pulley divisor="1.41421" />
      <site site="v59_centre" />
      <site site="v94_centre" />
      <pulley divisor="1.41421" />
      <site site="v59_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v59_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v59_centre" />
      <site site="v101_centre" />
      <pulley divisor="1.41421" />
      <site site="v59_centre" />
      <site site="v89_centre" />
      <pulley divisor="1.41421" />
      <site site="v59_centre" />
      <site site="v29_centre" />
    </spatial>
    <spatial name="v60_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v60_centre" />
      <site site="v59_centre" />
      <pulley divisor="1" />
      <site site="v60_centre" />
      <site site="v61_centre" />
      <pulley divisor="1" />
      <site site="v60_centre" />
      <site site="v54_centre" />
      <pulley divisor="1" />
      <site site="v60_centre" />
      <site site="v66_centre" />
      <pulley divisor="1" />
      <site site="v60_centre" />
      <site site="v24_centre" />
      <pulley divisor="1" />
      <site site="v60_centre" />
      <site site="v96_centre" />
      <pulley divisor="1.41421" />
      <site site="v60_centre" />
      <site site="v53_centre" />
      <pulley divisor="1.41421" />
      <site site="v60_centre" />
      <site site="v67_centre" />
      <pulley divisor="1.41421" />
      <site site="v60_centre" />
      <site site="v65_centre" />
      <pulley divisor="1.41421" />
      <site site="v60_centre" />
      <site site="v55_centre" />
      <pulley divisor="1.41421" />
      <site site="v60_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v60_centre" />
      <site site="v97_centre" />
      <pulley divisor="1.41421" />
      <site site="v60_centre" />
      <site site="v95_centre" />
      <pulley divisor="1.41421" />
      <site site="v60_centre" />
      <site site="v25_centre" />
      <pulley divisor="1.41421" />
      <site site="v60_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v60_centre" />
      <site site="v102_centre" />
      <pulley divisor="1.41421" />
      <site site="v60_centre" />
      <site site="v90_centre" />
      <pulley divisor="1.41421" />
      <site site="v60_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="v61_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v61_centre" />
      <site site="v60_centre" />
      <pulley divisor="1" />
      <site site="v61_centre" />
      <site site="v55_centre" />
      <pulley divisor="1" />
      <site site="v61_centre" />
      <site site="v67_centre" />
      <pulley divisor="1" />
      <site site="v61_centre" />
      <site site="v25_centre" />
      <pulley divisor="1" />
      <site site="v61_centre" />
      <site site="v97_centre" />
      <pulley divisor="1.41421" />
      <site site="v61_centre" />
      <site site="v54_centre" />
      <pulley divisor="1.41421" />
      <site site="v61_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v61_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v61_centre" />
      <site site="v96_centre" />
      <pulley divisor="1.41421" />
      <site site="v61_centre" />
      <site site="v19_centre" />
      <pulley divisor="1.41421" />
      <site site="v61_centre" />
      <site site="v103_centre" />
      <pulley divisor="1.41421" />
      <site site="v61_centre" />
      <site site="v91_centre" />
      <pulley divisor="1.41421" />
      <site site="v61_centre" />
      <site site="v31_centre" />
    </spatial>
    <spatial name="v62_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v62_centre" />
      <site site="v63_centre" />
      <pulley divisor="1" />
      <site site="v62_centre" />
      <site site="v56_centre" />
      <pulley divisor="1" />
      <site site="v62_centre" />
      <site site="v68_centre" />
      <pulley divisor="1" />
      <site site="v62_centre" />
      <site site="v26_centre" />
      <pulley divisor="1" />
      <site site="v62_centre" />
      <site site="v98_centre" />
      <pulley divisor="1.41421" />
      <site site="v62_centre" />
      <site site="v69_centre" />
      <pulley divisor="1.41421" />
      <site site="v62_centre" />
      <site site="v57_centre" />
      <pulley divisor="1.41421" />
      <site site="v62_centre" />
      <site site="v99_centre" />
      <pulley divisor="1.41421" />
      <site site="v62_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v62_centre" />
      <site site="v20_centre" />
      <pulley divisor="1.41421" />
      <site site="v62_centre" />
      <site site="v104_centre" />
      <pulley divisor="1.41421" />
      <site site="v62_centre" />
      <site site="v92_centre" />
      <pulley divisor="1.41421" />
      <site site="v62_centre" />
      <site site="v32_centre" />
    </spatial>
    <spatial name="v63_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v63_centre" />
      <site site="v62_centre" />
      <pulley divisor="1" />
      <site site="v63_centre" />
      <site site="v64_centre" />
      <pulley divisor="1" />
      <site site="v63_centre" />
      <site site="v57_centre" />
      <pulley divisor="1" />
      <site site="v63_centre" />
      <site site="v69_centre" />
      <pulley divisor="1" />
      <site site="v63_centre" />
      <site site="v27_centre" />
      <pulley divisor="1" />
      <site site="v63_centre" />
      <site site="v99_centre" />
      <pulley divisor="1.41421" />
      <site site="v63_centre" />
      <site site="v56_centre" />
      <pulley divisor="1.41421" />
      <site site="v63_centre" />
      <site site="v70_centre" />
      <pulley divisor="1.41421" />
      <site site="v63_centre" />
      <site site="v68_centre" />
      <pulley divisor="1.41421" />
      <site site="v63_centre" />
      <site site="v58_centre" />
      <pulley divisor="1.41421" />
      <site site="v63_centre" />
      <site site="v26_centre" />
      <pulley divisor="1.41421" />
      <site site="v63_centre" />
      <site site="v100_centre" />
      <pulley divisor="1.41421" />
      <site site="v63_centre" />
      <site site="v98_centre" />
      <pulley divisor="1.41421" />
      <site site="v63_centre" />
      <site site="v28_centre" />
      <pulley divisor="1.41421" />
      <site site="v63_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v63_centre" />
      <site site="v105_centre" />
      <pulley divisor="1.41421" />
      <site site="v63_centre" />
      <site site="v93_centre" />
      <pulley divisor="1.41421" />
      <site site="v63_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="v64_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v64_centre" />
      <site site="v63_centre" />
      <pulley divisor="1" />
      <site site="v64_centre" />
      <site site="v65_centre" />
      <pulley divisor="1" />
      <site site="v64_centre" />
      <site site="v58_centre" />
      <pulley divisor="1" />
      <site site="v64_centre" />
      <site site="v70_centre" />
      <pulley divisor="1" />
      <site site="v64_centre" />
      <site site="v28_centre" />
      <pulley divisor="1" />
      <site site="v64_centre" />
      <site site="v100_centre" />
      <pulley divisor="1.41421" />
      <site site="v64_centre" />
      <site site="v57_centre" />
      <pulley divisor="1.41421" />
      <site site="v64_centre" />
      <site site="v71_centre" />
      <pulley divisor="1.41421" />
      <site site="v64_centre" />
      <site site="v69_centre" />
      <pulley divisor="1.41421" />
      <site site="v64_centre" />
      <site site="v59_centre" />
      <pulley divisor="1.41421" />
      <site site="v64_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v64_centre" />
      <site site="v101_centre" />
      <pulley divisor="1.41421" />
      <site site="v64_centre" />
      <site site="v99_centre" />
      <pulley divisor="1.41421" />
      <site site="v64_centre" />
      <site site="v29_centre" />
      <pulley divisor="1.41421" />
      <site site="v64_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v64_centre" />
      <site site="v106_centre" />
      <pulley divisor="1.41421" />
      <site site="v64_centre" />
      <site site="v94_centre" />
      <pulley divisor="1.41421" />
      <site site="v64_centre" />
      <site site="v34_centre" />
    </spatial>
    <spatial name="v65_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v65_centre" />
      <site site="v64_centre" />
      <pulley divisor="1" />
      <site site="v65_centre" />
      <site site="v66_centre" />
      <pulley divisor="1" />
      <site site="v65_centre" />
      <site site="v59_centre" />
      <pulley divisor="1" />
      <site site="v65_centre" />
      <site site="v71_centre" />
      <pulley divisor="1" />
      <site site="v65_centre" />
      <site site="v29_centre" />
      <pulley divisor="1" />
      <site site="v65_centre" />
      <site site="v101_centre" />
      <pulley divisor="1.41421" />
      <site site="v65_centre" />
      <site site="v58_centre" />
      <pulley divisor="1.41421" />
      <site site="v65_centre" />
      <site site="v72_centre" />
      <pulley divisor="1.41421" />
      <site site="v65_centre" />
      <site site="v70_centre" />
      <pulley divisor="1.41421" />
      <site site="v65_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v65_centre" />
      <site site="v28_centre" />
      <pulley divisor="1.41421" />
      <site site="v65_centre" />
      <site site="v102_centre" />
      <pulley divisor="1.41421" />
      <site site="v65_centre" />
      <site site="v100_centre" />
      <pulley divisor="1.41421" />
      <site site="v65_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v65_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v65_centre" />
      <site site="v107_centre" />
      <pulley divisor="1.41421" />
      <site site="v65_centre" />
      <site site="v95_centre" />
      <pulley divisor="1.41421" />
      <site site="v65_centre" />
      <site site="v35_centre" />
    </spatial>
    <spatial name="v66_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v66_centre" />
      <site site="v65_centre" />
      <pulley divisor="1" />
      <site site="v66_centre" />
      <site site="v67_centre" />
      <pulley divisor="1" />
      <site site="v66_centre" />
      <site site="v60_centre" />
      <pulley divisor="1" />
      <site site="v66_centre" />
      <site site="v72_centre" />
      <pulley divisor="1" />
      <site site="v66_centre" />
      <site site="v30_centre" />
      <pulley divisor="1" />
      <site site="v66_centre" />
      <site site="v102_centre" />
      <pulley divisor="1.41421" />
      <site site="v66_centre" />
      <site site="v59_centre" />
      <pulley divisor="1.41421" />
      <site site="v66_centre" />
      <site site="v73_centre" />
      <pulley divisor="1.41421" />
      <site site="v66_centre" />
      <site site="v71_centre" />
      <pulley divisor="1.41421" />
      <site site="v66_centre" />
      <site site="v61_centre" />
      <pulley divisor="1.41421" />
      <site site="v66_centre" />
      <site site="v29_centre" />
      <pulley divisor="1.41421" />
      <site site="v66_centre" />
      <site site="v103_centre" />
      <pulley divisor="1.41421" />
      <site site="v66_centre" />
      <site site="v101_centre" />
      <pulley divisor="1.41421" />
      <site site="v66_centre" />
      <site site="v31_centre" />
      <pulley divisor="1.41421" />
      <site site="v66_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v66_centre" />
      <site site="v108_centre" />
      <pulley divisor="1.41421" />
      <site site="v66_centre" />
      <site site="v96_centre" />
      <pulley divisor="1.41421" />
      <site site="v66_centre" />
      <site site="v36_centre" />
    </spatial>
    <spatial name="v67_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v67_centre" />
      <site site="v66_centre" />
      <pulley divisor="1" />
      <site site="v67_centre" />
      <site site="v61_centre" />
      <pulley divisor="1" />
      <site site="v67_centre" />
      <site site="v73_centre" />
      <pulley divisor="1" />
      <site site="v67_centre" />
      <site site="v31_centre" />
      <pulley divisor="1" />
      <site site="v67_centre" />
      <site site="v103_centre" />
      <pulley divisor="1.41421" />
      <site site="v67_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v67_centre" />
      <site site="v72_centre" />
      <pulley divisor="1.41421" />
      <site site="v67_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v67_centre" />
      <site site="v102_centre" />
      <pulley divisor="1.41421" />
      <site site="v67_centre" />
      <site site="v25_centre" />
      <pulley divisor="1.41421" />
      <site site="v67_centre" />
      <site site="v109_centre" />
      <pulley divisor="1.41421" />
      <site site="v67_centre" />
      <site site="v97_centre" />
      <pulley divisor="1.41421" />
      <site site="v67_centre" />
      <site site="v37_centre" />
    </spatial>
    <spatial name="v68_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v68_centre" />
      <site site="v69_centre" />
      <pulley divisor="1" />
      <site site="v68_centre" />
      <site site="v62_centre" />
      <pulley divisor="1" />
      <site site="v68_centre" />
      <site site="v74_centre" />
      <pulley divisor="1" />
      <site site="v68_centre" />
      <site site="v32_centre" />
      <pulley divisor="1" />
      <site site="v68_centre" />
      <site site="v104_centre" />
      <pulley divisor="1.41421" />
      <site site="v68_centre" />
      <site site="v75_centre" />
      <pulley divisor="1.41421" />
      <site site="v68_centre" />
      <site site="v63_centre" />
      <pulley divisor="1.41421" />
      <site site="v68_centre" />
      <site site="v105_centre" />
      <pulley divisor="1.41421" />
      <site site="v68_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v68_centre" />
      <site site="v26_centre" />
      <pulley divisor="1.41421" />
      <site site="v68_centre" />
      <site site="v110_centre" />
      <pulley divisor="1.41421" />
      <site site="v68_centre" />
      <site site="v98_centre" />
      <pulley divisor="1.41421" />
      <site site="v68_centre" />
      <site site="v38_centre" />
    </spatial>
    <spatial name="v69_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v69_centre" />
      <site site="v68_centre" />
      <pulley divisor="1" />
      <site site="v69_centre" />
      <site site="v70_centre" />
      <pulley divisor="1" />
      <site site="v69_centre" />
      <site site="v63_centre" />
      <pulley divisor="1" />
      <site site="v69_centre" />
      <site site="v75_centre" />
      <pulley divisor="1" />
      <site site="v69_centre" />
      <site site="v33_centre" />
      <pulley divisor="1" />
      <site site="v69_centre" />
      <site site="v105_centre" />
      <pulley divisor="1.41421" />
      <site site="v69_centre" />
      <site site="v62_centre" />
      <pulley divisor="1.41421" />
      <site site="v69_centre" />
      <site site="v76_centre" />
      <pulley divisor="1.41421" />
      <site site="v69_centre" />
      <site site="v74_centre" />
      <pulley divisor="1.41421" />
      <site site="v69_centre" />
      <site site="v64_centre" />
      <pulley divisor="1.41421" />
      <site site="v69_centre" />
      <site site="v32_centre" />
      <pulley divisor="1.41421" />
      <site site="v69_centre" />
      <site site="v106_centre" />
      <pulley divisor="1.41421" />
      <site site="v69_centre" />
      <site site="v104_centre" />
      <pulley divisor="1.41421" />
      <site site="v69_centre" />
      <site site="v34_centre" />
      <pulley divisor="1.41421" />
      <site site="v69_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v69_centre" />
      <site site="v111_centre" />
      <pulley divisor="1.41421" />
      <site site="v69_centre" />
      <site site="v99_centre" />
      <pulley divisor="1.41421" />
      <site site="v69_centre" />
      <site site="v39_centre" />
    </spatial>
    <spatial name="v70_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v70_centre" />
      <site site="v69_centre" />
      <pulley divisor="1" />
      <site site="v70_centre" />
      <site site="v71_centre" />
      <pulley divisor="1" />
      <site site="v70_centre" />
      <site site="v64_centre" />
      <pulley divisor="1" />
      <site site="v70_centre" />
      <site site="v76_centre" />
      <pulley divisor="1" />
      <site site="v70_centre" />
      <site site="v34_centre" />
      <pulley divisor="1" />
      <site site="v70_centre" />
      <site site="v106_centre" />
      <pulley divisor="1.41421" />
      <site site="v70_centre" />
      <site site="v63_centre" />
      <pulley divisor="1.41421" />
      <site site="v70_centre" />
      <site site="v77_centre" />
      <pulley divisor="1.41421" />
      <site site="v70_centre" />
      <site site="v75_centre" />
      <pulley divisor="1.41421" />
      <site site="v70_centre" />
      <site site="v65_centre" />
      <pulley divisor="1.41421" />
      <site site="v70_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v70_centre" />
      <site site="v107_centre" />
      <pulley divisor="1.41421" />
      <site site="v70_centre" />
      <site site="v105_centre" />
      <pulley divisor="1.41421" />
      <site site="v70_centre" />
      <site site="v35_centre" />
      <pulley divisor="1.41421" />
      <site site="v70_centre" />
      <site site="v28_centre" />
      <pulley divisor="1.41421" />
      <site site="v70_centre" />
      <site site="v112_centre" />
      <pulley divisor="1.41421" />
      <site site="v70_centre" />
      <site site="v100_centre" />
      <pulley divisor="1.41421" />
      <site site="v70_centre" />
      <site site="v40_centre" />
    </spatial>
    <spatial name="v71_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v71_centre" />
      <site site="v70_centre" />
      <pulley divisor="1" />
      <site site="v71_centre" />
      <site site="v72_centre" />
      <pulley divisor="1" />
      <site site="v71_centre" />
      <site site="v65_centre" />
      <pulley divisor="1" />
      <site site="v71_centre" />
      <site site="v77_centre" />
      <pulley divisor="1" />
      <site site="v71_centre" />
      <site site="v35_centre" />
      <pulley divisor="1" />
      <site site="v71_centre" />
      <site site="v107_centre" />
      <pulley divisor="1.41421" />
      <site site="v71_centre" />
      <site site="v64_centre" />
      <pulley divisor="1.41421" />
      <site site="v71_centre" />
      <site site="v78_centre" />
      <pulley divisor="1.41421" />
      <site site="v71_centre" />
      <site site="v76_centre" />
      <pulley divisor="1.41421" />
      <site site="v71_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v71_centre" />
      <site site="v34_centre" />
      <pulley divisor="1.41421" />
      <site site="v71_centre" />
      <site site="v108_centre" />
      <pulley divisor="1.41421" />
      <site site="v71_centre" />
      <site site="v106_centre" />
      <pulley divisor="1.41421" />
      <site site="v71_centre" />
      <site site="v36_centre" />
      <pulley divisor="1.41421" />
      <site site="v71_centre" />
      <site site="v29_centre" />
      <pulley divisor="1.41421" />
      <site site="v71_centre" />
      <site site="v113_centre" />
      <pulley divisor="1.41421" />
      <site site="v71_centre" />
      <site site="v101_centre" />
      <pulley divisor="1.41421" />
      <site site="v71_centre" />
      <site site="v41_centre" />
    </spatial>
    <spatial name="v72_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v72_centre" />
      <site site="v71_centre" />
      <pulley divisor="1" />
      <site site="v72_centre" />
      <site site="v73_centre" />
      <pulley divisor="1" />
      <site site="v72_centre" />
      <site site="v66_centre" />
      <pulley divisor="1" />
      <site site="v72_centre" />
      <site site="v78_centre" />
      <pulley divisor="1" />
      <site site="v72_centre" />
      <site site="v36_centre" />
      <pulley divisor="1" />
      <site site="v72_centre" />
      <site site="v108_centre" />
      <pulley divisor="1.41421" />
      <site site="v72_centre" />
      <site site="v65_centre" />
      <pulley divisor="1.41421" />
      <site site="v72_centre" />
      <site site="v79_centre" />
      <pulley divisor="1.41421" />
      <site site="v72_centre" />
      <site site="v77_centre" />
      <pulley divisor="1.41421" />
      <site site="v72_centre" />
      <site site="v67_centre" />
      <pulley divisor="1.41421" />
      <site site="v72_centre" />
      <site site="v35_centre" />
      <pulley divisor="1.41421" />
      <site site="v72_centre" />
      <site site="v109_centre" />
      <pulley divisor="1.41421" />
      <site site="v72_centre" />
      <site site="v107_centre" />
      <pulley divisor="1.41421" />
      <site site="v72_centre" />
      <site site="v37_centre" />
      <pulley divisor="1.41421" />
      <site site="v72_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v72_centre" />
      <site site="v114_centre" />
      <pulley divisor="1.41421" />
      <site site="v72_centre" />
      <site site="v102_centre" />
      <pulley divisor="1.41421" />
      <site site="v72_centre" />
      <site site="v42_centre" />
    </spatial>
    <spatial name="v73_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v73_centre" />
      <site site="v72_centre" />
      <pulley divisor="1" />
      <site site="v73_centre" />
      <site site="v67_centre" />
      <pulley divisor="1" />
      <site site="v73_centre" />
      <site site="v79_centre" />
      <pulley divisor="1" />
      <site site="v73_centre" />
      <site site="v37_centre" />
      <pulley divisor="1" />
      <site site="v73_centre" />
      <site site="v109_centre" />
      <pulley divisor="1.41421" />
      <site site="v73_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v73_centre" />
      <site site="v78_centre" />
      <pulley divisor="1.41421" />
      <site site="v73_centre" />
      <site site="v36_centre" />
      <pulley divisor="1.41421" />
      <site site="v73_centre" />
      <site site="v108_centre" />
      <pulley divisor="1.41421" />
      <site site="v73_centre" />
      <site site="v31_centre" />
      <pulley divisor="1.41421" />
      <site site="v73_centre" />
      <site site="v115_centre" />
      <pulley divisor="1.41421" />
      <site site="v73_centre" />
      <site site="v103_centre" />
      <pulley divisor="1.41421" />
      <site site="v73_centre" />
      <site site="v43_centre" />
    </spatial>
    <spatial name="v74_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v74_centre" />
      <site site="v75_centre" />
      <pulley divisor="1" />
      <site site="v74_centre" />
      <site site="v68_centre" />
      <pulley divisor="1" />
      <site site="v74_centre" />
      <site site="v38_centre" />
      <pulley divisor="1" />
      <site site="v74_centre" />
      <site site="v110_centre" />
      <pulley divisor="1.41421" />
      <site site="v74_centre" />
      <site site="v69_centre" />
      <pulley divisor="1.41421" />
      <site site="v74_centre" />
      <site site="v111_centre" />
      <pulley divisor="1.41421" />
      <site site="v74_centre" />
      <site site="v39_centre" />
      <pulley divisor="1.41421" />
      <site site="v74_centre" />
      <site site="v32_centre" />
      <pulley divisor="1.41421" />
      <site site="v74_centre" />
      <site site="v104_centre" />
    </spatial>
    <spatial name="v75_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v75_centre" />
      <site site="v74_centre" />
      <pulley divisor="1" />
      <site site="v75_centre" />
      <site site="v76_centre" />
      <pulley divisor="1" />
      <site site="v75_centre" />
      <site site="v69_centre" />
      <pulley divisor="1" />
      <site site="v75_centre" />
      <site site="v39_centre" />
      <pulley divisor="1" />
      <site site="v75_centre" />
      <site site="v111_centre" />
      <pulley divisor="1.41421" />
      <site site="v75_centre" />
      <site site="v68_centre" />
      <pulley divisor="1.41421" />
      <site site="v75_centre" />
      <site site="v70_centre" />
      <pulley divisor="1.41421" />
      <site site="v75_centre" />
      <site site="v38_centre" />
      <pulley divisor="1.41421" />
      <site site="v75_centre" />
      <site site="v112_centre" />
      <pulley divisor="1.41421" />
      <site site="v75_centre" />
      <site site="v110_centre" />
      <pulley divisor="1.41421" />
      <site site="v75_centre" />
      <site site="v40_centre" />
      <pulley divisor="1.41421" />
      <site site="v75_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v75_centre" />
      <site site="v105_centre" />
    </spatial>
    <spatial name="v76_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v76_centre" />
      <site site="v75_centre" />
      <pulley divisor="1" />
      <site site="v76_centre" />
      <site site="v77_centre" />
      <pulley divisor="1" />
      <site site="v76_centre" />
      <site site="v70_centre" />
      <pulley divisor="1" />
      <site site="v76_centre" />
      <site site="v40_centre" />
      <pulley divisor="1" />
      <site site="v76_centre" />
      <site site="v112_centre" />
      <pulley divisor="1.41421" />
      <site site="v76_centre" />
      <site site="v69_centre" />
      <pulley divisor="1.41421" />
      <site site="v76_centre" />
      <site site="v71_centre" />
      <pulley divisor="1.41421" />
      <site site="v76_centre" />
      <site site="v39_centre" />
      <pulley divisor="1.41421" />
      <site site="v76_centre" />
      <site site="v113_centre" />
      <pulley divisor="1.41421" />
      <site site="v76_centre" />
      <site site="v111_centre" />
      <pulley divisor="1.41421" />
      <site site="v76_centre" />
      <site site="v41_centre" />
      <pulley divisor="1.41421" />
      <site site="v76_centre" />
      <site site="v34_centre" />
      <pulley divisor="1.41421" />
      <site site="v76_centre" />
      <site site="v106_centre" />
    </spatial>
    <spatial name="v77_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v77_centre" />
      <site site="v76_centre" />
      <pulley divisor="1" />
      <site site="v77_centre" />
      <site site="v78_centre" />
      <pulley divisor="1" />
      <site site="v77_centre" />
      <site site="v71_centre" />
      <pulley divisor="1" />
      <site site="v77_centre" />
      <site site="v41_centre" />
      <pulley divisor="1" />
      <site site="v77_centre" />
      <site site="v113_centre" />
      <pulley divisor="1.41421" />
      <site site="v77_centre" />
      <site site="v70_centre" />
      <pulley divisor="1.41421" />
      <site site="v77_centre" />
      <site site="v72_centre" />
      <pulley divisor="1.41421" />
      <site site="v77_centre" />
      <site site="v40_centre" />
      <pulley divisor="1.41421" />
      <site site="v77_centre" />
      <site site="v114_centre" />
      <pulley divisor="1.41421" />
      <site site="v77_centre" />
      <site site="v112_centre" />
      <pulley divisor="1.41421" />
      <site site="v77_centre" />
      <site site="v42_centre" />
      <pulley divisor="1.41421" />
      <site site="v77_centre" />
      <site site="v35_centre" />
      <pulley divisor="1.41421" />
      <site site="v77_centre" />
      <site site="v107_centre" />
    </spatial>
    <spatial name="v78_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v78_centre" />
      <site site="v77_centre" />
      <pulley divisor="1" />
      <site site="v78_centre" />
      <site site="v79_centre" />
      <pulley divisor="1" />
      <site site="v78_centre" />
      <site site="v72_centre" />
      <pulley divisor="1" />
      <site site="v78_centre" />
      <site site="v42_centre" />
      <pulley divisor="1" />
      <site site="v78_centre" />
      <site site="v114_centre" />
      <pulley divisor="1.41421" />
      <site site="v78_centre" />
      <site site="v71_centre" />
      <pulley divisor="1.41421" />
      <site site="v78_centre" />
      <site site="v73_centre" />
      <pulley divisor="1.41421" />
      <site site="v78_centre" />
      <site site="v41_centre" />
      <pulley divisor="1.41421" />
      <site site="v78_centre" />
      <site site="v115_centre" />
      <pulley divisor="1.41421" />
      <site site="v78_centre" />
      <site site="v113_centre" />
      <pulley divisor="1.41421" />
      <site site="v78_centre" />
      <site site="v43_centre" />
      <pulley divisor="1.41421" />
      <site site="v78_centre" />
      <site site="v36_centre" />
      <pulley divisor="1.41421" />
      <site site="v78_centre" />
      <site site="v108_centre" />
    </spatial>
    <spatial name="v79_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v79_centre" />
      <site site="v78_centre" />
      <pulley divisor="1" />
      <site site="v79_centre" />
      <site site="v73_centre" />
      <pulley divisor="1" />
      <site site="v79_centre" />
      <site site="v43_centre" />
      <pulley divisor="1" />
      <site site="v79_centre" />
      <site site="v115_centre" />
      <pulley divisor="1.41421" />
      <site site="v79_centre" />
      <site site="v72_centre" />
      <pulley divisor="1.41421" />
      <site site="v79_centre" />
      <site site="v42_centre" />
      <pulley divisor="1.41421" />
      <site site="v79_centre" />
      <site site="v114_centre" />
      <pulley divisor="1.41421" />
      <site site="v79_centre" />
      <site site="v37_centre" />
      <pulley divisor="1.41421" />
      <site site="v79_centre" />
      <site site="v109_centre" />
    </spatial>
    <spatial name="v80_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v80_centre" />
      <site site="v81_centre" />
      <pulley divisor="1" />
      <site site="v80_centre" />
      <site site="v86_centre" />
      <pulley divisor="1" />
      <site site="v80_centre" />
      <site site="v44_centre" />
      <pulley divisor="1.41421" />
      <site site="v80_centre" />
      <site site="v87_centre" />
      <pulley divisor="1.41421" />
      <site site="v80_centre" />
      <site site="v45_centre" />
      <pulley divisor="1.41421" />
      <site site="v80_centre" />
      <site site="v50_centre" />
    </spatial>
    <spatial name="v81_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v81_centre" />
      <site site="v80_centre" />
      <pulley divisor="1" />
      <site site="v81_centre" />
      <site site="v82_centre" />
      <pulley divisor="1" />
      <site site="v81_centre" />
      <site site="v87_centre" />
      <pulley divisor="1" />
      <site site="v81_centre" />
      <site site="v45_centre" />
      <pulley divisor="1.41421" />
      <site site="v81_centre" />
      <site site="v88_centre" />
      <pulley divisor="1.41421" />
      <site site="v81_centre" />
      <site site="v86_centre" />
      <pulley divisor="1.41421" />
      <site site="v81_centre" />
      <site site="v44_centre" />
      <pulley divisor="1.41421" />
      <site site="v81_centre" />
      <site site="v46_centre" />
      <pulley divisor="1.41421" />
      <site site="v81_centre" />
      <site site="v51_centre" />
    </spatial>
    <spatial name="v82_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v82_centre" />
      <site site="v81_centre" />
      <pulley divisor="1" />
      <site site="v82_centre" />
      <site site="v83_centre" />
      <pulley divisor="1" />
      <site site="v82_centre" />
      <site site="v88_centre" />
      <pulley divisor="1" />
      <site site="v82_centre" />
      <site site="v46_centre" />
      <pulley divisor="1.41421" />
      <site site="v82_centre" />
      <site site="v89_centre" />
      <pulley divisor="1.41421" />
      <site site="v82_centre" />
      <site site="v87_centre" />
      <pulley divisor="1.41421" />
      <site site="v82_centre" />
      <site site="v45_centre" />
      <pulley divisor="1.41421" />
      <site site="v82_centre" />
      <site site="v47_centre" />
      <pulley divisor="1.41421" />
      <site site="v82_centre" />
      <site site="v52_centre" />
    </spatial>
    <spatial name="v83_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v83_centre" />
      <site site="v82_centre" />
      <pulley divisor="1" />
      <site site="v83_centre" />
      <site site="v84_centre" />
      <pulley divisor="1" />
      <site site="v83_centre" />
      <site site="v89_centre" />
      <pulley divisor="1" />
      <site site="v83_centre" />
      <site site="v47_centre" />
      <pulley divisor="1.41421" />
      <site site="v83_centre" />
      <site site="v90_centre" />
      <pulley divisor="1.41421" />
      <site site="v83_centre" />
      <site site="v88_centre" />
      <pulley divisor="1.41421" />
      <site site="v83_centre" />
      <site site="v46_centre" />
      <pulley divisor="1.41421" />
      <site site="v83_centre" />
      <site site="v48_centre" />
      <pulley divisor="1.41421" />
      <site site="v83_centre" />
      <site site="v53_centre" />
    </spatial>
    <spatial name="v84_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v84_centre" />
      <site site="v83_centre" />
      <pulley divisor="1" />
      <site site="v84_centre" />
      <site site="v85_centre" />
      <pulley divisor="1" />
      <site site="v84_centre" />
      <site site="v90_centre" />
      <pulley divisor="1" />
      <site site="v84_centre" />
      <site site="v48_centre" />
      <pulley divisor="1.41421" />
      <site site="v84_centre" />
      <site site="v91_centre" />
      <pulley divisor="1.41421" />
      <site site="v84_centre" />
      <site site="v89_centre" />
      <pulley divisor="1.41421" />
      <site site="v84_centre" />
      <site site="v47_centre" />
      <pulley divisor="1.41421" />
      <site site="v84_centre" />
      <site site="v49_centre" />
      <pulley divisor="1.41421" />
      <site site="v84_centre" />
      <site site="v54_centre" />
    </spatial>
    <spatial name="v85_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v85_centre" />
      <site site="v84_centre" />
      <pulley divisor="1" />
      <site site="v85_centre" />
      <site site="v91_centre" />
      <pulley divisor="1" />
      <site site="v85_centre" />
      <site site="v49_centre" />
      <pulley divisor="1.41421" />
      <site site="v85_centre" />
      <site site="v90_centre" />
      <pulley divisor="1.41421" />
      <site site="v85_centre" />
      <site site="v48_centre" />
      <pulley divisor="1.41421" />
      <site site="v85_centre" />
      <site site="v55_centre" />
    </spatial>
    <spatial name="v86_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v86_centre" />
      <site site="v87_centre" />
      <pulley divisor="1" />
      <site site="v86_centre" />
      <site site="v80_centre" />
      <pulley divisor="1" />
      <site site="v86_centre" />
      <site site="v92_centre" />
      <pulley divisor="1" />
      <site site="v86_centre" />
      <site site="v50_centre" />
      <pulley divisor="1.41421" />
      <site site="v86_centre" />
      <site site="v93_centre" />
      <pulley divisor="1.41421" />
      <site site="v86_centre" />
      <site site="v81_centre" />
      <pulley divisor="1.41421" />
      <site site="v86_centre" />
      <site site="v51_centre" />
      <pulley divisor="1.41421" />
      <site site="v86_centre" />
      <site site="v44_centre" />
      <pulley divisor="1.41421" />
      <site site="v86_centre" />
      <site site="v56_centre" />
    </spatial>
    <spatial name="v87_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v87_centre" />
      <site site="v86_centre" />
      <pulley divisor="1" />
      <site site="v87_centre" />
      <site site="v88_centre" />
      <pulley divisor="1" />
      <site site="v87_centre" />
      <site site="v81_centre" />
      <pulley divisor="1" />
      <site site="v87_centre" />
      <site site="v93_centre" />
      <pulley divisor="1" />
      <site site="v87_centre" />
      <site site="v51_centre" />
      <pulley divisor="1.41421" />
      <site site="v87_centre" />
      <site site="v80_centre" />
      <pulley divisor="1.41421" />
      <site site="v87_centre" />
      <site site="v94_centre" />
      <pulley divisor="1.41421" />
      <site site="v87_centre" />
      <site site="v92_centre" />
      <pulley divisor="1.41421" />
      <site site="v87_centre" />
      <site site="v82_centre" />
      <pulley divisor="1.41421" />
      <site site="v87_centre" />
      <site site="v50_centre" />
      <pulley divisor="1.41421" />
      <site site="v87_centre" />
      <site site="v52_centre" />
      <pulley divisor="1.41421" />
      <site site="v87_centre" />
      <site site="v45_centre" />
      <pulley divisor="1.41421" />
      <site site="v87_centre" />
      <site site="v57_centre" />
    </spatial>
    <spatial name="v88_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v88_centre" />
      <site site="v87_centre" />
      <pulley divisor="1" />
      <site site="v88_centre" />
      <site site="v89_centre" />
      <pulley divisor="1" />
      <site site="v88_centre" />
      <site site="v82_centre" />
      <pulley divisor="1" />
      <site site="v88_centre" />
      <site site="v94_centre" />
      <pulley divisor="1" />
      <site site="v88_centre" />
      <site site="v52_centre" />
      <pulley divisor="1.41421" />
      <site site="v88_centre" />
      <site site="v81_centre" />
      <pulley divisor="1.41421" />
      <site site="v88_centre" />
      <site site="v95_centre" />
      <pulley divisor="1.41421" />
      <site site="v88_centre" />
      <site site="v93_centre" />
      <pulley divisor="1.41421" />
      <site site="v88_centre" />
      <site site="v83_centre" />
      <pulley divisor="1.41421" />
      <site site="v88_centre" />
      <site site="v51_centre" />
      <pulley divisor="1.41421" />
      <site site="v88_centre" />
      <site site="v53_centre" />
      <pulley divisor="1.41421" />
      <site site="v88_centre" />
      <site site="v46_centre" />
      <pulley divisor="1.41421" />
      <site site="v88_centre" />
      <site site="v58_centre" />
    </spatial>
    <spatial name="v89_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v89_centre" />
      <site site="v88_centre" />
      <pulley divisor="1" />
      <site site="v89_centre" />
      <site site="v90_centre" />
      <pulley divisor="1" />
      <site site="v89_centre" />
      <site site="v83_centre" />
      <pulley divisor="1" />
      <site site="v89_centre" />
      <site site="v95_centre" />
      <pulley divisor="1" />
      <site site="v89_centre" />
      <site site="v53_centre" />
      <pulley divisor="1.41421" />
      <site site="v89_centre" />
      <site site="v82_centre" />
      <pulley divisor="1.41421" />
      <site site="v89_centre" />
      <site site="v96_centre" />
      <pulley divisor="1.41421" />
      <site site="v89_centre" />
      <site site="v94_centre" />
      <pulley divisor="1.41421" />
      <site site="v89_centre" />
      <site site="v84_centre" />
      <pulley divisor="1.41421" />
      <site site="v89_centre" />
      <site site="v52_centre" />
      <pulley divisor="1.41421" />
      <site site="v89_centre" />
      <site site="v54_centre" />
      <pulley divisor="1.41421" />
      <site site="v89_centre" />
      <site site="v47_centre" />
      <pulley divisor="1.41421" />
      <site site="v89_centre" />
      <site site="v59_centre" />
    </spatial>
    <spatial name="v90_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v90_centre" />
      <site site="v89_centre" />
      <pulley divisor="1" />
      <site site="v90_centre" />
      <site site="v91_centre" />
      <pulley divisor="1" />
      <site site="v90_centre" />
      <site site="v84_centre" />
      <pulley divisor="1" />
      <site site="v90_centre" />
      <site site="v96_centre" />
      <pulley divisor="1" />
      <site site="v90_centre" />
      <site site="v54_centre" />
      <pulley divisor="1.41421" />
      <site site="v90_centre" />
      <site site="v83_centre" />
      <pulley divisor="1.41421" />
      <site site="v90_centre" />
      <site site="v97_centre" />
      <pulley divisor="1.41421" />
      <site site="v90_centre" />
      <site site="v95_centre" />
      <pulley divisor="1.41421" />
      <site site="v90_centre" />
      <site site="v85_centre" />
      <pulley divisor="1.41421" />
      <site site="v90_centre" />
      <site site="v53_centre" />
      <pulley divisor="1.41421" />
      <site site="v90_centre" />
      <site site="v55_centre" />
      <pulley divisor="1.41421" />
      <site site="v90_centre" />
      <site site="v48_centre" />
      <pulley divisor="1.41421" />
      <site site="v90_centre" />
      <site site="v60_centre" />
    </spatial>
    <spatial name="v91_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v91_centre" />
      <site site="v90_centre" />
      <pulley divisor="1" />
      <site site="v91_centre" />
      <site site="v85_centre" />
      <pulley divisor="1" />
      <site site="v91_centre" />
      <site site="v97_centre" />
      <pulley divisor="1" />
      <site site="v91_centre" />
      <site site="v55_centre" />
      <pulley divisor="1.41421" />
      <site site="v91_centre" />
      <site site="v84_centre" />
      <pulley divisor="1.41421" />
      <site site="v91_centre" />
      <site site="v96_centre" />
      <pulley divisor="1.41421" />
      <site site="v91_centre" />
      <site site="v54_centre" />
      <pulley divisor="1.41421" />
      <site site="v91_centre" />
      <site site="v49_centre" />
      <pulley divisor="1.41421" />
      <site site="v91_centre" />
      <site site="v61_centre" />
    </spatial>
    <spatial name="v92_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v92_centre" />
      <site site="v93_centre" />
      <pulley divisor="1" />
      <site site="v92_centre" />
      <site site="v86_centre" />
      <pulley divisor="1" />
      <site site="v92_centre" />
      <site site="v98_centre" />
      <pulley divisor="1" />
      <site site="v92_centre" />
      <site site="v56_centre" />
      <pulley divisor="1.41421" />
      <site site="v92_centre" />
      <site site="v99_centre" />
      <pulley divisor="1.41421" />
      <site site="v92_centre" />
      <site site="v87_centre" />
      <pulley divisor="1.41421" />
      <site site="v92_centre" />
      <site site="v57_centre" />
      <pulley divisor="1.41421" />
      <site site="v92_centre" />
      <site site="v50_centre" />
      <pulley divisor="1.41421" />
      <site site="v92_centre" />
      <site site="v62_centre" />
    </spatial>
    <spatial name="v93_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v93_centre" />
      <site site="v92_centre" />
      <pulley divisor="1" />
      <site site="v93_centre" />
      <site site="v94_centre" />
      <pulley divisor="1" />
      <site site="v93_centre" />
      <site site="v87_centre" />
      <pulley divisor="1" />
      <site site="v93_centre" />
      <site site="v99_centre" />
      <pulley divisor="1" />
      <site site="v93_centre" />
      <site site="v57_centre" />
      <pulley divisor="1.41421" />
      <site site="v93_centre" />
      <site site="v86_centre" />
      <pulley divisor="1.41421" />
      <site site="v93_centre" />
      <site site="v100_centre" />
      <pulley divisor="1.41421" />
      <site site="v93_centre" />
      <site site="v98_centre" />
      <pulley divisor="1.41421" />
      <site site="v93_centre" />
      <site site="v88_centre" />
      <pulley divisor="1.41421" />
      <site site="v93_centre" />
      <site site="v56_centre" />
      <pulley divisor="1.41421" />
      <site site="v93_centre" />
      <site site="v58_centre" />
      <pulley divisor="1.41421" />
      <site site="v93_centre" />
      <site site="v51_centre" />
      <pulley divisor="1.41421" />
      <site site="v93_centre" />
      <site site="v63_centre" />
    </spatial>
    <spatial name="v94_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v94_centre" />
      <site site="v93_centre" />
      <pulley divisor="1" />
      <site site="v94_centre" />
      <site site="v95_centre" />
      <pulley divisor="1" />
      <site site="v94_centre" />
      <site site="v88_centre" />
      <pulley divisor="1" />
      <site site="v94_centre" />
      <site site="v100_centre" />
      <pulley divisor="1" />
      <site site="v94_centre" />
      <site site="v58_centre" />
      <pulley divisor="1.41421" />
      <site site="v94_centre" />
      <site site="v87_centre" />
      <pulley divisor="1.41421" />
      <site site="v94_centre" />
      <site site="v101_centre" />
      <pulley divisor="1.41421" />
      <site site="v94_centre" />
      <site site="v99_centre" />
      <pulley divisor="1.41421" />
      <site site="v94_centre" />
      <site site="v89_centre" />
      <pulley divisor="1.41421" />
      <site site="v94_centre" />
      <site site="v57_centre" />
      <pulley divisor="1.41421" />
      <site site="v94_centre" />
      <site site="v59_centre" />
      <pulley divisor="1.41421" />
      <site site="v94_centre" />
      <site site="v52_centre" />
      <pulley divisor="1.41421" />
      <site site="v94_centre" />
      <site site="v64_centre" />
    </spatial>
    <spatial name="v95_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v95_centre" />
      <site site="v94_centre" />
      <pulley divisor="1" />
      <site site="v95_centre" />
      <site site="v96_centre" />
      <pulley divisor="1" />
      <site site="v95_centre" />
      <site site="v89_centre" />
      <pulley divisor="1" />
      <site site="v95_centre" />
      <site site="v101_centre" />
      <pulley divisor="1" />
      <site site="v95_centre" />
      <site site="v59_centre" />
      <pulley divisor="1.41421" />
      <site site="v95_centre" />
      <site site="v88_centre" />
      <pulley divisor="1.41421" />
      <site site="v95_centre" />
      <site site="v102_centre" />
      <pulley divisor="1.41421" />
      <site site="v95_centre" />
      <site site="v100_centre" />
      <pulley divisor="1.41421" />
      <site site="v95_centre" />
      <site site="v90_centre" />
      <pulley divisor="1.41421" />
      <site site="v95_centre" />
      <site site="v58_centre" />
      <pulley divisor="1.41421" />
      <site site="v95_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v95_centre" />
      <site site="v53_centre" />
      <pulley divisor="1.41421" />
      <site site="v95_centre" />
      <site site="v65_centre" />
    </spatial>
    <spatial name="v96_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v96_centre" />
      <site site="v95_centre" />
      <pulley divisor="1" />
      <site site="v96_centre" />
      <site site="v97_centre" />
      <pulley divisor="1" />
      <site site="v96_centre" />
      <site site="v90_centre" />
      <pulley divisor="1" />
      <site site="v96_centre" />
      <site site="v102_centre" />
      <pulley divisor="1" />
      <site site="v96_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v96_centre" />
      <site site="v89_centre" />
      <pulley divisor="1.41421" />
      <site site="v96_centre" />
      <site site="v103_centre" />
      <pulley divisor="1.41421" />
      <site site="v96_centre" />
      <site site="v101_centre" />
      <pulley divisor="1.41421" />
      <site site="v96_centre" />
      <site site="v91_centre" />
      <pulley divisor="1.41421" />
      <site site="v96_centre" />
      <site site="v59_centre" />
      <pulley divisor="1.41421" />
      <site site="v96_centre" />
      <site site="v61_centre" />
      <pulley divisor="1.41421" />
      <site site="v96_centre" />
      <site site="v54_centre" />
      <pulley divisor="1.41421" />
      <site site="v96_centre" />
      <site site="v66_centre" />
    </spatial>
    <spatial name="v97_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v97_centre" />
      <site site="v96_centre" />
      <pulley divisor="1" />
      <site site="v97_centre" />
      <site site="v91_centre" />
      <pulley divisor="1" />
      <site site="v97_centre" />
      <site site="v103_centre" />
      <pulley divisor="1" />
      <site site="v97_centre" />
      <site site="v61_centre" />
      <pulley divisor="1.41421" />
      <site site="v97_centre" />
      <site site="v90_centre" />
      <pulley divisor="1.41421" />
      <site site="v97_centre" />
      <site site="v102_centre" />
      <pulley divisor="1.41421" />
      <site site="v97_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v97_centre" />
      <site site="v55_centre" />
      <pulley divisor="1.41421" />
      <site site="v97_centre" />
      <site site="v67_centre" />
    </spatial>
    <spatial name="v98_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v98_centre" />
      <site site="v99_centre" />
      <pulley divisor="1" />
      <site site="v98_centre" />
      <site site="v92_centre" />
      <pulley divisor="1" />
      <site site="v98_centre" />
      <site site="v104_centre" />
      <pulley divisor="1" />
      <site site="v98_centre" />
      <site site="v62_centre" />
      <pulley divisor="1.41421" />
      <site site="v98_centre" />
      <site site="v105_centre" />
      <pulley divisor="1.41421" />
      <site site="v98_centre" />
      <site site="v93_centre" />
      <pulley divisor="1.41421" />
      <site site="v98_centre" />
      <site site="v63_centre" />
      <pulley divisor="1.41421" />
      <site site="v98_centre" />
      <site site="v56_centre" />
      <pulley divisor="1.41421" />
      <site site="v98_centre" />
      <site site="v68_centre" />
    </spatial>
    <spatial name="v99_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v99_centre" />
      <site site="v98_centre" />
      <pulley divisor="1" />
      <site site="v99_centre" />
      <site site="v100_centre" />
      <pulley divisor="1" />
      <site site="v99_centre" />
      <site site="v93_centre" />
      <pulley divisor="1" />
      <site site="v99_centre" />
      <site site="v105_centre" />
      <pulley divisor="1" />
      <site site="v99_centre" />
      <site site="v63_centre" />
      <pulley divisor="1.41421" />
      <site site="v99_centre" />
      <site site="v92_centre" />
      <pulley divisor="1.41421" />
      <site site="v99_centre" />
      <site site="v106_centre" />
      <pulley divisor="1.41421" />
      <site site="v99_centre" />
      <site site="v104_centre" />
      <pulley divisor="1.41421" />
      <site site="v99_centre" />
      <site site="v94_centre" />
      <pulley divisor="1.41421" />
      <site site="v99_centre" />
      <site site="v62_centre" />
      <pulley divisor="1.41421" />
      <site site="v99_centre" />
      <site site="v64_centre" />
      <pulley divisor="1.41421" />
      <site site="v99_centre" />
      <site site="v57_centre" />
      <pulley divisor="1.41421" />
      <site site="v99_centre" />
      <site site="v69_centre" />
    </spatial>
    <spatial name="v100_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v100_centre" />
      <site site="v99_centre" />
      <pulley divisor="1" />
      <site site="v100_centre" />
      <site site="v101_centre" />
      <pulley divisor="1" />
      <site site="v100_centre" />
      <site site="v94_centre" />
      <pulley divisor="1" />
      <site site="v100_centre" />
      <site site="v106_centre" />
      <pulley divisor="1" />
      <site site="v100_centre" />
      <site site="v64_centre" />
      <pulley divisor="1.41421" />
      <site site="v100_centre" />
      <site site="v93_centre" />
      <pulley divisor="1.41421" />
      <site site="v100_centre" />
      <site site="v107_centre" />
      <pulley divisor="1.41421" />
      <site site="v100_centre" />
      <site site="v105_centre" />
      <pulley divisor="1.41421" />
      <site site="v100_centre" />
      <site site="v95_centre" />
      <pulley divisor="1.41421" />
      <site site="v100_centre" />
      <site site="v63_centre" />
      <pulley divisor="1.41421" />
      <site site="v100_centre" />
      <site site="v65_centre" />
      <pulley divisor="1.41421" />
      <site site="v100_centre" />
      <site site="v58_centre" />
      <pulley divisor="1.41421" />
      <site site="v100_centre" />
      <site site="v70_centre" />
    </spatial>
    <spatial name="v101_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v101_centre" />
      <site site="v100_centre" />
      <pulley divisor="1" />
      <site site="v101_centre" />
      <site site="v102_centre" />
      <pulley divisor="1" />
      <site site="v101_centre" />
      <site site="v95_centre" />
      <pulley divisor="1" />
      <site site="v101_centre" />
      <site site="v107_centre" />
      <pulley divisor="1" />
      <site site="v101_centre" />
      <site site="v65_centre" />
      <pulley divisor="1.41421" />
      <site site="v101_centre" />
      <site site="v94_centre" />
      <pulley divisor="1.41421" />
      <site site="v101_centre" />
      <site site="v108_centre" />
      <pulley divisor="1.41421" />
      <site site="v101_centre" />
      <site site="v106_centre" />
      <pulley divisor="1.41421" />
      <site site="v101_centre" />
      <site site="v96_centre" />
      <pulley divisor="1.41421" />
      <site site="v101_centre" />
      <site site="v64_centre" />
      <pulley divisor="1.41421" />
      <site site="v101_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v101_centre" />
      <site site="v59_centre" />
      <pulley divisor="1.41421" />
      <site site="v101_centre" />
      <site site="v71_centre" />
    </spatial>
    <spatial name="v102_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v102_centre" />
      <site site="v101_centre" />
      <pulley divisor="1" />
      <site site="v102_centre" />
      <site site="v103_centre" />
      <pulley divisor="1" />
      <site site="v102_centre" />
      <site site="v96_centre" />
      <pulley divisor="1" />
      <site site="v102_centre" />
      <site site="v108_centre" />
      <pulley divisor="1" />
      <site site="v102_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v102_centre" />
      <site site="v95_centre" />
      <pulley divisor="1.41421" />
      <site site="v102_centre" />
      <site site="v109_centre" />
      <pulley divisor="1.41421" />
      <site site="v102_centre" />
      <site site="v107_centre" />
      <pulley divisor="1.41421" />
      <site site="v102_centre" />
      <site site="v97_centre" />
      <pulley divisor="1.41421" />
      <site site="v102_centre" />
      <site site="v65_centre" />
      <pulley divisor="1.41421" />
      <site site="v102_centre" />
      <site site="v67_centre" />
      <pulley divisor="1.41421" />
      <site site="v102_centre" />
      <site site="v60_centre" />
      <pulley divisor="1.41421" />
      <site site="v102_centre" />
      <site site="v72_centre" />
    </spatial>
    <spatial name="v103_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v103_centre" />
      <site site="v102_centre" />
      <pulley divisor="1" />
      <site site="v103_centre" />
      <site site="v97_centre" />
      <pulley divisor="1" />
      <site site="v103_centre" />
      <site site="v109_centre" />
      <pulley divisor="1" />
      <site site="v103_centre" />
      <site site="v67_centre" />
      <pulley divisor="1.41421" />
      <site site="v103_centre" />
      <site site="v96_centre" />
      <pulley divisor="1.41421" />
      <site site="v103_centre" />
      <site site="v108_centre" />
      <pulley divisor="1.41421" />
      <site site="v103_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v103_centre" />
      <site site="v61_centre" />
      <pulley divisor="1.41421" />
      <site site="v103_centre" />
      <site site="v73_centre" />
    </spatial>
    <spatial name="v104_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v104_centre" />
      <site site="v105_centre" />
      <pulley divisor="1" />
      <site site="v104_centre" />
      <site site="v98_centre" />
      <pulley divisor="1" />
      <site site="v104_centre" />
      <site site="v110_centre" />
      <pulley divisor="1" />
      <site site="v104_centre" />
      <site site="v68_centre" />
      <pulley divisor="1.41421" />
      <site site="v104_centre" />
      <site site="v111_centre" />
      <pulley divisor="1.41421" />
      <site site="v104_centre" />
      <site site="v99_centre" />
      <pulley divisor="1.41421" />
      <site site="v104_centre" />
      <site site="v69_centre" />
      <pulley divisor="1.41421" />
      <site site="v104_centre" />
      <site site="v62_centre" />
      <pulley divisor="1.41421" />
      <site site="v104_centre" />
      <site site="v74_centre" />
    </spatial>
    <spatial name="v105_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v105_centre" />
      <site site="v104_centre" />
      <pulley divisor="1" />
      <site site="v105_centre" />
      <site site="v106_centre" />
      <pulley divisor="1" />
      <site site="v105_centre" />
      <site site="v99_centre" />
      <pulley divisor="1" />
      <site site="v105_centre" />
      <site site="v111_centre" />
      <pulley divisor="1" />
      <site site="v105_centre" />
      <site site="v69_centre" />
      <pulley divisor="1.41421" />
      <site site="v105_centre" />
      <site site="v98_centre" />
      <pulley divisor="1.41421" />
      <site site="v105_centre" />
      <site site="v112_centre" />
      <pulley divisor="1.41421" />
      <site site="v105_centre" />
      <site site="v110_centre" />
      <pulley divisor="1.41421" />
      <site site="v105_centre" />
      <site site="v100_centre" />
      <pulley divisor="1.41421" />
      <site site="v105_centre" />
      <site site="v68_centre" />
      <pulley divisor="1.41421" />
      <site site="v105_centre" />
      <site site="v70_centre" />
      <pulley divisor="1.41421" />
      <site site="v105_centre" />
      <site site="v63_centre" />
      <pulley divisor="1.41421" />
      <site site="v105_centre" />
      <site site="v75_centre" />
    </spatial>
    <spatial name="v106_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v106_centre" />
      <site site="v105_centre" />
      <pulley divisor="1" />
      <site site="v106_centre" />
      <site site="v107_centre" />
      <pulley divisor="1" />
      <site site="v106_centre" />
      <site site="v100_centre" />
      <pulley divisor="1" />
      <site site="v106_centre" />
      <site site="v112_centre" />
      <pulley divisor="1" />
      <site site="v106_centre" />
      <site site="v70_centre" />
      <pulley divisor="1.41421" />
      <site site="v106_centre" />
      <site site="v99_centre" />
      <pulley divisor="1.41421" />
      <site site="v106_centre" />
      <site site="v113_centre" />
      <pulley divisor="1.41421" />
      <site site="v106_centre" />
      <site site="v111_centre" />
      <pulley divisor="1.41421" />
      <site site="v106_centre" />
      <site site="v101_centre" />
      <pulley divisor="1.41421" />
      <site site="v106_centre" />
      <site site="v69_centre" />
      <pulley divisor="1.41421" />
      <site site="v106_centre" />
      <site site="v71_centre" />
      <pulley divisor="1.41421" />
      <site site="v106_centre" />
      <site site="v64_centre" />
      <pulley divisor="1.41421" />
      <site site="v106_centre" />
      <site site="v76_centre" />
    </spatial>
    <spatial name="v107_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v107_centre" />
      <site site="v106_centre" />
      <pulley divisor="1" />
      <site site="v107_centre" />
      <site site="v108_centre" />
      <pulley divisor="1" />
      <site site="v107_centre" />
      <site site="v101_centre" />
      <pulley divisor="1" />
      <site site="v107_centre" />
      <site site="v113_centre" />
      <pulley divisor="1" />
      <site site="v107_centre" />
      <site site="v71_centre" />
      <pulley divisor="1.41421" />
      <site site="v107_centre" />
      <site site="v100_centre" />
      <pulley divisor="1.41421" />
      <site site="v107_centre" />
      <site site="v114_centre" />
      <pulley divisor="1.41421" />
      <site site="v107_centre" />
      <site site="v112_centre" />
      <pulley divisor="1.41421" />
      <site site="v107_centre" />
      <site site="v102_centre" />
      <pulley divisor="1.41421" />
      <site site="v107_centre" />
      <site site="v70_centre" />
      <pulley divisor="1.41421" />
      <site site="v107_centre" />
      <site site="v72_centre" />
      <pulley divisor="1.41421" />
      <site site="v107_centre" />
      <site site="v65_centre" />
      <pulley divisor="1.41421" />
      <site site="v107_centre" />
      <site site="v77_centre" />
    </spatial>
    <spatial name="v108_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v108_centre" />
      <site site="v107_centre" />
      <pulley divisor="1" />
      <site site="v108_centre" />
      <site site="v109_centre" />
      <pulley divisor="1" />
      <site site="v108_centre" />
      <site site="v102_centre" />
      <pulley divisor="1" />
      <site site="v108_centre" />
      <site site="v114_centre" />
      <pulley divisor="1" />
      <site site="v108_centre" />
      <site site="v72_centre" />
      <pulley divisor="1.41421" />
      <site site="v108_centre" />
      <site site="v101_centre" />
      <pulley divisor="1.41421" />
      <site site="v108_centre" />
      <site site="v115_centre" />
      <pulley divisor="1.41421" />
      <site site="v108_centre" />
      <site site="v113_centre" />
      <pulley divisor="1.41421" />
      <site site="v108_centre" />
      <site site="v103_centre" />
      <pulley divisor="1.41421" />
      <site site="v108_centre" />
      <site site="v71_centre" />
      <pulley divisor="1.41421" />
      <site site="v108_centre" />
      <site site="v73_centre" />
      <pulley divisor="1.41421" />
      <site site="v108_centre" />
      <site site="v66_centre" />
      <pulley divisor="1.41421" />
      <site site="v108_centre" />
      <site site="v78_centre" />
    </spatial>
    <spatial name="v109_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v109_centre" />
      <site site="v108_centre" />
      <pulley divisor="1" />
      <site site="v109_centre" />
      <site site="v103_centre" />
      <pulley divisor="1" />
      <site site="v109_centre" />
      <site site="v115_centre" />
      <pulley divisor="1" />
      <site site="v109_centre" />
      <site site="v73_centre" />
      <pulley divisor="1.41421" />
      <site site="v109_centre" />
      <site site="v102_centre" />
      <pulley divisor="1.41421" />
      <site site="v109_centre" />
      <site site="v114_centre" />
      <pulley divisor="1.41421" />
      <site site="v109_centre" />
      <site site="v72_centre" />
      <pulley divisor="1.41421" />
      <site site="v109_centre" />
      <site site="v67_centre" />
      <pulley divisor="1.41421" />
      <site site="v109_centre" />
      <site site="v79_centre" />
    </spatial>
    <spatial name="v110_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v110_centre" />
      <site site="v111_centre" />
      <pulley divisor="1" />
      <site site="v110_centre" />
      <site site="v104_centre" />
      <pulley divisor="1" />
      <site site="v110_centre" />
      <site site="v74_centre" />
      <pulley divisor="1.41421" />
      <site site="v110_centre" />
      <site site="v105_centre" />
      <pulley divisor="1.41421" />
      <site site="v110_centre" />
      <site site="v75_centre" />
      <pulley divisor="1.41421" />
      <site site="v110_centre" />
      <site site="v68_centre" />
    </spatial>
    <spatial name="v111_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v111_centre" />
      <site site="v110_centre" />
      <pulley divisor="1" />
      <site site="v111_centre" />
      <site site="v112_centre" />
      <pulley divisor="1" />
      <site site="v111_centre" />
      <site site="v105_centre" />
      <pulley divisor="1" />
      <site site="v111_centre" />
      <site site="v75_centre" />
      <pulley divisor="1.41421" />
      <site site="v111_centre" />
      <site site="v104_centre" />
      <pulley divisor="1.41421" />
      <site site="v111_centre" />
      <site site="v106_centre" />
      <pulley divisor="1.41421" />
      <site site="v111_centre" />
      <site site="v74_centre" />
      <pulley divisor="1.41421" />
      <site site="v111_centre" />
      <site site="v76_centre" />
      <pulley divisor="1.41421" />
      <site site="v111_centre" />
      <site site="v69_centre" />
    </spatial>
    <spatial name="v112_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v112_centre" />
      <site site="v111_centre" />
      <pulley divisor="1" />
      <site site="v112_centre" />
      <site site="v113_centre" />
      <pulley divisor="1" />
      <site site="v112_centre" />
      <site site="v106_centre" />
      <pulley divisor="1" />
      <site site="v112_centre" />
      <site site="v76_centre" />
      <pulley divisor="1.41421" />
      <site site="v112_centre" />
      <site site="v105_centre" />
      <pulley divisor="1.41421" />
      <site site="v112_centre" />
      <site site="v107_centre" />
      <pulley divisor="1.41421" />
      <site site="v112_centre" />
      <site site="v75_centre" />
      <pulley divisor="1.41421" />
      <site site="v112_centre" />
      <site site="v77_centre" />
      <pulley divisor="1.41421" />
      <site site="v112_centre" />
      <site site="v70_centre" />
    </spatial>
    <spatial name="v113_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v113_centre" />
      <site site="v112_centre" />
      <pulley divisor="1" />
      <site site="v113_centre" />
      <site site="v114_centre" />
      <pulley divisor="1" />
      <site site="v113_centre" />
      <site site="v107_centre" />
      <pulley divisor="1" />
      <site site="v113_centre" />
      <site site="v77_centre" />
      <pulley divisor="1.41421" />
      <site site="v113_centre" />
      <site site="v106_centre" />
      <pulley divisor="1.41421" />
      <site site="v113_centre" />
      <site site="v108_centre" />
      <pulley divisor="1.41421" />
      <site site="v113_centre" />
      <site site="v76_centre" />
      <pulley divisor="1.41421" />
      <site site="v113_centre" />
      <site site="v78_centre" />
      <pulley divisor="1.41421" />
      <site site="v113_centre" />
      <site site="v71_centre" />
    </spatial>
    <spatial name="v114_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v114_centre" />
      <site site="v113_centre" />
      <pulley divisor="1" />
      <site site="v114_centre" />
      <site site="v115_centre" />
      <pulley divisor="1" />
      <site site="v114_centre" />
      <site site="v108_centre" />
      <pulley divisor="1" />
      <site site="v114_centre" />
      <site site="v78_centre" />
      <pulley divisor="1.41421" />
      <site site="v114_centre" />
      <site site="v107_centre" />
      <pulley divisor="1.41421" />
      <site site="v114_centre" />
      <site site="v109_centre" />
      <pulley divisor="1.41421" />
      <site site="v114_centre" />
      <site site="v77_centre" />
      <pulley divisor="1.41421" />
      <site site="v114_centre" />
      <site site="v79_centre" />
      <pulley divisor="1.41421" />
      <site site="v114_centre" />
      <site site="v72_centre" />
    </spatial>
    <spatial name="v115_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v115_centre" />
      <site site="v114_centre" />
      <pulley divisor="1" />
      <site site="v115_centre" />
      <site site="v109_centre" />
      <pulley divisor="1" />
      <site site="v115_centre" />
      <site site="v79_centre" />
      <pulley divisor="1.41421" />
      <site site="v115_centre" />
      <site site="v108_centre" />
      <pulley divisor="1.41421" />
      <site site="v115_centre" />
      <site site="v78_centre" />
      <pulley divisor="1.41421" />
      <site site="v115_centre" />
      <site site="v73_centre" />
    </spatial>
  </tendon>
  <actuator>
    <general name="v0_size" tendon="v0_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v1_size" tendon="v1_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v2_size" tendon="v2_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v3_size" tendon="v3_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v4_size" tendon="v4_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v5_size" tendon="v5_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v6_size" tendon="v6_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v7_size" tendon="v7_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v8_size" tendon="v8_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v9_size" tendon="v9_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v10_size" tendon="v10_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v11_size" tendon="v11_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v12_size" tendon="v12_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v13_size" tendon="v13_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v14_size" tendon="v14_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v15_size" tendon="v15_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v16_size" tendon="v16_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v17_size" tendon="v17_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v18_size" tendon="v18_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v19_size" tendon="v19_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v20_size" tendon="v20_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v21_size" tendon="v21_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v22_size" tendon="v22_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v23_size" tendon="v23_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v24_size" tendon="v24_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v25_size" tendon="v25_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v26_size" tendon="v26_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v27_size" tendon="v27_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v28_size" tendon="v28_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v29_size" tendon="v29_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v30_size" tendon="v30_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v31_size" tendon="v31_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v32_size" tendon="v32_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v33_size" tendon="v33_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v34_size" tendon="v34_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v35_size" tendon="v35_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v36_size" tendon="v36_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v37_size" tendon="v37_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v38_size" tendon="v38_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v39_size" tendon="v39_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v40_size" tendon="v40_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v41_size" tendon="v41_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v42_size" tendon="v42_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v43_size" tendon="v43_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v44_size" tendon="v44_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v45_size" tendon="v45_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v46_size" tendon="v46_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v47_size" tendon="v47_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v48_size" tendon="v48_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v49_size" tendon="v49_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v50_size" tendon="v50_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v51_size" tendon="v51_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v52_size" tendon="v52_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v53_size" tendon="v53_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v54_size" tendon="v54_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v55_size" tendon="v55_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v56_size" tendon="v56_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v57_size" tendon="v57_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v58_size" tendon="v58_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v59_size" tendon="v59_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v60_size" tendon="v60_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v61_size" tendon="v61_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v62_size" tendon="v62_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v63_size" tendon="v63_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v64_size" tendon="v64_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v65_size" tendon="v65_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v66_size" tendon="v66_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v67_size" tendon="v67_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v68_size" tendon="v68_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v69_size" tendon="v69_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v70_size" tendon="v70_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v71_size" tendon="v71_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v72_size" tendon="v72_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v73_size" tendon="v73_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v74_size" tendon="v74_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v75_size" tendon="v75_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v76_size" tendon="v76_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v77_size" tendon="v77_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v78_size" tendon="v78_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v79_size" tendon="v79_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v80_size" tendon="v80_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v81_size" tendon="v81_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v82_size" tendon="v82_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v83_size" tendon="v83_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v84_size" tendon="v84_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v85_size" tendon="v85_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v86_size" tendon="v86_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v87_size" tendon="v87_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v88_size" tendon="v88_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v89_size" tendon="v89_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v90_size" tendon="v90_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v91_size" tendon="v91_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v92_size" tendon="v92_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v93_size" tendon="v93_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v94_size" tendon="v94_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v95_size" tendon="v95_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v96_size" tendon="v96_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v97_size" tendon="v97_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v98_size" tendon="v98_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v99_size" tendon="v99_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v100_size" tendon="v100_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v101_size" tendon="v101_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v102_size" tendon="v102_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v103_size" tendon="v103_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v104_size" tendon="v104_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v105_size" tendon="v105_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v106_size" tendon="v106_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v107_size" tendon="v107_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v108_size" tendon="v108_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v109_size" tendon="v109_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v110_size" tendon="v110_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v111_size" tendon="v111_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v112_size" tendon="v112_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v113_size" tendon="v113_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v114_size" tendon="v114_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
    <general name="v115_size" tendon="v115_size" ctrlrange="-1 1" ctrllimited="true" gainprm="72.3571" />
  </actuator>
</mujoco>
