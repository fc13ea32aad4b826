find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/unit_tests/test_*.cpp goes into one GoogleTest program; ctest lists each test.
file(GLOB BODYFIT_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit_tests/test_*.cpp)
add_executable(bodyfit_unit_tests ${BODYFIT_UNIT_TEST_SOURCES})
target_link_libraries(bodyfit_unit_tests PRIVATE bodyfit GTest::gtest GTest::gtest_main)
target_compile_definitions(bodyfit_unit_tests PRIVATE
  BODYFIT_TEST_DATA_DIR="${CMAKE_CURRENT_BINARY_DIR}/unit_test_data")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/unit_test_data)
gtest_discover_tests(bodyfit_unit_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)

add_subdirectory(3d_examples)
