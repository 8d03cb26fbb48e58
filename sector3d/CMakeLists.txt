# sector3d/: the 120-degree 3D sector pump (issue 7): the pump's 3D meshes made by revolving the
# (r, z) cross-section (also used by full3d/ for 360 degrees), the sector's FSI scene and its run
# (`model: sector3d`, through axisym's run driver).
add_library(wmbp_sector3d revolved_meshes.cpp sector_pump.cpp sector_keys.cpp sector_run.cpp)
target_include_directories(wmbp_sector3d PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wmbp_sector3d PUBLIC wmbp_axisym wmbp_pump wmbp_mesh PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
