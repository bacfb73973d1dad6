cmake_minimum_required(VERSION 3.25)
project(gfxsim VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GFXSIM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(GFXSIM_BUILD_TESTS "Build the tests" ON)
option(GFXSIM_BUILD_BENCH "Build the benchmarks" ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SystemC REQUIRED IMPORTED_TARGET systemc)
pkg_check_modules(TomlPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(Snappy REQUIRED IMPORTED_TARGET snappy)
pkg_check_modules(Assimp REQUIRED IMPORTED_TARGET assimp)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

# Debian's libsystemc is built as C++17; a C++20 build links only with this.
add_compile_definitions(SC_CPLUSPLUS=201703L)

set(GFXSIM_WARNINGS -Wall -Wextra -Wno-unused-parameter)
if(GFXSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(traces)
add_subdirectory(pipeline_stages)
add_subdirectory(model)

if(GFXSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
