<mujoco model="three_quarter_body scene">
  <!-- three_quarter_body on a floor; the robot is in three_quarter_body.xml. Written by mjshift export-mjcf. -->
  <include file="three_quarter_body.xml" />
  <statistic extent="0.1" center="0.03 0.03 0.03" />
  <visual>
    <global azimuth="135" elevation="-25" />
    <headlight ambient="0.3 0.3 0.3" diffuse="0.6 0.6 0.6" />
  </visual>
  <asset>
    <texture type="2d" colorspace="auto" name="grid" builtin="checker" mark="edge" rgb1="0.92 0.92 0.92" rgb2="0.8 0.8 0.8" markrgb="0.55 0.55 0.55" width="64" height="64" />
    <material name="grid" texture="grid" texrepeat="50 50" texuniform="true" />
  </asset>
  <worldbody>
    <geom name="floor" size="0.5 0.5 0.01" type="plane" contype="0" conaffinity="0" material="grid" />
    <camera name="track" quat="0.779192 0.4964 0.205616 0.322752" pos="0.2256 -0.1333 0.1476" mode="trackcom" />
    <light name="sun" pos="0.03 0.03 0.6" type="directional" />
  </worldbody>
  <contact>
    <pair geom1="floor" geom2="v0_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v1_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v2_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v3_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v4_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v5_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v6_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v7_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v8_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v9_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v10_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v11_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v12_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v13_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v14_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v15_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v16_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v17_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v18_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v19_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v20_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v21_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v22_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v23_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v24_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v25_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v26_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v27_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v28_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v29_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v30_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v31_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v32_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v33_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v34_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v8_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v10_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v14_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v16_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v1_hull" geom2="v8_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v1_hull" geom2="v9_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v1_hull" geom2="v11_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v1_hull" geom2="v14_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v1_hull" geom2="v15_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v2_hull" geom2="v8_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v2_hull" geom2="v9_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v2_hull" geom2="v10_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v2_hull" geom2="v11_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v2_hull" geom2="v13_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v3_hull" geom2="v9_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v3_hull" geom2="v10_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v3_hull" geom2="v11_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v3_hull" geom2="v14_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v17_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v19_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v23_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v25_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v8_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v14_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v17_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v18_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v20_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v23_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v24_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v8_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v10_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v17_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v18_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v19_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v20_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v22_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v7_hull" geom2="v8_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v7_hull" geom2="v9_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v7_hull" geom2="v11_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v7_hull" geom2="v18_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v7_hull" geom2="v19_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v7_hull" geom2="v20_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v7_hull" geom2="v23_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v16_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v22_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v24_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v25_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v28_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v30_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v31_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v32_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v33_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v23_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v25_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v31_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v32_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v33_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v14_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v20_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v23_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v24_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v26_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v30_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v33_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v19_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v25_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v27_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v28_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v31_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v33_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v17_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v23_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v26_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v27_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v32_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v33_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v18_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v19_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v22_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v26_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v27_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v30_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v31_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v17_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v19_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v26_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v27_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v28_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v31_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v17_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v18_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v20_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v27_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v28_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v30_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v32_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v25_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v31_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v33_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v32_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v23_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v32_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v33_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v28_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v26_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v32_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v27_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v28_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v31_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v26_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v28_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v26_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v27_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v32_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
  </contact>
</mujoco>
