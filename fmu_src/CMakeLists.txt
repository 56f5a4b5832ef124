# Everything that goes into an FMU: the FMI 2.0 layer, the shared fluid library, the pump
# models and the FMUs binding them (models/). All headers are included relative to this
# folder (#include "fluid/...", "pump/geometry/...", "fmi2/...").
set(GP_FMU_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(fmi2)
add_subdirectory(fluid)
add_subdirectory(simulation)
add_subdirectory(pump)
add_subdirectory(models)
add_subdirectory(circuit)
