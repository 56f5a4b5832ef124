# The runtime every circuit component FMU is built on: a CircuitComponent (a small ODE)
# bound to its variable table and integrated as a gp::fmi2::Model (ComponentModel), the
# step means' quadrature, the parameter reader, and the rows the components share (fluid.*,
# two-port inputs/outputs, step-mean outputs).
add_library(gp_circuit_runtime STATIC component_model.cpp step_quadrature.cpp parameter_reader.cpp circuit_variables.cpp)
target_link_libraries(gp_circuit_runtime PUBLIC gp_fmi2_model gp_fluid gp_solvers)
set_target_properties(gp_circuit_runtime PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
