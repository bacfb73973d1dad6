# The display architecture, configuration, reports and the gfxsim command line.
# Sources are globbed so that each unit adds its files without editing this list:
#   model/      architecture blocks (cpu, bus, memory, display processor,
#               frame buffer, video controller), configuration, runs
#   model/gl/   the GL front end (the driver the CPU runs): every GL state
#   model/cli/  the gfxsim command line, one file per subcommand
#   model/report/  report.json / report.txt
set(GFX_MODEL_DIRS ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/gl ${CMAKE_CURRENT_SOURCE_DIR}/report)
set(GFX_MODEL_SOURCES)
foreach(dir ${GFX_MODEL_DIRS})
  file(GLOB dir_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(APPEND GFX_MODEL_SOURCES ${dir_sources})
endforeach()
file(GLOB GFX_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(APPEND GFX_MODEL_SOURCES ${GFX_CLI_SOURCES})
list(REMOVE_ITEM GFX_MODEL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/image.cpp)

# Images and PNG files on their own, without SystemC (whose library defines
# main and needs sc_main), for tools such as the reference renderer.
add_library(gfx_image STATIC image.cpp)
target_include_directories(gfx_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gfx_image PUBLIC PNG::PNG)
target_compile_options(gfx_image PRIVATE ${GFXSIM_WARNINGS})

add_library(gfx_model STATIC ${GFX_MODEL_SOURCES})
target_include_directories(gfx_model PUBLIC ${GFX_MODEL_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(gfx_model PUBLIC gfx_image gfx_trace gfx_pipeline CLI11::CLI11 nlohmann_json::nlohmann_json
                      PkgConfig::TomlPP PkgConfig::SystemC PNG::PNG fmt::fmt Threads::Threads)
if(TARGET gfx_gen)
  target_link_libraries(gfx_model PUBLIC gfx_gen)
endif()
target_compile_options(gfx_model PRIVATE ${GFXSIM_WARNINGS})

add_executable(gfxsim cli/main.cpp)
target_link_libraries(gfxsim PRIVATE gfx_model)
set_target_properties(gfxsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
