# Light smoke filling the whole space: visibility 30 m. Walls beyond about 10 m start to be
# lost to the smoke's own echo near the sensor (Hahner et al. 2021 soft-target model).
kind: uniform         # clear | uniform | boxes | hot_layer
density:              # give exactly one of visibility_m or soot_density_g_m3
  visibility_m: 30.0  # m, meteorological optical range V; extinction alpha = ln(20) / V
