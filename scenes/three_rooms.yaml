# A small known plan for the lidar-mapping check (tests/e2e/lidar_truth_cli_test.cpp): three
# rooms in a 10 x 7 m shell, joined by open doorways so the robot's coverage route sees every
# wall from every side it has. No glass (a 905 nm lidar sees through it, so the floor-plan
# raster would hold walls no lidar map can), no closed doors, no lift core (free space no route
# can enter). Every wall face lies on a 0.1 m cell centre (outer shell faces at 0.15 m, 0.1 m
# partitions at 4.95 / 5.05 m and 3.45 / 3.55 m), so a face falls in one cell, not on a border.
# Schema: scenes/README.md. Metres, REP-103 frame (x east, y north, z up), z = 0 is the floor.
name: three_rooms
level: 0
ceiling_height: 2.7
floor_construction: concrete_slab
ceiling_construction: concrete_slab
walls:
  - id: outer
    polyline: [[0, 0], [10, 0], [10, 7], [0, 7]]
    closed: true
    thickness: 0.3
    height: 2.7
    construction: concrete_block_plaster
  - id: west_east
    polyline: [[5, 0], [5, 7]]
    thickness: 0.1
    height: 2.7
    construction: stud_wall
  - id: south_north
    polyline: [[5, 3.5], [10, 3.5]]
    thickness: 0.1
    height: 2.7
    construction: stud_wall
openings:
  - id: door_ab
    kind: door
    wall: west_east
    position: 1.75
    width: 1.0
    height: 2.1
    panel_thickness: 0.04
    construction: hollow_wood_door
    open: true
  - id: door_bc
    kind: door
    wall: south_north
    position: 2.5
    width: 1.0
    height: 2.1
    panel_thickness: 0.04
    construction: hollow_wood_door
    open: true
objects:
  - id: pillar
    kind: pillar
    footprint: [[2.45, 3.45], [2.85, 3.45], [2.85, 3.85], [2.45, 3.85]]
    height: 2.7
    construction: concrete_pillar
