# A small hand-made office floor: an L-shaped corridor (west-east along y = 0..2 m, then north
# along x = 16..18 m) with three rooms to the south and two to the east, doors (one left open),
# a glass pane into a meeting room, a window, a lift door, a pillar and some furniture.
# Schema: scenes/README.md. Metres, REP-103 frame (x east, y north, z up), z = 0 is the floor.
name: corridor
level: 0
ceiling_height: 2.7
floor_construction: concrete_slab
ceiling_construction: concrete_slab
walls:
  # Outer shell of the L, closed.
  - id: outer
    polyline: [[0, -5], [24, -5], [24, 14], [16, 14], [16, 2], [0, 2]]
    closed: true
    thickness: 0.3
    height: 2.7
    construction: concrete_block_plaster
  # Corridor wall: south side of the west-east leg, then east side of the north leg.
  - id: corridor
    polyline: [[0, 0], [18, 0], [18, 14]]
    thickness: 0.1
    height: 2.7
    construction: stud_wall
  - id: room_ab
    polyline: [[6, -5], [6, 0]]
    thickness: 0.1
    height: 2.7
    construction: stud_wall
  - id: room_bc
    polyline: [[12, -5], [12, 0]]
    thickness: 0.1
    height: 2.7
    construction: stud_wall
  - id: room_cd
    polyline: [[18, 0], [24, 0]]
    thickness: 0.1
    height: 2.7
    construction: stud_wall
  - id: room_de
    polyline: [[18, 7], [24, 7]]
    thickness: 0.1
    height: 2.7
    construction: stud_wall
openings:
  - id: door_a
    kind: door
    wall: corridor
    position: 3
    width: 0.9
    height: 2.1
    panel_thickness: 0.04
    construction: hollow_wood_door
  - id: door_b
    kind: door
    wall: corridor
    position: 9
    width: 0.9
    height: 2.1
    panel_thickness: 0.04
    construction: hollow_wood_door
    open: true
  - id: pane_c
    kind: glass
    wall: corridor
    position: 15
    width: 2.0
    sill: 0.9
    height: 1.2
    panel_thickness: 0.006
    construction: glass_6mm
  - id: door_d
    kind: door
    wall: corridor
    position: 21        # 18 m along the first segment, then 3 m north: (18, 3)
    width: 1.0
    height: 2.1
    panel_thickness: 0.05
    construction: solid_wood_door
  - id: door_e
    kind: door
    wall: corridor
    position: 28        # (18, 10)
    width: 0.9
    height: 2.1
    panel_thickness: 0.04
    construction: hollow_wood_door
  - id: window_a
    kind: window
    wall: outer
    position: 3         # (3, -5)
    width: 1.5
    sill: 0.9
    height: 1.2
    panel_thickness: 0.024
    construction: double_glazing
  - id: lift
    kind: lift
    wall: outer
    position: 50        # 24 + 19 + 7 m along the outer shell: (17, 14), north end of the corridor
    width: 1.0
    height: 2.1
    panel_thickness: 0.05
    construction: steel_lift_door
objects:
  - id: pillar
    kind: pillar
    footprint: [[16.8, 0.8], [17.2, 0.8], [17.2, 1.2], [16.8, 1.2]]
    height: 2.7
    construction: concrete_pillar
  - id: desk_a
    kind: box
    footprint: [[1, -4], [2.5, -4], [2.5, -3.2], [1, -3.2]]
    height: 0.75
    construction: chipboard_furniture
  - id: cabinet_c
    kind: box
    footprint: [[20, -4.5], [21, -4.5], [21, -4], [20, -4]]
    height: 1.8
    construction: metal_cabinet
