# The hydraulic circuits shipped with the project, as SSP 1.0 systems (circuits/README.md).
#
#   gp_add_circuit(NAME <name> SSD <file.ssd> FMUS <model identifiers...>)
#
# stages build/circuits/<name>/ (SystemStructure.ssd and resources/<id>.fmu: a bare .ssd
# that fmumaster cosim runs in place) and zips it to build/circuits/<name>.ssp, the archive
# to hand to another tool. The .ssd names its FMUs as resources/<id>.fmu.

function(gp_add_circuit)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "" "NAME;SSD" "FMUS")
  if(NOT ARG_NAME OR NOT ARG_SSD OR NOT ARG_FMUS)
    message(FATAL_ERROR "gp_add_circuit: NAME, SSD and FMUS are required")
  endif()
  set(stage ${GP_CIRCUIT_OUTPUT_DIR}/${ARG_NAME})
  set(archive ${GP_CIRCUIT_OUTPUT_DIR}/${ARG_NAME}.ssp)
  set(ssd ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_SSD})
  set(copies "")
  set(depends ${ssd})
  foreach(id IN LISTS ARG_FMUS)
    get_target_property(fmu ${id}_fmu GP_FMU_FILE)
    list(APPEND copies COMMAND ${CMAKE_COMMAND} -E copy ${fmu} ${stage}/resources/${id}.fmu)
    list(APPEND depends ${id}_fmu ${fmu})
  endforeach()
  add_custom_command(
    OUTPUT ${archive} ${stage}/SystemStructure.ssd
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage} ${archive}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/resources
    COMMAND ${CMAKE_COMMAND} -E copy ${ssd} ${stage}/SystemStructure.ssd
    ${copies}
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ${archive} --format=zip
            SystemStructure.ssd resources
    DEPENDS ${depends}
    COMMENT "Packaging circuit ${ARG_NAME}.ssp"
    VERBATIM)
  add_custom_target(circuit_${ARG_NAME} ALL DEPENDS ${archive})
  set_property(GLOBAL APPEND PROPERTY GP_CIRCUIT_NAMES ${ARG_NAME})
  set_property(GLOBAL APPEND PROPERTY GP_CIRCUIT_SSD_SOURCES ${ssd})
endfunction()

gp_add_circuit(NAME pump_relief_valve SSD pump_relief_valve.ssd
  FMUS PressureSource PrimeMover ExternalGearPump HydraulicVolume ReliefValve Orifice)
gp_add_circuit(NAME pump_tlm_line SSD pump_tlm_line.ssd
  FMUS PressureSource PrimeMover ExternalGearPumpTLM HydraulicLine HydraulicVolume ReliefValve Orifice)
