cmake_minimum_required(VERSION 3.25)
project(gearpump_fmu VERSION 0.1.0 LANGUAGES C CXX)

# Physics-based gear pump models as FMI 2.0 co-simulation FMUs, and the fmumaster that
# simulates and checks them. See README.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Everything may end up inside an FMU shared library.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(GP_FMU_OUTPUT_DIR ${CMAKE_BINARY_DIR}/fmus)
set(GP_CIRCUIT_OUTPUT_DIR ${CMAKE_BINARY_DIR}/circuits)
set(GP_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "shared/ folder beside the repo (test data)")

# Link-time optimisation: the right-hand side calls across the pump library's files many
# times per evaluation (measured: 5 % fewer instructions per simulated second).
include(CheckIPOSupported)
check_ipo_supported(RESULT GP_IPO_SUPPORTED OUTPUT GP_IPO_MESSAGE LANGUAGES C CXX)
if(GP_IPO_SUPPORTED AND CMAKE_BUILD_TYPE STREQUAL "Release")
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# AddressSanitizer + UndefinedBehaviorSanitizer build (tools/sanitize.sh, run by .ci/run):
# everything, the FMU binaries included, is instrumented; any report aborts the test.
option(GP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(GP_SANITIZE)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(GP_SANITIZE=1)
endif()

option(GP_BUILD_TESTS "Build the tests and benchmarks" ON)


find_package(PkgConfig REQUIRED)
find_package(LibXml2 REQUIRED)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)

# SUNDIALS: the static, position-independent Debian archives, so the FMU carries CVODE.
find_library(SUNDIALS_CVODES_STATIC NAMES libsundials_cvodes.a REQUIRED)
find_library(SUNDIALS_NVECSERIAL_STATIC NAMES libsundials_nvecserial.a REQUIRED)
find_library(SUNDIALS_SUNMATRIXDENSE_STATIC NAMES libsundials_sunmatrixdense.a REQUIRED)
find_library(SUNDIALS_KINSOL_STATIC NAMES libsundials_kinsol.a REQUIRED)
find_library(SUNDIALS_SUNLINSOLDENSE_STATIC NAMES libsundials_sunlinsoldense.a REQUIRED)
add_library(sundials_static INTERFACE)
target_link_libraries(sundials_static INTERFACE
  ${SUNDIALS_CVODES_STATIC} ${SUNDIALS_KINSOL_STATIC} ${SUNDIALS_SUNLINSOLDENSE_STATIC}
  ${SUNDIALS_SUNMATRIXDENSE_STATIC} ${SUNDIALS_NVECSERIAL_STATIC} m)

include(fmu_src/AddFmu.cmake)

add_subdirectory(solvers)
add_subdirectory(model_description)
add_subdirectory(fmu_src)
add_subdirectory(circuits)
add_subdirectory(tools)
if(GP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
