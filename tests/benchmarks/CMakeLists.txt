# Benchmark programs: they print figures and never assert wall time. Run with
#   ctest --test-dir build -L benchmark --verbose
add_executable(benchmark_lumped benchmark_lumped.cpp)
target_link_libraries(benchmark_lumped PRIVATE wmbp_lumped fmt::fmt)
target_compile_definitions(benchmark_lumped PRIVATE WMBP_SOURCE_DIR="${WMBP_SOURCE_DIR}")
add_test(NAME benchmark_lumped COMMAND benchmark_lumped)
set_tests_properties(benchmark_lumped PROPERTIES LABELS benchmark)

# Cut + assembly + solve of a Stokes problem with an embedded ball, 2D to 400k and 3D to 1M cells,
# with the scaling exponents.
add_executable(benchmark_cut_flow benchmark_cut_flow.cpp)
target_link_libraries(benchmark_cut_flow PRIVATE wmbp_physics fmt::fmt)
add_test(NAME benchmark_cut_flow COMMAND benchmark_cut_flow)
set_tests_properties(benchmark_cut_flow PROPERTIES LABELS benchmark)
