# A fire's hot smoke layer under a 3 m ceiling: thick smoke above an interface that starts at
# 2.6 m and descends 1 cm/s until it reaches 1.0 m (after 160 s). Extinction is
# alpha(z, t) = alpha0 S((z - z_i(t)) / w) with a logistic step S.
kind: hot_layer                # clear | uniform | boxes | hot_layer
hot_layer:
  density:                     # density well above the interface (exactly one of the two)
    visibility_m: 2.0          # m, visibility V inside the layer; alpha0 = ln(20) / V
  initial_height_m: 2.6        # m, interface height z_i at t = 0 (scene frame, floor at 0)
  descent_rate_m_per_s: 0.01   # m/s, how fast the interface comes down
  min_height_m: 1.0            # m, the interface stops here
  transition_m: 0.3            # m, 10 %-90 % thickness of the smooth transition
