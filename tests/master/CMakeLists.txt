# Tests of fmumaster: archive safety, description parsing, inputs and values, and end to
# end runs through a fixture FMU built here (independent of the project's FMI layer).
find_package(ZLIB REQUIRED)

# The fixture FMU's binary, and a variant lacking fmi2DoStep for the refusal test.
foreach(variant master_test_fmu master_test_fmu_nodostep)
  add_library(${variant} MODULE fixture/master_test_fmu.c)
  target_include_directories(${variant} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../fmu_src/fmi2/include)
  set_target_properties(${variant} PROPERTIES PREFIX "" C_STANDARD 11
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fixture)
endforeach()
target_compile_definitions(master_test_fmu_nodostep PRIVATE MASTER_TEST_OMIT_DOSTEP)

add_executable(fmumaster_tests
  archive_test.cpp model_description_test.cpp values_test.cpp simulate_test.cpp)
target_link_libraries(fmumaster_tests PRIVATE fmumaster_cli GTest::gtest_main ZLIB::ZLIB)
target_compile_definitions(fmumaster_tests PRIVATE
  MASTER_TEST_FMU_BINARY="$<TARGET_FILE:master_test_fmu>"
  MASTER_TEST_FMU_NODOSTEP_BINARY="$<TARGET_FILE:master_test_fmu_nodostep>")
add_dependencies(fmumaster_tests master_test_fmu master_test_fmu_nodostep)
gtest_discover_tests(fmumaster_tests TEST_PREFIX "master." DISCOVERY_TIMEOUT 30)

# End to end through the command line on the project's own FMUs, when they are built here.
# add_test has no DEPENDS, so a setup test brings the FMU and fmumaster up to date first
# (a no-op after a full build); the lock keeps two such builds from running at once.
function(fmumaster_fmu_fixture id)
  add_test(NAME fmumaster.build.${id}
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${id}_fmu fmumaster)
  set_tests_properties(fmumaster.build.${id} PROPERTIES
    FIXTURES_SETUP fmu_${id} RESOURCE_LOCK fmumaster_build TIMEOUT 1800)
endfunction()
add_test(NAME fmumaster.simulate.FirstOrderTest
  COMMAND ${CMAKE_COMMAND} -DFMUMASTER=$<TARGET_FILE:fmumaster> -DFMU=${GP_FMU_OUTPUT_DIR}/FirstOrderTest.fmu
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/FirstOrderTest_out.csv -DSTOP_TIME=0.5
          "-DHEADER_REGEX=^time,y,e,steps,trend$" -DMIN_ROWS=50
          "-DEXTRA_ARGS=--start-value;tau;0.1;--start-value;u;1"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_simulate.cmake)
add_test(NAME fmumaster.info.FirstOrderTest COMMAND fmumaster info ${GP_FMU_OUTPUT_DIR}/FirstOrderTest.fmu)
set_tests_properties(fmumaster.info.FirstOrderTest PROPERTIES PASS_REGULAR_EXPRESSION "omega_c.*rad/s \\(rpm\\)")
fmumaster_fmu_fixture(FirstOrderTest)
set_tests_properties(fmumaster.simulate.FirstOrderTest fmumaster.info.FirstOrderTest PROPERTIES
  FIXTURES_REQUIRED fmu_FirstOrderTest)

# Library-level checks against the exact solution of the first-order lag.
add_executable(fmumaster_first_order_tests first_order_test.cpp)
target_link_libraries(fmumaster_first_order_tests PRIVATE fmumaster_cli GTest::gtest_main)
target_compile_definitions(fmumaster_first_order_tests PRIVATE
  FIRST_ORDER_TEST_FMU="${GP_FMU_OUTPUT_DIR}/FirstOrderTest.fmu")
add_dependencies(fmumaster_first_order_tests FirstOrderTest_fmu)
gtest_discover_tests(fmumaster_first_order_tests TEST_PREFIX "master." DISCOVERY_TIMEOUT 30)

add_test(NAME fmumaster.simulate.ExternalGearPump
  COMMAND ${CMAKE_COMMAND} -DFMUMASTER=$<TARGET_FILE:fmumaster> -DFMU=${GP_FMU_OUTPUT_DIR}/ExternalGearPump.fmu
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/ExternalGearPump_out.csv -DSTOP_TIME=0.01
          "-DHEADER_REGEX=^time,.+" -DMIN_ROWS=2
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_simulate.cmake)
fmumaster_fmu_fixture(ExternalGearPump)
set_tests_properties(fmumaster.simulate.ExternalGearPump PROPERTIES
  TIMEOUT 600 FIXTURES_REQUIRED fmu_ExternalGearPump)

# fmumaster cosim: SSP systems of FirstOrderTest copies (and the fixture FMU above); every
# SystemStructure.ssd and .ssv the tests write is validated against the SSP 1.0 schemas in
# ${GP_SHARED_DIR}/ssp-schema when they are there (SspSchema.Available says when not).
add_executable(fmumaster_cosim_tests cosim_ssp_test.cpp cosim_numerics_test.cpp)
target_link_libraries(fmumaster_cosim_tests PRIVATE fmumaster_cli GTest::gtest_main ZLIB::ZLIB)
target_compile_definitions(fmumaster_cosim_tests PRIVATE
  FIRST_ORDER_TEST_FMU="${GP_FMU_OUTPUT_DIR}/FirstOrderTest.fmu"
  MASTER_TEST_FMU_BINARY="$<TARGET_FILE:master_test_fmu>"
  SSP_SCHEMA_DIR="${GP_SHARED_DIR}/ssp-schema")
add_dependencies(fmumaster_cosim_tests FirstOrderTest_fmu master_test_fmu)
gtest_discover_tests(fmumaster_cosim_tests TEST_PREFIX "master.cosim." DISCOVERY_TIMEOUT 30)
