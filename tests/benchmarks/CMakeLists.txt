# Benchmarks: executables that print figures (real-time factor), never timed assertions.
if(TARGET gp_pump)
  add_executable(pump_realtime pump_realtime.cpp)
  target_link_libraries(pump_realtime PRIVATE gp_pump)
endif()
