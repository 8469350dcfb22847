# shaders/: the GLSL compute kernels, one per .comp file, the renderer's vertex and fragment
# shaders (.vert, .frag), and shared declarations in include/.
#
# The build compiles every shader to SPIR-V with glslangValidator and embeds it in a generated
# C++ header, shaders/<kernel>.spv.h (shaders/<name>_vert.spv.h and <name>_frag.spv.h for
# the graphics stages, so that a stage pair shares its name without clashing), as a std::array<std::uint32_t, N>, together with the block
# layouts glslang reflects (push-constant member offsets and sizes), so that host structs are
# static_asserted against the shader itself. No .spv file is ever committed: they cannot drift
# from their sources. Without glslangValidator the configure step fails here.
find_program(SDM_GLSLANG_VALIDATOR glslangValidator)
if(NOT SDM_GLSLANG_VALIDATOR)
  message(FATAL_ERROR "glslangValidator was not found: it compiles shaders/*.comp, *.vert and *.frag to SPIR-V at build time "
                      "(Debian: apt-get install glslang-tools)")
endif()

file(GLOB SDM_SHADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.comp ${CMAKE_CURRENT_SOURCE_DIR}/*.vert
     ${CMAKE_CURRENT_SOURCE_DIR}/*.frag)
file(GLOB SDM_SHADER_INCLUDES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/*.glsl)
if(NOT SDM_SHADER_SOURCES)
  message(FATAL_ERROR "shaders/ has no .comp, .vert or .frag sources")
endif()

set(SDM_SHADER_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(SDM_SHADER_HEADERS)
foreach(source ${SDM_SHADER_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  get_filename_component(file_name ${source} NAME)
  get_filename_component(stage ${source} LAST_EXT)
  if(NOT stage STREQUAL ".comp")
    string(SUBSTRING ${stage} 1 -1 stage)
    set(name ${name}_${stage})
  endif()
  set(header ${SDM_SHADER_GENERATED}/shaders/${name}.spv.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DGLSLANG=${SDM_GLSLANG_VALIDATOR} -DSOURCE=${source}
            -DINCLUDE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/include -DWORK=${CMAKE_CURRENT_BINARY_DIR}/spirv
            -DHEADER=${header} -DNAME=${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake
    DEPENDS ${source} ${SDM_SHADER_INCLUDES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake
    COMMENT "Compiling shaders/${file_name} to SPIR-V"
    VERBATIM)
  list(APPEND SDM_SHADER_HEADERS ${header})
endforeach()

add_custom_target(sdm_shader_headers DEPENDS ${SDM_SHADER_HEADERS})
# Consumers include "shaders/winner_search.spv.h"; the dependency makes them wait for the headers.
add_library(sdm_shaders INTERFACE)
target_include_directories(sdm_shaders INTERFACE ${SDM_SHADER_GENERATED})
add_dependencies(sdm_shaders sdm_shader_headers)
