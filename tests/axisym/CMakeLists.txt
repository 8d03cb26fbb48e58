# Tests of axisym/: the pump's meshes (tags, areas, cells through the membrane, scaling with the
# refinement), the .msh round trip and the picture; `wmbp mesh` end to end. All run in CI.
wmbp_add_test(axisym_pump_meshes_test SOURCES pump_meshes_test.cpp LIBS wmbp_axisym)
wmbp_add_test(axisym_mesh_cli_test SOURCES mesh_cli_test.cpp)
# The CLI test drives the wmbp executable.
add_dependencies(axisym_mesh_cli_test wmbp)
wmbp_add_test(axisym_pump_run_test SOURCES pump_run_test.cpp LIBS wmbp_axisym)
# A user's .msh and .geo geometry against the parametric flat design (two short runs, ~1 min).
wmbp_add_test(axisym_user_geometry_test SOURCES user_geometry_test.cpp LIBS wmbp_axisym)
# The fields for ParaView carry the solver's own values (inlet flux, no slip, axis, holder motion).
wmbp_add_test(axisym_pump_fields_test SOURCES pump_fields_test.cpp LIBS wmbp_axisym)
wmbp_add_test(axisym_pump_cli_test SOURCES pump_cli_test.cpp LIBS nlohmann_json::nlohmann_json fmt::fmt)
add_dependencies(axisym_pump_cli_test wmbp)
# Checkpoint, interruption and resume of `wmbp run` (one fast period several times, ~1 min).
wmbp_add_test(axisym_pump_checkpoint_cli_test SOURCES pump_checkpoint_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(axisym_pump_checkpoint_cli_test wmbp)
# The README's main job, the calibrated flat design's H-Q sweep, against the in-vitro points (~20 min).
wmbp_add_test(axisym_flat_hq_verification_test SOURCES flat_hq_verification_test.cpp LIBS nlohmann_json::nlohmann_json
              LABELS verification)
add_dependencies(axisym_flat_hq_verification_test wmbp)
