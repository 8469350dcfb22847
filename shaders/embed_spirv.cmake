# Compiles one shader (a kernel, or a vertex or fragment stage: glslang takes the stage from the
# file's extension) to SPIR-V and writes shaders/<NAME>.spv.h (run by shaders/CMakeLists.txt):
#
#   namespace sdm::shaders::<NAME> {
#   inline constexpr std::array<std::uint32_t, N> spirv = {...};
#   namespace layout { struct <Block> { static constexpr std::size_t <member> = <offset>; ...; kSize }; }
#   }
#
# The layout structs come from glslang's reflection of the same compilation, so the offsets are
# the shader's own: host push-constant structs static_assert against them.
# Inputs: GLSLANG, SOURCE, INCLUDE_DIR, WORK (scratch folder), HEADER, NAME.
file(MAKE_DIRECTORY ${WORK})
set(words_file ${WORK}/${NAME}.spv.txt)
execute_process(
  COMMAND ${GLSLANG} -V --target-env vulkan1.1 -I${INCLUDE_DIR} -x -q --reflect-all-block-variables
          -o ${words_file} ${SOURCE}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE reflection
  ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "glslangValidator failed on ${SOURCE}:\n${reflection}${errors}")
endif()

file(READ ${words_file} text)
string(REGEX MATCHALL "0x[0-9a-fA-F]+" words "${text}")
list(LENGTH words count)
if(count LESS 5)
  message(FATAL_ERROR "${SOURCE}: glslangValidator wrote no SPIR-V words")
endif()
list(GET words 0 magic)
if(NOT magic STREQUAL "0x07230203")
  message(FATAL_ERROR "${SOURCE}: the output does not start with the SPIR-V magic number")
endif()
string(REPLACE ";" "," body "${words}")
# Eight words a line keeps the header readable and diffs small.
string(REGEX REPLACE "((0x[0-9a-fA-F]+,){8})" "\\1\n    " body "${body}")

# Reflection lines: "Block.member: offset 4, ..." and, under "Uniform block reflection",
# "Block: offset -1, type ffffffff, size 32, ...".
string(REPLACE "\n" ";" lines "${reflection}")
set(blocks)
foreach(line ${lines})
  if(line MATCHES "^([A-Za-z_][A-Za-z0-9_]*)\\.([A-Za-z_][A-Za-z0-9_]*): offset ([0-9]+),")
    set(block ${CMAKE_MATCH_1})
    list(APPEND blocks ${block})
    string(APPEND members_${block} "  static constexpr std::size_t ${CMAKE_MATCH_2} = ${CMAKE_MATCH_3};\n")
  elseif(line MATCHES "^([A-Za-z_][A-Za-z0-9_]*): offset -1, type [0-9a-fA-F]+, size ([0-9]+),")
    set(block ${CMAKE_MATCH_1})
    list(APPEND blocks ${block})
    string(APPEND members_${block} "  static constexpr std::size_t kSize = ${CMAKE_MATCH_2};\n")
  endif()
endforeach()
list(REMOVE_DUPLICATES blocks)
set(layouts "")
foreach(block ${blocks})
  string(APPEND layouts "struct ${block} {\n${members_${block}}};\n")
endforeach()

get_filename_component(source_name ${SOURCE} NAME)
set(content "// Generated from shaders/${source_name} by shaders/embed_spirv.cmake at build time: do not edit.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

namespace sdm::shaders::${NAME} {

inline constexpr std::array<std::uint32_t, ${count}> spirv = {
    ${body}};

// Block layouts as glslang laid them out (byte offsets; kSize is the block's size).
namespace layout {
${layouts}}  // namespace layout

}  // namespace sdm::shaders::${NAME}
")
file(WRITE ${HEADER} "${content}")
