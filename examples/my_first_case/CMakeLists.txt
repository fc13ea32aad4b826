# A case program of your own, built against an installed bodyfit:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/bodyfit/is/installed
#   cmake --build build
#   ./build/my_first_case --mesh part.stl --dx 0.5
cmake_minimum_required(VERSION 3.18)
project(my_first_case LANGUAGES CXX)

find_package(bodyfit 0.1 REQUIRED)

add_executable(my_first_case my_first_case.cpp)
target_link_libraries(my_first_case PRIVATE bodyfit::bodyfit3d)
