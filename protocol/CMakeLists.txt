volpaint_folder_library(volpaint_protocol protocol)
target_include_directories(volpaint_protocol PUBLIC ${ASIO_INCLUDE_DIR})
target_compile_definitions(volpaint_protocol PUBLIC ASIO_STANDALONE ASIO_NO_DEPRECATED)
target_link_libraries(volpaint_protocol PUBLIC volpaint_common OpenSSL::SSL OpenSSL::Crypto
                      PRIVATE PkgConfig::DEFLATE)
add_subdirectory(probe)
