# common/ in rooms, bottom up; each room is one library that names the rooms it stands on.
volpaint_folder_library(volpaint_base common/base)
target_link_libraries(volpaint_base PUBLIC nlohmann_json::nlohmann_json)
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
                      PkgConfig::DEFLATE)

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

# Everything above, for the programs and tests that use common/ as a whole.
add_library(volpaint_common INTERFACE)
target_link_libraries(volpaint_common INTERFACE volpaint_session volpaint_classify)
