# Light smoke filling the whole space: visibility 30 m. With the VLP-16 config, head-on walls of
# reflectance 0.5 beyond about 7 m are lost to the smoke's own echo 1-2 m from the sensor
# (Hahner et al. 2021 soft-target model); nearer walls are still seen, attenuated.
kind: uniform         # clear | uniform | boxes | hot_layer
density:              # give exactly one of visibility_m or soot_density_g_m3
  visibility_m: 30.0  # m, meteorological optical range V; extinction alpha = ln(20) / V
