cmake_minimum_required(VERSION 3.20)
project(salto VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# The instruction set: x86-64-v3 (AVX2, FMA; any x86-64 CPU since about 2015)
# by default, so a binary and its bit-identical results hold on every such
# machine; SALTO_NATIVE=ON builds for this CPU alone (-march=native, AVX-512
# where it has it).
option(SALTO_NATIVE "build for this machine's CPU only (-march=native)" OFF)
if(SALTO_NATIVE)
  set(SALTO_ARCH_FLAGS "-march=native")
else()
  set(SALTO_ARCH_FLAGS "-march=x86-64-v3")
endif()
# -fno-math-errno: salto never reads errno, and sqrt without it vectorises (the
# SGS viscosity); results are the same bits (IEEE sqrt is exact-rounded).
# -fno-trapping-math: salto never reads the floating-point exception flags,
# so a loop may compute both sides of a choice and keep one (the grains' drag
# and spin laws in lanes); it changes no value, only what may be speculated.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 ${SALTO_ARCH_FLAGS} -fno-math-errno -fno-trapping-math -DNDEBUG")
# `make sanitize`: the whole suite under AddressSanitizer and UBSan.
option(SALTO_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(SALTO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets (clang only; `make fuzz`): every object instrumented for
# coverage and checked by AddressSanitizer + UBSan.
option(SALTO_FUZZ "build the fuzz targets for libFuzzer (clang)" OFF)
if(SALTO_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET petsc)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

set(SALTO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# CI builds with every warning an error (make test SALTO_WERROR=ON).
option(SALTO_WERROR "treat warnings as errors" OFF)
if(SALTO_WERROR)
  list(APPEND SALTO_WARNINGS -Werror)
endif()

# One static library per module, whose link lines are the layering
#   core <- flow, particles <- coupling <- app
# (tools/check_layers.py, in make lint, holds every #include to it).
function(salto_module name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/src/app/main\\.cpp$")
  add_library(salto_${name} STATIC ${sources})
  target_include_directories(salto_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_compile_options(salto_${name} PRIVATE ${SALTO_WARNINGS})
endfunction()
salto_module(core)
# Third-party headers are system includes so our warning flags stay on our code only.
target_include_directories(salto_core SYSTEM PUBLIC /usr/include/eigen3)
target_link_libraries(salto_core PUBLIC MPI::MPI_C MPI::MPI_CXX PkgConfig::HDF5
  nlohmann_json::nlohmann_json)
salto_module(flow)
target_link_libraries(salto_flow PUBLIC salto_core PkgConfig::PETSC PkgConfig::FFTW)
salto_module(particles)
target_link_libraries(salto_particles PUBLIC salto_core)
# glibc's vector math library (libmvec, glibc 2.35 and later): the grains'
# expm1 four lanes at a time where the build targets AVX2; elsewhere the
# scalar expm1, lane by lane.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "${SALTO_ARCH_FLAGS}")
set(CMAKE_REQUIRED_LIBRARIES mvec)
check_cxx_source_compiles([[
#include <immintrin.h>
extern "C" __m256d expm1_x4(__m256d) __asm__("_ZGVdN4v_expm1");
int main() { return _mm256_cvtsd_f64(expm1_x4(_mm256_set1_pd(0.5))) > 0.0 ? 0 : 1; }
]] SALTO_HAVE_LIBMVEC_EXPM1)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LIBRARIES)
if(SALTO_HAVE_LIBMVEC_EXPM1)
  target_compile_definitions(salto_particles PRIVATE SALTO_LIBMVEC_EXPM1)
  target_link_libraries(salto_particles PUBLIC mvec)
endif()
salto_module(coupling)
target_link_libraries(salto_coupling PUBLIC salto_flow salto_particles)
salto_module(app)
target_link_libraries(salto_app PUBLIC salto_coupling)
# Every module below the command line: what the tests, benchmarks and fuzz targets link.
add_library(salto_lib INTERFACE)
target_link_libraries(salto_lib INTERFACE salto_coupling)

add_executable(salto src/app/main.cpp)
target_link_libraries(salto PRIVATE salto_app)
target_compile_options(salto PRIVATE ${SALTO_WARNINGS})

# What made the binary (`salto --version`, summary.json's `build`): the commit
# is read at every build, the rest at configure time.
add_custom_target(salto_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}
          -DOUT=${CMAKE_BINARY_DIR}/generated/salto_git_commit.hpp
          -P ${CMAKE_SOURCE_DIR}/tools/git_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/salto_git_commit.hpp)
add_dependencies(salto_app salto_git_commit)
target_include_directories(salto_app PRIVATE ${CMAKE_BINARY_DIR}/generated)
string(TOUPPER "${CMAKE_BUILD_TYPE}" SALTO_BUILD_TYPE_UPPER)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SALTO_BUILD_TYPE_UPPER}}" SALTO_CXX_FLAGS)
set_source_files_properties(src/app/build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "SALTO_VERSION=\"${PROJECT_VERSION}\";SALTO_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";\
SALTO_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\";\
SALTO_CXX_FLAGS=\"${SALTO_CXX_FLAGS}\"")

enable_testing()
add_subdirectory(tests)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
