# The circuit components as FMUs (fmu_src/circuit/README.md): runtime/ turns a component
# written as a small ODE into a gp::fmi2::Model, components/ holds the physics and the
# variable table of each, fmus/ the one file per FMU that names its component.
# prime_mover/ and line/ hold the PrimeMover's and the HydraulicLine's physics (libraries
# without FMI, tested in tests/circuit_line) and their bindings.
add_subdirectory(runtime)
add_subdirectory(prime_mover)
add_subdirectory(line)

add_library(gp_circuit_components STATIC
  components/two_port_flow.cpp
  components/orifice.cpp
  components/hydraulic_volume.cpp
  components/pressure_source.cpp
  components/check_valve.cpp
  components/relief_valve.cpp)
target_link_libraries(gp_circuit_components PUBLIC gp_circuit_runtime)
set_target_properties(gp_circuit_components PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

set(circuit_fmus Orifice HydraulicVolume PressureSource CheckValve ReliefValve)
foreach(id IN LISTS circuit_fmus)
  gp_add_fmu(MODEL_IDENTIFIER ${id} SOURCES fmus/${id}.cpp LINK gp_circuit_components)
endforeach()
# For tests/circuit, which loads each of them.
set_property(GLOBAL PROPERTY GP_CIRCUIT_FMUS ${circuit_fmus})

# PrimeMover on the runtime (a 1-state ODE); HydraulicLine, a delay element with a history,
# on gp::fmi2::Model directly (line/hydraulic_line_model.hpp says why).
gp_add_fmu(MODEL_IDENTIFIER PrimeMover
  SOURCES fmus/PrimeMover.cpp prime_mover/prime_mover_component.cpp
  LINK gp_prime_mover gp_circuit_runtime)
gp_add_fmu(MODEL_IDENTIFIER HydraulicLine
  SOURCES fmus/HydraulicLine.cpp line/hydraulic_line_model.cpp line/hydraulic_line_variables.cpp
  LINK gp_hydraulic_line gp_circuit_runtime)
