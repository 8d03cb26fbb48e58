# Tests of shared/structure and of its verification cases. Unlabelled: CI (a few seconds each);
# `verification`: the full cases; `benchmark`: assembly, factorisation and step times.
wmbp_add_test(structure_matrices_test SOURCES structure_matrices_test.cpp LIBS wmbp_structure)
wmbp_add_test(structure_time_integration_test SOURCES time_integration_test.cpp LIBS wmbp_structure)
wmbp_add_test(structure_contact_test SOURCES contact_test.cpp LIBS wmbp_structure)
wmbp_add_test(structure_sliding_planes_test SOURCES sliding_planes_test.cpp LIBS wmbp_structure)
wmbp_add_test(structure_modal_solver_test SOURCES modal_solver_test.cpp LIBS wmbp_verification_structure)
wmbp_add_test(structure_cases_test SOURCES structure_cases_test.cpp LIBS wmbp_verification_structure)
wmbp_add_test(structure_cases_full_test SOURCES structure_cases_full_test.cpp LIBS wmbp_verification_structure
              LABELS verification)
wmbp_add_test(structure_benchmark SOURCES structure_benchmark.cpp LIBS wmbp_structure fmt::fmt LABELS benchmark)
