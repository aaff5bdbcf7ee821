# Install rules (GNUInstallDirs), man pages and the .deb (CPack), included by the top-level
# CMakeLists.txt. The shaders are compiled into the renderer (renderer/embed_shaders.cmake), so
# no program reads a file of ours at run time: the strokes are examples and the docs are docs.
include(GNUInstallDirs)

set(volpaint_programs volpaint-trainer volpaint-renderer volpaint-probe)
install(TARGETS ${volpaint_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_SOURCE_DIR}/scripts/strokes/colin27_brain.json
              ${CMAKE_SOURCE_DIR}/scripts/strokes/colin27_scalp.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/volpaint/strokes)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scripts/strokes/corpus ${CMAKE_SOURCE_DIR}/scripts/strokes/drags
        DESTINATION ${CMAKE_INSTALL_DATADIR}/volpaint/strokes FILES_MATCHING PATTERN "*.json")
# The README links into docs/: installed beside it, so the links resolve there too.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs DESTINATION ${CMAKE_INSTALL_DOCDIR}
        FILES_MATCHING PATTERN "*.md")
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/LICENSE
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${CMAKE_SOURCE_DIR}/protocol/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}
        RENAME protocol.md)
install(FILES ${CMAKE_SOURCE_DIR}/renderer/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}
        RENAME renderer.md)
install(FILES ${CMAKE_SOURCE_DIR}/packaging/volpaint-trainer.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${CMAKE_SOURCE_DIR}/packaging/volpaint-mime.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME volpaint.xml)
install(FILES ${CMAKE_SOURCE_DIR}/packaging/volpaint-trainer.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# Man pages from each program's --help and --version, made at build time when help2man is there.
find_program(HELP2MAN_EXECUTABLE help2man)
if(HELP2MAN_EXECUTABLE)
  set(volpaint-trainer_name "paint material on volume slices; a small network learns it live")
  set(volpaint-renderer_name "ray cast a volume through the trainer's newest network")
  set(volpaint-probe_name "connect to a volpaint trainer and print its scene and weights")
  # Sections help2man cannot make from --help (EXAMPLES), where a program has them.
  set(volpaint-trainer_include_file ${CMAKE_SOURCE_DIR}/packaging/volpaint-trainer.h2m)
  set(volpaint-trainer_include --include=${volpaint-trainer_include_file})
  set(man_pages "")
  foreach(program IN LISTS volpaint_programs)
    set(page ${CMAKE_BINARY_DIR}/man/${program}.1)
    add_custom_command(
      OUTPUT ${page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
      COMMAND ${HELP2MAN_EXECUTABLE} --no-info "--name=${${program}_name}"
              ${${program}_include} --section=1 --output=${page} $<TARGET_FILE:${program}>
      DEPENDS ${program} ${${program}_include_file}
      COMMENT "Man page of ${program} (help2man)"
      VERBATIM)
    list(APPEND man_pages ${page})
  endforeach()
  add_custom_target(volpaint_man_pages ALL DEPENDS ${man_pages})
  install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man pages (scripts/setup.sh installs it)")
endif()

# scripts/package.sh: a .deb whose dependencies are the Debian runtime packages of the libraries
# the three programs link (readelf -d NEEDED, then dpkg -S, on Debian 12), plus libgl1, which GLFW
# loads at run time (dlopen) for the windows' GLX contexts, and fonts-dejavu-core, whose
# DejaVu Sans the trainer's window draws its text with (read by path, so no NEEDED names it).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME volpaint)
set(CPACK_PACKAGE_VENDOR "the volpaint authors")
set(CPACK_PACKAGE_CONTACT "the volpaint authors")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "classify a 3-D volume by painting on its slices; live-trained network, ray-cast renderer")
set(CPACK_PACKAGE_DESCRIPTION
    "volpaint lets you paint material / not material on a few voxels of an MRI or CT slice; a \
small neural network learns what you meant while you paint, and a renderer on the same or another \
machine ray casts the volume through the newest network.")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libc6, libstdc++6, libgcc-s1, libglfw3, libopengl0, libgl1, libosmesa6, libegl1, libssl3, \
zlib1g, libxxhash0, libdeflate0, libstb0, libglib2.0-0, libgtk-3-0, libinsighttoolkit5.2, \
libgdcm3.0, libvtk9.1, fonts-dejavu-core")
# The bundled MRI head (Colin27) that the trainer opens when no --volume is given.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS mricron-data)
set(CPACK_OUTPUT_FILE_PREFIX ${CMAKE_BINARY_DIR}/package)
include(CPack)
