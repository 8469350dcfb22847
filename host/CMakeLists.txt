# host/: geometry, mesh I/O, validation, primitives, the SDM algorithm and its scheduling.
# One static library per folder (one concept per folder, one job per file); sources are picked
# up by folder so that adding a file does not touch the build.
function(sdm_host_module name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    message(FATAL_ERROR "host/${folder} has no sources")
  endif()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
  target_link_libraries(${name} PUBLIC glm::glm ${ARGN})
  sdm_set_warnings(${name})
endfunction()

sdm_host_module(sdm_mesh mesh)
sdm_host_module(sdm_io_input io/input)
sdm_host_module(sdm_io_gltf io/gltf sdm_mesh sdm_io_input TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
sdm_host_module(sdm_io io sdm_mesh sdm_io_input sdm_io_gltf)
sdm_host_module(sdm_primitives primitives sdm_mesh TBB::tbb)
sdm_host_module(sdm_geometry geometry embree TBB::tbb)
sdm_host_module(sdm_param param sdm_geometry TBB::tbb)
sdm_host_module(sdm_target target sdm_mesh sdm_geometry CGAL::CGAL CGAL::Eigen3_support CGAL::TBB_support
                Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb)
sdm_host_module(sdm_fit fit sdm_param sdm_geometry sdm_mesh sdm_primitives sdm_io_input nlohmann_json::nlohmann_json TBB::tbb Eigen3::Eigen)
sdm_host_module(sdm_eval eval sdm_fit sdm_geometry sdm_mesh TBB::tbb nlohmann_json::nlohmann_json)
sdm_host_module(sdm_pipeline pipeline sdm_fit sdm_eval sdm_io sdm_primitives sdm_target nlohmann_json::nlohmann_json TBB::tbb)
sdm_host_module(sdm_render render sdm_io sdm_engine sdm_shaders PkgConfig::STB)
sdm_host_module(sdm_vulkan vulkan sdm_fit sdm_engine sdm_shaders TBB::tbb)
