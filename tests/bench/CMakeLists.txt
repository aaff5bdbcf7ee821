# One executable per *_bench.cpp: tests/bench/NAME_bench.cpp -> build/bin/volpaint-bench-NAME.
# Each is driven by scripts/bench_NAME.sh, which prints its headline lines `figure NAME VALUE UNIT`.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${stem})
  string(REPLACE "_" "-" name ${name})
  add_executable(volpaint-bench-${name} ${src})
  target_link_libraries(volpaint-bench-${name} PRIVATE volpaint_renderer volpaint_trainer
                        volpaint_protocol volpaint_common benchmark::benchmark)
  target_compile_definitions(volpaint-bench-${name} PRIVATE VOLPAINT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
