# Case programs: each folder is one case; the CAD-geometry cases run the library's
# runCadBodyCase (src/for_3D_build/validation/cad_body_case.h).

add_subdirectory(test_3d_sphere_relaxation)
add_subdirectory(test_3d_hydrostatic_tank)
add_subdirectory(test_3d_dambreak)

# bodyfit_add_cad_case(NAME SOURCE): the program test_3d_NAME and its regression test at --coarse.
function(bodyfit_add_cad_case name source)
  add_executable(test_3d_${name} ${source})
  target_link_libraries(test_3d_${name} PRIVATE bodyfit3d bodyfit_repository_assets)
  add_test(NAME ${name}_coarse
           COMMAND test_3d_${name} --coarse --check --output ${CMAKE_CURRENT_BINARY_DIR}/output/${name})
  set_tests_properties(${name}_coarse PROPERTIES LABELS "case;regression")
endfunction()

bodyfit_add_cad_case(propeller test_3d_propeller/propeller.cpp)
bodyfit_add_cad_case(heart test_3d_heart/heart.cpp)
# The heart meets the sphere's bounds at its case resolution (415 k particles, about a minute).
add_test(NAME heart_case_resolution
         COMMAND test_3d_heart --check --output ${CMAKE_CURRENT_BINARY_DIR}/output/heart_case)
set_tests_properties(heart_case_resolution PROPERTIES LABELS "case;regression")
bodyfit_add_cad_case(stent_ps test_3d_stent_ps/stent_ps.cpp)
bodyfit_add_cad_case(stent_cypher test_3d_stent_cypher/stent_cypher.cpp)
add_subdirectory(test_3d_owsc)
