if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fmumaster/CMakeLists.txt)
  add_subdirectory(fmumaster)
endif()
