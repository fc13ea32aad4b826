# Programs that regenerate the files in assets/ (see assets/README.md): every make_<name>.cpp here
# becomes the program make_<name>, and every <name>.cmake beside it adds that asset's tests.

# The geometry the generators mesh (propeller, heart, stents, sphere): not part of the library, only
# of the generators and of the unit tests that check them.
file(GLOB BODYFIT_ASSET_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp)
add_library(bodyfit_asset_geometry STATIC ${BODYFIT_ASSET_GEOMETRY_SOURCES})
target_include_directories(bodyfit_asset_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/geometry)
target_link_libraries(bodyfit_asset_geometry PUBLIC bodyfit)
target_compile_options(bodyfit_asset_geometry PRIVATE -Wall -Wextra)
# The assets are compared byte for byte with the committed files: no fused multiply-adds, whose
# use depends on the compiler and -march, in the generators' arithmetic.
target_compile_options(bodyfit_asset_geometry PUBLIC -ffp-contract=off)

file(GLOB BODYFIT_ASSET_GENERATORS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_*.cpp)
foreach(source ${BODYFIT_ASSET_GENERATORS})
  get_filename_component(generator ${source} NAME_WE)
  add_executable(${generator} ${source})
  target_link_libraries(${generator} PRIVATE bodyfit_asset_geometry)
endforeach()

# bodyfit_add_asset_check(NAME GENERATOR ASSET ARGS...): ctest that runs the generator into the
# build folder and compares its output byte for byte with the committed assets/ASSET.
function(bodyfit_add_asset_check name generator asset)
  if(NOT BODYFIT_BUILD_TESTS)
    return()
  endif()
  add_test(NAME asset_${name}_generate
    COMMAND ${generator} ${CMAKE_CURRENT_BINARY_DIR}/${asset} ${ARGN})
  set_tests_properties(asset_${name}_generate PROPERTIES FIXTURES_SETUP asset_${name})
  add_test(NAME asset_${name}_reproducible
    COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/${asset} ${CMAKE_SOURCE_DIR}/assets/${asset})
  set_tests_properties(asset_${name}_reproducible PROPERTIES FIXTURES_REQUIRED asset_${name})
endfunction()

bodyfit_add_asset_check(sphere_R40 make_sphere_stl sphere_R40.stl --radius 40 --subdivisions 6)

file(GLOB BODYFIT_ASSET_CHECKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(check ${BODYFIT_ASSET_CHECKS})
  include(${check})
endforeach()
