# Flat wave membrane pump (design A): an ILLUSTRATIVE geometry. The real device's dimensions are
# confidential; these numbers are the plausible starting proposal of
# ../shared/reference/illustrative-designs.md (beside the checkout), consistent with what the
# reference thesis discloses. Axisymmetric cross-section (r, z), z up, outlet boundary at z = 0.
# All lengths in mm. Reading and consistency checks: shared/pump/design.cpp; keys: README.md.
description: flat membrane, annular holder at the rim, magnet ring with a 0.5 mm clearance to the stator

outlet:            # axial outlet channel r <= radius, from the outlet boundary up to the pump head
  radius: 4
  z: 0
lower_flange:      # cone from (outlet radius, inner_z) to (cone_outer_radius, outer_z), then flat at outer_z
  inner_z: 12.186764706 # CALIBRATED (see membrane): the proposal's 12.5 and 10.5 lowered with the thicker
  cone_outer_radius: 22 # membrane's lower surface, so that the gaps at rest stay the proposal's
  outer_z: 9.435
upper_flange:      # the stator's lower face: the cone through (inner_radius, inner_z) and (outer_radius, outer_z),
  inner_radius: 4  # extended to the axis and cut by the stator's side
  inner_z: 15.813235294 # CALIBRATED: the proposal's 15.5 and 17.5 raised with the membrane's upper surface
  outer_radius: 22
  outer_z: 18.565
housing:           # inner wall r = inner_radius from the flat part of the lower flange up to top_z
  inner_radius: 26
  top_z: 44
inlet:             # axial inlet channel r <= radius from the housing top up to the inlet boundary
  radius: 6
  top_z: 54
stator:            # fixed actuator r <= radius from the upper flange up to top_z; outer corners rounded
  radius: 19
  top_z: 38
  corner_radius: 1
magnet_ring:       # rigid, moving; clearance to the stator = inner_radius - stator.radius = 0.5
  inner_radius: 19.5
  outer_radius: 22.5
  bottom_z: 24
  top_z: 32
  corner_radius: 0 # the proposal gives sharp corners for the flat design's ring
membrane:          # disc with a central orifice; thickness linear in r from the tip to the rim
  # CALIBRATED (issue 6 item 7, axisym/README.md "Calibration"): the one fitted scale is the membrane
  # thickness, the proposal's 0.5 (tip) to 1.5 (rim) times s = 2.42, with the flanges moved out by the
  # growth of each half-thickness so that the gaps at rest stay the proposal's (1.36 mm at the tip,
  # 2.75 mm at the rim). With s = 2.42 the axisymmetric model (data/cases/pump/flat-default.yaml:
  # default mesh, Newmark + BDF2 with implicit convection, 84 steps per period, 10 periods) pumps
  # 1.63 and 1.21 l/min at H = 50 and 55 mmHg, 120 Hz, 1.06 mm: -11 % and +11 % of the in-vitro
  # points (the means of periods 6-10: +6 % and -3 %); not yet converged in the mesh.
  # The proposal's membrane (s = 1) flaps against the flanges at that operating point.
  # scripts/flat-calibration.sh OUTDIR s... reproduces the fit.
  inner_radius: 5
  outer_radius: 22
  mid_z: 14
  thickness_inner: 1.21
  thickness_outer: 3.63
holder:            # rigid, moves with the ring; its inner face r = membrane.outer_radius is bonded to the rim
  shape: annulus   # CALIBRATED: 0.25 proud of the thicker rim on both sides, as in the proposal
  inner_radius: 22
  outer_radius: 24
  bottom_z: 11.935
  top_z: 16.065
