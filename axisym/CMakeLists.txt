# axisym/: the 2D axisymmetric (r,z) pump (issue 6): case keys, the pump's gmsh meshes and the picture
# of its cross-section; the run driver, checkpoints and fields of every pump fidelity (the 3D sector's
# too: pump_run_driver.hpp).
add_library(wmbp_axisym axisym_keys.cpp pump_meshes.cpp pump_picture.cpp mesh_files.cpp
  pump_case.cpp pump_scene.cpp axisymmetric_pump.cpp pump_checkpoint.cpp pump_fields.cpp pump_run_outputs.cpp pump_run.cpp)
target_include_directories(wmbp_axisym PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wmbp_axisym PUBLIC wmbp_pump wmbp_fsi wmbp_mesh wmbp_config wmbp_io PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
