cmake_minimum_required(VERSION 3.25)
project(erp VERSION 0.1.0 LANGUAGES C CXX)

# SystemC 2.3.4 in Debian is a C++17 build; every target follows it so the layers link together.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ERP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ERP_BUILD_TESTS "Build the CTest suite" ON)
option(ERP_BUILD_RTL "Verilate the kernels' RTL and Yosys netlists (needs verilator, yosys)" ON)
option(ERP_FUZZ "Build only the loaders' libFuzzer harnesses (clang; the fuzz preset)" OFF)
option(ERP_COSIM_PGO "Compile the RTL array models with GCC profile feedback from a training run \
(testbench/CMakeLists.txt; 5 to 15% faster co-simulation for a second build of the models)" OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR NOT CMAKE_BUILD_TYPE STREQUAL "Release" OR
   NOT ERP_BUILD_RTL)
  set(ERP_COSIM_PGO OFF)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
# Debian's NIFTI CMake config names library paths that the package does not install, and
# teem's config is dated; plain find_library is reliable for both.
find_library(NIFTIIO_LIBRARY niftiio REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)
find_path(NIFTI_INCLUDE_DIR nifti1_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(TEEM_LIBRARY teem REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
pkg_check_modules(HWY REQUIRED IMPORTED_TARGET libhwy)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_path(TEEM_INCLUDE_DIR teem/nrrd.h REQUIRED)

# Warnings are errors on our own code only; imported targets stay as their packagers built them.
add_library(erp_warnings INTERFACE)
# The kernels' HLS pragmas mean nothing to g++ or clang (Vitis reads them), and their loop labels
# name loops for Vitis directives and reports: after -Wall, as clang applies flags in order.
target_compile_options(erp_warnings INTERFACE -Wall -Wextra -Werror -Wno-unknown-pragmas
                                              -Wno-unused-label)
if(ERP_SANITIZE OR ERP_FUZZ)
  target_compile_options(erp_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                -fno-sanitize-recover=all)
  target_link_options(erp_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(ERP_BUILD_TESTS)
  enable_testing()
endif()

# A bench's exit status is its verdict. It runs under its fixed default seed with `labels`, and
# again as <name>_fresh_seed with the label "random" under a seed drawn at run time (printed).
function(erp_bench_test name labels)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}")
  add_test(NAME ${name}_fresh_seed COMMAND ${ARGN})
  set_tests_properties(${name}_fresh_seed PROPERTIES LABELS random ENVIRONMENT ERP_SEED=random)
endfunction()

# Every bit width comes from constraints/formats.json through one generated header.
include(cmake/GenerateFormats.cmake)
set(ERP_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
erp_generate_formats(${PROJECT_SOURCE_DIR}/constraints/formats.json
                     ${ERP_GENERATED_DIR}/erp/formats.h)
erp_generate_parameters(${PROJECT_SOURCE_DIR}/constraints/pipeline.json
                        ${ERP_GENERATED_DIR}/erp/pipeline.h PipelineParams kDefaultPipeline)
erp_generate_latency_package(${PROJECT_SOURCE_DIR}/constraints/pipeline.json
                             ${ERP_GENERATED_DIR}/erp/erp_pipeline_pkg.sv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS constraints/formats.json
                                                               constraints/pipeline.json)
include(cmake/RtlSources.cmake)
erp_generate_rtl_units(${ERP_GENERATED_DIR}/erp/rtl_units.h ray_stepper gradient_unit sampler
                       shader sample_gate compositor resampler merge_unit split_unit
                       combine_unit pe link_port distributor)

if(ERP_FUZZ)
  # Everything the harnesses reach is instrumented for coverage; libFuzzer's main links into
  # the harnesses only.
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(ERP_BUILD_TESTS OFF)
endif()
add_subdirectory(reference)
add_subdirectory(hls)
add_subdirectory(host)
if(ERP_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(tlm)
add_subdirectory(estimate)
add_subdirectory(app)

if(ERP_BUILD_RTL)
  add_subdirectory(testbench)
endif()
if(ERP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
