# The fuzz build (tools/fuzz): libFuzzer targets for every reader and for the primitive spec
# parser, built with Debian's clang under AddressSanitizer and UndefinedBehaviorSanitizer. A
# project of its own, with only the sources the readers need, so that it builds in a minute and
# apart from build/.
cmake_minimum_required(VERSION 3.25)
project(sdm_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz build needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

set(SDM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_path(SDM_TINYGLTF_INCLUDE tiny_gltf.h REQUIRED)
find_path(SDM_STB_INCLUDE stb_image.h PATH_SUFFIXES stb REQUIRED)

# Everything is instrumented for coverage and checked; -fno-sanitize-recover makes the first
# undefined behaviour a finding instead of a log line.
# Line tables are enough for symbolized reports and compile faster than full debug information.
set(SDM_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
    -gline-tables-only -O1)
add_compile_options(${SDM_FUZZ_FLAGS} -fsanitize=fuzzer-no-link -Wall -Wextra)
add_link_options(-fsanitize=address,undefined)
add_compile_definitions(GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)

file(GLOB SDM_READER_SOURCES CONFIGURE_DEPENDS
     ${SDM_ROOT}/host/io/*.cpp ${SDM_ROOT}/host/io/input/*.cpp ${SDM_ROOT}/host/io/gltf/*.cpp)
list(APPEND SDM_READER_SOURCES ${SDM_ROOT}/host/mesh/weld.cpp)  # the STL reader welds corners
add_library(sdm_fuzz_readers STATIC ${SDM_READER_SOURCES} tinygltf_implementation.cpp
            ${SDM_ROOT}/host/fit/feature_file.cpp ${SDM_ROOT}/host/primitives/primitive_spec.cpp
            # the spec parser caps a primitive by the vertex count each shape plans
            ${SDM_ROOT}/host/primitives/cylinder.cpp ${SDM_ROOT}/host/primitives/capsule.cpp
            ${SDM_ROOT}/host/primitives/box.cpp ${SDM_ROOT}/host/primitives/ring_strips.cpp)
target_include_directories(sdm_fuzz_readers PUBLIC ${SDM_ROOT}/host ${SDM_TINYGLTF_INCLUDE})
# tinygltf includes <stb_image.h>; Debian puts it in stb/. Only its implementation file needs it.
set_source_files_properties(tinygltf_implementation.cpp PROPERTIES INCLUDE_DIRECTORIES ${SDM_STB_INCLUDE})
target_link_libraries(sdm_fuzz_readers PUBLIC glm::glm nlohmann_json::nlohmann_json)

function(sdm_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE sdm_fuzz_readers)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ${ARGN})
endfunction()

foreach(format obj off ply stl gltf)
  sdm_fuzzer(fuzz_${format} mesh_fuzzer.cpp SDM_FUZZ_FORMAT="${format}")
endforeach()
sdm_fuzzer(fuzz_features feature_file_fuzzer.cpp)
sdm_fuzzer(fuzz_primitive_spec primitive_spec_fuzzer.cpp)
