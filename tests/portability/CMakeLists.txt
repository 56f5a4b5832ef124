# Portability: fmu_smoke.c, a plain-C FMI 2.0 driver (libc and libdl only), run on every
# FMU the build produces. Here it runs under the build machine's glibc; tools/old_glibc.sh
# compiles the same file inside a Debian 11 root and runs it there under glibc 2.31.
get_property(fmu_ids GLOBAL PROPERTY GP_FMU_IDENTIFIERS)
if(NOT fmu_ids)
  return()
endif()
add_executable(fmu_smoke fmu_smoke.c)
target_include_directories(fmu_smoke PRIVATE ${CMAKE_SOURCE_DIR}/fmu_src/fmi2/include)
find_package(Threads REQUIRED)
target_link_libraries(fmu_smoke PRIVATE ${CMAKE_DL_LIBS} Threads::Threads m)
target_compile_options(fmu_smoke PRIVATE -Wall -Wextra)
foreach(id IN LISTS fmu_ids)
  add_dependencies(fmu_smoke ${id}_fmu)
  set(arguments --stop 0.02 --step 0.001)
  # The same String parameter tools/old_glibc.sh sets: a resource file read at start.
  if(id STREQUAL "ExternalGearPump")
    list(APPEND arguments --string fluid.propertyTable=iso_vg46.csv)
  endif()
  add_test(NAME portability.smoke.${id} COMMAND fmu_smoke ${GP_FMU_OUTPUT_DIR}/${id} ${arguments})
endforeach()
