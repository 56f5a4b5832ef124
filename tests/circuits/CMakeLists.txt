# The shipped circuits co-simulated through fmumaster's core (circuits/).
add_executable(circuit_cosim_tests pump_circuit_test.cpp)
target_link_libraries(circuit_cosim_tests PRIVATE fmumaster_core gp_fluid GTest::gtest_main)
target_compile_definitions(circuit_cosim_tests PRIVATE GP_CIRCUIT_DIR="${GP_CIRCUIT_OUTPUT_DIR}")
add_dependencies(circuit_cosim_tests circuit_pump_relief_valve circuit_pump_tlm_line)
gtest_discover_tests(circuit_cosim_tests TEST_PREFIX "circuits." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)
