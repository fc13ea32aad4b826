add_executable(test_3d_owsc owsc_3d.cpp)
target_link_libraries(test_3d_owsc PRIVATE bodyfit3d bodyfit_repository_assets)
# The paper's spacing: the counts, memory and time it would take (about 1.5 million water and
# 0.6 million solid particles).
add_test(NAME owsc_3d_dry_run COMMAND test_3d_owsc --dry-run --resolution 4)
set_tests_properties(owsc_3d_dry_run PROPERTIES PASS_REGULAR_EXPRESSION "1539720 water and 600484 solid particles")
# CI's smoke: dx = 0.06 m (2 particles across the flap, allowed by --allow-thin-flap), lattice,
# 0.1 s settling and 0.2 s of the piston: the flap moves, nothing is lost.
add_test(NAME owsc_3d_smoke COMMAND test_3d_owsc --resolution 2 --allow-thin-flap --initial lattice --settle 0.1
         --end-time 0.3 --sample 0.05 --check --threads 2 --output ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set_tests_properties(owsc_3d_smoke PROPERTIES LABELS "case;fluid" TIMEOUT 600)
add_test(NAME owsc_3d_flap_too_thin COMMAND test_3d_owsc --resolution 2 --output ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(owsc_3d_flap_too_thin PROPERTIES PASS_REGULAR_EXPRESSION "error: --resolution 2 puts fewer than 3 particles across")
# The half tank: half the water at the paper's spacing (its lattice has a cell face on the centre
# plane, the whole tank's lies a third of a cell off it), and CI's smoke run of it resumed.
add_test(NAME owsc_3d_half_tank_dry_run COMMAND test_3d_owsc --dry-run --resolution 4 --half-tank)
set_tests_properties(owsc_3d_half_tank_dry_run PROPERTIES PASS_REGULAR_EXPRESSION "764856 water and 311502 solid particles")
add_test(NAME owsc_3d_half_tank_smoke_and_restart COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_half_tank.sh
         $<TARGET_FILE:test_3d_owsc> ${CMAKE_CURRENT_BINARY_DIR}/half_tank)
set_tests_properties(owsc_3d_half_tank_smoke_and_restart PROPERTIES TIMEOUT 600)
set_tests_properties(owsc_3d_dry_run owsc_3d_flap_too_thin owsc_3d_half_tank_dry_run owsc_3d_half_tank_smoke_and_restart
                     PROPERTIES LABELS "case;fluid")
