# engine/: the Vulkan layer, which knows nothing of meshes. A small vocabulary, one Vulkan object
# each: ComputeDevice (instance, physical and logical device, compute queue), DeviceBuffer and
# TypedBuffer (storage buffers), ComputeKernel and KernelBindings (a pipeline from SPIR-V and its
# descriptor set), CommandSequence (a command buffer with its barriers, transfers and timers);
# for drawing, OffscreenTarget (colour and depth images with their render pass) and
# GraphicsPipeline (a pipeline from SPIR-V vertex and fragment shaders, and its bindings).
# Code includes its headers relative to engine/ ("compute_device.h").
file(GLOB SDM_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sdm_engine STATIC ${SDM_ENGINE_SOURCES})
target_include_directories(sdm_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sdm_engine PUBLIC Vulkan::Vulkan)
sdm_set_warnings(sdm_engine)
