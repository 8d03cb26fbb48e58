# The flat design (illustrative, ../../designs/flat.yaml, its membrane thickness calibrated on the
# in-vitro H-Q points) in the 2D axisymmetric model, at the in-vitro operating point (the defaults:
# 120 Hz, 1.06 mm, H = 50 mmHg, P_out = 120 mmHg), with the numerics under which its flow rate
# converges in the time step: about 3.4 min per operating point. The settled flow is not periodic
# (about ±20 % from period to period): use the later periods' mean and its standard error in
# summary.json (about ±10 % over 10 periods; axisym/README.md, "Convergence").
# flat-screening.yaml is the same pump with the thesis's numerics, 4 times faster and carrying
# their error.
# `wmbp mesh data/cases/pump/flat-default.yaml` writes its meshes and a picture of the cross-section.
name: flat-default
model: axisym
description: flat wave membrane pump, illustrative design A (calibrated), default mesh
design: ../../designs/flat.yaml
numerics:
  structure_scheme: newmark       # second order in time for membrane and fluid: with the thesis's
  fluid_scheme: bdf2              # first-order pair Q does not converge in dt at this head
  convection: modified_newton     # implicit convection: the semi-implicit one is off by ~2 l/min here
  convection_tolerance: 1e-4      # changes Q by < 1e-4 against 1e-6
  steps_per_period: 84            # 84 and 168 agree within 4 %; 42 does not
  ramp_periods: 2
  periods: 10                     # the outflow settles in about 6 periods
# `wmbp sweep ... --vary operating_point.H_mmHg=50,55,60` draws the measured points beside the curve.
sweep:
  reference: ../../validation/flat-hq-invitro.yaml
