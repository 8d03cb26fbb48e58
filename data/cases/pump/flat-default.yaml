# The flat design (illustrative, ../../designs/flat.yaml, its membrane thickness calibrated on the
# in-vitro H-Q points) in the 2D axisymmetric model, at the in-vitro operating point (the defaults:
# 120 Hz, 1.06 mm, H = 50 mmHg, P_out = 120 mmHg).
# `wmbp mesh data/cases/pump/flat-default.yaml` writes its meshes and a picture of the cross-section.
name: flat-default
model: axisym
description: flat wave membrane pump, illustrative design A (calibrated), default mesh
design: ../../designs/flat.yaml
numerics:
  periods: 8       # the outflow settles in about 6 periods from rest (axisym/README.md, calibration)
# `wmbp sweep ... --vary operating_point.H_mmHg=50,55,60` draws the measured points beside the curve.
sweep:
  reference: ../../validation/flat-hq-invitro.yaml
