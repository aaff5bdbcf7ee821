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

find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(glm REQUIRED)
find_package(OpenGL REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)

# Adds a library from every .cpp in a folder except its main.cpp, so adding a file never needs an
# edit here; files named *_avx512.cpp get the AVX-512 flags.
function(volpaint_folder_library name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${folder}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/main\\.cpp$")
  if(NOT sources)  # a folder whose first file has not landed yet still links
    file(WRITE ${CMAKE_BINARY_DIR}/empty_${name}.cpp "")
    set(sources ${CMAKE_BINARY_DIR}/empty_${name}.cpp)
  endif()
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

enable_testing()
add_subdirectory(tests)
