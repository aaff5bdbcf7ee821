# libFuzzer targets, built only with clang and -DVOLPAINT_FUZZ=ON (scripts/fuzz.sh does it):
# tests/fuzz/NAME_fuzz.cpp -> build-fuzz/bin/volpaint-fuzz-NAME.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src IN LISTS fuzz_sources)
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${stem})
  add_executable(volpaint-fuzz-${name} ${src})
  target_link_libraries(volpaint-fuzz-${name} PRIVATE volpaint_protocol volpaint_common)
  target_link_options(volpaint-fuzz-${name} PRIVATE -fsanitize=fuzzer)
endforeach()
