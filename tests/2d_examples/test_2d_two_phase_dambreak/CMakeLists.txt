add_executable(test_2d_two_phase_dambreak two_phase_dambreak_2d.cpp)
target_link_libraries(test_2d_two_phase_dambreak PRIVATE bodyfit2d)
# H/20 to t sqrt(g/H) = 6 with --check: the water against Martin & Moyce's front and De Courcy et
# al.'s wall pressures (the single-phase case's bounds), no particle of either phase lost, and the
# air's pressure at the far-wall sensors within its acoustic scale rho_air c0 U. H/40 by hand
# (docs/validation/dambreak.md).
add_test(NAME two_phase_dambreak_2d COMMAND test_2d_two_phase_dambreak --resolution 20 --check --threads 2
         --output ${CMAKE_CURRENT_BINARY_DIR}/check)
set_tests_properties(two_phase_dambreak_2d PROPERTIES LABELS "case;fluid" TIMEOUT 600)
add_test(NAME two_phase_dambreak_2d_dry_run COMMAND test_2d_two_phase_dambreak --dry-run)
set_tests_properties(two_phase_dambreak_2d_dry_run PROPERTIES LABELS "case;fluid"
                     PASS_REGULAR_EXPRESSION "H/dx = 40, 3200 water, 14000 air and 2424 wall particles")
