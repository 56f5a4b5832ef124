# The PrimeMover and HydraulicLine components: physics without FMI (circuit_line_tests),
# and the zipped FMUs through the master's library (circuit_line_fmu_tests), the line's
# step mean b.m_flow_step with a HydraulicVolume among them.
add_executable(circuit_line_tests induction_motor_test.cpp transmission_line_test.cpp)
target_link_libraries(circuit_line_tests PRIVATE gp_prime_mover gp_hydraulic_line GTest::gtest_main)
gtest_discover_tests(circuit_line_tests TEST_PREFIX "circuit_line.")

add_executable(circuit_line_fmu_tests prime_mover_fmu_test.cpp hydraulic_line_fmu_test.cpp hydraulic_line_step_mean_test.cpp)
target_link_libraries(circuit_line_fmu_tests PRIVATE fmumaster_core gp_prime_mover gp_hydraulic_line GTest::gtest_main)
target_compile_definitions(circuit_line_fmu_tests PRIVATE GP_FMU_DIR="${GP_FMU_OUTPUT_DIR}")
add_dependencies(circuit_line_fmu_tests PrimeMover_fmu HydraulicLine_fmu HydraulicVolume_fmu)
gtest_discover_tests(circuit_line_fmu_tests TEST_PREFIX "circuit_line.fmu." DISCOVERY_TIMEOUT 30)
