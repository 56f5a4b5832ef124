# fmumaster: loads and simulates any FMI 2.0 co-simulation FMU. The library holds all
# logic (organised like libcosim: archive, description, slave, observer, algorithm);
# the executable is a thin command line over it.
add_library(fmumaster_lib STATIC
  error.cpp
  temp_dir.cpp
  archive.cpp
  xml_util.cpp
  model_description.cpp
  fmu.cpp
  fmi2_library.cpp
  slave.cpp
  values.cpp
  input_table.cpp
  recorder.cpp
  algorithm.cpp
  progress.cpp
  cli_args.cpp
  cli_info.cpp
  cli_simulate.cpp)
target_include_directories(fmumaster_lib PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../../fmu_src/fmi2/include)
target_compile_features(fmumaster_lib PUBLIC cxx_std_20)
target_link_libraries(fmumaster_lib PUBLIC PkgConfig::MINIZIP LibXml2::LibXml2 ${CMAKE_DL_LIBS})

add_executable(fmumaster main.cpp)
target_link_libraries(fmumaster PRIVATE fmumaster_lib)
