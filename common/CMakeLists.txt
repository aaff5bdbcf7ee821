# common/ in rooms, bottom up; each room is one library that names the rooms it stands on.
volpaint_folder_library(volpaint_base common/base)
target_link_libraries(volpaint_base PUBLIC nlohmann_json::nlohmann_json)

volpaint_folder_library(volpaint_volume common/volume)
target_link_libraries(volpaint_volume PUBLIC volpaint_base PRIVATE ZLIB::ZLIB PkgConfig::XXHASH)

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
