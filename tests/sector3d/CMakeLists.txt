# Tests of sector3d/: the revolved pump meshes (volumes and areas of revolution to the chord error and
# its O(h^2) convergence, tags, flat cut planes, a watertight full revolution, cells through the
# membrane). All run in CI (under 20 s each).
wmbp_add_test(sector3d_revolved_meshes_test SOURCES revolved_meshes_test.cpp LIBS wmbp_sector3d fmt::fmt)
wmbp_add_test(sector3d_sector_pump_test SOURCES sector_pump_test.cpp LIBS wmbp_sector3d fmt::fmt)
