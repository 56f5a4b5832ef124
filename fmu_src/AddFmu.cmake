# gp_add_fmu: one call builds an FMI 2.0 co-simulation FMU.
#
#   gp_add_fmu(MODEL_IDENTIFIER <id>
#              SOURCES <model .cpp files>        # define gp::fmi2::describeModel/createModel
#              [LINK <static libraries>]         # e.g. the pump library
#              [RESOURCES <files>]               # copied into resources/
#              [DOCUMENTATION <files>])          # copied into documentation/
#
# Produces, all in the ALL target:
#   target <id>             the shared library <id>.so (FMI layer compiled in, only fmi2*
#                           exported, libstdc++/libgcc static, no undefined symbols)
#   target <id>_describe    host tool: <id>_describe <file> writes modelDescription.xml
#   target <id>_fmu         stages ${GP_FMU_OUTPUT_DIR}/<id>/ and zips ${GP_FMU_OUTPUT_DIR}/<id>.fmu
# Finding an FMU: the convention ${GP_FMU_OUTPUT_DIR}/<id>.fmu, or the target properties
# GP_FMU_FILE / GP_FMU_STAGING_DIR / GP_FMU_DESCRIPTION of <id>_fmu, or the global
# property GP_FMU_IDENTIFIERS (every id added so far, in order).

set(GP_FMI2_SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR}/fmi2)
set(GP_GLIBC_COMPAT_SOURCE ${CMAKE_CURRENT_LIST_DIR}/runtime/glibc_compat.c)

# Symbols newer than glibc 2.28 that the FMU's objects and its static libstdc++/libgcc
# reference; runtime/glibc_compat.c defines __wrap_<name> for each, bound to the old
# version (see there). tests/check/test_project_fmus.cpp audits the result.
set(GP_GLIBC_COMPAT_WRAPPED
  exp log pow hypot
  stat lstat fstat fstat64
  pthread_once pthread_key_create __pthread_key_create pthread_key_delete
  pthread_getspecific pthread_setspecific
  pthread_rwlock_rdlock pthread_rwlock_wrlock pthread_rwlock_unlock
  arc4random _dl_find_object)

function(gp_add_fmu)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "" "MODEL_IDENTIFIER" "SOURCES;LINK;RESOURCES;DOCUMENTATION")
  if(NOT ARG_MODEL_IDENTIFIER OR NOT ARG_SOURCES)
    message(FATAL_ERROR "gp_add_fmu: MODEL_IDENTIFIER and SOURCES are required")
  endif()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "gp_add_fmu(${ARG_MODEL_IDENTIFIER}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT TARGET gp_fmi2_layer)
    message(FATAL_ERROR "gp_add_fmu: the FMI layer (fmu_src/fmi2) must be added first")
  endif()
  set(id ${ARG_MODEL_IDENTIFIER})

  # The model sources are compiled once and used by both the FMU and its describe tool,
  # so the table the binary checks at run time is the one the description is written from.
  add_library(${id}_model OBJECT ${ARG_SOURCES})
  target_link_libraries(${id}_model PUBLIC gp_fmi2_model ${ARG_LINK})
  set_target_properties(${id}_model PROPERTIES
    POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

  # release_runtime_memory.cpp: frees the static libstdc++'s exception pool at unload.
  # glibc_compat.c: lets the binary load on glibc 2.28; no LTO, its .symver must stay put.
  # Not in sanitizer builds: those binaries need libasan, so they are never portable, and
  # ASan's interceptors look the wrapped functions up by their default versions only.
  add_library(${id} SHARED ${CMAKE_SOURCE_DIR}/fmu_src/runtime/release_runtime_memory.cpp)
  set(compat_options "")
  if(NOT GP_SANITIZE)
    target_sources(${id} PRIVATE ${GP_GLIBC_COMPAT_SOURCE})
    set_source_files_properties(${GP_GLIBC_COMPAT_SOURCE} PROPERTIES COMPILE_OPTIONS -fno-lto)
    list(TRANSFORM GP_GLIBC_COMPAT_WRAPPED PREPEND "-Wl,--wrap=" OUTPUT_VARIABLE compat_options)
    # libpthread.so.0 is glibc's own: before 2.34 it holds the pthread functions bound in
    # glibc_compat.c; from 2.34 it is an empty stub. Kept although no symbol binds to it here.
    list(APPEND compat_options -Wl,--push-state,--no-as-needed -l:libpthread.so.0 -Wl,--pop-state)
  endif()
  # Linking object libraries directly puts their objects into the .so: the fmi2 entry
  # points are referenced by nobody inside, so a static library would drop them.
  target_link_libraries(${id} PRIVATE ${id}_model gp_fmi2_layer)
  set_target_properties(${id} PROPERTIES
    PREFIX "" OUTPUT_NAME ${id}
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fmu_binaries/${id}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LINK_DEPENDS ${GP_FMI2_SOURCE_DIR}/exports.map)
  target_link_options(${id} PRIVATE
    -static-libstdc++ -static-libgcc
    -Wl,--no-undefined -Wl,-z,defs
    -Wl,--version-script=${GP_FMI2_SOURCE_DIR}/exports.map
    ${compat_options})

  add_executable(${id}_describe)
  target_link_libraries(${id}_describe PRIVATE ${id}_model gp_fmi2_describe_main)
  set_target_properties(${id}_describe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/describe)

  set(stage ${GP_FMU_OUTPUT_DIR}/${id})
  set(fmu_file ${GP_FMU_OUTPUT_DIR}/${id}.fmu)
  set(copy_resources "")
  if(ARG_RESOURCES)
    set(copy_resources COMMAND ${CMAKE_COMMAND} -E copy ${ARG_RESOURCES} ${stage}/resources/)
  endif()
  set(copy_docs "")
  if(ARG_DOCUMENTATION)
    set(copy_docs COMMAND ${CMAKE_COMMAND} -E copy ${ARG_DOCUMENTATION} ${stage}/documentation/)
  endif()
  add_custom_command(
    OUTPUT ${fmu_file} ${stage}/modelDescription.xml
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage} ${fmu_file}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/linux64 ${stage}/resources ${stage}/documentation
    COMMAND $<TARGET_FILE:${id}_describe> ${stage}/modelDescription.xml
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${id}> ${stage}/binaries/linux64/${id}.so
    ${copy_resources}
    ${copy_docs}
    # Entries relative to the staging dir, forward slashes: what an FMU zip must contain.
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage}
            ${CMAKE_COMMAND} -E tar cf ${fmu_file} --format=zip
            modelDescription.xml binaries resources documentation
    DEPENDS ${id} ${id}_describe ${ARG_RESOURCES} ${ARG_DOCUMENTATION}
    COMMENT "Packaging FMU ${id}.fmu"
    VERBATIM)
  add_custom_target(${id}_fmu ALL DEPENDS ${fmu_file})
  set_target_properties(${id}_fmu PROPERTIES
    GP_FMU_FILE ${fmu_file}
    GP_FMU_STAGING_DIR ${stage}
    GP_FMU_DESCRIPTION ${stage}/modelDescription.xml)
  set_property(GLOBAL APPEND PROPERTY GP_FMU_IDENTIFIERS ${id})
endfunction()
