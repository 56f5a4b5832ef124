# The pump FMUs: one gp_add_fmu call per FMU.
#
# The model class, variable tables and state format of the external gear pump, shared by its
# two FMUs (compiled once; each FMU's entry file binds it to its port coupling).
add_library(gp_external_gear_pump_model STATIC
  external_gear_pump_model.cpp external_gear_pump_variables.cpp external_gear_pump_outputs.cpp
  external_gear_pump_state.cpp)
target_link_libraries(gp_external_gear_pump_model PUBLIC gp_fmi2_model gp_pump)
set_target_properties(gp_external_gear_pump_model PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

gp_add_fmu(MODEL_IDENTIFIER ExternalGearPump
  SOURCES ExternalGearPump.cpp
  LINK gp_external_gear_pump_model
  # An example liquid property table (fluid.propertyTable = "iso_vg46.csv"): the built-in
  # correlations written out, to start a user's own table from.
  RESOURCES ${CMAKE_CURRENT_SOURCE_DIR}/resources/iso_vg46.csv)

# The same pump with transmission-line (TLM) ports, for coupling through a HydraulicLine.
gp_add_fmu(MODEL_IDENTIFIER ExternalGearPumpTLM
  SOURCES ExternalGearPumpTLM.cpp
  LINK gp_external_gear_pump_model
  RESOURCES ${CMAKE_CURRENT_SOURCE_DIR}/resources/iso_vg46.csv)
