# common/ in rooms, bottom up; each room is one library that names the rooms it stands on.
volpaint_folder_library(volpaint_base common/base)
target_link_libraries(volpaint_base PUBLIC nlohmann_json::nlohmann_json CLI11::CLI11)
# version.cpp's header, regenerated at every build (the git revision moves without a configure).
set(version_header ${CMAKE_BINARY_DIR}/generated/volpaint_version.h)
add_custom_target(volpaint_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${version_header}
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${version_header}
  COMMENT "Version header (project version, git revision)"
  VERBATIM)
add_dependencies(volpaint_base volpaint_version_header)
target_include_directories(volpaint_base PRIVATE ${CMAKE_BINARY_DIR}/generated)

volpaint_folder_library(volpaint_volume common/volume)
target_link_libraries(volpaint_volume PUBLIC volpaint_base PRIVATE ZLIB::ZLIB PkgConfig::XXHASH
                      PkgConfig::DEFLATE PkgConfig::TIFF)
# ITK's image I/O (DICOM through GDCM, NRRD, MetaImage, Analyze, TIFF) for common/volume/
# itk_reader.cpp alone: its headers are found through that one file's flags, as system headers
# (their warnings are not ours), so no other file's compile line, nor its build time, changes.
# Debian's ITK headers accept GCC only; a clang build (the libFuzzer targets, which cover what the
# project parses itself) gets the adapter's refusal instead of ITK.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  find_package(ITK 5 REQUIRED COMPONENTS ITKIOImageBase ITKIOGDCM ITKIONRRD ITKIOMeta ITKIONIFTI
               ITKIOTIFF)
  find_package(GDCM REQUIRED)  # the adapter asks GDCM itself whether a file's pixels are compressed
  # /usr/include is the compiler's own: as -isystem it would break <cstdlib>'s #include_next.
  set(itk_flags -DVOLPAINT_WITH_ITK=1)
  foreach(dir IN LISTS ITK_INCLUDE_DIRS GDCM_INCLUDE_DIRS)
    if(NOT dir STREQUAL "/usr/include")
      list(APPEND itk_flags -isystem ${dir})
    endif()
  endforeach()
  set_source_files_properties(${CMAKE_SOURCE_DIR}/common/volume/itk_reader.cpp
                              PROPERTIES COMPILE_OPTIONS "${itk_flags}")
  # LINK_ONLY: ITK's targets carry include paths that would otherwise reach every file here.
  foreach(lib IN LISTS ITK_LIBRARIES ITKGDCM_LIBRARIES)
    target_link_libraries(volpaint_volume PRIVATE $<LINK_ONLY:${lib}>)
  endforeach()
endif()

# HDF5 (Debian's serial build) for common/volume/hdf5_file.cpp alone, the one file that includes
# hdf5.h: its include path reaches only that file's flags (as a system header), its library is
# linked only, so no other file's compile line changes.
pkg_check_modules(HDF5 REQUIRED hdf5-serial)
set(hdf5_flags)
foreach(dir IN LISTS HDF5_INCLUDE_DIRS)
  list(APPEND hdf5_flags -isystem ${dir})
endforeach()
set_source_files_properties(${CMAKE_SOURCE_DIR}/common/volume/hdf5_file.cpp
                            PROPERTIES COMPILE_OPTIONS "${hdf5_flags}")
target_link_libraries(volpaint_volume PRIVATE ${HDF5_LINK_LIBRARIES})

volpaint_folder_library(volpaint_features common/features)
target_link_libraries(volpaint_features PUBLIC volpaint_volume)

volpaint_folder_library(volpaint_learning common/learning)
target_link_libraries(volpaint_learning PUBLIC volpaint_features)

volpaint_folder_library(volpaint_classify common/classify)
target_link_libraries(volpaint_classify PUBLIC volpaint_learning Threads::Threads)

volpaint_folder_library(volpaint_paint common/paint)
target_link_libraries(volpaint_paint PUBLIC volpaint_learning)

volpaint_folder_library(volpaint_session common/session)
target_link_libraries(volpaint_session PUBLIC volpaint_paint volpaint_learning)

# Surface meshes through VTK's filters (flying edges, windowed-sinc smoothing, STL and OBJ
# writers) for common/mesh/surface_mesh.cpp alone, the room's one file: VTK's targets are linked
# to this library only, so their include paths reach no other file.
volpaint_folder_library(volpaint_mesh common/mesh)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonTransforms FiltersCore
             FiltersGeneral IOGeometry)
target_link_libraries(volpaint_mesh PUBLIC volpaint_volume PRIVATE ${VTK_LIBRARIES})

# Everything above, for the programs and tests that use common/ as a whole.
add_library(volpaint_common INTERFACE)
target_link_libraries(volpaint_common INTERFACE volpaint_session volpaint_classify volpaint_mesh)
