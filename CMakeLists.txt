cmake_minimum_required(VERSION 3.25)
project(sdm VERSION 0.1.0 LANGUAGES C CXX)

# sdm: Self-organizing Deformable Model fitting engine.
# Every dependency is a Debian 12 package found here; nothing is built from source in the tree.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SDM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SDM_BUILD_TESTS "Build the test suite" ON)

# Warnings on and treated as a contract: the project's own code builds clean with these.
function(sdm_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual)
endfunction()
if(SDM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Python bindings (tools/python/, `import sdm`): on by default when Python 3 with its headers and NumPy,
# and pybind11, are there. The module is a shared object made of the same static libraries as the
# CLI, so every object is built position-independent when it is on.
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)  # pybind11 would look for a Python of its own otherwise, and fail loudly
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(SDM_PYTHON_DEFAULT ON)
else()
  set(SDM_PYTHON_DEFAULT OFF)
  message(STATUS "sdm: Python module off (needs Python 3 with its headers and NumPy, and pybind11: "
                 "python3-dev python3-numpy pybind11-dev)")
endif()
option(SDM_PYTHON "Build the Python module (import sdm) into build/python" ${SDM_PYTHON_DEFAULT})
if(SDM_PYTHON)
  if(NOT (Python3_FOUND AND pybind11_FOUND))
    message(FATAL_ERROR "SDM_PYTHON needs Python 3 with its headers and NumPy, and pybind11")
  endif()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(embree 3.13 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# sdm batch: item keys (xxHash) and CSV manifests (libcsv, which ships no CMake or pkg-config file).
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_path(CSV_INCLUDE_DIR csv.h REQUIRED)
find_library(CSV_LIBRARY csv REQUIRED)
find_package(Vulkan REQUIRED)
# CGAL (header-only; gmp and mpfr) for target preparation: soup repair, hole filling, handle
# cutting, alpha wrapping, point-cloud normals and Poisson reconstruction. Its config would
# otherwise warn that it prefers a Release build, which is already the default here.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE ON)
find_package(CGAL 5.5 REQUIRED)
include(CGAL_Eigen3_support)
include(CGAL_TBB_support)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(host)
add_subdirectory(tools)
if(SDM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
