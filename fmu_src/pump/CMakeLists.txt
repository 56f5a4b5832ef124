# The pump model: fluid properties and flow laws, geometry preprocessor, fluid network,
# the model class. No FMI headers here.
add_library(gp_pump_fluid STATIC fluid/fluid_properties.cpp fluid/liquid_property_table.cpp
            fluid/liquid_correlation.cpp fluid/liquid_property_csv.cpp)
target_include_directories(gp_pump_fluid PUBLIC ${CMAKE_SOURCE_DIR}/fmu_src)
target_link_libraries(gp_pump_fluid PUBLIC gp_solvers)

if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/geometry/CMakeLists.txt)
  return()  # the geometry preprocessor is being written
endif()
add_subdirectory(geometry)
add_subdirectory(friction)  # friction and loss sources of the thermal model

add_library(gp_pump STATIC
  tooth_space_kinematics.cpp
  fluid_network.cpp
  friction/friction_losses.cpp
  revolution_means.cpp
  external_gear_pump.cpp)
target_include_directories(gp_pump PUBLIC ${CMAKE_SOURCE_DIR}/fmu_src)
target_link_libraries(gp_pump PUBLIC gp_pump_geometry gp_pump_friction gp_pump_fluid gp_solvers)
