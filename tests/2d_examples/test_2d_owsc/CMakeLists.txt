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
# The kernel gradient correction carries Biesel's wave to WP04 in the empty tank (within 5 % of H by its harmonics).
add_test(NAME owsc_2d_kernel_correction_keeps_the_wave COMMAND test_2d_owsc --resolution 3 --no-flap --initial lattice
         --stroke biesel --kernel-correction --end-time 9.2 --check --threads 2 --output ${CMAKE_CURRENT_BINARY_DIR}/kernel_correction)
set_tests_properties(owsc_2d_kernel_correction_keeps_the_wave PROPERTIES LABELS "case;fluid" TIMEOUT 600)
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
# Options no run can take: refused before the run, each with a message naming the option.
function(owsc_2d_refusal name expected)
  add_test(NAME owsc_2d_refuses_${name} COMMAND test_2d_owsc ${ARGN} --output ${CMAKE_CURRENT_BINARY_DIR}/refused_${name})
  set_tests_properties(owsc_2d_refuses_${name} PROPERTIES LABELS "case;fluid" PASS_REGULAR_EXPRESSION "${expected}")
endfunction()
owsc_2d_refusal(infinite_end_time "error: --end-time must be positive and finite, got inf" --end-time inf)
owsc_2d_refusal(too_many_samples "error: --sample is too small" --sample 1e-300)
owsc_2d_refusal(huge_sound_speed "error: --c0-factor must lie in \\(0, 100\\]" --c0-factor 1e300)
owsc_2d_refusal(stiff_power_take_off "error: --pto-damping 100000 N m s would stop the flap within" --pto-damping 1e5)
owsc_2d_refusal(unresolved_period "error: --period 0.05 s makes waves 0.00390327 m long" --period 0.05)
owsc_2d_refusal(negative_picture_time "error: --picture-time must be finite and >= 0, got -5" --picture-time -5)
owsc_2d_refusal(stray_argument "error: too many positional options" stray)
owsc_2d_refusal(negative_seed "error: --seed must be a whole number >= 0" --seed -1)
owsc_2d_refusal(resume_without_restart "error: --resume: there is no restart file .*test_2d_owsc_lattice.restart" --resume)
# A restart file whose name the system refuses (a folder name over 255 bytes) is a message, not a crash.
string(REPEAT "x" 300 too_long_name)
add_test(NAME owsc_2d_refuses_resume_from_a_name_too_long
         COMMAND test_2d_owsc --resume --output ${CMAKE_CURRENT_BINARY_DIR}/${too_long_name})
set_tests_properties(owsc_2d_refuses_resume_from_a_name_too_long PROPERTIES LABELS "case;fluid"
                     PASS_REGULAR_EXPRESSION "error: --resume: cannot look for the restart file .* of the lattice run: File name too long")
# Fitted particles: a run that made them resumes; they are remade when made otherwise (more
# relaxation steps) and refused when changed; an edited wave calibration is refused.
add_test(NAME owsc_2d_fitted_particles_and_calibration COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_fitted_particles.sh
         $<TARGET_FILE:test_2d_owsc> ${CMAKE_CURRENT_BINARY_DIR}/fitted_particles)
set_tests_properties(owsc_2d_fitted_particles_and_calibration PROPERTIES LABELS "case;fluid" TIMEOUT 600)
# One run per output folder, and SIGINT ends a run with a message, exit status 130 and whole files.
add_test(NAME owsc_2d_lock_and_signal COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_lock_and_signal.sh
         $<TARGET_FILE:test_2d_owsc> ${CMAKE_CURRENT_BINARY_DIR}/lock_and_signal)
set_tests_properties(owsc_2d_lock_and_signal PROPERTIES LABELS "case;fluid" TIMEOUT 300)
# With SPHinXsys's flap model the flap swings as SPHinXsys's own 2-D OWSC does (../shared/reference).
add_test(NAME owsc_2d_sphinxsys_flap_model COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_sphinxsys_flap.sh
         $<TARGET_FILE:test_2d_owsc> ${CMAKE_CURRENT_BINARY_DIR}/sphinxsys_flap)
set_tests_properties(owsc_2d_sphinxsys_flap_model PROPERTIES LABELS "case;fluid" TIMEOUT 600)
