volpaint_folder_library(volpaint_render_core renderer renderer/components)
# Nothing here reads errno or floating-point traps: without them GCC may if-convert float selects
# and sqrt, so the texel-packing rows vectorise (baking a 512^3 material: the pack ran 2x faster).
# Results are unchanged (no reassociation; this is not -ffast-math).
target_compile_options(volpaint_render_core PRIVATE -fno-trapping-math -fno-math-errno)
# Three libraries, so that the trainer can draw with the renderer in its own window: OSMesa's
# gl* entry points would shadow libOpenGL's there. volpaint_glfw: the GLFW start-up both windows
# share; volpaint_render_core: the renderer, every GL call through a loaded table (no GL
# library); volpaint_renderer: that and the off-screen contexts (OSMesa, EGL).
set(offscreen_sources ${CMAKE_CURRENT_SOURCE_DIR}/osmesa_context.cpp
                      ${CMAKE_CURRENT_SOURCE_DIR}/egl_context.cpp)
get_target_property(renderer_sources volpaint_render_core SOURCES)
list(FILTER renderer_sources EXCLUDE REGEX "/(glfw_window|osmesa_context|egl_context)\\.cpp$")
set_target_properties(volpaint_render_core PROPERTIES SOURCES "${renderer_sources}")
add_library(volpaint_glfw STATIC glfw_window.cpp)
target_include_directories(volpaint_glfw PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(volpaint_glfw PUBLIC glfw)
target_link_libraries(volpaint_render_core PUBLIC volpaint_glfw volpaint_protocol volpaint_common
                      glm::glm glfw)

# EGL (glvnd's libEGL, Mesa or NVIDIA behind it) for off-screen contexts without an X server;
# only egl_context.cpp includes it.
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
add_library(volpaint_renderer STATIC ${offscreen_sources})
target_link_libraries(volpaint_renderer PUBLIC volpaint_render_core OpenGL::GL PkgConfig::OSMESA
                      PkgConfig::EGL)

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
target_sources(volpaint_render_core PRIVATE ${shader_header})
target_include_directories(volpaint_render_core PUBLIC ${CMAKE_BINARY_DIR}/generated)

add_executable(volpaint-renderer main.cpp)
target_link_libraries(volpaint-renderer PRIVATE volpaint_renderer)
