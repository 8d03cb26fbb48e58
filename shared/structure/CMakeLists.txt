# shared/structure: linear elastodynamics on the Lagrangian mesh of a structure (the membrane):
# mass and stiffness for planar (plane strain), axisymmetric and 3D, P1/P2; prescribed motion on
# tagged boundaries; sliding (symmetry) planes by Nitsche's method; Newmark and the thesis's
# backward scheme; modes; von Mises stress; penalty contact against rigid walls.
add_library(wmbp_structure
  structure_matrices.cpp
  dirichlet_motion.cpp
  sliding_planes.cpp
  constrained_solver.cpp
  time_integration.cpp
  modal_solver.cpp
  von_mises.cpp
  contact.cpp
  structure_probe.cpp)
target_link_libraries(wmbp_structure PUBLIC wmbp_fem wmbp_mesh PRIVATE fmt::fmt)
