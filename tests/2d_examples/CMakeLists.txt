# 2-D cases, on the 2-D library; each folder is one case.
add_subdirectory(test_2d_polygon_relaxation)
# The 2-D unit tests, which the cases rest on, live beside the 3-D ones in tests/.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../unit_tests_2d ${CMAKE_CURRENT_BINARY_DIR}/../unit_tests_2d)
add_subdirectory(test_2d_hydrostatic_tank)
add_subdirectory(test_2d_dambreak)
add_subdirectory(test_2d_owsc)
add_subdirectory(test_2d_two_phase_dambreak)
