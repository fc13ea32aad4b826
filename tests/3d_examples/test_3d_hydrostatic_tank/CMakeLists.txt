add_executable(test_3d_hydrostatic_tank hydrostatic_tank_3d.cpp)
target_link_libraries(test_3d_hydrostatic_tank PRIVATE bodyfit3d)
# The settled state (--check, bounds in src/shared/validation/hydrostatic_tank_report.cpp), 3-D at H/dx = 30 for 10 s (5 s damped).
add_test(NAME hydrostatic_tank_3d_check COMMAND test_3d_hydrostatic_tank --check --threads 2 --output ${CMAKE_CURRENT_BINARY_DIR}/check)
set_tests_properties(hydrostatic_tank_3d_check PROPERTIES LABELS "case;fluid" TIMEOUT 600)
add_test(NAME hydrostatic_tank_3d_dry_run COMMAND test_3d_hydrostatic_tank --dry-run)
set_tests_properties(hydrostatic_tank_3d_dry_run PROPERTIES PASS_REGULAR_EXPRESSION "water and [0-9]+ wall particles")
# c0 = 5 sqrt(gH) is below 10 times the expected speed: an InputError before the run.
add_test(NAME hydrostatic_tank_3d_low_sound_speed COMMAND test_3d_hydrostatic_tank --c0-factor 5 --output ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(hydrostatic_tank_3d_low_sound_speed PROPERTIES PASS_REGULAR_EXPRESSION "error: fluid 'water': the sound speed c0")
set_tests_properties(hydrostatic_tank_3d_dry_run hydrostatic_tank_3d_low_sound_speed PROPERTIES LABELS "case;fluid")
# At H/dx = 10 the 0.5 m tank leaves no bottom probe a kernel's reach from both side walls: an
# InputError before the run.
add_test(NAME hydrostatic_tank_3d_too_coarse_for_probes COMMAND test_3d_hydrostatic_tank --resolution 10 --output ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(hydrostatic_tank_3d_too_coarse_for_probes PROPERTIES LABELS "case;fluid"
                     PASS_REGULAR_EXPRESSION "error: --resolution 10: the tank is narrower than the two kernel reaches")
