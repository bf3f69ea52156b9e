<mujoco model="three_quarter_body">
  <!-- three_quarter_body: one actuator per voxel, v0_size etc., control -1..1 shrinks or grows the voxel by the paper's drive amplitude. Written by mjshift export-mjcf. -->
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
    <body name="v8" pos="0.035 0.035 0.025">
      <joint name="v8_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v8_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v8_z" type="slide" damping="6.32456" />
      <geom name="v8_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v8_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v8_centre" />
    </body>
    <body name="v9" pos="0.045 0.035 0.025">
      <joint name="v9_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v9_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v9_z" type="slide" damping="6.32456" />
      <geom name="v9_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v9_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v9_centre" />
    </body>
    <body name="v10" pos="0.055 0.035 0.025">
      <joint name="v10_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v10_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v10_z" type="slide" damping="6.32456" />
      <geom name="v10_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v10_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v10_centre" />
    </body>
    <body name="v11" pos="0.035 0.045 0.025">
      <joint name="v11_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v11_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v11_z" type="slide" damping="6.32456" />
      <geom name="v11_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v11_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v11_centre" />
    </body>
    <body name="v12" pos="0.045 0.045 0.025">
      <joint name="v12_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v12_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v12_z" type="slide" damping="6.32456" />
      <geom name="v12_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v12_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v12_centre" />
    </body>
    <body name="v13" pos="0.055 0.045 0.025">
      <joint name="v13_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v13_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v13_z" type="slide" damping="6.32456" />
      <geom name="v13_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v13_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v13_centre" />
    </body>
    <body name="v14" pos="0.035 0.055 0.025">
      <joint name="v14_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v14_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v14_z" type="slide" damping="6.32456" />
      <geom name="v14_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v14_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v14_centre" />
    </body>
    <body name="v15" pos="0.045 0.055 0.025">
      <joint name="v15_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v15_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v15_z" type="slide" damping="6.32456" />
      <geom name="v15_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v15_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v15_centre" />
    </body>
    <body name="v16" pos="0.055 0.055 0.025">
      <joint name="v16_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v16_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v16_z" type="slide" damping="6.32456" />
      <geom name="v16_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v16_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v16_centre" />
    </body>
    <body name="v17" pos="0.035 0.035 0.035">
      <joint name="v17_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v17_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v17_z" type="slide" damping="6.32456" />
      <geom name="v17_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v17_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v17_centre" />
    </body>
    <body name="v18" pos="0.045 0.035 0.035">
      <joint name="v18_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v18_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v18_z" type="slide" damping="6.32456" />
      <geom name="v18_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v18_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v18_centre" />
    </body>
    <body name="v19" pos="0.055 0.035 0.035">
      <joint name="v19_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v19_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v19_z" type="slide" damping="6.32456" />
      <geom name="v19_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v19_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v19_centre" />
    </body>
    <body name="v20" pos="0.035 0.045 0.035">
      <joint name="v20_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v20_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v20_z" type="slide" damping="6.32456" />
      <geom name="v20_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v20_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v20_centre" />
    </body>
    <body name="v21" pos="0.045 0.045 0.035">
      <joint name="v21_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v21_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v21_z" type="slide" damping="6.32456" />
      <geom name="v21_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v21_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v21_centre" />
    </body>
    <body name="v22" pos="0.055 0.045 0.035">
      <joint name="v22_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v22_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v22_z" type="slide" damping="6.32456" />
      <geom name="v22_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v22_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v22_centre" />
    </body>
    <body name="v23" pos="0.035 0.055 0.035">
      <joint name="v23_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v23_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v23_z" type="slide" damping="6.32456" />
      <geom name="v23_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v23_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v23_centre" />
    </body>
    <body name="v24" pos="0.045 0.055 0.035">
      <joint name="v24_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v24_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v24_z" type="slide" damping="6.32456" />
      <geom name="v24_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v24_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v24_centre" />
    </body>
    <body name="v25" pos="0.055 0.055 0.035">
      <joint name="v25_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v25_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v25_z" type="slide" damping="6.32456" />
      <geom name="v25_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v25_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v25_centre" />
    </body>
    <body name="v26" pos="0.035 0.035 0.045">
      <joint name="v26_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v26_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v26_z" type="slide" damping="6.32456" />
      <geom name="v26_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v26_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v26_centre" />
    </body>
    <body name="v27" pos="0.045 0.035 0.045">
      <joint name="v27_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v27_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v27_z" type="slide" damping="6.32456" />
      <geom name="v27_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v27_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v27_centre" />
    </body>
    <body name="v28" pos="0.055 0.035 0.045">
      <joint name="v28_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v28_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v28_z" type="slide" damping="6.32456" />
      <geom name="v28_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v28_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v28_centre" />
    </body>
    <body name="v29" pos="0.035 0.045 0.045">
      <joint name="v29_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v29_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v29_z" type="slide" damping="6.32456" />
      <geom name="v29_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v29_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v29_centre" />
    </body>
    <body name="v30" pos="0.045 0.045 0.045">
      <joint name="v30_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v30_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v30_z" type="slide" damping="6.32456" />
      <geom name="v30_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v30_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v30_centre" />
    </body>
    <body name="v31" pos="0.055 0.045 0.045">
      <joint name="v31_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v31_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v31_z" type="slide" damping="6.32456" />
      <geom name="v31_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v31_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v31_centre" />
    </body>
    <body name="v32" pos="0.035 0.055 0.045">
      <joint name="v32_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v32_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v32_z" type="slide" damping="6.32456" />
      <geom name="v32_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v32_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v32_centre" />
    </body>
    <body name="v33" pos="0.045 0.055 0.045">
      <joint name="v33_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v33_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v33_z" type="slide" damping="6.32456" />
      <geom name="v33_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v33_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v33_centre" />
    </body>
    <body name="v34" pos="0.055 0.055 0.045">
      <joint name="v34_x" type="slide" damping="6.32456" axis="1 0 0" />
      <joint name="v34_y" type="slide" damping="6.32456" axis="0 1 0" />
      <joint name="v34_z" type="slide" damping="6.32456" />
      <geom name="v34_sphere" size="0.005" contype="0" conaffinity="0" rgba="0.2 0.45 0.85 1" mass="1" />
      <geom name="v34_hull" size="0.0075" contype="0" conaffinity="0" group="3" rgba="0.2 0.45 0.85 0" mass="0" />
      <site name="v34_centre" />
    </body>
  </worldbody>
  <tendon>
    <spatial name="s0" stiffness="100000" springlength="0.01">
      <site site="v8_centre" />
      <site site="v9_centre" />
    </spatial>
    <spatial name="s1" stiffness="100000" springlength="0.01">
      <site site="v17_centre" />
      <site site="v18_centre" />
    </spatial>
    <spatial name="s2" stiffness="100000" springlength="0.01">
      <site site="v26_centre" />
      <site site="v27_centre" />
    </spatial>
    <spatial name="s3" stiffness="100000" springlength="0.01">
      <site site="v11_centre" />
      <site site="v12_centre" />
    </spatial>
    <spatial name="s4" stiffness="100000" springlength="0.01">
      <site site="v20_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s5" stiffness="100000" springlength="0.01">
      <site site="v29_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s6" stiffness="100000" springlength="0.01">
      <site site="v14_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="s7" stiffness="100000" springlength="0.01">
      <site site="v23_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="s8" stiffness="100000" springlength="0.01">
      <site site="v32_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="s9" stiffness="100000" springlength="0.01">
      <site site="v9_centre" />
      <site site="v10_centre" />
    </spatial>
    <spatial name="s10" stiffness="100000" springlength="0.01">
      <site site="v18_centre" />
      <site site="v19_centre" />
    </spatial>
    <spatial name="s11" stiffness="100000" springlength="0.01">
      <site site="v27_centre" />
      <site site="v28_centre" />
    </spatial>
    <spatial name="s12" stiffness="100000" springlength="0.01">
      <site site="v0_centre" />
      <site site="v1_centre" />
    </spatial>
    <spatial name="s13" stiffness="100000" springlength="0.01">
      <site site="v4_centre" />
      <site site="v5_centre" />
    </spatial>
    <spatial name="s14" stiffness="100000" springlength="0.01">
      <site site="v12_centre" />
      <site site="v13_centre" />
    </spatial>
    <spatial name="s15" stiffness="100000" springlength="0.01">
      <site site="v21_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="s16" stiffness="100000" springlength="0.01">
      <site site="v30_centre" />
      <site site="v31_centre" />
    </spatial>
    <spatial name="s17" stiffness="100000" springlength="0.01">
      <site site="v2_centre" />
      <site site="v3_centre" />
    </spatial>
    <spatial name="s18" stiffness="100000" springlength="0.01">
      <site site="v6_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="s19" stiffness="100000" springlength="0.01">
      <site site="v15_centre" />
      <site site="v16_centre" />
    </spatial>
    <spatial name="s20" stiffness="100000" springlength="0.01">
      <site site="v24_centre" />
      <site site="v25_centre" />
    </spatial>
    <spatial name="s21" stiffness="100000" springlength="0.01">
      <site site="v33_centre" />
      <site site="v34_centre" />
    </spatial>
    <spatial name="s22" stiffness="100000" springlength="0.01">
      <site site="v8_centre" />
      <site site="v11_centre" />
    </spatial>
    <spatial name="s23" stiffness="100000" springlength="0.01">
      <site site="v17_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="s24" stiffness="100000" springlength="0.01">
      <site site="v26_centre" />
      <site site="v29_centre" />
    </spatial>
    <spatial name="s25" stiffness="100000" springlength="0.01">
      <site site="v11_centre" />
      <site site="v14_centre" />
    </spatial>
    <spatial name="s26" stiffness="100000" springlength="0.01">
      <site site="v20_centre" />
      <site site="v23_centre" />
    </spatial>
    <spatial name="s27" stiffness="100000" springlength="0.01">
      <site site="v29_centre" />
      <site site="v32_centre" />
    </spatial>
    <spatial name="s28" stiffness="100000" springlength="0.01">
      <site site="v9_centre" />
      <site site="v12_centre" />
    </spatial>
    <spatial name="s29" stiffness="100000" springlength="0.01">
      <site site="v18_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s30" stiffness="100000" springlength="0.01">
      <site site="v27_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s31" stiffness="100000" springlength="0.01">
      <site site="v0_centre" />
      <site site="v2_centre" />
    </spatial>
    <spatial name="s32" stiffness="100000" springlength="0.01">
      <site site="v4_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="s33" stiffness="100000" springlength="0.01">
      <site site="v12_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="s34" stiffness="100000" springlength="0.01">
      <site site="v21_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="s35" stiffness="100000" springlength="0.01">
      <site site="v30_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="s36" stiffness="100000" springlength="0.01">
      <site site="v10_centre" />
      <site site="v13_centre" />
    </spatial>
    <spatial name="s37" stiffness="100000" springlength="0.01">
      <site site="v19_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="s38" stiffness="100000" springlength="0.01">
      <site site="v28_centre" />
      <site site="v31_centre" />
    </spatial>
    <spatial name="s39" stiffness="100000" springlength="0.01">
      <site site="v1_centre" />
      <site site="v3_centre" />
    </spatial>
    <spatial name="s40" stiffness="100000" springlength="0.01">
      <site site="v5_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="s41" stiffness="100000" springlength="0.01">
      <site site="v13_centre" />
      <site site="v16_centre" />
    </spatial>
    <spatial name="s42" stiffness="100000" springlength="0.01">
      <site site="v22_centre" />
      <site site="v25_centre" />
    </spatial>
    <spatial name="s43" stiffness="100000" springlength="0.01">
      <site site="v31_centre" />
      <site site="v34_centre" />
    </spatial>
    <spatial name="s44" stiffness="100000" springlength="0.01">
      <site site="v8_centre" />
      <site site="v17_centre" />
    </spatial>
    <spatial name="s45" stiffness="100000" springlength="0.01">
      <site site="v17_centre" />
      <site site="v26_centre" />
    </spatial>
    <spatial name="s46" stiffness="100000" springlength="0.01">
      <site site="v11_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="s47" stiffness="100000" springlength="0.01">
      <site site="v20_centre" />
      <site site="v29_centre" />
    </spatial>
    <spatial name="s48" stiffness="100000" springlength="0.01">
      <site site="v14_centre" />
      <site site="v23_centre" />
    </spatial>
    <spatial name="s49" stiffness="100000" springlength="0.01">
      <site site="v23_centre" />
      <site site="v32_centre" />
    </spatial>
    <spatial name="s50" stiffness="100000" springlength="0.01">
      <site site="v9_centre" />
      <site site="v18_centre" />
    </spatial>
    <spatial name="s51" stiffness="100000" springlength="0.01">
      <site site="v18_centre" />
      <site site="v27_centre" />
    </spatial>
    <spatial name="s52" stiffness="100000" springlength="0.01">
      <site site="v0_centre" />
      <site site="v4_centre" />
    </spatial>
    <spatial name="s53" stiffness="100000" springlength="0.01">
      <site site="v4_centre" />
      <site site="v12_centre" />
    </spatial>
    <spatial name="s54" stiffness="100000" springlength="0.01">
      <site site="v12_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s55" stiffness="100000" springlength="0.01">
      <site site="v21_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s56" stiffness="100000" springlength="0.01">
      <site site="v2_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="s57" stiffness="100000" springlength="0.01">
      <site site="v6_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="s58" stiffness="100000" springlength="0.01">
      <site site="v15_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="s59" stiffness="100000" springlength="0.01">
      <site site="v24_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="s60" stiffness="100000" springlength="0.01">
      <site site="v10_centre" />
      <site site="v19_centre" />
    </spatial>
    <spatial name="s61" stiffness="100000" springlength="0.01">
      <site site="v19_centre" />
      <site site="v28_centre" />
    </spatial>
    <spatial name="s62" stiffness="100000" springlength="0.01">
      <site site="v1_centre" />
      <site site="v5_centre" />
    </spatial>
    <spatial name="s63" stiffness="100000" springlength="0.01">
      <site site="v5_centre" />
      <site site="v13_centre" />
    </spatial>
    <spatial name="s64" stiffness="100000" springlength="0.01">
      <site site="v13_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="s65" stiffness="100000" springlength="0.01">
      <site site="v22_centre" />
      <site site="v31_centre" />
    </spatial>
    <spatial name="s66" stiffness="100000" springlength="0.01">
      <site site="v3_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="s67" stiffness="100000" springlength="0.01">
      <site site="v7_centre" />
      <site site="v16_centre" />
    </spatial>
    <spatial name="s68" stiffness="100000" springlength="0.01">
      <site site="v16_centre" />
      <site site="v25_centre" />
    </spatial>
    <spatial name="s69" stiffness="100000" springlength="0.01">
      <site site="v25_centre" />
      <site site="v34_centre" />
    </spatial>
    <spatial name="s70" stiffness="50000" springlength="0.0141421">
      <site site="v8_centre" />
      <site site="v12_centre" />
    </spatial>
    <spatial name="s71" stiffness="50000" springlength="0.0141421">
      <site site="v17_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s72" stiffness="50000" springlength="0.0141421">
      <site site="v26_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s73" stiffness="50000" springlength="0.0141421">
      <site site="v11_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="s74" stiffness="50000" springlength="0.0141421">
      <site site="v20_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="s75" stiffness="50000" springlength="0.0141421">
      <site site="v29_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="s76" stiffness="50000" springlength="0.0141421">
      <site site="v9_centre" />
      <site site="v13_centre" />
    </spatial>
    <spatial name="s77" stiffness="50000" springlength="0.0141421">
      <site site="v18_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="s78" stiffness="50000" springlength="0.0141421">
      <site site="v27_centre" />
      <site site="v31_centre" />
    </spatial>
    <spatial name="s79" stiffness="50000" springlength="0.0141421">
      <site site="v0_centre" />
      <site site="v3_centre" />
    </spatial>
    <spatial name="s80" stiffness="50000" springlength="0.0141421">
      <site site="v4_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="s81" stiffness="50000" springlength="0.0141421">
      <site site="v12_centre" />
      <site site="v16_centre" />
    </spatial>
    <spatial name="s82" stiffness="50000" springlength="0.0141421">
      <site site="v21_centre" />
      <site site="v25_centre" />
    </spatial>
    <spatial name="s83" stiffness="50000" springlength="0.0141421">
      <site site="v30_centre" />
      <site site="v34_centre" />
    </spatial>
    <spatial name="s84" stiffness="50000" springlength="0.0141421">
      <site site="v9_centre" />
      <site site="v11_centre" />
    </spatial>
    <spatial name="s85" stiffness="50000" springlength="0.0141421">
      <site site="v18_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="s86" stiffness="50000" springlength="0.0141421">
      <site site="v27_centre" />
      <site site="v29_centre" />
    </spatial>
    <spatial name="s87" stiffness="50000" springlength="0.0141421">
      <site site="v12_centre" />
      <site site="v14_centre" />
    </spatial>
    <spatial name="s88" stiffness="50000" springlength="0.0141421">
      <site site="v21_centre" />
      <site site="v23_centre" />
    </spatial>
    <spatial name="s89" stiffness="50000" springlength="0.0141421">
      <site site="v30_centre" />
      <site site="v32_centre" />
    </spatial>
    <spatial name="s90" stiffness="50000" springlength="0.0141421">
      <site site="v10_centre" />
      <site site="v12_centre" />
    </spatial>
    <spatial name="s91" stiffness="50000" springlength="0.0141421">
      <site site="v19_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s92" stiffness="50000" springlength="0.0141421">
      <site site="v28_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s93" stiffness="50000" springlength="0.0141421">
      <site site="v1_centre" />
      <site site="v2_centre" />
    </spatial>
    <spatial name="s94" stiffness="50000" springlength="0.0141421">
      <site site="v5_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="s95" stiffness="50000" springlength="0.0141421">
      <site site="v13_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="s96" stiffness="50000" springlength="0.0141421">
      <site site="v22_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="s97" stiffness="50000" springlength="0.0141421">
      <site site="v31_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="s98" stiffness="50000" springlength="0.0141421">
      <site site="v8_centre" />
      <site site="v18_centre" />
    </spatial>
    <spatial name="s99" stiffness="50000" springlength="0.0141421">
      <site site="v17_centre" />
      <site site="v27_centre" />
    </spatial>
    <spatial name="s100" stiffness="50000" springlength="0.0141421">
      <site site="v11_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s101" stiffness="50000" springlength="0.0141421">
      <site site="v20_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s102" stiffness="50000" springlength="0.0141421">
      <site site="v14_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="s103" stiffness="50000" springlength="0.0141421">
      <site site="v23_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="s104" stiffness="50000" springlength="0.0141421">
      <site site="v9_centre" />
      <site site="v19_centre" />
    </spatial>
    <spatial name="s105" stiffness="50000" springlength="0.0141421">
      <site site="v18_centre" />
      <site site="v28_centre" />
    </spatial>
    <spatial name="s106" stiffness="50000" springlength="0.0141421">
      <site site="v0_centre" />
      <site site="v5_centre" />
    </spatial>
    <spatial name="s107" stiffness="50000" springlength="0.0141421">
      <site site="v4_centre" />
      <site site="v13_centre" />
    </spatial>
    <spatial name="s108" stiffness="50000" springlength="0.0141421">
      <site site="v12_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="s109" stiffness="50000" springlength="0.0141421">
      <site site="v21_centre" />
      <site site="v31_centre" />
    </spatial>
    <spatial name="s110" stiffness="50000" springlength="0.0141421">
      <site site="v2_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="s111" stiffness="50000" springlength="0.0141421">
      <site site="v6_centre" />
      <site site="v16_centre" />
    </spatial>
    <spatial name="s112" stiffness="50000" springlength="0.0141421">
      <site site="v15_centre" />
      <site site="v25_centre" />
    </spatial>
    <spatial name="s113" stiffness="50000" springlength="0.0141421">
      <site site="v24_centre" />
      <site site="v34_centre" />
    </spatial>
    <spatial name="s114" stiffness="50000" springlength="0.0141421">
      <site site="v9_centre" />
      <site site="v17_centre" />
    </spatial>
    <spatial name="s115" stiffness="50000" springlength="0.0141421">
      <site site="v18_centre" />
      <site site="v26_centre" />
    </spatial>
    <spatial name="s116" stiffness="50000" springlength="0.0141421">
      <site site="v4_centre" />
      <site site="v11_centre" />
    </spatial>
    <spatial name="s117" stiffness="50000" springlength="0.0141421">
      <site site="v12_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="s118" stiffness="50000" springlength="0.0141421">
      <site site="v21_centre" />
      <site site="v29_centre" />
    </spatial>
    <spatial name="s119" stiffness="50000" springlength="0.0141421">
      <site site="v6_centre" />
      <site site="v14_centre" />
    </spatial>
    <spatial name="s120" stiffness="50000" springlength="0.0141421">
      <site site="v15_centre" />
      <site site="v23_centre" />
    </spatial>
    <spatial name="s121" stiffness="50000" springlength="0.0141421">
      <site site="v24_centre" />
      <site site="v32_centre" />
    </spatial>
    <spatial name="s122" stiffness="50000" springlength="0.0141421">
      <site site="v10_centre" />
      <site site="v18_centre" />
    </spatial>
    <spatial name="s123" stiffness="50000" springlength="0.0141421">
      <site site="v19_centre" />
      <site site="v27_centre" />
    </spatial>
    <spatial name="s124" stiffness="50000" springlength="0.0141421">
      <site site="v1_centre" />
      <site site="v4_centre" />
    </spatial>
    <spatial name="s125" stiffness="50000" springlength="0.0141421">
      <site site="v5_centre" />
      <site site="v12_centre" />
    </spatial>
    <spatial name="s126" stiffness="50000" springlength="0.0141421">
      <site site="v13_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s127" stiffness="50000" springlength="0.0141421">
      <site site="v22_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s128" stiffness="50000" springlength="0.0141421">
      <site site="v3_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="s129" stiffness="50000" springlength="0.0141421">
      <site site="v7_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="s130" stiffness="50000" springlength="0.0141421">
      <site site="v16_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="s131" stiffness="50000" springlength="0.0141421">
      <site site="v25_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="s132" stiffness="50000" springlength="0.0141421">
      <site site="v8_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="s133" stiffness="50000" springlength="0.0141421">
      <site site="v17_centre" />
      <site site="v29_centre" />
    </spatial>
    <spatial name="s134" stiffness="50000" springlength="0.0141421">
      <site site="v11_centre" />
      <site site="v23_centre" />
    </spatial>
    <spatial name="s135" stiffness="50000" springlength="0.0141421">
      <site site="v20_centre" />
      <site site="v32_centre" />
    </spatial>
    <spatial name="s136" stiffness="50000" springlength="0.0141421">
      <site site="v9_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s137" stiffness="50000" springlength="0.0141421">
      <site site="v18_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s138" stiffness="50000" springlength="0.0141421">
      <site site="v0_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="s139" stiffness="50000" springlength="0.0141421">
      <site site="v4_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="s140" stiffness="50000" springlength="0.0141421">
      <site site="v12_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="s141" stiffness="50000" springlength="0.0141421">
      <site site="v21_centre" />
      <site site="v33_centre" />
    </spatial>
    <spatial name="s142" stiffness="50000" springlength="0.0141421">
      <site site="v10_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="s143" stiffness="50000" springlength="0.0141421">
      <site site="v19_centre" />
      <site site="v31_centre" />
    </spatial>
    <spatial name="s144" stiffness="50000" springlength="0.0141421">
      <site site="v1_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="s145" stiffness="50000" springlength="0.0141421">
      <site site="v5_centre" />
      <site site="v16_centre" />
    </spatial>
    <spatial name="s146" stiffness="50000" springlength="0.0141421">
      <site site="v13_centre" />
      <site site="v25_centre" />
    </spatial>
    <spatial name="s147" stiffness="50000" springlength="0.0141421">
      <site site="v22_centre" />
      <site site="v34_centre" />
    </spatial>
    <spatial name="s148" stiffness="50000" springlength="0.0141421">
      <site site="v11_centre" />
      <site site="v17_centre" />
    </spatial>
    <spatial name="s149" stiffness="50000" springlength="0.0141421">
      <site site="v20_centre" />
      <site site="v26_centre" />
    </spatial>
    <spatial name="s150" stiffness="50000" springlength="0.0141421">
      <site site="v14_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="s151" stiffness="50000" springlength="0.0141421">
      <site site="v23_centre" />
      <site site="v29_centre" />
    </spatial>
    <spatial name="s152" stiffness="50000" springlength="0.0141421">
      <site site="v4_centre" />
      <site site="v9_centre" />
    </spatial>
    <spatial name="s153" stiffness="50000" springlength="0.0141421">
      <site site="v12_centre" />
      <site site="v18_centre" />
    </spatial>
    <spatial name="s154" stiffness="50000" springlength="0.0141421">
      <site site="v21_centre" />
      <site site="v27_centre" />
    </spatial>
    <spatial name="s155" stiffness="50000" springlength="0.0141421">
      <site site="v2_centre" />
      <site site="v4_centre" />
    </spatial>
    <spatial name="s156" stiffness="50000" springlength="0.0141421">
      <site site="v6_centre" />
      <site site="v12_centre" />
    </spatial>
    <spatial name="s157" stiffness="50000" springlength="0.0141421">
      <site site="v15_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="s158" stiffness="50000" springlength="0.0141421">
      <site site="v24_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="s159" stiffness="50000" springlength="0.0141421">
      <site site="v5_centre" />
      <site site="v10_centre" />
    </spatial>
    <spatial name="s160" stiffness="50000" springlength="0.0141421">
      <site site="v13_centre" />
      <site site="v19_centre" />
    </spatial>
    <spatial name="s161" stiffness="50000" springlength="0.0141421">
      <site site="v22_centre" />
      <site site="v28_centre" />
    </spatial>
    <spatial name="s162" stiffness="50000" springlength="0.0141421">
      <site site="v3_centre" />
      <site site="v5_centre" />
    </spatial>
    <spatial name="s163" stiffness="50000" springlength="0.0141421">
      <site site="v7_centre" />
      <site site="v13_centre" />
    </spatial>
    <spatial name="s164" stiffness="50000" springlength="0.0141421">
      <site site="v16_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="s165" stiffness="50000" springlength="0.0141421">
      <site site="v25_centre" />
      <site site="v31_centre" />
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
      <joint joint="v17_x" coef="-1" />
      <joint joint="v18_x" coef="1" />
    </fixed>
    <fixed name="d1y" damping="316.228" springlength="0">
      <joint joint="v17_y" coef="-1" />
      <joint joint="v18_y" coef="1" />
    </fixed>
    <fixed name="d1z" damping="316.228" springlength="0">
      <joint joint="v17_z" coef="-1" />
      <joint joint="v18_z" coef="1" />
    </fixed>
    <fixed name="d2x" damping="316.228" springlength="0">
      <joint joint="v26_x" coef="-1" />
      <joint joint="v27_x" coef="1" />
    </fixed>
    <fixed name="d2y" damping="316.228" springlength="0">
      <joint joint="v26_y" coef="-1" />
      <joint joint="v27_y" coef="1" />
    </fixed>
    <fixed name="d2z" damping="316.228" springlength="0">
      <joint joint="v26_z" coef="-1" />
      <joint joint="v27_z" coef="1" />
    </fixed>
    <fixed name="d3x" damping="316.228" springlength="0">
      <joint joint="v11_x" coef="-1" />
      <joint joint="v12_x" coef="1" />
    </fixed>
    <fixed name="d3y" damping="316.228" springlength="0">
      <joint joint="v11_y" coef="-1" />
      <joint joint="v12_y" coef="1" />
    </fixed>
    <fixed name="d3z" damping="316.228" springlength="0">
      <joint joint="v11_z" coef="-1" />
      <joint joint="v12_z" coef="1" />
    </fixed>
    <fixed name="d4x" damping="316.228" springlength="0">
      <joint joint="v20_x" coef="-1" />
      <joint joint="v21_x" coef="1" />
    </fixed>
    <fixed name="d4y" damping="316.228" springlength="0">
      <joint joint="v20_y" coef="-1" />
      <joint joint="v21_y" coef="1" />
    </fixed>
    <fixed name="d4z" damping="316.228" springlength="0">
      <joint joint="v20_z" coef="-1" />
      <joint joint="v21_z" coef="1" />
    </fixed>
    <fixed name="d5x" damping="316.228" springlength="0">
      <joint joint="v29_x" coef="-1" />
      <joint joint="v30_x" coef="1" />
    </fixed>
    <fixed name="d5y" damping="316.228" springlength="0">
      <joint joint="v29_y" coef="-1" />
      <joint joint="v30_y" coef="1" />
    </fixed>
    <fixed name="d5z" damping="316.228" springlength="0">
      <joint joint="v29_z" coef="-1" />
      <joint joint="v30_z" coef="1" />
    </fixed>
    <fixed name="d6x" damping="316.228" springlength="0">
      <joint joint="v14_x" coef="-1" />
      <joint joint="v15_x" coef="1" />
    </fixed>
    <fixed name="d6y" damping="316.228" springlength="0">
      <joint joint="v14_y" coef="-1" />
      <joint joint="v15_y" coef="1" />
    </fixed>
    <fixed name="d6z" damping="316.228" springlength="0">
      <joint joint="v14_z" coef="-1" />
      <joint joint="v15_z" coef="1" />
    </fixed>
    <fixed name="d7x" damping="316.228" springlength="0">
      <joint joint="v23_x" coef="-1" />
      <joint joint="v24_x" coef="1" />
    </fixed>
    <fixed name="d7y" damping="316.228" springlength="0">
      <joint joint="v23_y" coef="-1" />
      <joint joint="v24_y" coef="1" />
    </fixed>
    <fixed name="d7z" damping="316.228" springlength="0">
      <joint joint="v23_z" coef="-1" />
      <joint joint="v24_z" coef="1" />
    </fixed>
    <fixed name="d8x" damping="316.228" springlength="0">
      <joint joint="v32_x" coef="-1" />
      <joint joint="v33_x" coef="1" />
    </fixed>
    <fixed name="d8y" damping="316.228" springlength="0">
      <joint joint="v32_y" coef="-1" />
      <joint joint="v33_y" coef="1" />
    </fixed>
    <fixed name="d8z" damping="316.228" springlength="0">
      <joint joint="v32_z" coef="-1" />
      <joint joint="v33_z" coef="1" />
    </fixed>
    <fixed name="d9x" damping="316.228" springlength="0">
      <joint joint="v9_x" coef="-1" />
      <joint joint="v10_x" coef="1" />
    </fixed>
    <fixed name="d9y" damping="316.228" springlength="0">
      <joint joint="v9_y" coef="-1" />
      <joint joint="v10_y" coef="1" />
    </fixed>
    <fixed name="d9z" damping="316.228" springlength="0">
      <joint joint="v9_z" coef="-1" />
      <joint joint="v10_z" coef="1" />
    </fixed>
    <fixed name="d10x" damping="316.228" springlength="0">
      <joint joint="v18_x" coef="-1" />
      <joint joint="v19_x" coef="1" />
    </fixed>
    <fixed name="d10y" damping="316.228" springlength="0">
      <joint joint="v18_y" coef="-1" />
      <joint joint="v19_y" coef="1" />
    </fixed>
    <fixed name="d10z" damping="316.228" springlength="0">
      <joint joint="v18_z" coef="-1" />
      <joint joint="v19_z" coef="1" />
    </fixed>
    <fixed name="d11x" damping="316.228" springlength="0">
      <joint joint="v27_x" coef="-1" />
      <joint joint="v28_x" coef="1" />
    </fixed>
    <fixed name="d11y" damping="316.228" springlength="0">
      <joint joint="v27_y" coef="-1" />
      <joint joint="v28_y" coef="1" />
    </fixed>
    <fixed name="d11z" damping="316.228" springlength="0">
      <joint joint="v27_z" coef="-1" />
      <joint joint="v28_z" coef="1" />
    </fixed>
    <fixed name="d12x" damping="316.228" springlength="0">
      <joint joint="v0_x" coef="-1" />
      <joint joint="v1_x" coef="1" />
    </fixed>
    <fixed name="d12y" damping="316.228" springlength="0">
      <joint joint="v0_y" coef="-1" />
      <joint joint="v1_y" coef="1" />
    </fixed>
    <fixed name="d12z" damping="316.228" springlength="0">
      <joint joint="v0_z" coef="-1" />
      <joint joint="v1_z" coef="1" />
    </fixed>
    <fixed name="d13x" damping="316.228" springlength="0">
      <joint joint="v4_x" coef="-1" />
      <joint joint="v5_x" coef="1" />
    </fixed>
    <fixed name="d13y" damping="316.228" springlength="0">
      <joint joint="v4_y" coef="-1" />
      <joint joint="v5_y" coef="1" />
    </fixed>
    <fixed name="d13z" damping="316.228" springlength="0">
      <joint joint="v4_z" coef="-1" />
      <joint joint="v5_z" coef="1" />
    </fixed>
    <fixed name="d14x" damping="316.228" springlength="0">
      <joint joint="v12_x" coef="-1" />
      <joint joint="v13_x" coef="1" />
    </fixed>
    <fixed name="d14y" damping="316.228" springlength="0">
      <joint joint="v12_y" coef="-1" />
      <joint joint="v13_y" coef="1" />
    </fixed>
    <fixed name="d14z" damping="316.228" springlength="0">
      <joint joint="v12_z" coef="-1" />
      <joint joint="v13_z" coef="1" />
    </fixed>
    <fixed name="d15x" damping="316.228" springlength="0">
      <joint joint="v21_x" coef="-1" />
      <joint joint="v22_x" coef="1" />
    </fixed>
    <fixed name="d15y" damping="316.228" springlength="0">
      <joint joint="v21_y" coef="-1" />
      <joint joint="v22_y" coef="1" />
    </fixed>
    <fixed name="d15z" damping="316.228" springlength="0">
      <joint joint="v21_z" coef="-1" />
      <joint joint="v22_z" coef="1" />
    </fixed>
    <fixed name="d16x" damping="316.228" springlength="0">
      <joint joint="v30_x" coef="-1" />
      <joint joint="v31_x" coef="1" />
    </fixed>
    <fixed name="d16y" damping="316.228" springlength="0">
      <joint joint="v30_y" coef="-1" />
      <joint joint="v31_y" coef="1" />
    </fixed>
    <fixed name="d16z" damping="316.228" springlength="0">
      <joint joint="v30_z" coef="-1" />
      <joint joint="v31_z" coef="1" />
    </fixed>
    <fixed name="d17x" damping="316.228" springlength="0">
      <joint joint="v2_x" coef="-1" />
      <joint joint="v3_x" coef="1" />
    </fixed>
    <fixed name="d17y" damping="316.228" springlength="0">
      <joint joint="v2_y" coef="-1" />
      <joint joint="v3_y" coef="1" />
    </fixed>
    <fixed name="d17z" damping="316.228" springlength="0">
      <joint joint="v2_z" coef="-1" />
      <joint joint="v3_z" coef="1" />
    </fixed>
    <fixed name="d18x" damping="316.228" springlength="0">
      <joint joint="v6_x" coef="-1" />
      <joint joint="v7_x" coef="1" />
    </fixed>
    <fixed name="d18y" damping="316.228" springlength="0">
      <joint joint="v6_y" coef="-1" />
      <joint joint="v7_y" coef="1" />
    </fixed>
    <fixed name="d18z" damping="316.228" springlength="0">
      <joint joint="v6_z" coef="-1" />
      <joint joint="v7_z" coef="1" />
    </fixed>
    <fixed name="d19x" damping="316.228" springlength="0">
      <joint joint="v15_x" coef="-1" />
      <joint joint="v16_x" coef="1" />
    </fixed>
    <fixed name="d19y" damping="316.228" springlength="0">
      <joint joint="v15_y" coef="-1" />
      <joint joint="v16_y" coef="1" />
    </fixed>
    <fixed name="d19z" damping="316.228" springlength="0">
      <joint joint="v15_z" coef="-1" />
      <joint joint="v16_z" coef="1" />
    </fixed>
    <fixed name="d20x" damping="316.228" springlength="0">
      <joint joint="v24_x" coef="-1" />
      <joint joint="v25_x" coef="1" />
    </fixed>
    <fixed name="d20y" damping="316.228" springlength="0">
      <joint joint="v24_y" coef="-1" />
      <joint joint="v25_y" coef="1" />
    </fixed>
    <fixed name="d20z" damping="316.228" springlength="0">
      <joint joint="v24_z" coef="-1" />
      <joint joint="v25_z" coef="1" />
    </fixed>
    <fixed name="d21x" damping="316.228" springlength="0">
      <joint joint="v33_x" coef="-1" />
      <joint joint="v34_x" coef="1" />
    </fixed>
    <fixed name="d21y" damping="316.228" springlength="0">
      <joint joint="v33_y" coef="-1" />
      <joint joint="v34_y" coef="1" />
    </fixed>
    <fixed name="d21z" damping="316.228" springlength="0">
      <joint joint="v33_z" coef="-1" />
      <joint joint="v34_z" coef="1" />
    </fixed>
    <fixed name="d22x" damping="316.228" springlength="0">
      <joint joint="v8_x" coef="-1" />
      <joint joint="v11_x" coef="1" />
    </fixed>
    <fixed name="d22y" damping="316.228" springlength="0">
      <joint joint="v8_y" coef="-1" />
      <joint joint="v11_y" coef="1" />
    </fixed>
    <fixed name="d22z" damping="316.228" springlength="0">
      <joint joint="v8_z" coef="-1" />
      <joint joint="v11_z" coef="1" />
    </fixed>
    <fixed name="d23x" damping="316.228" springlength="0">
      <joint joint="v17_x" coef="-1" />
      <joint joint="v20_x" coef="1" />
    </fixed>
    <fixed name="d23y" damping="316.228" springlength="0">
      <joint joint="v17_y" coef="-1" />
      <joint joint="v20_y" coef="1" />
    </fixed>
    <fixed name="d23z" damping="316.228" springlength="0">
      <joint joint="v17_z" coef="-1" />
      <joint joint="v20_z" coef="1" />
    </fixed>
    <fixed name="d24x" damping="316.228" springlength="0">
      <joint joint="v26_x" coef="-1" />
      <joint joint="v29_x" coef="1" />
    </fixed>
    <fixed name="d24y" damping="316.228" springlength="0">
      <joint joint="v26_y" coef="-1" />
      <joint joint="v29_y" coef="1" />
    </fixed>
    <fixed name="d24z" damping="316.228" springlength="0">
      <joint joint="v26_z" coef="-1" />
      <joint joint="v29_z" coef="1" />
    </fixed>
    <fixed name="d25x" damping="316.228" springlength="0">
      <joint joint="v11_x" coef="-1" />
      <joint joint="v14_x" coef="1" />
    </fixed>
    <fixed name="d25y" damping="316.228" springlength="0">
      <joint joint="v11_y" coef="-1" />
      <joint joint="v14_y" coef="1" />
    </fixed>
    <fixed name="d25z" damping="316.228" springlength="0">
      <joint joint="v11_z" coef="-1" />
      <joint joint="v14_z" coef="1" />
    </fixed>
    <fixed name="d26x" damping="316.228" springlength="0">
      <joint joint="v20_x" coef="-1" />
      <joint joint="v23_x" coef="1" />
    </fixed>
    <fixed name="d26y" damping="316.228" springlength="0">
      <joint joint="v20_y" coef="-1" />
      <joint joint="v23_y" coef="1" />
    </fixed>
    <fixed name="d26z" damping="316.228" springlength="0">
      <joint joint="v20_z" coef="-1" />
      <joint joint="v23_z" coef="1" />
    </fixed>
    <fixed name="d27x" damping="316.228" springlength="0">
      <joint joint="v29_x" coef="-1" />
      <joint joint="v32_x" coef="1" />
    </fixed>
    <fixed name="d27y" damping="316.228" springlength="0">
      <joint joint="v29_y" coef="-1" />
      <joint joint="v32_y" coef="1" />
    </fixed>
    <fixed name="d27z" damping="316.228" springlength="0">
      <joint joint="v29_z" coef="-1" />
      <joint joint="v32_z" coef="1" />
    </fixed>
    <fixed name="d28x" damping="316.228" springlength="0">
      <joint joint="v9_x" coef="-1" />
      <joint joint="v12_x" coef="1" />
    </fixed>
    <fixed name="d28y" damping="316.228" springlength="0">
      <joint joint="v9_y" coef="-1" />
      <joint joint="v12_y" coef="1" />
    </fixed>
    <fixed name="d28z" damping="316.228" springlength="0">
      <joint joint="v9_z" coef="-1" />
      <joint joint="v12_z" coef="1" />
    </fixed>
    <fixed name="d29x" damping="316.228" springlength="0">
      <joint joint="v18_x" coef="-1" />
      <joint joint="v21_x" coef="1" />
    </fixed>
    <fixed name="d29y" damping="316.228" springlength="0">
      <joint joint="v18_y" coef="-1" />
      <joint joint="v21_y" coef="1" />
    </fixed>
    <fixed name="d29z" damping="316.228" springlength="0">
      <joint joint="v18_z" coef="-1" />
      <joint joint="v21_z" coef="1" />
    </fixed>
    <fixed name="d30x" damping="316.228" springlength="0">
      <joint joint="v27_x" coef="-1" />
      <joint joint="v30_x" coef="1" />
    </fixed>
    <fixed name="d30y" damping="316.228" springlength="0">
      <joint joint="v27_y" coef="-1" />
      <joint joint="v30_y" coef="1" />
    </fixed>
    <fixed name="d30z" damping="316.228" springlength="0">
      <joint joint="v27_z" coef="-1" />
      <joint joint="v30_z" coef="1" />
    </fixed>
    <fixed name="d31x" damping="316.228" springlength="0">
      <joint joint="v0_x" coef="-1" />
      <joint joint="v2_x" coef="1" />
    </fixed>
    <fixed name="d31y" damping="316.228" springlength="0">
      <joint joint="v0_y" coef="-1" />
      <joint joint="v2_y" coef="1" />
    </fixed>
    <fixed name="d31z" damping="316.228" springlength="0">
      <joint joint="v0_z" coef="-1" />
      <joint joint="v2_z" coef="1" />
    </fixed>
    <fixed name="d32x" damping="316.228" springlength="0">
      <joint joint="v4_x" coef="-1" />
      <joint joint="v6_x" coef="1" />
    </fixed>
    <fixed name="d32y" damping="316.228" springlength="0">
      <joint joint="v4_y" coef="-1" />
      <joint joint="v6_y" coef="1" />
    </fixed>
    <fixed name="d32z" damping="316.228" springlength="0">
      <joint joint="v4_z" coef="-1" />
      <joint joint="v6_z" coef="1" />
    </fixed>
    <fixed name="d33x" damping="316.228" springlength="0">
      <joint joint="v12_x" coef="-1" />
      <joint joint="v15_x" coef="1" />
    </fixed>
    <fixed name="d33y" damping="316.228" springlength="0">
      <joint joint="v12_y" coef="-1" />
      <joint joint="v15_y" coef="1" />
    </fixed>
    <fixed name="d33z" damping="316.228" springlength="0">
      <joint joint="v12_z" coef="-1" />
      <joint joint="v15_z" coef="1" />
    </fixed>
    <fixed name="d34x" damping="316.228" springlength="0">
      <joint joint="v21_x" coef="-1" />
      <joint joint="v24_x" coef="1" />
    </fixed>
    <fixed name="d34y" damping="316.228" springlength="0">
      <joint joint="v21_y" coef="-1" />
      <joint joint="v24_y" coef="1" />
    </fixed>
    <fixed name="d34z" damping="316.228" springlength="0">
      <joint joint="v21_z" coef="-1" />
      <joint joint="v24_z" coef="1" />
    </fixed>
    <fixed name="d35x" damping="316.228" springlength="0">
      <joint joint="v30_x" coef="-1" />
      <joint joint="v33_x" coef="1" />
    </fixed>
    <fixed name="d35y" damping="316.228" springlength="0">
      <joint joint="v30_y" coef="-1" />
      <joint joint="v33_y" coef="1" />
    </fixed>
    <fixed name="d35z" damping="316.228" springlength="0">
      <joint joint="v30_z" coef="-1" />
      <joint joint="v33_z" coef="1" />
    </fixed>
    <fixed name="d36x" damping="316.228" springlength="0">
      <joint joint="v10_x" coef="-1" />
      <joint joint="v13_x" coef="1" />
    </fixed>
    <fixed name="d36y" damping="316.228" springlength="0">
      <joint joint="v10_y" coef="-1" />
      <joint joint="v13_y" coef="1" />
    </fixed>
    <fixed name="d36z" damping="316.228" springlength="0">
      <joint joint="v10_z" coef="-1" />
      <joint joint="v13_z" coef="1" />
    </fixed>
    <fixed name="d37x" damping="316.228" springlength="0">
      <joint joint="v19_x" coef="-1" />
      <joint joint="v22_x" coef="1" />
    </fixed>
    <fixed name="d37y" damping="316.228" springlength="0">
      <joint joint="v19_y" coef="-1" />
      <joint joint="v22_y" coef="1" />
    </fixed>
    <fixed name="d37z" damping="316.228" springlength="0">
      <joint joint="v19_z" coef="-1" />
      <joint joint="v22_z" coef="1" />
    </fixed>
    <fixed name="d38x" damping="316.228" springlength="0">
      <joint joint="v28_x" coef="-1" />
      <joint joint="v31_x" coef="1" />
    </fixed>
    <fixed name="d38y" damping="316.228" springlength="0">
      <joint joint="v28_y" coef="-1" />
      <joint joint="v31_y" coef="1" />
    </fixed>
    <fixed name="d38z" damping="316.228" springlength="0">
      <joint joint="v28_z" coef="-1" />
      <joint joint="v31_z" coef="1" />
    </fixed>
    <fixed name="d39x" damping="316.228" springlength="0">
      <joint joint="v1_x" coef="-1" />
      <joint joint="v3_x" coef="1" />
    </fixed>
    <fixed name="d39y" damping="316.228" springlength="0">
      <joint joint="v1_y" coef="-1" />
      <joint joint="v3_y" coef="1" />
    </fixed>
    <fixed name="d39z" damping="316.228" springlength="0">
      <joint joint="v1_z" coef="-1" />
      <joint joint="v3_z" coef="1" />
    </fixed>
    <fixed name="d40x" damping="316.228" springlength="0">
      <joint joint="v5_x" coef="-1" />
      <joint joint="v7_x" coef="1" />
    </fixed>
    <fixed name="d40y" damping="316.228" springlength="0">
      <joint joint="v5_y" coef="-1" />
      <joint joint="v7_y" coef="1" />
    </fixed>
    <fixed name="d40z" damping="316.228" springlength="0">
      <joint joint="v5_z" coef="-1" />
      <joint joint="v7_z" coef="1" />
    </fixed>
    <fixed name="d41x" damping="316.228" springlength="0">
      <joint joint="v13_x" coef="-1" />
      <joint joint="v16_x" coef="1" />
    </fixed>
    <fixed name="d41y" damping="316.228" springlength="0">
      <joint joint="v13_y" coef="-1" />
      <joint joint="v16_y" coef="1" />
    </fixed>
    <fixed name="d41z" damping="316.228" springlength="0">
      <joint joint="v13_z" coef="-1" />
      <joint joint="v16_z" coef="1" />
    </fixed>
    <fixed name="d42x" damping="316.228" springlength="0">
      <joint joint="v22_x" coef="-1" />
      <joint joint="v25_x" coef="1" />
    </fixed>
    <fixed name="d42y" damping="316.228" springlength="0">
      <joint joint="v22_y" coef="-1" />
      <joint joint="v25_y" coef="1" />
    </fixed>
    <fixed name="d42z" damping="316.228" springlength="0">
      <joint joint="v22_z" coef="-1" />
      <joint joint="v25_z" coef="1" />
    </fixed>
    <fixed name="d43x" damping="316.228" springlength="0">
      <joint joint="v31_x" coef="-1" />
      <joint joint="v34_x" coef="1" />
    </fixed>
    <fixed name="d43y" damping="316.228" springlength="0">
      <joint joint="v31_y" coef="-1" />
      <joint joint="v34_y" coef="1" />
    </fixed>
    <fixed name="d43z" damping="316.228" springlength="0">
      <joint joint="v31_z" coef="-1" />
      <joint joint="v34_z" coef="1" />
    </fixed>
    <fixed name="d44x" damping="316.228" springlength="0">
      <joint joint="v8_x" coef="-1" />
      <joint joint="v17_x" coef="1" />
    </fixed>
    <fixed name="d44y" damping="316.228" springlength="0">
      <joint joint="v8_y" coef="-1" />
      <joint joint="v17_y" coef="1" />
    </fixed>
    <fixed name="d44z" damping="316.228" springlength="0">
      <joint joint="v8_z" coef="-1" />
      <joint joint="v17_z" coef="1" />
    </fixed>
    <fixed name="d45x" damping="316.228" springlength="0">
      <joint joint="v17_x" coef="-1" />
      <joint joint="v26_x" coef="1" />
    </fixed>
    <fixed name="d45y" damping="316.228" springlength="0">
      <joint joint="v17_y" coef="-1" />
      <joint joint="v26_y" coef="1" />
    </fixed>
    <fixed name="d45z" damping="316.228" springlength="0">
      <joint joint="v17_z" coef="-1" />
      <joint joint="v26_z" coef="1" />
    </fixed>
    <fixed name="d46x" damping="316.228" springlength="0">
      <joint joint="v11_x" coef="-1" />
      <joint joint="v20_x" coef="1" />
    </fixed>
    <fixed name="d46y" damping="316.228" springlength="0">
      <joint joint="v11_y" coef="-1" />
      <joint joint="v20_y" coef="1" />
    </fixed>
    <fixed name="d46z" damping="316.228" springlength="0">
      <joint joint="v11_z" coef="-1" />
      <joint joint="v20_z" coef="1" />
    </fixed>
    <fixed name="d47x" damping="316.228" springlength="0">
      <joint joint="v20_x" coef="-1" />
      <joint joint="v29_x" coef="1" />
    </fixed>
    <fixed name="d47y" damping="316.228" springlength="0">
      <joint joint="v20_y" coef="-1" />
      <joint joint="v29_y" coef="1" />
    </fixed>
    <fixed name="d47z" damping="316.228" springlength="0">
      <joint joint="v20_z" coef="-1" />
      <joint joint="v29_z" coef="1" />
    </fixed>
    <fixed name="d48x" damping="316.228" springlength="0">
      <joint joint="v14_x" coef="-1" />
      <joint joint="v23_x" coef="1" />
    </fixed>
    <fixed name="d48y" damping="316.228" springlength="0">
      <joint joint="v14_y" coef="-1" />
      <joint joint="v23_y" coef="1" />
    </fixed>
    <fixed name="d48z" damping="316.228" springlength="0">
      <joint joint="v14_z" coef="-1" />
      <joint joint="v23_z" coef="1" />
    </fixed>
    <fixed name="d49x" damping="316.228" springlength="0">
      <joint joint="v23_x" coef="-1" />
      <joint joint="v32_x" coef="1" />
    </fixed>
    <fixed name="d49y" damping="316.228" springlength="0">
      <joint joint="v23_y" coef="-1" />
      <joint joint="v32_y" coef="1" />
    </fixed>
    <fixed name="d49z" damping="316.228" springlength="0">
      <joint joint="v23_z" coef="-1" />
      <joint joint="v32_z" coef="1" />
    </fixed>
    <fixed name="d50x" damping="316.228" springlength="0">
      <joint joint="v9_x" coef="-1" />
      <joint joint="v18_x" coef="1" />
    </fixed>
    <fixed name="d50y" damping="316.228" springlength="0">
      <joint joint="v9_y" coef="-1" />
      <joint joint="v18_y" coef="1" />
    </fixed>
    <fixed name="d50z" damping="316.228" springlength="0">
      <joint joint="v9_z" coef="-1" />
      <joint joint="v18_z" coef="1" />
    </fixed>
    <fixed name="d51x" damping="316.228" springlength="0">
      <joint joint="v18_x" coef="-1" />
      <joint joint="v27_x" coef="1" />
    </fixed>
    <fixed name="d51y" damping="316.228" springlength="0">
      <joint joint="v18_y" coef="-1" />
      <joint joint="v27_y" coef="1" />
    </fixed>
    <fixed name="d51z" damping="316.228" springlength="0">
      <joint joint="v18_z" coef="-1" />
      <joint joint="v27_z" coef="1" />
    </fixed>
    <fixed name="d52x" damping="316.228" springlength="0">
      <joint joint="v0_x" coef="-1" />
      <joint joint="v4_x" coef="1" />
    </fixed>
    <fixed name="d52y" damping="316.228" springlength="0">
      <joint joint="v0_y" coef="-1" />
      <joint joint="v4_y" coef="1" />
    </fixed>
    <fixed name="d52z" damping="316.228" springlength="0">
      <joint joint="v0_z" coef="-1" />
      <joint joint="v4_z" coef="1" />
    </fixed>
    <fixed name="d53x" damping="316.228" springlength="0">
      <joint joint="v4_x" coef="-1" />
      <joint joint="v12_x" coef="1" />
    </fixed>
    <fixed name="d53y" damping="316.228" springlength="0">
      <joint joint="v4_y" coef="-1" />
      <joint joint="v12_y" coef="1" />
    </fixed>
    <fixed name="d53z" damping="316.228" springlength="0">
      <joint joint="v4_z" coef="-1" />
      <joint joint="v12_z" coef="1" />
    </fixed>
    <fixed name="d54x" damping="316.228" springlength="0">
      <joint joint="v12_x" coef="-1" />
      <joint joint="v21_x" coef="1" />
    </fixed>
    <fixed name="d54y" damping="316.228" springlength="0">
      <joint joint="v12_y" coef="-1" />
      <joint joint="v21_y" coef="1" />
    </fixed>
    <fixed name="d54z" damping="316.228" springlength="0">
      <joint joint="v12_z" coef="-1" />
      <joint joint="v21_z" coef="1" />
    </fixed>
    <fixed name="d55x" damping="316.228" springlength="0">
      <joint joint="v21_x" coef="-1" />
      <joint joint="v30_x" coef="1" />
    </fixed>
    <fixed name="d55y" damping="316.228" springlength="0">
      <joint joint="v21_y" coef="-1" />
      <joint joint="v30_y" coef="1" />
    </fixed>
    <fixed name="d55z" damping="316.228" springlength="0">
      <joint joint="v21_z" coef="-1" />
      <joint joint="v30_z" coef="1" />
    </fixed>
    <fixed name="d56x" damping="316.228" springlength="0">
      <joint joint="v2_x" coef="-1" />
      <joint joint="v6_x" coef="1" />
    </fixed>
    <fixed name="d56y" damping="316.228" springlength="0">
      <joint joint="v2_y" coef="-1" />
      <joint joint="v6_y" coef="1" />
    </fixed>
    <fixed name="d56z" damping="316.228" springlength="0">
      <joint joint="v2_z" coef="-1" />
      <joint joint="v6_z" coef="1" />
    </fixed>
    <fixed name="d57x" damping="316.228" springlength="0">
      <joint joint="v6_x" coef="-1" />
      <joint joint="v15_x" coef="1" />
    </fixed>
    <fixed name="d57y" damping="316.228" springlength="0">
      <joint joint="v6_y" coef="-1" />
      <joint joint="v15_y" coef="1" />
    </fixed>
    <fixed name="d57z" damping="316.228" springlength="0">
      <joint joint="v6_z" coef="-1" />
      <joint joint="v15_z" coef="1" />
    </fixed>
    <fixed name="d58x" damping="316.228" springlength="0">
      <joint joint="v15_x" coef="-1" />
      <joint joint="v24_x" coef="1" />
    </fixed>
    <fixed name="d58y" damping="316.228" springlength="0">
      <joint joint="v15_y" coef="-1" />
      <joint joint="v24_y" coef="1" />
    </fixed>
    <fixed name="d58z" damping="316.228" springlength="0">
      <joint joint="v15_z" coef="-1" />
      <joint joint="v24_z" coef="1" />
    </fixed>
    <fixed name="d59x" damping="316.228" springlength="0">
      <joint joint="v24_x" coef="-1" />
      <joint joint="v33_x" coef="1" />
    </fixed>
    <fixed name="d59y" damping="316.228" springlength="0">
      <joint joint="v24_y" coef="-1" />
      <joint joint="v33_y" coef="1" />
    </fixed>
    <fixed name="d59z" damping="316.228" springlength="0">
      <joint joint="v24_z" coef="-1" />
      <joint joint="v33_z" coef="1" />
    </fixed>
    <fixed name="d60x" damping="316.228" springlength="0">
      <joint joint="v10_x" coef="-1" />
      <joint joint="v19_x" coef="1" />
    </fixed>
    <fixed name="d60y" damping="316.228" springlength="0">
      <joint joint="v10_y" coef="-1" />
      <joint joint="v19_y" coef="1" />
    </fixed>
    <fixed name="d60z" damping="316.228" springlength="0">
      <joint joint="v10_z" coef="-1" />
      <joint joint="v19_z" coef="1" />
    </fixed>
    <fixed name="d61x" damping="316.228" springlength="0">
      <joint joint="v19_x" coef="-1" />
      <joint joint="v28_x" coef="1" />
    </fixed>
    <fixed name="d61y" damping="316.228" springlength="0">
      <joint joint="v19_y" coef="-1" />
      <joint joint="v28_y" coef="1" />
    </fixed>
    <fixed name="d61z" damping="316.228" springlength="0">
      <joint joint="v19_z" coef="-1" />
      <joint joint="v28_z" coef="1" />
    </fixed>
    <fixed name="d62x" damping="316.228" springlength="0">
      <joint joint="v1_x" coef="-1" />
      <joint joint="v5_x" coef="1" />
    </fixed>
    <fixed name="d62y" damping="316.228" springlength="0">
      <joint joint="v1_y" coef="-1" />
      <joint joint="v5_y" coef="1" />
    </fixed>
    <fixed name="d62z" damping="316.228" springlength="0">
      <joint joint="v1_z" coef="-1" />
      <joint joint="v5_z" coef="1" />
    </fixed>
    <fixed name="d63x" damping="316.228" springlength="0">
      <joint joint="v5_x" coef="-1" />
      <joint joint="v13_x" coef="1" />
    </fixed>
    <fixed name="d63y" damping="316.228" springlength="0">
      <joint joint="v5_y" coef="-1" />
      <joint joint="v13_y" coef="1" />
    </fixed>
    <fixed name="d63z" damping="316.228" springlength="0">
      <joint joint="v5_z" coef="-1" />
      <joint joint="v13_z" coef="1" />
    </fixed>
    <fixed name="d64x" damping="316.228" springlength="0">
      <joint joint="v13_x" coef="-1" />
      <joint joint="v22_x" coef="1" />
    </fixed>
    <fixed name="d64y" damping="316.228" springlength="0">
      <joint joint="v13_y" coef="-1" />
      <joint joint="v22_y" coef="1" />
    </fixed>
    <fixed name="d64z" damping="316.228" springlength="0">
      <joint joint="v13_z" coef="-1" />
      <joint joint="v22_z" coef="1" />
    </fixed>
    <fixed name="d65x" damping="316.228" springlength="0">
      <joint joint="v22_x" coef="-1" />
      <joint joint="v31_x" coef="1" />
    </fixed>
    <fixed name="d65y" damping="316.228" springlength="0">
      <joint joint="v22_y" coef="-1" />
      <joint joint="v31_y" coef="1" />
    </fixed>
    <fixed name="d65z" damping="316.228" springlength="0">
      <joint joint="v22_z" coef="-1" />
      <joint joint="v31_z" coef="1" />
    </fixed>
    <fixed name="d66x" damping="316.228" springlength="0">
      <joint joint="v3_x" coef="-1" />
      <joint joint="v7_x" coef="1" />
    </fixed>
    <fixed name="d66y" damping="316.228" springlength="0">
      <joint joint="v3_y" coef="-1" />
      <joint joint="v7_y" coef="1" />
    </fixed>
    <fixed name="d66z" damping="316.228" springlength="0">
      <joint joint="v3_z" coef="-1" />
      <joint joint="v7_z" coef="1" />
    </fixed>
    <fixed name="d67x" damping="316.228" springlength="0">
      <joint joint="v7_x" coef="-1" />
      <joint joint="v16_x" coef="1" />
    </fixed>
    <fixed name="d67y" damping="316.228" springlength="0">
      <joint joint="v7_y" coef="-1" />
      <joint joint="v16_y" coef="1" />
    </fixed>
    <fixed name="d67z" damping="316.228" springlength="0">
      <joint joint="v7_z" coef="-1" />
      <joint joint="v16_z" coef="1" />
    </fixed>
    <fixed name="d68x" damping="316.228" springlength="0">
      <joint joint="v16_x" coef="-1" />
      <joint joint="v25_x" coef="1" />
    </fixed>
    <fixed name="d68y" damping="316.228" springlength="0">
      <joint joint="v16_y" coef="-1" />
      <joint joint="v25_y" coef="1" />
    </fixed>
    <fixed name="d68z" damping="316.228" springlength="0">
      <joint joint="v16_z" coef="-1" />
      <joint joint="v25_z" coef="1" />
    </fixed>
    <fixed name="d69x" damping="316.228" springlength="0">
      <joint joint="v25_x" coef="-1" />
      <joint joint="v34_x" coef="1" />
    </fixed>
    <fixed name="d69y" damping="316.228" springlength="0">
      <joint joint="v25_y" coef="-1" />
      <joint joint="v34_y" coef="1" />
    </fixed>
    <fixed name="d69z" damping="316.228" springlength="0">
      <joint joint="v25_z" coef="-1" />
      <joint joint="v34_z" coef="1" />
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
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v7_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v13_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v11_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v1_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v4_centre" />
      <site site="v9_centre" />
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
      <site site="v13_centre" />
      <pulley divisor="1.41421" />
      <site site="v5_centre" />
      <site site="v6_centre" />
      <pulley divisor="1.41421" />
      <site site="v5_centre" />
      <site site="v0_centre" />
      <pulley divisor="1.41421" />
      <site site="v5_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v5_centre" />
      <site site="v16_centre" />
      <pulley divisor="1.41421" />
      <site site="v5_centre" />
      <site site="v10_centre" />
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
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v6_centre" />
      <site site="v5_centre" />
      <pulley divisor="1.41421" />
      <site site="v6_centre" />
      <site site="v16_centre" />
      <pulley divisor="1.41421" />
      <site site="v6_centre" />
      <site site="v14_centre" />
      <pulley divisor="1.41421" />
      <site site="v6_centre" />
      <site site="v3_centre" />
      <pulley divisor="1.41421" />
      <site site="v6_centre" />
      <site site="v0_centre" />
      <pulley divisor="1.41421" />
      <site site="v6_centre" />
      <site site="v12_centre" />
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
      <site site="v16_centre" />
      <pulley divisor="1.41421" />
      <site site="v7_centre" />
      <site site="v4_centre" />
      <pulley divisor="1.41421" />
      <site site="v7_centre" />
      <site site="v2_centre" />
      <pulley divisor="1.41421" />
      <site site="v7_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v7_centre" />
      <site site="v1_centre" />
      <pulley divisor="1.41421" />
      <site site="v7_centre" />
      <site site="v13_centre" />
    </spatial>
    <spatial name="v8_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v8_centre" />
      <site site="v9_centre" />
      <pulley divisor="1" />
      <site site="v8_centre" />
      <site site="v11_centre" />
      <pulley divisor="1" />
      <site site="v8_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v8_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v8_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v8_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="v9_size" group="3" springlength="0.1">
      <pulley divisor="1" />
      <site site="v9_centre" />
      <site site="v8_centre" />
      <pulley divisor="1" />
      <site site="v9_centre" />
      <site site="v10_centre" />
      <pulley divisor="1" />
      <site site="v9_centre" />
      <site site="v12_centre" />
      <pulley divisor="1" />
      <site site="v9_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v9_centre" />
      <site site="v13_centre" />
      <pulley divisor="1.41421" />
      <site site="v9_centre" />
      <site site="v11_centre" />
      <pulley divisor="1.41421" />
      <site site="v9_centre" />
      <site site="v19_centre" />
      <pulley divisor="1.41421" />
      <site site="v9_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v9_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v9_centre" />
      <site site="v4_centre" />
    </spatial>
    <spatial name="v10_size" group="3" springlength="0.07">
      <pulley divisor="1" />
      <site site="v10_centre" />
      <site site="v9_centre" />
      <pulley divisor="1" />
      <site site="v10_centre" />
      <site site="v13_centre" />
      <pulley divisor="1" />
      <site site="v10_centre" />
      <site site="v19_centre" />
      <pulley divisor="1.41421" />
      <site site="v10_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v10_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v10_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v10_centre" />
      <site site="v5_centre" />
    </spatial>
    <spatial name="v11_size" group="3" springlength="0.1">
      <pulley divisor="1" />
      <site site="v11_centre" />
      <site site="v12_centre" />
      <pulley divisor="1" />
      <site site="v11_centre" />
      <site site="v8_centre" />
      <pulley divisor="1" />
      <site site="v11_centre" />
      <site site="v14_centre" />
      <pulley divisor="1" />
      <site site="v11_centre" />
      <site site="v20_centre" />
      <pulley divisor="1.41421" />
      <site site="v11_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v11_centre" />
      <site site="v9_centre" />
      <pulley divisor="1.41421" />
      <site site="v11_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v11_centre" />
      <site site="v4_centre" />
      <pulley divisor="1.41421" />
      <site site="v11_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v11_centre" />
      <site site="v17_centre" />
    </spatial>
    <spatial name="v12_size" group="3" springlength="0.16">
      <pulley divisor="1" />
      <site site="v12_centre" />
      <site site="v11_centre" />
      <pulley divisor="1" />
      <site site="v12_centre" />
      <site site="v13_centre" />
      <pulley divisor="1" />
      <site site="v12_centre" />
      <site site="v9_centre" />
      <pulley divisor="1" />
      <site site="v12_centre" />
      <site site="v15_centre" />
      <pulley divisor="1" />
      <site site="v12_centre" />
      <site site="v4_centre" />
      <pulley divisor="1" />
      <site site="v12_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v8_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v16_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v14_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v10_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v20_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v5_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v12_centre" />
      <site site="v6_centre" />
    </spatial>
    <spatial name="v13_size" group="3" springlength="0.12">
      <pulley divisor="1" />
      <site site="v13_centre" />
      <site site="v12_centre" />
      <pulley divisor="1" />
      <site site="v13_centre" />
      <site site="v10_centre" />
      <pulley divisor="1" />
      <site site="v13_centre" />
      <site site="v16_centre" />
      <pulley divisor="1" />
      <site site="v13_centre" />
      <site site="v5_centre" />
      <pulley divisor="1" />
      <site site="v13_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v13_centre" />
      <site site="v9_centre" />
      <pulley divisor="1.41421" />
      <site site="v13_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v13_centre" />
      <site site="v4_centre" />
      <pulley divisor="1.41421" />
      <site site="v13_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v13_centre" />
      <site site="v25_centre" />
      <pulley divisor="1.41421" />
      <site site="v13_centre" />
      <site site="v19_centre" />
      <pulley divisor="1.41421" />
      <site site="v13_centre" />
      <site site="v7_centre" />
    </spatial>
    <spatial name="v14_size" group="3" springlength="0.07">
      <pulley divisor="1" />
      <site site="v14_centre" />
      <site site="v15_centre" />
      <pulley divisor="1" />
      <site site="v14_centre" />
      <site site="v11_centre" />
      <pulley divisor="1" />
      <site site="v14_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v14_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v14_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v14_centre" />
      <site site="v6_centre" />
      <pulley divisor="1.41421" />
      <site site="v14_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="v15_size" group="3" springlength="0.12">
      <pulley divisor="1" />
      <site site="v15_centre" />
      <site site="v14_centre" />
      <pulley divisor="1" />
      <site site="v15_centre" />
      <site site="v16_centre" />
      <pulley divisor="1" />
      <site site="v15_centre" />
      <site site="v12_centre" />
      <pulley divisor="1" />
      <site site="v15_centre" />
      <site site="v6_centre" />
      <pulley divisor="1" />
      <site site="v15_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v11_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v13_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v25_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v7_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v4_centre" />
      <pulley divisor="1.41421" />
      <site site="v15_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="v16_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v16_centre" />
      <site site="v15_centre" />
      <pulley divisor="1" />
      <site site="v16_centre" />
      <site site="v13_centre" />
      <pulley divisor="1" />
      <site site="v16_centre" />
      <site site="v7_centre" />
      <pulley divisor="1" />
      <site site="v16_centre" />
      <site site="v25_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v6_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v5_centre" />
      <pulley divisor="1.41421" />
      <site site="v16_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="v17_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v17_centre" />
      <site site="v18_centre" />
      <pulley divisor="1" />
      <site site="v17_centre" />
      <site site="v20_centre" />
      <pulley divisor="1" />
      <site site="v17_centre" />
      <site site="v8_centre" />
      <pulley divisor="1" />
      <site site="v17_centre" />
      <site site="v26_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v9_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v29_centre" />
      <pulley divisor="1.41421" />
      <site site="v17_centre" />
      <site site="v11_centre" />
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
      <site site="v21_centre" />
      <pulley divisor="1" />
      <site site="v18_centre" />
      <site site="v9_centre" />
      <pulley divisor="1" />
      <site site="v18_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v20_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v8_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v28_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v26_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v10_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v18_centre" />
      <site site="v12_centre" />
    </spatial>
    <spatial name="v19_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v19_centre" />
      <site site="v18_centre" />
      <pulley divisor="1" />
      <site site="v19_centre" />
      <site site="v22_centre" />
      <pulley divisor="1" />
      <site site="v19_centre" />
      <site site="v10_centre" />
      <pulley divisor="1" />
      <site site="v19_centre" />
      <site site="v28_centre" />
      <pulley divisor="1.41421" />
      <site site="v19_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v19_centre" />
      <site site="v9_centre" />
      <pulley divisor="1.41421" />
      <site site="v19_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v19_centre" />
      <site site="v31_centre" />
      <pulley divisor="1.41421" />
      <site site="v19_centre" />
      <site site="v13_centre" />
    </spatial>
    <spatial name="v20_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v20_centre" />
      <site site="v21_centre" />
      <pulley divisor="1" />
      <site site="v20_centre" />
      <site site="v17_centre" />
      <pulley divisor="1" />
      <site site="v20_centre" />
      <site site="v23_centre" />
      <pulley divisor="1" />
      <site site="v20_centre" />
      <site site="v11_centre" />
      <pulley divisor="1" />
      <site site="v20_centre" />
      <site site="v29_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v8_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v32_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v26_centre" />
      <pulley divisor="1.41421" />
      <site site="v20_centre" />
      <site site="v14_centre" />
    </spatial>
    <spatial name="v21_size" group="3" springlength="0.18">
      <pulley divisor="1" />
      <site site="v21_centre" />
      <site site="v20_centre" />
      <pulley divisor="1" />
      <site site="v21_centre" />
      <site site="v22_centre" />
      <pulley divisor="1" />
      <site site="v21_centre" />
      <site site="v18_centre" />
      <pulley divisor="1" />
      <site site="v21_centre" />
      <site site="v24_centre" />
      <pulley divisor="1" />
      <site site="v21_centre" />
      <site site="v12_centre" />
      <pulley divisor="1" />
      <site site="v21_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v25_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v19_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v11_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v31_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v29_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v13_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v9_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v21_centre" />
      <site site="v15_centre" />
    </spatial>
    <spatial name="v22_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v22_centre" />
      <site site="v21_centre" />
      <pulley divisor="1" />
      <site site="v22_centre" />
      <site site="v19_centre" />
      <pulley divisor="1" />
      <site site="v22_centre" />
      <site site="v25_centre" />
      <pulley divisor="1" />
      <site site="v22_centre" />
      <site site="v13_centre" />
      <pulley divisor="1" />
      <site site="v22_centre" />
      <site site="v31_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v10_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v34_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v28_centre" />
      <pulley divisor="1.41421" />
      <site site="v22_centre" />
      <site site="v16_centre" />
    </spatial>
    <spatial name="v23_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v23_centre" />
      <site site="v24_centre" />
      <pulley divisor="1" />
      <site site="v23_centre" />
      <site site="v20_centre" />
      <pulley divisor="1" />
      <site site="v23_centre" />
      <site site="v14_centre" />
      <pulley divisor="1" />
      <site site="v23_centre" />
      <site site="v32_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v11_centre" />
      <pulley divisor="1.41421" />
      <site site="v23_centre" />
      <site site="v29_centre" />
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
      <site site="v21_centre" />
      <pulley divisor="1" />
      <site site="v24_centre" />
      <site site="v15_centre" />
      <pulley divisor="1" />
      <site site="v24_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v20_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v14_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v34_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v32_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v16_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v12_centre" />
      <pulley divisor="1.41421" />
      <site site="v24_centre" />
      <site site="v30_centre" />
    </spatial>
    <spatial name="v25_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v25_centre" />
      <site site="v24_centre" />
      <pulley divisor="1" />
      <site site="v25_centre" />
      <site site="v22_centre" />
      <pulley divisor="1" />
      <site site="v25_centre" />
      <site site="v16_centre" />
      <pulley divisor="1" />
      <site site="v25_centre" />
      <site site="v34_centre" />
      <pulley divisor="1.41421" />
      <site site="v25_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v25_centre" />
      <site site="v15_centre" />
      <pulley divisor="1.41421" />
      <site site="v25_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v25_centre" />
      <site site="v13_centre" />
      <pulley divisor="1.41421" />
      <site site="v25_centre" />
      <site site="v31_centre" />
    </spatial>
    <spatial name="v26_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v26_centre" />
      <site site="v27_centre" />
      <pulley divisor="1" />
      <site site="v26_centre" />
      <site site="v29_centre" />
      <pulley divisor="1" />
      <site site="v26_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v26_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v26_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v26_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="v27_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v27_centre" />
      <site site="v26_centre" />
      <pulley divisor="1" />
      <site site="v27_centre" />
      <site site="v28_centre" />
      <pulley divisor="1" />
      <site site="v27_centre" />
      <site site="v30_centre" />
      <pulley divisor="1" />
      <site site="v27_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v31_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v29_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v19_centre" />
      <pulley divisor="1.41421" />
      <site site="v27_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="v28_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v28_centre" />
      <site site="v27_centre" />
      <pulley divisor="1" />
      <site site="v28_centre" />
      <site site="v31_centre" />
      <pulley divisor="1" />
      <site site="v28_centre" />
      <site site="v19_centre" />
      <pulley divisor="1.41421" />
      <site site="v28_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v28_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v28_centre" />
      <site site="v22_centre" />
    </spatial>
    <spatial name="v29_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v29_centre" />
      <site site="v30_centre" />
      <pulley divisor="1" />
      <site site="v29_centre" />
      <site site="v26_centre" />
      <pulley divisor="1" />
      <site site="v29_centre" />
      <site site="v32_centre" />
      <pulley divisor="1" />
      <site site="v29_centre" />
      <site site="v20_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v17_centre" />
      <pulley divisor="1.41421" />
      <site site="v29_centre" />
      <site site="v23_centre" />
    </spatial>
    <spatial name="v30_size" group="3" springlength="0.13">
      <pulley divisor="1" />
      <site site="v30_centre" />
      <site site="v29_centre" />
      <pulley divisor="1" />
      <site site="v30_centre" />
      <site site="v31_centre" />
      <pulley divisor="1" />
      <site site="v30_centre" />
      <site site="v27_centre" />
      <pulley divisor="1" />
      <site site="v30_centre" />
      <site site="v33_centre" />
      <pulley divisor="1" />
      <site site="v30_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v26_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v34_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v32_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v28_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v20_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v18_centre" />
      <pulley divisor="1.41421" />
      <site site="v30_centre" />
      <site site="v24_centre" />
    </spatial>
    <spatial name="v31_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v31_centre" />
      <site site="v30_centre" />
      <pulley divisor="1" />
      <site site="v31_centre" />
      <site site="v28_centre" />
      <pulley divisor="1" />
      <site site="v31_centre" />
      <site site="v34_centre" />
      <pulley divisor="1" />
      <site site="v31_centre" />
      <site site="v22_centre" />
      <pulley divisor="1.41421" />
      <site site="v31_centre" />
      <site site="v27_centre" />
      <pulley divisor="1.41421" />
      <site site="v31_centre" />
      <site site="v33_centre" />
      <pulley divisor="1.41421" />
      <site site="v31_centre" />
      <site site="v21_centre" />
      <pulley divisor="1.41421" />
      <site site="v31_centre" />
      <site site="v19_centre" />
      <pulley divisor="1.41421" />
      <site site="v31_centre" />
      <site site="v25_centre" />
    </spatial>
    <spatial name="v32_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v32_centre" />
      <site site="v33_centre" />
      <pulley divisor="1" />
      <site site="v32_centre" />
      <site site="v29_centre" />
      <pulley divisor="1" />
      <site site="v32_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v32_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v32_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v32_centre" />
      <site site="v20_centre" />
    </spatial>
    <spatial name="v33_size" group="3" springlength="0.09">
      <pulley divisor="1" />
      <site site="v33_centre" />
      <site site="v32_centre" />
      <pulley divisor="1" />
      <site site="v33_centre" />
      <site site="v34_centre" />
      <pulley divisor="1" />
      <site site="v33_centre" />
      <site site="v30_centre" />
      <pulley divisor="1" />
      <site site="v33_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v29_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v31_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v23_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v25_centre" />
      <pulley divisor="1.41421" />
      <site site="v33_centre" />
      <site site="v21_centre" />
    </spatial>
    <spatial name="v34_size" group="3" springlength="0.06">
      <pulley divisor="1" />
      <site site="v34_centre" />
      <site site="v33_centre" />
      <pulley divisor="1" />
      <site site="v34_centre" />
      <site site="v31_centre" />
      <pulley divisor="1" />
      <site site="v34_centre" />
      <site site="v25_centre" />
      <pulley divisor="1.41421" />
      <site site="v34_centre" />
      <site site="v30_centre" />
      <pulley divisor="1.41421" />
      <site site="v34_centre" />
      <site site="v24_centre" />
      <pulley divisor="1.41421" />
      <site site="v34_centre" />
      <site site="v22_centre" />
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
  </actuator>
</mujoco>
