# tools/: the `sdm` command-line program (one file per subcommand).
file(GLOB SDM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sdm/*.cpp)
add_executable(sdm ${SDM_CLI_SOURCES})
target_link_libraries(sdm PRIVATE sdm_batch sdm_vulkan sdm_render sdm_pipeline sdm_target sdm_fit sdm_eval sdm_shape sdm_io sdm_mesh sdm_primitives TBB::tbb CLI11::CLI11 nlohmann_json::nlohmann_json)
sdm_set_warnings(sdm)
# The binary lands at build/sdm so that README commands stay short.
set_target_properties(sdm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_subdirectory(bench-backends)
if(SDM_PYTHON)
  add_subdirectory(python)
endif()
