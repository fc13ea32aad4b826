add_executable(test_2d_owsc owsc_2d.cpp)
target_link_libraries(test_2d_owsc PRIVATE bodyfit2d)
# CI: dx = 0.04 m (3 particles across the flap), 1 s settling and 12 s of waves, lattice and
# body-fitted, the stroke calibrated in the empty tank first; bounds in owsc_report.cpp (checkFigures).
add_test(NAME owsc_2d COMMAND test_2d_owsc --resolution 3 --check --threads 2 --output ${CMAKE_CURRENT_BINARY_DIR}/output)
set_tests_properties(owsc_2d PROPERTIES LABELS "case;regression;fluid" TIMEOUT 900)
# The coupling in still water: the flap, held upright by buoyancy, stays at rest.
add_test(NAME owsc_2d_still_water COMMAND test_2d_owsc --resolution 3 --wave-height 0 --end-time 4 --initial fitted
         --check --threads 2 --output ${CMAKE_CURRENT_BINARY_DIR}/still)
set_tests_properties(owsc_2d_still_water PROPERTIES LABELS "case;fluid" TIMEOUT 600)
add_test(NAME owsc_2d_dry_run COMMAND test_2d_owsc --dry-run)
set_tests_properties(owsc_2d_dry_run PROPERTIES PASS_REGULAR_EXPRESSION "10008 water and 2864 solid particles")
add_test(NAME owsc_2d_flap_too_thin COMMAND test_2d_owsc --resolution 2 --output ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(owsc_2d_flap_too_thin PROPERTIES PASS_REGULAR_EXPRESSION "error: --resolution 2 puts fewer than 3 particles across")
add_test(NAME owsc_2d_breaking_wave COMMAND test_2d_owsc --wave-height 0.45 --output ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(owsc_2d_breaking_wave PROPERTIES PASS_REGULAR_EXPRESSION "error: wave maker: waves 0.450000 m high break before the flap")
add_test(NAME owsc_2d_bad_stroke COMMAND test_2d_owsc --stroke large --output ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(owsc_2d_bad_stroke PROPERTIES PASS_REGULAR_EXPRESSION "error: --stroke must be calibrated, biesel or a positive number")
add_test(NAME owsc_2d_kernel_through_flap COMMAND test_2d_owsc --resolution 3 --smoothing-ratio 2 --output ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(owsc_2d_kernel_through_flap PROPERTIES PASS_REGULAR_EXPRESSION "error: --smoothing-ratio 2.000000: the kernel's reach of 4.000000 dx passes through a flap")
set_tests_properties(owsc_2d_dry_run owsc_2d_flap_too_thin owsc_2d_breaking_wave owsc_2d_bad_stroke owsc_2d_kernel_through_flap
                     PROPERTIES LABELS "case;fluid")
# A run continued from its restart file matches the run straight through.
add_test(NAME owsc_2d_restart COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.sh $<TARGET_FILE:test_2d_owsc>
         ${CMAKE_CURRENT_BINARY_DIR}/restart)
set_tests_properties(owsc_2d_restart PROPERTIES LABELS "case;fluid" TIMEOUT 600)
