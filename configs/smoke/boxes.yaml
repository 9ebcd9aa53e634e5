# Pockets of smoke as axis-aligned boxes (scene frame, m); where boxes overlap their
# extinctions add. A dense plume near a fire and a lighter cloud drifting along a corridor.
kind: boxes                      # clear | uniform | boxes | hot_layer
boxes:
  - center: [4.0, 2.0, 1.5]      # m, box centre x, y, z
    size: [2.0, 2.0, 3.0]        # m, edge lengths along x, y, z (each > 0)
    density:                     # exactly one of visibility_m or soot_density_g_m3
      soot_density_g_m3: 0.2     # g/m^3, soot concentration; alpha = 8.7 * 0.2 = 1.74 /m
      mass_extinction_m2_per_g: 8.7  # m^2/g, K_m (NIST FDS default)
  - center: [10.0, 6.0, 1.5]     # m, box centre
    size: [6.0, 1.6, 3.0]        # m, edge lengths
    density:
      visibility_m: 8.0          # m, visibility inside the box; alpha = ln(20) / 8 = 0.37 /m
