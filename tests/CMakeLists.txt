# Test areas: unit (solvers, fluid), films (Reynolds film solver), mixed_lubrication (the
# films' flow factors, asperity contact, friction), elastic (the films' half-space deformation
# and EHD coupling), geometry, friction, gear dynamics, fluid network, gear micromotion, model
# description, FMI layer, master, circuits (co-simulated by the master), checker, fmu
# (through the zipped FMU and the master), robustness, portability, benchmarks. Each area has
# its own CMakeLists.txt.
foreach(area unit films mixed_lubrication elastic geometry friction dynamics fluid micromotion model_description fmi2 circuit circuit_line master circuits check fmu robustness portability benchmarks)
  add_subdirectory(${area})
endforeach()
