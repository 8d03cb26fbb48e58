add_executable(wmbp main.cpp models.cpp sweep.cpp sweep_grid.cpp hq_reference.cpp child_processes.cpp)
target_include_directories(wmbp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wmbp PRIVATE wmbp_lumped wmbp_axisym wmbp_sector3d wmbp_flow wmbp_verify wmbp_verification_core wmbp_config CLI11::CLI11)
# build/wmbp, the path the README uses.
set_target_properties(wmbp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
