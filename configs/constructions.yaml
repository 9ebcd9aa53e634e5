# Library of constructions: what each wall, door, pane, lift door, floor and piece of furniture of
# a scene is built of. Parsed by tools/config/construction_config.cpp (LoadConstructionLibrary);
# the radio response of a construction is computed by sim/materials/construction_response.h
# (transfer-matrix method over the layers, ITU-R P.2040-1 Table 3 permittivities).
#
# Keys
#   design_band_ghz      [min, max], GHz: every layer's material must be defined by ITU-R P.2040
#                        over this whole band (checked at load; the AWR1443 chirps 77-81 GHz).
#   constructions        map: construction name -> its description:
#     class              semantic class for the maps and the SOI classifier:
#                        wall, door, glass, lift or other.
#     layers             list, front (the face a sensor sees first) to back, of:
#       material         ITU-R P.2040 material: concrete, plasterboard, wood, glass,
#                        ceiling_board, chipboard, floorboard, metal; or air (cavities).
#                        Brick, marble and plywood are not defined at 77-81 GHz: not allowed.
#       thickness_mm     mm, > 0.
#     lidar              the surface at 905 nm (lidar):
#       reflectance      diffuse (Lambertian) reflectance, in [0, 1].
#       transmittance    fraction of the beam passing through (glass), in [0, 1], default 0;
#                        reflectance + transmittance <= 1.
#     roughness_rms_mm   mm, >= 0: rms surface height for the radar. The specular amplitude is
#                        reduced by exp(-2 (k sigma cos theta)^2) (Beckmann-Spizzichino); at
#                        79 GHz (lambda = 3.8 mm) the Rayleigh criterion for "smooth" at normal
#                        incidence is sigma < lambda / 8 = 0.47 mm.
#     spread             optional: the build-ups standards and manufacturers allow for it, a
#                        list of {layers: [...]}, each layer {material, thickness_mm: a number or
#                        [min, max]} or {material, thickness_choices_mm: [nominal sizes]}.
#                        `scene generate --draw-constructions K` draws K variants of each
#                        construction a building uses (a build-up uniformly, then each thickness
#                        uniformly), per building and seeded; the class, lidar and roughness stay
#                        the construction's. Spreads shared by several constructions are YAML
#                        anchors (&name) and aliases (*name).
#
# Sources and assumptions
#   - Layer build-ups: common European interior practice (12.5 mm gypsum board on 75 mm studs;
#     rendered block; 40 mm door leaves; 6-12-6 insulated glazing units).
#   - Variants per class and building style (sim/scene/generator): the office style (commercial
#     fit-out) builds with stud_wall, concrete_block_plaster, concrete_wall, hollow_wood_door,
#     solid_wood_door, fire_door_fd60, glass_6mm, glass_handrail, double_glazing and
#     steel_lift_door; the rooms style (older residential or small-office stock) with
#     timber_stud_wall, block_wall_wet_plaster, cavity_block_wall, hollow_panel_door,
#     solid_pine_door, fire_door_fd30, glass_4mm, double_glazing_4_16_4 and
#     painted_steel_lift_door. The two share no construction of the four surveyed classes, so a
#     building of the other style is an unseen building for the surface classifier too. Drawn
#     per building (`spread`), they share the standards' ranges where one range covers both
#     (door leaves, panes, insulating units, blockwork, lift door sheet): then only the draws
#     differ.
#   - Fire doors: EN 1634-1 rated leaves are 44 mm (FD30) or 54 mm (FD60) thick, a particle or
#     flaxboard core (chipboard here) between hardwood facings (typical manufacturers' data).
#   - Mineral wool and polyurethane foam (cavity insulation, upholstery) are ~95 % air; their
#     permittivity is within a few per cent of 1, so they are modelled as air layers.
#   - Out-of-set objects (class other; the surface classifier never trains on them): tables,
#     chairs, sofas, washbasins and fridges. Vitreous china is not in ITU-R P.2040; it is
#     modelled with P.2040 glass (eta' 6.31), within the 5.5-7 range of porcelain's permittivity
#     at microwave frequencies (ASSUMED proxy).
#   - Lidar reflectances are ASSUMED, of the order of near-infrared (900 nm) reflectance spectra
#     of building materials in public spectral libraries (e.g. ECOSTRESS/ASTER): light paint
#     0.7-0.9, bare concrete 0.3-0.4, wood 0.4-0.6, metals 0.5-0.6 (mostly specular).
#   - Glass: clear soda-lime glass transmits ~0.9 at 905 nm: each air-glass face reflects
#     ((n - 1) / (n + 1))^2 = 4 % (n = 1.5), bulk absorption ~1 % per 6 mm, so a single pane
#     passes 0.96^2 * 0.99 = 0.91 and a double-glazing unit (4 faces) 0.96^4 * 0.98 = 0.83.
#     Its "reflectance" is the small diffuse part of those face reflections.
#   - Roughness values are ASSUMED typical finishes (mm scale, see each entry).
#   - Spreads (sources of each range; where no standard fixes a size, manufacturers' ranges):
#     * Gypsum boards: EN 520 standard thicknesses 9.5, 12.5 and 15 mm; one or two boards a face
#       (British Gypsum, The White Book, partition systems).
#     * Metal studs: EN 14195 C studs, 48 to 146 mm wide (British Gypsum Gypframe 48 to 146 mm).
#     * Timber studs: BS EN 336 / CLS regularised sections 63 to 100 mm deep.
#     * Concrete blocks: EN 771-3 units, UK work widths 100, 140, 190 and 215 mm (BS 6073-2).
#     * Gypsum plaster: two-coat work 11 to 13 mm, thin-coat 3 to 5 mm (BS EN 13914-2); dry lining
#       on adhesive dabs leaves a 10 to 25 mm air gap behind the 12.5 mm board (manufacturers).
#     * Cast concrete walls: EN 1992-1-1 walls from 150 mm; lift and stair cores 200 to 300 mm
#       (ASSUMED typical, no standard fixes it).
#     * Cavity walls: 50 to 150 mm cavities (BS EN 1996-2 / Approved Document L practice), leaves
#       of 100 or 140 mm blocks.
#     * Door leaves: EN 1529 sets tolerances, not sizes; manufacturers' flush leaves are 35 mm
#       (UK residential), 40 mm (DIN 18101) or 44 mm, with 3 to 6 mm hardboard, MDF or plywood
#       skins on a honeycomb (air) core, or solid cores of timber or particleboard; fire leaves
#       44 mm (FD30) and 54 mm (FD60) with particleboard cores (BWF-Certifire data sheets).
#     * Glass: EN 572-2 float glass nominal thicknesses 3, 4, 5, 6, 8 and 10 mm; insulating units
#       (EN 1279) of 4 to 6 mm panes and 6 to 20 mm cavities, double or triple; toughened
#       balustrade panes 10, 12 and 15 mm (BS 6180).
#     * Lift landing doors: EN 81-20 sets their strength, not the sheet; manufacturers' panels are
#       1 to 2 mm stainless or painted steel sheet.

design_band_ghz: [77, 81]   # GHz, the AWR1443 chirp (TI AWR1443 datasheet, SWRS211)

constructions:
  stud_wall:                # gypsum-board partition on metal studs, 75 mm cavity
    class: wall             # semantic class
    layers:                 # front to back
      - {material: plasterboard, thickness_mm: 12.5}   # gypsum board
      - {material: air, thickness_mm: 75}              # stud cavity (no insulation)
      - {material: plasterboard, thickness_mm: 12.5}   # gypsum board
    lidar:
      reflectance: 0.80     # white emulsion paint (assumed, see header)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.2   # painted paper face: smooth at 79 GHz (assumed)
    spread: &metal_stud_partition   # see header: EN 520 boards, EN 14195 studs
      - layers:             # one board a face
          - {material: plasterboard, thickness_choices_mm: [9.5, 12.5, 15]}
          - {material: air, thickness_mm: [48, 146]}
          - {material: plasterboard, thickness_choices_mm: [9.5, 12.5, 15]}
      - layers:             # two boards a face
          - {material: plasterboard, thickness_choices_mm: [12.5, 15]}
          - {material: plasterboard, thickness_choices_mm: [12.5, 15]}
          - {material: air, thickness_mm: [48, 146]}
          - {material: plasterboard, thickness_choices_mm: [12.5, 15]}
          - {material: plasterboard, thickness_choices_mm: [12.5, 15]}

  concrete_block_plaster:   # concrete blockwork with 10 mm gypsum finish on both faces
    class: wall             # semantic class
    layers:                 # front to back
      - {material: plasterboard, thickness_mm: 10}     # gypsum plaster / dry lining
      - {material: concrete, thickness_mm: 100}        # block
      - {material: plasterboard, thickness_mm: 10}     # gypsum plaster / dry lining
    lidar:
      reflectance: 0.75     # painted plaster (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.5   # hand-finished plaster, slightly uneven (assumed)
    spread: &plastered_blockwork    # see header: EN 771-3 blocks, BS EN 13914-2 plaster
      - layers:             # wet plaster both faces
          - {material: plasterboard, thickness_mm: [3, 13]}
          - {material: concrete, thickness_choices_mm: [100, 140, 190, 215]}
          - {material: plasterboard, thickness_mm: [3, 13]}
      - layers:             # dry lining on dabs both faces
          - {material: plasterboard, thickness_mm: 12.5}
          - {material: air, thickness_mm: [10, 25]}
          - {material: concrete, thickness_choices_mm: [100, 140, 190, 215]}
          - {material: air, thickness_mm: [10, 25]}
          - {material: plasterboard, thickness_mm: 12.5}

  concrete_wall:            # cast concrete wall (core walls, stair shafts)
    class: wall             # semantic class
    layers:                 # front to back
      - {material: concrete, thickness_mm: 200}
    lidar:
      reflectance: 0.35     # bare grey concrete (assumed, see header)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 1.0   # as-cast concrete with formwork marks (assumed)
    spread:                 # see header: cast walls and cores
      - layers:
          - {material: concrete, thickness_mm: [150, 300]}

  hollow_wood_door:         # interior flush door: two skins on a hollow core
    class: door             # semantic class
    layers:                 # front to back
      - {material: wood, thickness_mm: 4}              # hardboard / veneer skin
      - {material: air, thickness_mm: 32}              # hollow (honeycomb) core
      - {material: wood, thickness_mm: 4}              # skin
    lidar:
      reflectance: 0.55     # painted or light veneer (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.1   # smooth factory finish (assumed)
    spread: &hollow_core_leaf       # see header: 35 to 44 mm leaves, 3 to 6 mm skins
      - layers:
          - {material: wood, thickness_mm: [3, 6]}
          - {material: air, thickness_mm: [23, 38]}
          - {material: wood, thickness_mm: [3, 6]}

  solid_wood_door:          # solid-core door leaf (fire door)
    class: door             # semantic class
    layers:                 # front to back
      - {material: wood, thickness_mm: 40}
    lidar:
      reflectance: 0.50     # lacquered wood (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.1   # smooth factory finish (assumed)
    spread: &solid_core_leaf        # see header: 35 to 44 mm solid leaves
      - layers:             # solid timber
          - {material: wood, thickness_mm: [35, 44]}
      - layers:             # particleboard core, veneered
          - {material: wood, thickness_mm: [3, 6]}
          - {material: chipboard, thickness_mm: [23, 38]}
          - {material: wood, thickness_mm: [3, 6]}

  glass_6mm:                # single pane, internal glazed screens and doors
    class: glass            # semantic class
    layers:                 # front to back
      - {material: glass, thickness_mm: 6}
    lidar:
      reflectance: 0.05     # diffuse share of the 2 x 4 % face reflections (see header)
      transmittance: 0.90   # clear glass at 905 nm (see header)
    roughness_rms_mm: 0.001 # float glass: optically smooth
    spread: &single_pane            # see header: EN 572-2 nominal thicknesses
      - layers:
          - {material: glass, thickness_choices_mm: [3, 4, 5, 6, 8, 10]}

  double_glazing:           # insulated glazing unit 6-12-6 (external windows, facades)
    class: glass            # semantic class
    layers:                 # front to back
      - {material: glass, thickness_mm: 6}             # pane
      - {material: air, thickness_mm: 12}              # sealed gap (air or argon: eta ~ 1)
      - {material: glass, thickness_mm: 6}             # pane
    lidar:
      reflectance: 0.08     # diffuse share of 4 face reflections (assumed)
      transmittance: 0.83   # 0.96^4 * 0.98 (see header)
    roughness_rms_mm: 0.001 # float glass: optically smooth
    spread: &insulating_unit        # see header: EN 1279 units, double or triple
      - layers:
          - {material: glass, thickness_choices_mm: [4, 5, 6]}
          - {material: air, thickness_mm: [6, 20]}
          - {material: glass, thickness_choices_mm: [4, 5, 6]}
      - layers:
          - {material: glass, thickness_choices_mm: [4, 5, 6]}
          - {material: air, thickness_mm: [8, 16]}
          - {material: glass, thickness_choices_mm: [4, 5, 6]}
          - {material: air, thickness_mm: [8, 16]}
          - {material: glass, thickness_choices_mm: [4, 5, 6]}

  glass_handrail:           # toughened glass balustrade (atria, stairs, mezzanines)
    class: glass            # semantic class
    layers:                 # front to back
      - {material: glass, thickness_mm: 10}
    lidar:
      reflectance: 0.05     # diffuse share of the face reflections (assumed)
      transmittance: 0.90   # 0.96^2 * 0.98 at 10 mm (see header)
    roughness_rms_mm: 0.001 # float glass: optically smooth
    spread:                 # see header: BS 6180 toughened balustrade panes
      - layers:
          - {material: glass, thickness_choices_mm: [10, 12, 15]}

  steel_lift_door:          # lift landing door, stainless steel sheet
    class: lift             # semantic class
    layers:                 # front to back
      - {material: metal, thickness_mm: 1.5}
    lidar:
      reflectance: 0.55     # brushed stainless steel, largely specular (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.002 # brushed finish, micrometre scale (assumed)
    spread: &lift_door_sheet        # see header: 1 to 2 mm sheet
      - layers:
          - {material: metal, thickness_mm: [1, 2]}

  fire_door_fd60:           # 60-minute fire door leaf, 54 mm (office style)
    class: door             # semantic class
    layers:                 # front to back
      - {material: wood, thickness_mm: 4}              # hardwood facing
      - {material: chipboard, thickness_mm: 46}        # particleboard core
      - {material: wood, thickness_mm: 4}              # hardwood facing
    lidar:
      reflectance: 0.50     # lacquered veneer (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.1   # smooth factory finish (assumed)
    spread:                 # see header: FD60 leaves, 54 mm
      - layers:
          - {material: wood, thickness_mm: [3, 6]}
          - {material: chipboard, thickness_mm: [42, 48]}
          - {material: wood, thickness_mm: [3, 6]}

  # Rooms style: older residential or small-office stock.
  timber_stud_wall:         # gypsum board on 100 mm timber studs, mineral-wool cavity
    class: wall             # semantic class
    layers:                 # front to back
      - {material: plasterboard, thickness_mm: 12.5}   # gypsum board
      - {material: air, thickness_mm: 100}             # cavity with mineral wool (air, see header)
      - {material: plasterboard, thickness_mm: 12.5}   # gypsum board
    lidar:
      reflectance: 0.75     # emulsion over textured paper (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.4   # textured wallpaper and repainting (assumed)
    spread:                 # see header: EN 520 boards on BS EN 336 timber studs
      - layers:
          - {material: plasterboard, thickness_choices_mm: [9.5, 12.5, 15]}
          - {material: air, thickness_mm: [63, 100]}
          - {material: plasterboard, thickness_choices_mm: [9.5, 12.5, 15]}

  block_wall_wet_plaster:   # 140 mm concrete blockwork, 13 mm wet gypsum plaster both faces
    class: wall             # semantic class
    layers:                 # front to back
      - {material: plasterboard, thickness_mm: 13}     # gypsum plaster (plasterboard's P.2040 fit)
      - {material: concrete, thickness_mm: 140}        # block
      - {material: plasterboard, thickness_mm: 13}     # gypsum plaster
    lidar:
      reflectance: 0.70     # painted plaster (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.8   # hand-floated plaster (assumed)
    spread: *plastered_blockwork

  cavity_block_wall:        # outer wall: plastered block, 50 mm cavity, outer block leaf
    class: wall             # semantic class
    layers:                 # front (inside) to back (outside)
      - {material: plasterboard, thickness_mm: 13}     # gypsum plaster
      - {material: concrete, thickness_mm: 100}        # inner leaf
      - {material: air, thickness_mm: 50}              # cavity
      - {material: concrete, thickness_mm: 100}        # outer leaf
    lidar:
      reflectance: 0.70     # painted plaster (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.8   # hand-floated plaster (assumed)
    spread:                 # see header: cavity walls
      - layers:
          - {material: plasterboard, thickness_mm: [3, 13]}
          - {material: concrete, thickness_choices_mm: [100, 140]}
          - {material: air, thickness_mm: [50, 150]}
          - {material: concrete, thickness_choices_mm: [100, 140]}

  hollow_panel_door:        # 35 mm residential flush door: hardboard skins on a hollow core
    class: door             # semantic class
    layers:                 # front to back
      - {material: wood, thickness_mm: 3}              # hardboard skin
      - {material: air, thickness_mm: 29}              # hollow (cardboard honeycomb) core
      - {material: wood, thickness_mm: 3}              # skin
    lidar:
      reflectance: 0.70     # white gloss paint (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.2   # brushed paint over moulded skin (assumed)
    spread: *hollow_core_leaf

  solid_pine_door:          # 35 mm solid softwood door
    class: door             # semantic class
    layers:                 # front to back
      - {material: wood, thickness_mm: 35}
    lidar:
      reflectance: 0.55     # varnished pine (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.3   # planed and varnished boards (assumed)
    spread: *solid_core_leaf

  fire_door_fd30:           # 30-minute fire door leaf, 44 mm (rooms style)
    class: door             # semantic class
    layers:                 # front to back
      - {material: wood, thickness_mm: 3}              # facing
      - {material: chipboard, thickness_mm: 38}        # particleboard core
      - {material: wood, thickness_mm: 3}              # facing
    lidar:
      reflectance: 0.65     # painted facing (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.2   # painted (assumed)
    spread:                 # see header: FD30 leaves, 44 mm
      - layers:
          - {material: wood, thickness_mm: [3, 6]}
          - {material: chipboard, thickness_mm: [32, 38]}
          - {material: wood, thickness_mm: [3, 6]}

  glass_4mm:                # single 4 mm pane: glazed doors, sidelights, borrowed lights
    class: glass            # semantic class
    layers:                 # front to back
      - {material: glass, thickness_mm: 4}
    lidar:
      reflectance: 0.05     # diffuse share of the 2 x 4 % face reflections (see header)
      transmittance: 0.91   # 0.96^2 * 0.99 (see header)
    roughness_rms_mm: 0.001 # float glass: optically smooth
    spread: *single_pane

  double_glazing_4_16_4:    # insulated glazing unit 4-16-4 (French windows, patio doors)
    class: glass            # semantic class
    layers:                 # front to back
      - {material: glass, thickness_mm: 4}             # pane
      - {material: air, thickness_mm: 16}              # sealed gap (air or argon: eta ~ 1)
      - {material: glass, thickness_mm: 4}             # pane
    lidar:
      reflectance: 0.08     # diffuse share of 4 face reflections (assumed)
      transmittance: 0.84   # 0.96^4 * 0.99 (see header)
    roughness_rms_mm: 0.001 # float glass: optically smooth
    spread: *insulating_unit

  painted_steel_lift_door:  # lift landing door, painted mild-steel sheet (rooms style)
    class: lift             # semantic class
    layers:                 # front to back
      - {material: metal, thickness_mm: 1.2}
    lidar:
      reflectance: 0.45     # satin paint (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.02  # sprayed paint, tens of micrometres (assumed)
    spread: *lift_door_sheet

  # Out-of-set objects (class other, see header).
  wood_table:               # table or desk with a solid wood apron and pedestal
    class: other            # semantic class
    layers:                 # front to back
      - {material: wood, thickness_mm: 28}
    lidar:
      reflectance: 0.50     # oiled oak (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.2   # oiled wood (assumed)

  wood_chair:               # chair with a wooden back and seat shell
    class: other            # semantic class
    layers:                 # front to back
      - {material: wood, thickness_mm: 15}
    lidar:
      reflectance: 0.50     # lacquered beech (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.1   # lacquered (assumed)

  upholstered_sofa:         # sofa: foam cushions on a chipboard frame
    class: other            # semantic class
    layers:                 # front to back
      - {material: air, thickness_mm: 120}             # polyurethane foam (air, see header)
      - {material: chipboard, thickness_mm: 18}        # frame
      - {material: air, thickness_mm: 300}             # void under the seat
      - {material: chipboard, thickness_mm: 18}        # back frame
    lidar:
      reflectance: 0.40     # woven fabric (assumed)
      transmittance: 0.0    # opaque to the lidar (fabric)
    roughness_rms_mm: 0.0   # the foam's face is not a radar interface

  ceramic_basin:            # washbasin on its pedestal: vitreous china shells (see header)
    class: other            # semantic class
    layers:                 # front to back
      - {material: glass, thickness_mm: 9}             # vitreous china (P.2040 glass proxy)
      - {material: air, thickness_mm: 150}             # hollow pedestal
      - {material: glass, thickness_mm: 9}             # back shell
    lidar:
      reflectance: 0.80     # white glazed china (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.01  # glazed (assumed)

  fridge:                   # refrigerator: steel skin on polyurethane foam
    class: other            # semantic class
    layers:                 # front to back
      - {material: metal, thickness_mm: 0.6}           # pre-painted steel door skin
      - {material: air, thickness_mm: 50}              # foam insulation (air, see header)
    lidar:
      reflectance: 0.70     # white enamel (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.005 # enamel (assumed)

  concrete_slab:            # floor and ceiling slab
    class: other            # semantic class (floors and ceilings are not mapped as walls)
    layers:                 # front to back
      - {material: concrete, thickness_mm: 200}
    lidar:
      reflectance: 0.35     # bare or sealed concrete (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 1.0   # power-floated / soffit concrete (assumed)

  concrete_pillar:          # structural column
    class: other            # semantic class
    layers:                 # front to back
      - {material: concrete, thickness_mm: 400}
    lidar:
      reflectance: 0.40     # concrete, often painted (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.8   # as-cast concrete (assumed)

  chipboard_furniture:      # cabinets, desks, shelving (melamine-faced chipboard)
    class: other            # semantic class
    layers:                 # front to back
      - {material: chipboard, thickness_mm: 18}
    lidar:
      reflectance: 0.60     # light melamine face (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.05  # laminate face (assumed)

  metal_cabinet:            # steel filing cabinet / locker
    class: other            # semantic class
    layers:                 # front to back
      - {material: metal, thickness_mm: 1}
    lidar:
      reflectance: 0.50     # powder-coated steel (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.01  # powder coating (assumed)

  ceiling_tile:             # suspended-ceiling mineral-fibre tile
    class: other            # semantic class
    layers:                 # front to back
      - {material: ceiling_board, thickness_mm: 15}
    lidar:
      reflectance: 0.80     # white tile (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.5   # fissured tile face (assumed)

  wood_floor:               # engineered floorboards on a concrete slab
    class: other            # semantic class
    layers:                 # front (top) to back
      - {material: floorboard, thickness_mm: 14}       # floorboards
      - {material: concrete, thickness_mm: 200}        # slab
    lidar:
      reflectance: 0.45     # lacquered oak (assumed)
      transmittance: 0.0    # opaque
    roughness_rms_mm: 0.1   # lacquered boards (assumed)
