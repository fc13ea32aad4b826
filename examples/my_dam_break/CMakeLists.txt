# A fluid case of your own, built against an installed bodyfit (docs/fluid_case.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/bodyfit/is/installed
#   cmake --build build
#   ./build/my_dam_break --resolution 40
cmake_minimum_required(VERSION 3.18)
project(my_dam_break LANGUAGES CXX)

find_package(bodyfit 0.1 REQUIRED)

add_executable(my_dam_break my_dam_break.cpp)
target_link_libraries(my_dam_break PRIVATE bodyfit::bodyfit2d)
