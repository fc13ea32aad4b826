add_executable(test_2d_hydrostatic_tank hydrostatic_tank_2d.cpp)
target_link_libraries(test_2d_hydrostatic_tank PRIVATE bodyfit2d)
# The settled state (--check, bounds in src/shared/validation/hydrostatic_tank_report.cpp), 2-D at H/dx = 40 for 20 s (10 s damped).
add_test(NAME hydrostatic_tank_2d_check COMMAND test_2d_hydrostatic_tank --check --output ${CMAKE_CURRENT_BINARY_DIR}/check)
set_tests_properties(hydrostatic_tank_2d_check PROPERTIES LABELS "case;fluid" TIMEOUT 600)
# Another arrangement of the relaxed start (seed 3), which the limited Riemann dissipation let
# grow spurious motion after the damping.
add_test(NAME hydrostatic_tank_2d_check_seed3 COMMAND test_2d_hydrostatic_tank --check --seed 3 --output ${CMAKE_CURRENT_BINARY_DIR}/check_seed3)
set_tests_properties(hydrostatic_tank_2d_check_seed3 PROPERTIES LABELS "case;fluid" TIMEOUT 600)
add_test(NAME hydrostatic_tank_2d_dry_run COMMAND test_2d_hydrostatic_tank --dry-run)
set_tests_properties(hydrostatic_tank_2d_dry_run PROPERTIES PASS_REGULAR_EXPRESSION "water and [0-9]+ wall particles")
# c0 = 5 sqrt(gH) is below 10 times the expected speed: an InputError before the run.
add_test(NAME hydrostatic_tank_2d_low_sound_speed COMMAND test_2d_hydrostatic_tank --c0-factor 5 --output ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(hydrostatic_tank_2d_low_sound_speed PROPERTIES PASS_REGULAR_EXPRESSION "error: fluid 'water': the sound speed c0")
add_test(NAME hydrostatic_tank_2d_bad_normalisation COMMAND test_2d_hydrostatic_tank --gradient-normalisation kernel --output ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(hydrostatic_tank_2d_bad_normalisation PROPERTIES PASS_REGULAR_EXPRESSION "error: --gradient-normalisation must be arrangement, lattice or none, not 'kernel'")
set_tests_properties(hydrostatic_tank_2d_dry_run hydrostatic_tank_2d_low_sound_speed hydrostatic_tank_2d_bad_normalisation PROPERTIES LABELS "case;fluid")
# Refused before the run: an infinite end time, and a perturbation of more than half a spacing.
add_test(NAME hydrostatic_tank_2d_refuses_infinite_end_time COMMAND test_2d_hydrostatic_tank --end-time inf --settle 0.5 --output ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(hydrostatic_tank_2d_refuses_infinite_end_time PROPERTIES LABELS "case;fluid"
                     PASS_REGULAR_EXPRESSION "error: --end-time must be positive and finite, got inf")
add_test(NAME hydrostatic_tank_2d_refuses_large_perturbation COMMAND test_2d_hydrostatic_tank --perturbation 5 --output ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(hydrostatic_tank_2d_refuses_large_perturbation PROPERTIES LABELS "case;fluid"
                     PASS_REGULAR_EXPRESSION "error: --perturbation must lie in \\[0, 0.5\\]")
# A perturbation without relaxation, which would change nothing, is refused.
add_test(NAME hydrostatic_tank_2d_refuses_perturbation_without_relaxation
         COMMAND test_2d_hydrostatic_tank --relax-steps 0 --perturbation 0.2 --output ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(hydrostatic_tank_2d_refuses_perturbation_without_relaxation PROPERTIES LABELS "case;fluid"
                     PASS_REGULAR_EXPRESSION "error: --perturbation perturbs the lattice before the relaxation")
