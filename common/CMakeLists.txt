volpaint_folder_library(volpaint_common common)
target_link_libraries(volpaint_common PUBLIC ZLIB::ZLIB nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE PkgConfig::XXHASH)
