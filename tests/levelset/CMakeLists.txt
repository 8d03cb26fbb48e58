# tests of shared/levelset. The tests use CGAL's exact inside tests as oracles.
add_library(wmbp_levelset_test_geometry STATIC test_geometry.cpp exact_oracles.cpp)
target_link_libraries(wmbp_levelset_test_geometry PUBLIC wmbp_levelset PRIVATE CGAL::CGAL)

wmbp_add_test(levelset_test
  SOURCES shapes_test.cpp booleans_test.cpp moving_body_test.cpp body_velocity_test.cpp
          polygon_distance_test.cpp surface_distance_test.cpp
  LIBS wmbp_levelset_test_geometry)

wmbp_add_test(levelset_verification_test
  SOURCES levelset_verification_test.cpp
  LIBS wmbp_levelset_test_geometry fmt::fmt
  LABELS verification)

# Timing figures, never asserted: run with `ctest -L benchmark --verbose`.
add_executable(levelset_benchmark levelset_benchmark.cpp)
target_link_libraries(levelset_benchmark PRIVATE wmbp_levelset_test_geometry fmt::fmt)
add_test(NAME levelset_benchmark COMMAND levelset_benchmark)
set_tests_properties(levelset_benchmark PROPERTIES LABELS benchmark)
