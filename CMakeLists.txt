cmake_minimum_required(VERSION 3.25)
project(volpaint VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Baseline ISA is x86-64-v3 (AVX2 + FMA): the binary runs on any AVX2 machine. Kernels that can use
# AVX-512 live in files named *_avx512.cpp, compiled for it alone and chosen at run time.
option(VOLPAINT_NATIVE_BASELINE "Compile for x86-64-v3 (AVX2+FMA)" ON)
if(VOLPAINT_NATIVE_BASELINE AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_compile_options(-march=x86-64-v3)
endif()
set(VOLPAINT_AVX512_FLAGS -mavx512f -mavx512bw -mavx512dq -mavx512vl -mprefer-vector-width=512)
add_compile_options(-Wall -Wextra)

option(VOLPAINT_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(VOLPAINT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenSSL 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Command lines (common/base/cli.h): header-only.
find_package(CLI11 2 CONFIG REQUIRED)
find_package(glm REQUIRED)
find_package(OpenGL REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# Parallel gzip members for exported volumes (common/volume/deflate_writer.cpp, its only user).
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# libtiff: the TIFF reader checks every page before ITK stacks them (common/volume/tiff_pages.h).
pkg_check_modules(TIFF REQUIRED IMPORTED_TARGET libtiff-4)
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)

# Adds a library from every .cpp in the folders given (one folder, or the rooms of one) except a
# main.cpp, so adding a file never needs an edit here; files named *_avx512.cpp get the
# AVX-512 flags.
function(volpaint_folder_library name)
  set(sources)
  foreach(folder IN LISTS ARGN)
    file(GLOB folder_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${folder}/*.cpp)
    list(APPEND sources ${folder_sources})
  endforeach()
  list(FILTER sources EXCLUDE REGEX "/main\\.cpp$")
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
  foreach(src IN LISTS sources)
    if(src MATCHES "_avx512\\.cpp$")
      set_source_files_properties(${src} PROPERTIES COMPILE_OPTIONS "${VOLPAINT_AVX512_FLAGS}")
    endif()
  endforeach()
endfunction()

add_subdirectory(common)
add_subdirectory(protocol)
add_subdirectory(renderer)
add_subdirectory(trainer)
include(cmake/install.cmake)

if(VOLPAINT_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  enable_testing()
  add_subdirectory(tests)
endif()
