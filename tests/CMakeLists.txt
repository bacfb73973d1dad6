find_package(GTest REQUIRED)
include(GoogleTest)

# Tier 1: unit tests of plain C++ cores (no SystemC elaboration).
add_library(gfx_unit_sc_stub OBJECT unit_sc_main_stub.cpp)
function(gfx_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:gfx_unit_sc_stub>)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_options(${name} PRIVATE ${GFXSIM_WARNINGS})
  target_compile_definitions(${name} PRIVATE GFXSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             GFXSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "${T_LABELS}")
endfunction()

# Tier 2: SystemC module tests. libsystemc owns main() and calls sc_main, which
# runs GoogleTest; gtest_discover_tests gives each test its own process, as a
# process can elaborate only one simulation.
add_library(gfx_sc_test_main OBJECT sc_test_main.cpp)
target_link_libraries(gfx_sc_test_main PUBLIC PkgConfig::SystemC GTest::gtest)
function(gfx_systemc_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:gfx_sc_test_main>)
  target_link_libraries(${name} PRIVATE ${T_LIBS} PkgConfig::SystemC GTest::gtest GTest::gmock)
  target_compile_options(${name} PRIVATE ${GFXSIM_WARNINGS})
  target_compile_definitions(${name} PRIVATE GFXSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             GFXSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT T_LABELS)
    set(T_LABELS module)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "${T_LABELS}"
                       ENVIRONMENT SC_COPYRIGHT_MESSAGE=DISABLE)
endfunction()

# One folder per area; each adds its own tests.
set(GFX_TEST_AREAS trace gen reference pipeline model cli golden apitrace recorded timed tools aa raster_alg)
if(GFXSIM_BUILD_BENCH)
  list(APPEND GFX_TEST_AREAS bench)
endif()
foreach(area ${GFX_TEST_AREAS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
