# Tests of the circuit component FMUs (fmu_src/circuit): physics against closed forms and
# conservation laws through the component models directly, and each FMU through the FMI C
# API (dlopen of the built binary): state save/restore bitwise, NaN refused; the step means
# (m_flow_step) against fine integrations and across connections.
add_executable(gp_circuit_tests
  orifice_test.cpp
  hydraulic_volume_test.cpp
  relief_valve_test.cpp
  check_valve_test.cpp
  pressure_source_test.cpp
  step_quadrature_test.cpp
  runtime_step_mean_test.cpp
  step_mean_test.cpp
  step_mean_conservation_test.cpp)
target_link_libraries(gp_circuit_tests PRIVATE gp_circuit_components GTest::gtest_main)
gtest_discover_tests(gp_circuit_tests TEST_PREFIX "circuit." DISCOVERY_MODE PRE_TEST)

# Through the built FMU binaries (dlopen), with the FMI layer tests' loader.
find_package(Threads REQUIRED)
add_executable(gp_circuit_fmu_tests fmu_api_test.cpp)
target_include_directories(gp_circuit_fmu_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/fmi2)
target_link_libraries(gp_circuit_fmu_tests PRIVATE gp_circuit_components gp_fmi2_headers GTest::gtest_main
  ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(gp_circuit_fmu_tests PRIVATE GP_FMU_OUTPUT_DIR="${GP_FMU_OUTPUT_DIR}")
get_property(circuit_fmus GLOBAL PROPERTY GP_CIRCUIT_FMUS)
foreach(id IN LISTS circuit_fmus)
  add_dependencies(gp_circuit_fmu_tests ${id}_fmu)
endforeach()
gtest_discover_tests(gp_circuit_fmu_tests TEST_PREFIX "circuit." DISCOVERY_MODE PRE_TEST)
