# The induction motor's torque-speed curve and equation of motion (no FMI).
add_library(gp_prime_mover STATIC induction_motor.cpp)
target_include_directories(gp_prime_mover PUBLIC ${GP_FMU_SOURCE_ROOT})
set_target_properties(gp_prime_mover PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
