add_executable(volpaint-probe main.cpp)
target_link_libraries(volpaint-probe PRIVATE volpaint_protocol)
