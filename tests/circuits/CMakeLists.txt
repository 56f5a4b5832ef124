# Circuits co-simulated by fmumaster (tests/circuits): a volume fed by an ideal flow source
# and drained by an orifice against its closed forms and an independent integration; every
# shipped circuit (circuits/) valid against the SSP 1.0 schema and buildable as a system of
# its FMUs; the shipped circuits run: the pump against the relief valve, mass conservation
# across every connection, the motor's slip, the TLM circuit against the pressure-input one.
add_executable(circuit_cosim_tests
  circuit_system.cpp
  volume_orifice_reference.cpp
  volume_orifice_cosim_test.cpp
  shipped_circuits_test.cpp
  pump_circuit_test.cpp)
target_link_libraries(circuit_cosim_tests PRIVATE fmumaster_check gp_fluid GTest::gtest_main)

get_property(circuit_names GLOBAL PROPERTY GP_CIRCUIT_NAMES)
get_property(circuit_sources GLOBAL PROPERTY GP_CIRCUIT_SSD_SOURCES)
# Comma-separated: a ';' would split the definition.
list(JOIN circuit_names "," circuit_names_text)
list(JOIN circuit_sources "," circuit_sources_text)
target_compile_definitions(circuit_cosim_tests PRIVATE
  GP_FMU_DIR="${GP_FMU_OUTPUT_DIR}"
  GP_CIRCUIT_DIR="${GP_CIRCUIT_OUTPUT_DIR}"
  GP_CIRCUIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}/circuits"
  GP_CIRCUIT_NAMES="${circuit_names_text}"
  GP_CIRCUIT_SSD_SOURCES="${circuit_sources_text}"
  SSP_SCHEMA_DIR="${GP_SHARED_DIR}/ssp-schema")
add_dependencies(circuit_cosim_tests HydraulicVolume_fmu Orifice_fmu PressureSource_fmu)
foreach(name IN LISTS circuit_names)
  add_dependencies(circuit_cosim_tests circuit_${name})
endforeach()
gtest_discover_tests(circuit_cosim_tests TEST_PREFIX "circuits." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)
