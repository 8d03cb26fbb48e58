# Tests of sector3d/: the revolved pump meshes (volumes and areas of revolution to the chord error and
# its O(h^2) convergence, tags, flat cut planes, a watertight full revolution, cells through the
# membrane). All run in CI (under 20 s each).
wmbp_add_test(sector3d_revolved_meshes_test SOURCES revolved_meshes_test.cpp LIBS wmbp_sector3d fmt::fmt)
wmbp_add_test(sector3d_sector_pump_test SOURCES sector_pump_test.cpp LIBS wmbp_sector3d fmt::fmt)
# One period at the largest stroke (2 mm) on coarse meshes: several minutes, label verification.
wmbp_add_test(sector3d_sector_pump_stroke_test SOURCES sector_pump_stroke_test.cpp LIBS wmbp_sector3d fmt::fmt
              LABELS verification)
# `wmbp run` of model sector3d: three coarse steps, interrupted and resumed, and bad input (~35 s).
wmbp_add_test(sector3d_sector_run_cli_test SOURCES sector_run_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(sector3d_sector_run_cli_test wmbp)
