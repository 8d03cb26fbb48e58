# shared/verification: the verification vehicles of the cut-FEM core (unfitted Poisson with Nitsche
# and ghost penalty, errors over the fluid domain, exact planar cuts) and its `wmbp verify` cases,
# among them the flow cases on cut meshes (pipe, sphere drag, DFG 2D-1, thin-wall leak).
add_library(wmbp_verification_core
  unfitted_poisson.cpp
  fluid_error_norms.cpp
  planar_cut_reference.cpp
  poisson_unfitted_cases.cpp
  cut_robustness_case.cpp
  flow_error_norms.cpp
  poiseuille_axisym_case.cpp
  stokes_sphere_case.cpp
  dfg_embedded_case.cpp
  verification_cases.cpp)
target_link_libraries(wmbp_verification_core PUBLIC wmbp_cut wmbp_physics wmbp_verify PRIVATE fmt::fmt)
