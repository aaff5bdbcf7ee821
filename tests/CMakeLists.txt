find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(volpaint_tests ${test_sources})
target_include_directories(volpaint_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(volpaint_tests PRIVATE volpaint_renderer volpaint_trainer volpaint_protocol
                      volpaint_common GTest::gtest_main PkgConfig::TIFF ZLIB::ZLIB)
# Tests find shared data (the bench stroke files) and write scratch files relative to these.
target_compile_definitions(volpaint_tests PRIVATE
  VOLPAINT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" VOLPAINT_SCRATCH_DIR="${CMAKE_BINARY_DIR}/scratch"
  VOLPAINT_TRAINER_BIN="$<TARGET_FILE:volpaint-trainer>"
  VOLPAINT_BIN_DIR="$<TARGET_FILE_DIR:volpaint-renderer>")
# The headless and lying-server tests run these binaries for their exit codes.
add_dependencies(volpaint_tests volpaint-trainer volpaint-renderer volpaint-probe)
gtest_discover_tests(volpaint_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
add_subdirectory(bench)
