# Trajectory of a simulated run (read by tools/config/trajectory_config.cpp). Units in every key
# name or comment; frames REP-103 (x forward, y left, z up).
mode: robot            # robot (coverage route + wheel odometry), handheld (walker + PDR), survey
                       # (stops at walls, doors, glass, lifts; labelled range profiles + poses)
pose_rate_hz: 50       # rate of poses_truth.txt and poses_odom.txt, Hz

robot:                 # automatic coverage route over the scene's ground-truth RosMap
  clearance_m: 0.25            # least distance from the body centre to any non-free cell, m: a
                               # TurtleBot 2-sized base (Kobuki, 351.5 mm across) + 7 cm, which
                               # passes 0.80 m doors (5 cm map, 0.1 m grid: up to 0.3 m more)
  cell_m: 0.1                  # planning grid block, m
  preferred_clearance_m: 0.8   # corridors: no cost penalty beyond this clearance, m
  clearance_weight: 2.0        # step cost factor 1 + weight * (1 - clearance / preferred)
  max_radius_m: 0.6            # largest fillet arc at corners, m
  min_radius_m: 0.15           # corners tighter than this turn on the spot, m
  max_fillet_turn_rad: 2.6     # sharper corners (about 150 deg) turn on the spot, rad
  max_speed_mps: 0.8           # speed cap, m/s (the task asks for <= 1 m/s)
  max_accel_mps2: 0.5          # linear acceleration and braking, m/s^2
  max_turn_rate_rps: 0.8       # yaw rate cap, rad/s
  max_angular_accel_rps2: 1.5  # yaw acceleration on turns on the spot, rad/s^2
  goal_spacing_m: 1.0          # lattice of coverage candidates, m
  coverage_radius_m: 1.5       # a candidate counts as covered when seen within this range, m
  body_height_m: 0.0           # z of the body frame (robot base on the floor), m
  # start: [1.0, 1.0, 0.0]     # optional start [x m, y m, yaw rad]; default: the most open
                               # cell of the largest free region the robot fits in
  # The route ends when everything reachable is covered (the summary says so) or at --duration;
  # a region so small that the start sees all of it is an input error (nowhere to drive).

odometry:              # wheel odometry of a differential drive (sim/trajectory/wheel_odometry.h)
  # Profiles, from Borenstein & Feng, IEEE Trans. Robotics and Automation 12(6), 1996 (UMBmark):
  #  calibrated   (default) their TRC LabMate after a UMBmark calibration: E_max,syst 21 mm on
  #               the 4 m x 4 m square run both ways (paper: 317 -> 21 mm; 12-35 mm over 8 runs)
  #  uncalibrated the same LabMate before it: Ed = 1.00084, Eb = 336.17 / 340 (their measured
  #               corrections); E_max,syst 316 mm (paper: 317 mm; 232-423 mm over 8 runs)
  #  amcl         ROS AMCL's default alphas (0.2 each): a filter's pessimistic motion noise, for
  #               stress tests; takes the keys alpha1..4, update_min_d, update_min_a instead
  profile: calibrated
  # Keys below override the profile's values (differential-drive profiles):
  # wheelbase_m: 0.34              # nominal wheelbase b, m (LabMate: 340 mm)
  # diameter_ratio: 1.0000556      # Ed = D_R / D_L (calibrated: 1 + 0.00084 x 21/317)
  # wheelbase_ratio: 0.999254      # Eb = b_actual / b_nominal (calibrated: 1 - 0.01126 x 21/317)
  # distance_scale: 1.0            # Es = average / nominal wheel diameter (UMBmark: tape measure)
  # wheel_noise_m_per_sqrt_m: 4e-4 # random travel error of a wheel, std after 1 m rolled, m;
  #                                # variance grows with the distance (Chong & Kleeman, ICRA
  #                                # 1997); 0.4 mm reproduces UMBmark's ~25 mm return scatter
  #                                # per 16 m square (standard error 11.2 mm over 5 runs)

handheld:              # a person walking with the rig at chest height
  step_length_m: 0.7                       # true step length, m (1.8 Hz at 1.26 m/s)
  chest_height_m: 1.3                      # rig height, m
  bob_amplitude_m: 0.025                   # vertical bob once per step, m
  sway_amplitude_m: 0.02                   # sideways sway once per stride, m
  step_length_bias: 0.0                    # relative bias of the PDR step length
  step_length_noise: 0.05                  # relative std of the PDR step length per step
  heading_noise_rad: 0.02                  # PDR heading noise per step, rad
  heading_random_walk_rad_per_sqrt_s: 0.005  # gyro bias random walk, rad/sqrt(s)
  route:                                   # walking route (same keys as robot:)
    clearance_m: 0.25      # as the robot's: passes 0.80 m doors on the 0.1 m planning grid
                           # (0.3 m would need 0.90 m doors)
    max_speed_mps: 1.26
    max_accel_mps2: 1.0
    max_turn_rate_rps: 1.5
    max_angular_accel_rps2: 4.0

survey:                # stops in front of target surfaces for the surface classifier
  standoff_m: 0.5              # distance from the surface at the stop, m
  standoff_jitter_m: 0.03      # std of that distance, m
  angle_jitter_rad: 0.05       # std of the settled heading from perpendicular, rad
  sweep_half_angle_rad: 1.0472 # sweep +-60 deg (AWR1443 azimuth field of view), rad
  sweep_rate_rps: 0.4          # turn rate while sweeping, rad/s
  dwell_s: 3.0                 # time perpendicular at each stop, s (30 profiles at 10 Hz)
  snap_radius_m: 0.3           # the stop may move this far to reach free space, m
  profile_rate_hz: 10          # range profiles recorded per second of dwell, Hz (milliMap: 10)
  targets:                     # which surfaces it stops at (sim/trajectory/survey_targets.h)
    classes: [wall, door, glass, lift]  # classes to survey; add other for out-of-set objects
                               # (furniture, tables, chairs, sofas, basins, fridges, pillars)
    spacing_m: 2.0             # one stop per this much face width at the radar's height, m
    min_face_width_m: 0.3      # narrower faces (wall ends, reveals) get no stop, m
    max_per_class: 0           # at most this many stops of one class (seeded subset); 0: all
