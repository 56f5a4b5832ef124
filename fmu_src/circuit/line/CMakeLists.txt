# The TLM hydraulic line: constants from the fluid library, the wave history, the line (no FMI).
add_library(gp_hydraulic_line STATIC line_properties.cpp wave_history.cpp transmission_line.cpp)
target_include_directories(gp_hydraulic_line PUBLIC ${GP_FMU_SOURCE_ROOT})
target_link_libraries(gp_hydraulic_line PUBLIC gp_fluid)
set_target_properties(gp_hydraulic_line PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
