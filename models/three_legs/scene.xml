<mujoco model="three_legs scene">
  <!-- three_legs on a floor; the robot is in three_legs.xml. Written by mjshift export-mjcf. -->
  <include file="three_legs.xml" />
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
    <camera name="track" quat="0.779192 0.4964 0.205616 0.322752" pos="0.2108 -0.1481 0.1516" mode="trackcom" />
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
    <pair geom1="floor" geom2="v35_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v36_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v37_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v38_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v39_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v40_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v41_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v42_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v43_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v44_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v45_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v46_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v47_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v48_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v49_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v50_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v51_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v52_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v53_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v54_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v55_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v56_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v57_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v58_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v59_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v60_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v61_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v62_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v63_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v64_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v65_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v66_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v67_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v68_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v69_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v70_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v71_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v72_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v73_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v74_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v75_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v76_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v77_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v78_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v79_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v80_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v81_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v82_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v83_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v84_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v85_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v86_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v87_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v88_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v89_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v90_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v91_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v92_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v93_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v94_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v95_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v96_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v97_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v98_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v99_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v100_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v101_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v102_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v103_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v104_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v105_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v106_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v107_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v108_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v109_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v110_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v111_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v112_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v113_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v114_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="floor" geom2="v115_sphere" solref="-200000 -505.964" solreffriction="0 -40.002" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v23_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v24_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v25_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v28_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v31_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v40_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v41_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v0_hull" geom2="v43_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v1_hull" geom2="v24_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v1_hull" geom2="v25_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v1_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v1_hull" geom2="v30_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v1_hull" geom2="v35_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v1_hull" geom2="v41_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v1_hull" geom2="v42_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v2_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v2_hull" geom2="v30_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v2_hull" geom2="v31_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v2_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v2_hull" geom2="v35_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v2_hull" geom2="v37_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v2_hull" geom2="v40_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v3_hull" geom2="v30_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v3_hull" geom2="v31_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v3_hull" geom2="v35_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v3_hull" geom2="v41_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v22_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v23_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v25_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v28_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v40_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v61_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v67_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v76_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v77_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v4_hull" geom2="v79_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v23_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v24_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v41_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v61_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v77_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v5_hull" geom2="v78_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v28_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v31_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v67_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v73_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v6_hull" geom2="v76_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v7_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v7_hull" geom2="v30_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v7_hull" geom2="v35_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v7_hull" geom2="v67_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v7_hull" geom2="v77_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v22_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v82_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v87_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v92_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v8_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v23_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v56_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v83_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v86_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v92_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v9_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v20_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v24_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v50_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v56_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v80_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v84_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v86_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v87_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v90_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v10_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v21_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v25_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v55_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v61_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v81_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v85_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v87_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v90_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v91_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v11_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v12_hull" geom2="v22_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v12_hull" geom2="v61_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v12_hull" geom2="v82_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v12_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v12_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v12_hull" geom2="v91_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v12_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v12_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v12_hull" geom2="v97_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v23_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v83_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v90_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v13_hull" geom2="v97_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v28_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v46_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v81_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v82_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v98_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v14_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v47_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v62_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v80_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v82_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v83_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v92_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v98_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v15_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v26_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v30_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v44_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v48_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v56_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v62_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v80_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v81_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v83_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v84_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v86_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v90_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v92_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v16_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v27_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v31_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v45_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v49_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v61_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v67_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v81_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v82_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v84_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v85_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v87_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v91_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v97_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v17_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v28_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v46_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v67_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v82_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v83_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v85_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v97_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v18_hull" geom2="v103_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v29_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v47_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v83_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v84_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v19_hull" geom2="v103_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v45_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v46_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v80_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v81_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v87_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v104_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v20_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v35_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v44_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v46_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v47_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v68_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v80_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v81_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v82_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v86_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v98_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v104_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v21_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v32_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v44_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v45_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v47_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v48_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v50_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v62_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v68_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v81_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v82_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v83_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v86_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v87_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v90_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v92_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v98_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v22_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v33_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v37_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v45_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v46_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v48_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v49_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v55_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v67_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v73_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v82_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v83_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v84_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v87_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v90_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v91_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v97_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v103_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v23_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v34_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v46_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v47_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v49_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v73_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v83_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v84_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v85_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v91_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v103_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v24_hull" geom2="v109_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v35_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v47_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v48_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v84_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v85_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v90_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v25_hull" geom2="v109_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v40_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v75_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v76_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v86_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v87_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v110_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v26_hull" geom2="v111_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v41_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v50_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v74_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v76_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v77_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v86_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v87_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v92_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v104_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v110_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v111_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v27_hull" geom2="v112_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v38_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v42_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v50_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v56_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v68_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v74_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v75_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v77_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v78_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v87_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v92_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v98_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v104_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v111_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v112_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v28_hull" geom2="v113_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v39_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v43_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v55_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v61_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v73_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v75_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v76_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v78_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v79_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v90_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v97_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v103_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v109_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v112_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v113_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v29_hull" geom2="v114_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v40_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v55_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v76_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v77_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v79_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v90_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v91_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v97_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v109_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v113_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v114_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v30_hull" geom2="v115_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v31_hull" geom2="v41_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v31_hull" geom2="v77_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v31_hull" geom2="v78_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v31_hull" geom2="v90_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v31_hull" geom2="v91_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v31_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v31_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v31_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v31_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v31_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v31_hull" geom2="v114_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v31_hull" geom2="v115_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v32_hull" geom2="v76_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v32_hull" geom2="v92_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v32_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v32_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v32_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v32_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v32_hull" geom2="v111_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v32_hull" geom2="v112_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v33_hull" geom2="v56_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v33_hull" geom2="v77_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v33_hull" geom2="v92_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v33_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v33_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v33_hull" geom2="v98_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v33_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v33_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v33_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v33_hull" geom2="v110_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v33_hull" geom2="v112_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v33_hull" geom2="v113_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v56_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v62_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v74_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v78_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v98_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v104_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v110_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v111_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v113_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v34_hull" geom2="v114_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v61_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v67_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v75_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v79_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v103_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v109_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v111_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v112_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v114_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v35_hull" geom2="v115_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v37_hull" geom2="v77_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v37_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v37_hull" geom2="v97_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v37_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v37_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v37_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v37_hull" geom2="v113_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v37_hull" geom2="v114_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v38_hull" geom2="v98_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v38_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v38_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v38_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v38_hull" geom2="v112_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v39_hull" geom2="v62_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v39_hull" geom2="v98_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v39_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v39_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v39_hull" geom2="v104_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v39_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v39_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v39_hull" geom2="v113_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v40_hull" geom2="v62_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v40_hull" geom2="v68_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v40_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v40_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v40_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v40_hull" geom2="v104_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v40_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v40_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v40_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v40_hull" geom2="v110_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v40_hull" geom2="v114_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v41_hull" geom2="v67_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v41_hull" geom2="v73_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v41_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v41_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v41_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v41_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v41_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v41_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v41_hull" geom2="v109_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v41_hull" geom2="v111_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v41_hull" geom2="v115_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v42_hull" geom2="v67_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v42_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v42_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v42_hull" geom2="v103_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v42_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v42_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v42_hull" geom2="v109_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v42_hull" geom2="v112_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v43_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v43_hull" geom2="v103_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v43_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v43_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v43_hull" geom2="v113_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v44_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v44_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v44_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v45_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v45_hull" geom2="v92_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v45_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v45_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v46_hull" geom2="v56_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v46_hull" geom2="v86_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v46_hull" geom2="v90_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v46_hull" geom2="v92_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v46_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v46_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v46_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v47_hull" geom2="v61_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v47_hull" geom2="v87_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v47_hull" geom2="v91_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v47_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v47_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v47_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v47_hull" geom2="v97_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v48_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v48_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v48_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v48_hull" geom2="v97_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v49_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v49_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v49_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v50_hull" geom2="v82_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v50_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v50_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v50_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v55_hull" geom2="v83_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v55_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v55_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v55_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v56_hull" geom2="v81_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v56_hull" geom2="v82_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v56_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v56_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v56_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v56_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v61_hull" geom2="v83_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v61_hull" geom2="v84_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v61_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v61_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v61_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v61_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v62_hull" geom2="v76_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v62_hull" geom2="v87_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v62_hull" geom2="v88_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v62_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v62_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v62_hull" geom2="v111_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v62_hull" geom2="v112_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v67_hull" geom2="v77_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v67_hull" geom2="v89_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v67_hull" geom2="v90_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v67_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v67_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v67_hull" geom2="v113_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v67_hull" geom2="v114_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v68_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v68_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v68_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v68_hull" geom2="v112_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v73_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v73_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v73_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v73_hull" geom2="v113_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v74_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v74_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v74_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v75_hull" geom2="v98_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v75_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v75_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v75_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v76_hull" geom2="v98_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v76_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v76_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v76_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v76_hull" geom2="v104_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v76_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v77_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v77_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v77_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v77_hull" geom2="v103_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v77_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v77_hull" geom2="v109_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v78_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v78_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v78_hull" geom2="v103_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v78_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v79_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v79_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v79_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v80_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v81_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v82_hull" geom2="v92_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v82_hull" geom2="v96_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v83_hull" geom2="v93_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v83_hull" geom2="v97_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v84_hull" geom2="v94_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v85_hull" geom2="v95_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v86_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v87_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v88_hull" geom2="v98_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v88_hull" geom2="v102_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v89_hull" geom2="v99_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v89_hull" geom2="v103_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v90_hull" geom2="v100_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v91_hull" geom2="v101_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v92_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v93_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v94_hull" geom2="v104_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v94_hull" geom2="v108_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v95_hull" geom2="v105_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v95_hull" geom2="v109_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v96_hull" geom2="v106_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v97_hull" geom2="v107_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v98_hull" geom2="v112_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v99_hull" geom2="v113_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v100_hull" geom2="v110_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v100_hull" geom2="v114_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v101_hull" geom2="v111_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v101_hull" geom2="v115_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v102_hull" geom2="v112_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
    <pair geom1="v103_hull" geom2="v113_hull" condim="1" solref="-100000 0" solimp="0.02 0.02" />
  </contact>
</mujoco>
