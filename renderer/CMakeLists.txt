volpaint_folder_library(volpaint_renderer renderer)
target_link_libraries(volpaint_renderer PUBLIC volpaint_protocol volpaint_common glm::glm
                      OpenGL::GL glfw PkgConfig::OSMESA)
add_executable(volpaint-renderer main.cpp)
target_link_libraries(volpaint-renderer PRIVATE volpaint_renderer)
