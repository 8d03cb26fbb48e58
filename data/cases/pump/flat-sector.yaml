# The flat design (../../designs/flat.yaml) in the 120-degree 3D sector with symmetric cut planes
# (model sector3d, sector3d/README.md) at the operating point of the axisymmetric cross-check (the
# defaults: 120 Hz, 1.06 mm stroke, H = 50 mmHg, P_out = 120 mmHg), with short screening numerics:
# the thesis's schemes, 42 steps per period, 3 periods from a one-period ramp. Flows and volumes in
# summary.json are the whole pump's (the sector's x 3).
# Expensive: on the default sector meshes (8038 + 3339 vertices, 99 000 unknowns, GMRES) a step takes
# 13 s on one core of this 2-core machine with 7 GMRES iterations, so the 126 steps take 27 min
# (3.0 GB; benchmark_sector_vs_axisym, sector3d/README.md).
# Try it first on coarse meshes, about 3 s a step:
#   --set mesh.sector_refinement=0.5 --set mesh.membrane_cells_through_thickness=1.5
name: flat-sector
model: sector3d
description: flat wave membrane pump, illustrative design A (calibrated), 120-degree sector, screening numerics
design: ../../designs/flat.yaml
numerics:
  steps_per_period: 42
  periods: 3
  ramp_periods: 1
