# Dense smoke filling the whole space, from a soot concentration: alpha = K_m rho_soot =
# 8.7 m^2/g * 0.115 g/m^3 = 1.0 /m (visible), visibility ln(20) / alpha = 3.0 m; 0.61 /m at the
# lidar's 905 nm. The lidar sees mostly the smoke itself, about 1.3 m away: walls beyond about
# 3 m are lost.
kind: uniform                    # clear | uniform | boxes | hot_layer
density:                         # give exactly one of visibility_m or soot_density_g_m3
  soot_density_g_m3: 0.115       # g/m^3, soot mass concentration rho_soot
  mass_extinction_m2_per_g: 8.7  # m^2/g, K_m for visible light (NIST FDS default)
