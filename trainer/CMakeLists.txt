# One library from the trainer's rooms, bottom up (trainer/README.md); main.cpp, at the top, is
# the program's own.
volpaint_folder_library(volpaint_trainer trainer/engine trainer/corrective trainer/batch
                        trainer/window)
# libimgui-dev ships its GLFW and OpenGL3 backends inside libimgui.a, but its pkg-config file
# leaves out their header folder.
target_include_directories(volpaint_trainer PUBLIC ${IMGUI_INCLUDE_DIRS} ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(volpaint_trainer PUBLIC volpaint_render_core volpaint_protocol volpaint_common
                      PkgConfig::IMGUI OpenGL::GL glfw)
add_executable(volpaint-trainer main.cpp)
target_link_libraries(volpaint-trainer PRIVATE volpaint_trainer)
# GTK 3 for the native file choosers and the start-up error dialog, the two window/*_gtk.cpp
# files alone: its include paths go to their flags (as system headers) and its libraries are
# linked only, so no other file's compile line changes.
pkg_check_modules(GTK3 REQUIRED gtk+-3.0)
set(gtk_flags)
foreach(dir IN LISTS GTK3_INCLUDE_DIRS)
  list(APPEND gtk_flags -isystem ${dir})
endforeach()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/window/file_dialog_gtk.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/window/error_dialog_gtk.cpp PROPERTIES COMPILE_OPTIONS "${gtk_flags};${GTK3_CFLAGS_OTHER}")
target_link_libraries(volpaint_trainer PRIVATE ${GTK3_LINK_LIBRARIES})
