# fmumaster: loads, simulates and checks any FMI 2.0 co-simulation FMU, in three parts with
# dependencies core <- check <- cli. core is everything simulation needs (organised like
# libcosim: archive, description, slave, observer, algorithm) and must stay free of check and
# cli: co-simulation of several FMUs will be built on it alone. Includes are written from
# this folder ("core/slave.hpp"), so a name says which part it comes from.
find_package(Threads REQUIRED)
add_library(fmumaster_core STATIC
  core/error.cpp
  core/temp_dir.cpp
  core/archive.cpp
  core/xml_util.cpp
  core/model_description.cpp
  core/enumeration.cpp
  core/structured_name.cpp
  core/fmu.cpp
  core/fmi2_library.cpp
  core/slave.cpp
  core/values.cpp
  core/input_table.cpp
  core/recorder.cpp
  core/algorithm.cpp
  core/progress.cpp
  core/ssp_xml.cpp
  core/ssp_source.cpp
  core/ssp_parameters.cpp
  core/ssp_reader.cpp
  core/system.cpp
  core/system_graph.cpp
  core/worker_pool.cpp
  core/fmu_states.cpp
  core/coupling.cpp
  core/cosim.cpp
  core/cosim_adaptive.cpp
  core/step_log.cpp
  core/system_recorder.cpp)
target_include_directories(fmumaster_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../../fmu_src/fmi2/include)
target_compile_features(fmumaster_core PUBLIC cxx_std_20)
target_link_libraries(fmumaster_core PUBLIC PkgConfig::MINIZIP LibXml2::LibXml2 Threads::Threads ${CMAKE_DL_LIBS})

# The include root is shared, so the compiler would not notice core reaching into check or
# cli, nor check into cli: refuse it at configure time.
foreach(part core check)
  file(GLOB part_sources ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.hpp)
  set(forbidden "cli")
  if(part STREQUAL "core")
    set(forbidden "check|cli")
  endif()
  foreach(source IN LISTS part_sources)
    file(STRINGS ${source} upward REGEX "^#include \"(${forbidden})/")
    if(upward)
      message(FATAL_ERROR "fmumaster: ${source} includes ${upward}; dependencies go core <- check <- cli only")
    endif()
  endforeach()
endforeach()

# fmumaster check: the rule catalogue, the archive/description/binary/dynamic parts, reports.
add_library(fmumaster_check STATIC
  check/check.cpp
  check/check_rules.cpp
  check/check_report.cpp
  check/check_escape.cpp
  check/check_output_text.cpp
  check/check_output_json.cpp
  check/check_output_junit.cpp
  check/check_archive.cpp
  check/check_description.cpp
  check/check_header.cpp
  check/check_variables.cpp
  check/check_aliases.cpp
  check/check_types_units.cpp
  check/check_enumerations.cpp
  check/check_structure.cpp
  check/check_naming.cpp
  check/check_binary.cpp
  check/check_trace.cpp
  check/check_dynamic.cpp
  check/check_dynamic_basics.cpp
  check/check_dynamic_start.cpp
  check/check_dynamic_runs.cpp
  check/check_dynamic_state.cpp
  check/check_dynamic_uri.cpp
  check/variable_rules.cpp
  check/xml_schema.cpp
  check/elf_image.cpp
  check/fmi2_function_list.cpp
  check/isolated_run.cpp)
target_link_libraries(fmumaster_check PUBLIC fmumaster_core)

# The command line: argument parsing and the info, simulate and check commands.
add_library(fmumaster_cli STATIC
  cli/cli_args.cpp
  cli/cli_info.cpp
  cli/cli_simulate.cpp
  cli/cli_check.cpp
  cli/cli_cosim.cpp)
target_link_libraries(fmumaster_cli PUBLIC fmumaster_check)

add_executable(fmumaster cli/main.cpp)
target_link_libraries(fmumaster PRIVATE fmumaster_cli)
