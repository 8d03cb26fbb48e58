# J-shape wave membrane pump (design B): an ILLUSTRATIVE geometry. The real device's dimensions are
# confidential; these numbers are the plausible starting proposal of
# ../shared/reference/illustrative-designs.md (beside the checkout). Same outlet, flanges, membrane
# and inlet as flat.yaml; larger housing, taller stator, a ring with a 1 mm clearance and rounded
# corners, and a J-shaped holder wall that splits the flow into an inner vein (stator side) and an
# outer vein (housing side). Axisymmetric (r, z), z up, outlet boundary at z = 0. Lengths in mm.
description: J-shape holder wall 18 mm high from the membrane rim to the magnet ring, 1 mm ring clearance

outlet:
  radius: 4
  z: 0
lower_flange:      # as in the (calibrated) flat design
  inner_z: 12.186764706
  cone_outer_radius: 22
  outer_z: 9.435
upper_flange:      # as in the (calibrated) flat design
  inner_radius: 4
  inner_z: 15.813235294
  outer_radius: 22
  outer_z: 18.565
housing:
  inner_radius: 27
  top_z: 48
inlet:
  radius: 6
  top_z: 58
stator:
  radius: 19
  top_z: 42
  corner_radius: 1
magnet_ring:       # clearance to the stator 1.0
  inner_radius: 20
  outer_radius: 23
  bottom_z: 32
  top_z: 40
  corner_radius: 1
membrane:
  inner_radius: 5
  outer_radius: 22
  mid_z: 14
  # The flat design's membrane, whose thickness is the one scale fitted to the flat pump's in-vitro
  # points (flat.yaml, axisym/README.md "Calibration"): the proposal's 0.5-1.5 mm times 2.42. The
  # J-shape takes it as the proposal says ("same membrane and flanges"); nothing is fitted to it.
  thickness_inner: 1.21
  thickness_outer: 3.63
holder:
  # A wall inner_radius <= r <= outer_radius rising from the membrane rim (mid-plane z = 14) to the
  # ring's lower face top_z = 32: 18 mm high. Its foot has the rim's thickness (3.63) and is bonded to
  # the rim edge r = 22; the J's bend joins foot and wall with two arcs.
  # ADJUSTED: the proposal asks for a bend of radius 2. With the wall's outer face at r = 23.5 and the
  # membrane rim at r = 22, an outer (convex) arc of radius R starts at r = 23.5 - R, inside the
  # membrane when R > 1.5, so the membrane rim could not meet the holder. We take the largest radii
  # whose arcs start exactly at the rim: bend_outer_radius = 23.5 - 22 = 1.5 (lower-outer face) and
  # bend_inner_radius = 22.5 - 22 = 0.5 (the fillet between the foot's top and the wall's inner face);
  # the bend's mid-line radius is then about 1, not 2. The wall overlaps the ring's lower face over
  # 22.5 <= r <= 23 and stands 0.5 proud of the ring's outer radius 23, as proposed.
  shape: j_wall
  inner_radius: 22.5
  outer_radius: 23.5
  top_z: 32
  bend_outer_radius: 1.5
  bend_inner_radius: 0.5
