# Tests of shared/verification. Unlabelled: the quick versions of the verification cases, the thin
# wall and the planar reference (CI). `verification`: the full cases, as `wmbp verify` runs them.
wmbp_add_test(verification_cases_test SOURCES verification_cases_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_cases_full_test SOURCES verification_cases_full_test.cpp LIBS wmbp_verification_core
              LABELS verification)
wmbp_add_test(verification_thin_wall_test SOURCES thin_wall_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_planar_cut_reference_test SOURCES planar_cut_reference_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_signal_analysis_test SOURCES signal_analysis_test.cpp LIBS wmbp_signal_analysis)
# The unsteady flow cases of issue 4: quick versions in CI, full ones with the label `verification`.
wmbp_add_test(verification_womersley_axisym_test SOURCES womersley_axisym_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_piston_axisym_test SOURCES piston_axisym_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_mms_moving_test SOURCES mms_moving_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_womersley_axisym_full_test SOURCES womersley_axisym_full_test.cpp
              LIBS wmbp_verification_core LABELS verification)
wmbp_add_test(verification_piston_axisym_full_test SOURCES piston_axisym_full_test.cpp LIBS wmbp_verification_core
              LABELS verification)
wmbp_add_test(verification_mms_moving_full_test SOURCES mms_moving_full_test.cpp LIBS wmbp_verification_core
              LABELS verification)
# dfg-2d2 and moving-cylinder-smoothness (issue 4): quick versions in CI, full ones labelled `verification`.
wmbp_add_test(verification_dfg_2d2_test SOURCES dfg_2d2_case_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_dfg_2d2_full_test SOURCES dfg_2d2_case_full_test.cpp LIBS wmbp_verification_core
              LABELS verification)
wmbp_add_test(verification_moving_cylinder_test SOURCES moving_cylinder_case_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_moving_cylinder_full_test SOURCES moving_cylinder_case_full_test.cpp
              LIBS wmbp_verification_core LABELS verification)
# The FSI cases of issue 5 (turek-hron-fsi1, thin-membrane-leak): quick in CI, full labelled `verification`.
wmbp_add_test(verification_fsi_cases_test SOURCES fsi_cases_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_fsi_cases_full_test SOURCES fsi_cases_full_test.cpp LIBS wmbp_verification_core
              LABELS verification)
# hemolysis-couette (issue 8): quick version in CI, full one labelled `verification`.
wmbp_add_test(verification_hemolysis_couette_test SOURCES hemolysis_couette_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_hemolysis_couette_full_test SOURCES hemolysis_couette_full_test.cpp
              LIBS wmbp_verification_core LABELS verification)
# sudden-expansion-axisym (issue 8): quick version in CI, full one labelled `verification`.
wmbp_add_test(verification_sudden_expansion_test SOURCES sudden_expansion_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_sudden_expansion_full_test SOURCES sudden_expansion_full_test.cpp
              LIBS wmbp_verification_core LABELS verification)
# poiseuille-flowrate-{axisym,3d} (issue 8): quick versions in CI, full ones labelled `verification`.
wmbp_add_test(verification_poiseuille_flowrate_test SOURCES poiseuille_flowrate_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_poiseuille_flowrate_full_test SOURCES poiseuille_flowrate_full_test.cpp
              LIBS wmbp_verification_core LABELS verification)
# probes-consistency (issue 8): quick version in CI, full one labelled `verification`.
wmbp_add_test(verification_probes_consistency_test SOURCES probes_consistency_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_probes_consistency_full_test SOURCES probes_consistency_full_test.cpp
              LIBS wmbp_verification_core LABELS verification)
# stokes-sector-vs-axisym (issue 7): quick version in CI, full one labelled `verification`.
wmbp_add_test(verification_stokes_sector_test SOURCES stokes_sector_test.cpp LIBS wmbp_verification_core)
wmbp_add_test(verification_stokes_sector_full_test SOURCES stokes_sector_full_test.cpp LIBS wmbp_verification_core
              LABELS verification)
