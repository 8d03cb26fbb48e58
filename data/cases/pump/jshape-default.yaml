# The J-shape design (illustrative, ../../designs/jshape.yaml: the flat design's calibrated membrane
# and flanges, nothing fitted to the J-shape) in the 2D axisymmetric model, at a J-shape operating
# point of the thesis (44 Hz, 1.5 mm, H = 60 mmHg, P_out = 120 mmHg).
# `wmbp mesh data/cases/pump/jshape-default.yaml` writes its meshes and a picture of the cross-section.
name: jshape-default
model: axisym
description: J-shape wave membrane pump, illustrative design B, default mesh
design: ../../designs/jshape.yaml
operating_point:
  f_Hz: 44
  stroke_mm: 1.5
  H_mmHg: 60
numerics:
  periods: 8
