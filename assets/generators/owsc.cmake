# The OWSC wave-tank assets (assets/owsc_*.stl): regenerated and compared byte for byte by ctest.
bodyfit_add_asset_check(owsc_tank_space make_owsc_stl owsc_tank_space.stl --part tank_space)
bodyfit_add_asset_check(owsc_flap make_owsc_stl owsc_flap.stl --part flap --segments 32)
bodyfit_add_asset_check(owsc_base make_owsc_stl owsc_base.stl --part base)

# The bodyfit command fills the committed flap (4 particles through its 0.12 m thickness) and
# leaves none outside it.
if(BODYFIT_BUILD_TESTS)
  add_test(NAME owsc_flap_bodyfit_cli
    COMMAND $<TARGET_FILE:bodyfit_cli> generate ${CMAKE_SOURCE_DIR}/assets/owsc_flap.stl --dx 0.03
            --out ${CMAKE_CURRENT_BINARY_DIR}/owsc_flap_particles --format csv --threads 2 --quiet)
  set_tests_properties(owsc_flap_bodyfit_cli PROPERTIES LABELS "cli" TIMEOUT 120
    FAIL_REGULAR_EXPRESSION "particles outside the mesh +[1-9]")
endif()
