add_executable(test_3d_sphere_relaxation sphere_relaxation.cpp)
target_link_libraries(test_3d_sphere_relaxation PRIVATE bodyfit)

set(SPHERE_OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/output)
add_test(NAME sphere_relaxation_R20
         COMMAND test_3d_sphere_relaxation --resolution 20 --check --output ${SPHERE_OUTPUT}/R20)
add_test(NAME sphere_relaxation_R40
         COMMAND test_3d_sphere_relaxation --resolution 40 --check --output ${SPHERE_OUTPUT}/R40)
set_tests_properties(sphere_relaxation_R20 sphere_relaxation_R40 PROPERTIES LABELS "case;regression")

add_test(NAME sphere_relaxation_bad_input
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/bad_input/check_bad_input.sh
                 $<TARGET_FILE:test_3d_sphere_relaxation> ${CMAKE_SOURCE_DIR}/assets ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
