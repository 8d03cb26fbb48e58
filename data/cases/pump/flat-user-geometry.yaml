# The flat design from its gmsh geometry (../../designs/flat-user.yaml, flat-user.geo) in the 2D
# axisymmetric model, at the in-vitro operating point: the same section as flat-default.yaml, meshed
# by gmsh with the same size fields except the pump head's top (axisym/README.md, user geometry).
# `wmbp mesh data/cases/pump/flat-user-geometry.yaml` writes its meshes and a picture.
name: flat-user-geometry
model: axisym
description: flat wave membrane pump from a user geometry file (.geo), default mesh
design: ../../designs/flat-user.yaml
numerics:
  periods: 8       # the outflow settles in about 6 periods from rest (axisym/README.md, calibration)
