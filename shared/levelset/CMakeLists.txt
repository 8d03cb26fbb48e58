# shared/levelset: level sets of the bodies that cut the fluid mesh (analytic shapes, booleans,
# rigid motions, signed distances to moving polygons and triangle surfaces).
# CGAL is a private dependency: only surface_distance.cpp includes it.
add_library(wmbp_levelset
  level_set.cpp
  shapes.cpp
  booleans.cpp
  moving_body.cpp
  motion_laws.cpp
  oriented_surface.cpp
  surface_distance.cpp)
target_link_libraries(wmbp_levelset PUBLIC wmbp_core PRIVATE CGAL::CGAL)
