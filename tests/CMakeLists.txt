# Test areas: unit (solvers, geometry, fluid), fmu (through the zipped FMU and the master),
# master, robustness, benchmarks. Each area has its own CMakeLists.txt.
foreach(area unit geometry friction fluid model_description fmi2 master check fmu robustness portability benchmarks)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
