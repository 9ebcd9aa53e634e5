# Light smoke filling the whole space: visibility 30 m (at 550 nm; at the lidar's 905 nm soot
# extinguishes 550 / 905 as much, sim/smoke/soot_optics.h). With the VLP-16 config, head-on walls
# of reflectance 0.5 beyond about 10 m are lost to the smoke's own echo 1-2 m from the sensor
# (Hahner et al. 2021 soft-target model, soot's lidar ratio); nearer walls are still seen,
# attenuated.
kind: uniform         # clear | uniform | boxes | hot_layer
density:              # give exactly one of visibility_m or soot_density_g_m3
  visibility_m: 30.0  # m, meteorological optical range V; extinction alpha = ln(20) / V
