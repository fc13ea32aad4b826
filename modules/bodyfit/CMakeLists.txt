# The bodyfit command-line tool: `bodyfit generate MESH --dx DX ...` (see README.md here).
# The generation pipeline and the option checks are one library, which the command and the Python
# module (modules/python) both link: one copy of the loop. The rest of the tool (files, summary,
# progress) is a second small library so that its unit tests can link it without main().
add_library(bodyfit_generator STATIC cli_options.cpp body_generation.cpp body_set_generation.cpp owsc_set_up.cpp)
target_include_directories(bodyfit_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bodyfit_generator PUBLIC bodyfit)
target_compile_definitions(bodyfit_generator PRIVATE BODYFIT_VERSION="${PROJECT_VERSION}")
target_compile_options(bodyfit_generator PRIVATE -Wall -Wextra)

add_library(bodyfit_cli_core STATIC generate.cpp generate_bodies.cpp summary_json.cpp json_writer.cpp progress.cpp file_checksum.cpp output_folder.cpp)
target_link_libraries(bodyfit_cli_core PUBLIC bodyfit_generator)
target_compile_options(bodyfit_cli_core PRIVATE -Wall -Wextra)

add_executable(bodyfit_cli main.cpp)
target_link_libraries(bodyfit_cli PRIVATE bodyfit_cli_core)
target_compile_options(bodyfit_cli PRIVATE -Wall -Wextra)
set_target_properties(bodyfit_cli PROPERTIES OUTPUT_NAME bodyfit)

if(BODYFIT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_executable(bodyfit_cli_unit_tests tests/test_cli.cpp tests/test_body_set.cpp)
  target_link_libraries(bodyfit_cli_unit_tests PRIVATE bodyfit_cli_core bodyfit_repository_assets GTest::gtest GTest::gtest_main)
  target_include_directories(bodyfit_cli_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit_tests)
  target_compile_definitions(bodyfit_cli_unit_tests PRIVATE BODYFIT_TEST_DATA_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_data")
  add_test(NAME bodyfit_cli_unit_tests COMMAND bodyfit_cli_unit_tests)

  # The built program on the sphere asset: outputs, summary.json, --dry-run, bad input.
  add_test(NAME bodyfit_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_cli.sh $<TARGET_FILE:bodyfit_cli>
                   ${CMAKE_SOURCE_DIR}/assets/sphere_R40.stl ${CMAKE_CURRENT_BINARY_DIR}/cli_test)
  # Two runs on one --out, runs killed while they write: one consistent set of files.
  add_test(NAME bodyfit_cli_output_set
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_output_set.sh $<TARGET_FILE:bodyfit_cli>
                   ${CMAKE_SOURCE_DIR}/assets/sphere_R40.stl ${CMAKE_CURRENT_BINARY_DIR}/output_set_test)
  set_tests_properties(bodyfit_cli bodyfit_cli_unit_tests bodyfit_cli_output_set PROPERTIES LABELS "cli" TIMEOUT 120)
endif()
