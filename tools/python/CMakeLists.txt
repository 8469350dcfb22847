# tools/python/: the `sdm` Python module (pybind11), built from the same libraries as the CLI. It lands in
# build/python, so that PYTHONPATH=build/python finds it, and installs into Python's platlib.
file(GLOB SDM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The fit, batch and average options and runs and the JSON progress events are the CLI's own
# (tools/sdm), compiled in. NO_EXTRAS: no link-time optimisation, under which GCC 12 warns falsely
# inside libstdc++ (-Wstringop-overflow).
pybind11_add_module(sdm_python MODULE NO_EXTRAS ${SDM_PYTHON_SOURCES} ${PROJECT_SOURCE_DIR}/tools/sdm/fit_flags.cpp
                    ${PROJECT_SOURCE_DIR}/tools/sdm/batch_run.cpp ${PROJECT_SOURCE_DIR}/tools/sdm/output_checks.cpp
                    ${PROJECT_SOURCE_DIR}/tools/sdm/average_run.cpp ${PROJECT_SOURCE_DIR}/tools/sdm/average_inputs.cpp
                    ${PROJECT_SOURCE_DIR}/tools/sdm/number_range.cpp ${PROJECT_SOURCE_DIR}/tools/sdm/progress_sinks.cpp)
target_include_directories(sdm_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tools/sdm)
target_link_libraries(sdm_python PRIVATE sdm_batch sdm_shape sdm_vulkan sdm_pipeline sdm_target sdm_fit sdm_eval sdm_io sdm_mesh sdm_primitives
                      TBB::tbb CLI11::CLI11 nlohmann_json::nlohmann_json)
sdm_set_warnings(sdm_python)
set_target_properties(sdm_python PROPERTIES OUTPUT_NAME sdm LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)

# Python's own platlib by default (site-packages or dist-packages, where `import` looks); a staged
# or private install sets SDM_PYTHON_INSTALL_DIR.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE SDM_PYTHON_PLATLIB OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SDM_PYTHON_INSTALL_DIR "${SDM_PYTHON_PLATLIB}" CACHE PATH "Where cmake --install puts the sdm Python module")
install(TARGETS sdm_python LIBRARY DESTINATION ${SDM_PYTHON_INSTALL_DIR})
