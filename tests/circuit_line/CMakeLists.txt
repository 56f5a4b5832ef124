# The PrimeMover and HydraulicLine components: physics without FMI.
add_executable(circuit_line_tests induction_motor_test.cpp transmission_line_test.cpp)
target_link_libraries(circuit_line_tests PRIVATE gp_prime_mover gp_hydraulic_line GTest::gtest_main)
gtest_discover_tests(circuit_line_tests TEST_PREFIX "circuit_line.")
