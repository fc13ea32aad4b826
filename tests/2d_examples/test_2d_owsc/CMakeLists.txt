add_executable(test_2d_owsc owsc_2d.cpp)
target_link_libraries(test_2d_owsc PRIVATE bodyfit2d)
