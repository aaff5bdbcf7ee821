volpaint_folder_library(volpaint_renderer renderer)
# Nothing here reads errno or floating-point traps: without them GCC may if-convert float selects
# and sqrt, so the texel-packing rows vectorise (baking a 512^3 material: the pack ran 2x faster).
# Results are unchanged (no reassociation; this is not -ffast-math).
target_compile_options(volpaint_renderer PRIVATE -fno-trapping-math -fno-math-errno)
# The GLFW start-up the trainer's window shares, as a library of its own: linking the whole
# renderer would bring OSMesa into the trainer, whose gl* entry points would shadow libOpenGL's.
get_target_property(renderer_sources volpaint_renderer SOURCES)
list(FILTER renderer_sources EXCLUDE REGEX "/glfw_window\\.cpp$")
set_target_properties(volpaint_renderer PROPERTIES SOURCES "${renderer_sources}")
add_library(volpaint_glfw STATIC glfw_window.cpp)
target_include_directories(volpaint_glfw PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(volpaint_glfw PUBLIC glfw)

# EGL (glvnd's libEGL, Mesa or NVIDIA behind it) for off-screen contexts without an X server;
# only egl_context.cpp includes it.
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
target_link_libraries(volpaint_renderer PUBLIC volpaint_glfw volpaint_protocol volpaint_common
                      glm::glm OpenGL::GL glfw PkgConfig::OSMESA PkgConfig::EGL)

# The static GLSL (shaders/*.glsl) becomes one generated header of string constants,
# generated/embedded_shaders.h in the build tree; editing a .glsl file regenerates it.
file(GLOB shader_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl)
set(shader_header ${CMAKE_BINARY_DIR}/generated/embedded_shaders.h)
add_custom_command(
  OUTPUT ${shader_header}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/shaders
          -DOUTPUT=${shader_header} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${shader_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding renderer/shaders/*.glsl"
  VERBATIM)
target_sources(volpaint_renderer PRIVATE ${shader_header})
target_include_directories(volpaint_renderer PUBLIC ${CMAKE_BINARY_DIR}/generated)

add_executable(volpaint-renderer main.cpp)
target_link_libraries(volpaint-renderer PRIVATE volpaint_renderer)
