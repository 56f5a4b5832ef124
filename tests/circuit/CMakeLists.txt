# Tests of the circuit component FMUs (fmu_src/circuit): physics against closed forms and
# conservation laws through the component models directly, and each FMU through the FMI C
# API (dlopen of the built binary): state save/restore bitwise, NaN refused.
add_executable(gp_circuit_tests
  orifice_test.cpp
  hydraulic_volume_test.cpp
  relief_valve_test.cpp
  check_valve_test.cpp
  pressure_source_test.cpp)
target_link_libraries(gp_circuit_tests PRIVATE gp_circuit_components GTest::gtest_main)
gtest_discover_tests(gp_circuit_tests TEST_PREFIX "circuit." DISCOVERY_MODE PRE_TEST)
