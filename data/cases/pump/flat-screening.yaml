# The calibrated flat design of flat-default.yaml with the thesis's numerics (the defaults: backward
# membrane scheme, BDF1, semi-implicit convection, 42 steps per period, 8 periods): a screening run
# of about 2 min per operating point, 4 times faster than flat-default.yaml. Its flow rate is not
# converged in the time step at a head the pump barely beats: at H = 50 and 55 mmHg it exceeds
# flat-default's by about 0.5 l/min (axisym/README.md, "Calibration").
name: flat-screening
model: axisym
description: flat wave membrane pump, illustrative design A (calibrated), default mesh, thesis numerics
design: ../../designs/flat.yaml
numerics:
  periods: 8       # the outflow settles in about 6 periods from rest
sweep:
  reference: ../../validation/flat-hq-invitro.yaml
