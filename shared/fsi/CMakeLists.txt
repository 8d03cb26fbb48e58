# shared/fsi: the monolithic fluid-structure step: the structure surface that cuts the fluid mesh,
# the Nitsche coupling blocks (thesis Eq. 3.36) and the block system of Eq. (3.51).
add_library(wmbp_fsi
  structure_surface.cpp
  interface_coupling.cpp
  block_preconditioner.cpp
  monolithic_fsi_solver.cpp)
target_link_libraries(wmbp_fsi PUBLIC wmbp_physics wmbp_structure wmbp_levelset PRIVATE fmt::fmt)
