# A 2-D program built against the installed package (the install test's check of bodyfit::bodyfit2d).
cmake_minimum_required(VERSION 3.18)
project(two_d_case LANGUAGES CXX)
find_package(bodyfit 0.1 REQUIRED)
add_executable(two_d_case two_d_case.cpp)
target_link_libraries(two_d_case PRIVATE bodyfit::bodyfit2d)
