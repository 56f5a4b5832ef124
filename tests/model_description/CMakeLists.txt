# Tests of the variable table -> modelDescription.xml generation, including validation of
# the generated files against the official FMI 2.0 XSD (libxml2, test-only dependency).
add_executable(gp_model_description_tests
  units_test.cpp
  guid_test.cpp
  validation_test.cpp
  xml_writer_test.cpp
  schema_test.cpp)
# FirstOrderTest_model: the fixture FMU's table (tests/fmi2/fixture), resolved at generate time.
target_link_libraries(gp_model_description_tests PRIVATE
  gp_model_description FirstOrderTest_model LibXml2::LibXml2 GTest::gtest_main)
target_compile_definitions(gp_model_description_tests PRIVATE
  GP_SHARED_DIR="${GP_SHARED_DIR}"
  GP_FMU_OUTPUT_DIR="${GP_FMU_OUTPUT_DIR}")
# The staged descriptions of every FMU in the build are checked at test time (whatever
# ${GP_FMU_OUTPUT_DIR} holds after the ALL build); only the fixture is a build dependency,
# so this test does not wait for, or break with, the pump FMUs.
add_dependencies(gp_model_description_tests FirstOrderTest_fmu)
gtest_discover_tests(gp_model_description_tests DISCOVERY_MODE PRE_TEST)
