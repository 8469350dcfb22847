# tools/bench-backends: sdm-bench-backends, the CPU and Vulkan backends side by side - per-kernel
# throughput and whole fits of sphere templates onto a target (CGAL's bunny00 by default) - as
# markdown tables. tools/gpu-check builds and runs it.
add_executable(sdm-bench-backends bench_backends.cpp)
target_link_libraries(sdm-bench-backends PRIVATE sdm_vulkan sdm_pipeline sdm_eval sdm_fit sdm_io sdm_primitives
                      CLI11::CLI11 TBB::tbb)
get_filename_component(SDM_BENCH_REPOSITORY ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
target_compile_definitions(sdm-bench-backends PRIVATE SDM_REPOSITORY_DIR="${SDM_BENCH_REPOSITORY}")
sdm_set_warnings(sdm-bench-backends)
set_target_properties(sdm-bench-backends PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
