volpaint_folder_library(volpaint_trainer trainer)
# libimgui-dev ships its GLFW and OpenGL3 backends inside libimgui.a, but its pkg-config file
# leaves out their header folder.
target_include_directories(volpaint_trainer PUBLIC ${IMGUI_INCLUDE_DIRS} ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(volpaint_trainer PUBLIC volpaint_render_core volpaint_protocol volpaint_common
                      PkgConfig::IMGUI OpenGL::GL glfw)
add_executable(volpaint-trainer main.cpp)
target_link_libraries(volpaint-trainer PRIVATE volpaint_trainer)
