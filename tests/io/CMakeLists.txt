# tests of shared/io

wmbp_add_test(test_io SOURCES test_table.cpp test_vtu_writer.cpp LIBS wmbp_io)

# Wall time and throughput of write_vtu, 4k to 1M triangles; prints figures, asserts nothing.
add_executable(benchmark_vtu_writer benchmark_vtu_writer.cpp)
target_link_libraries(benchmark_vtu_writer PRIVATE wmbp_io fmt::fmt)
add_test(NAME benchmark_vtu_writer COMMAND benchmark_vtu_writer)
set_tests_properties(benchmark_vtu_writer PROPERTIES LABELS benchmark)
