# The variable table -> modelDescription.xml, units, GUID, ModelStructure.
# Linked into every FMU binary (the FMU checks the GUID it is given against the table)
# and into the build-time description generators, so: static, PIC, no libxml2.
add_library(gp_model_description STATIC
  src/model_info.cpp
  src/names.cpp
  src/units.cpp
  src/validation.cpp
  src/guid.cpp
  src/xml_writer.cpp)
target_include_directories(gp_model_description PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(gp_model_description PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  # Hidden so a model's FMU exports nothing of ours; the version script is the final word.
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
