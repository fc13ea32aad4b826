# Programs that regenerate the files in assets/ (see assets/README.md).
add_executable(make_sphere_stl make_sphere_stl.cpp)
target_link_libraries(make_sphere_stl PRIVATE bodyfit)

if(BODYFIT_BUILD_TESTS)
  # The committed asset must be exactly what the generator makes today: regenerate, then compare.
  add_test(NAME asset_sphere_R40_generate
    COMMAND make_sphere_stl ${CMAKE_CURRENT_BINARY_DIR}/sphere_R40.stl --radius 40 --subdivisions 6)
  set_tests_properties(asset_sphere_R40_generate PROPERTIES FIXTURES_SETUP asset_sphere_R40)
  add_test(NAME asset_sphere_R40_reproducible
    COMMAND ${CMAKE_COMMAND} -E compare_files
      ${CMAKE_CURRENT_BINARY_DIR}/sphere_R40.stl ${CMAKE_SOURCE_DIR}/assets/sphere_R40.stl)
  set_tests_properties(asset_sphere_R40_reproducible PROPERTIES FIXTURES_REQUIRED asset_sphere_R40)
endif()
