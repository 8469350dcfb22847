# tests/ mirrors the source folders: one Catch2 binary per folder, every TEST_CASE registered
# with CTest. Tests tagged [slow] are the larger cases; CI runs them too.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(sdm_test_main STATIC test_main.cpp)
target_link_libraries(sdm_test_main PUBLIC Catch2::Catch2)

file(GLOB SDM_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)

# Seconds after which CTest stops a test and fails it: a hung test fails instead of stalling CI.
# The slowest test takes about 30 s in release and several times that under the sanitizers.
set(SDM_TEST_TIMEOUT_SECONDS 600)

function(sdm_test_module name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_executable(${name} ${sources} ${SDM_TEST_SUPPORT_SOURCES})
  target_link_libraries(${name} PRIVATE sdm_test_main ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SDM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SDM_BINARY_DIR="${PROJECT_BINARY_DIR}"
    SDM_CLI_PATH="$<TARGET_FILE:sdm>"
    SDM_NODE_PATH="${SDM_NODE_EXECUTABLE}")
  add_dependencies(${name} sdm)
  sdm_set_warnings(${name})
  if(SDM_SANITIZE AND folder IN_LIST SDM_VULKAN_TEST_FOLDERS)
    # LeakSanitizer cannot name the Mesa driver's own allocations once the Vulkan loader has
    # unloaded it at exit ("<unknown module>"), so it would fail every process that opened a
    # device. Leak checking stays on for all the other test binaries; ASan and UBSan stay on here.
    catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} TEST_PREFIX "${folder}/"
                         PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1"
                                    TIMEOUT ${SDM_TEST_TIMEOUT_SECONDS})
  else()
    catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} TEST_PREFIX "${folder}/"
                         PROPERTIES TIMEOUT ${SDM_TEST_TIMEOUT_SECONDS})
  endif()
endfunction()

# The test folders whose binaries (or the sdm commands they run) open a Vulkan device.
set(SDM_VULKAN_TEST_FOLDERS shaders vulkan render)

find_program(SDM_NODE_EXECUTABLE node REQUIRED)

sdm_test_module(sdm_mesh_tests mesh sdm_io sdm_mesh sdm_primitives)
sdm_test_module(sdm_io_tests io sdm_io sdm_primitives)
sdm_test_module(sdm_io_gltf_tests io/gltf sdm_io sdm_primitives)
sdm_test_module(sdm_primitives_tests primitives sdm_primitives sdm_mesh sdm_io)
sdm_test_module(sdm_cli_tests cli sdm_pipeline sdm_io sdm_mesh sdm_primitives)
sdm_test_module(sdm_geometry_tests geometry sdm_geometry sdm_primitives sdm_mesh)
sdm_test_module(sdm_param_tests param sdm_param sdm_io sdm_mesh)
sdm_test_module(sdm_target_tests target sdm_target sdm_primitives sdm_io sdm_mesh)
sdm_test_module(sdm_fit_tests fit sdm_pipeline sdm_fit sdm_eval sdm_io sdm_primitives)
sdm_test_module(sdm_eval_tests eval sdm_eval sdm_io sdm_primitives)
sdm_test_module(sdm_shape_tests shape sdm_shape sdm_io sdm_primitives nlohmann_json::nlohmann_json)
sdm_test_module(sdm_render_tests render sdm_render sdm_eval sdm_pipeline sdm_io sdm_primitives)
sdm_test_module(sdm_shaders_tests shaders sdm_vulkan sdm_fit sdm_io sdm_primitives sdm_mesh)
sdm_test_module(sdm_batch_tests batch sdm_batch sdm_io sdm_primitives nlohmann_json::nlohmann_json)
sdm_test_module(sdm_vulkan_tests vulkan sdm_vulkan sdm_pipeline sdm_fit sdm_eval sdm_io sdm_primitives nlohmann_json::nlohmann_json)
# The option ranges' check belongs to the command-line program; its test compiles it in.
target_sources(sdm_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/sdm/number_range.cpp)
target_include_directories(sdm_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/sdm)
target_link_libraries(sdm_cli_tests PRIVATE CLI11::CLI11)
# The progress sinks belong to the command-line program; their test compiles them in.
target_sources(sdm_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/sdm/progress_sinks.cpp)

# sdm batch sharded over a real Slurm array job on a private single-node cluster that the test
# starts and stops itself (tests/cluster/slurm-single-node; Slurm and MUNGE from tools/setup).
# `ctest -L cluster` runs it alone.
add_test(NAME "cluster/slurm array job"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_array_test.sh $<TARGET_FILE:sdm>
                 ${CMAKE_CURRENT_BINARY_DIR}/cluster)
set_tests_properties("cluster/slurm array job" PROPERTIES
                     TIMEOUT ${SDM_TEST_TIMEOUT_SECONDS} LABELS cluster)

# The Python module's tests (tests/python, pytest): it against the CLI built beside it.
if(SDM_PYTHON)
  add_test(NAME python/pytest COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python/pytest PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SDM_PYTHON_DIR=${PROJECT_BINARY_DIR}/python;SDM_CLI=$<TARGET_FILE:sdm>"
                       TIMEOUT ${SDM_TEST_TIMEOUT_SECONDS})
endif()
