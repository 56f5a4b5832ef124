# Tests through the zipped project FMUs and the master's library, as a user's tool runs them.
add_executable(pump_fmu_tests pump_physics_test.cpp pump_interface_test.cpp pump_thermal_test.cpp pump_threads_test.cpp
  pump_cosim_test.cpp pump_tlm_test.cpp)
target_link_libraries(pump_fmu_tests PRIVATE fmumaster_core gp_fluid GTest::gtest_main)
target_compile_definitions(pump_fmu_tests PRIVATE GP_FMU_DIR="${GP_FMU_OUTPUT_DIR}")
add_dependencies(pump_fmu_tests ExternalGearPump_fmu ExternalGearPumpTLM_fmu FirstOrderTest_fmu)  # cosim: a foreign state
gtest_discover_tests(pump_fmu_tests TEST_PREFIX "fmu." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600)
