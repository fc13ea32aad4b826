cmake_minimum_required(VERSION 3.18)
project(bodyfit VERSION 0.1.0 LANGUAGES C CXX) # C: FindHDF5 probes with a C compiler

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# No errno from sqrt and the like: nothing reads it, and keeping it forces a library call path
# into every neighbour loop, which then holds its sums in memory instead of registers.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -fno-math-errno")

option(BODYFIT_BUILD_TESTS "Build the unit tests and case regression tests" ON)
option(BODYFIT_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(BODYFIT_SANITIZE "Build with clang's sanitizers and libFuzzer instrumentation (cmake/sanitize.cmake)" OFF)
include(cmake/sanitize.cmake)

find_package(Simbody REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(HDF5 REQUIRED COMPONENTS C) # H5Part particle files
if(HDF5_C_LIBRARY_hdf5)
  set(BODYFIT_HDF5_LIBRARY ${HDF5_C_LIBRARY_hdf5})
else()
  set(BODYFIT_HDF5_LIBRARY ${HDF5_C_LIBRARIES})
endif()
include(GNUInstallDirs)

# Position-independent code, so that the Python module (a shared object) can link the libraries;
# without interposition, so that the compiler still inlines the libraries' own functions.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

# Two libraries from one source: src/shared is written for a dimension-generic vector type, and
# each library specialises it by the directory of dimension specifics that comes first on its
# include path (headers are included by bare name; every folder is on the include path).
file(GLOB_RECURSE BODYFIT_SHARED_SOURCES CONFIGURE_DEPENDS src/shared/*.cpp)
file(GLOB BODYFIT_SHARED_INCLUDE_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/shared/*)
list(FILTER BODYFIT_SHARED_INCLUDE_DIRS EXCLUDE REGEX "\\.[a-z]+$")

# bodyfit_add_library(TARGET DIRECTORY): src/shared and src/DIRECTORY, DIRECTORY's headers first.
# Installed, the headers keep their folders under include/bodyfit/{shared,DIRECTORY}, and the
# exported target lists those folders in the same order.
function(bodyfit_add_library target directory)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS src/${directory}/*.cpp)
  file(GLOB include_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${directory}/*)
  list(FILTER include_dirs EXCLUDE REGEX "\\.[a-z]+$")
  add_library(${target} ${BODYFIT_SHARED_SOURCES} ${sources})
  foreach(dir ${include_dirs} ${CMAKE_CURRENT_SOURCE_DIR}/src/shared ${BODYFIT_SHARED_INCLUDE_DIRS})
    file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR}/src ${dir})
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${dir}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bodyfit/${relative}>)
  endforeach()
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PUBLIC Eigen3::Eigen TBB::tbb Boost::program_options)
  # Simbody: mesh reading in 3-D, multibody dynamics of moving solids in both dimensions.
  target_link_libraries(${target} PRIVATE SimTKsimbody SimTKmath SimTKcommon)
  target_include_directories(${target} SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
  # HDF5 by its library file, so that a program linking the installed package needs no
  # FindHDF5 (which wants a C compiler) of its own.
  target_link_libraries(${target} PRIVATE ${BODYFIT_HDF5_LIBRARY})
  target_include_directories(${target} SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${target})
endfunction()

bodyfit_add_library(bodyfit3d for_3D_build)
add_library(bodyfit ALIAS bodyfit3d) # the 3-D library under its old name
bodyfit_add_library(bodyfit2d for_2D_build)
target_link_libraries(bodyfit2d PUBLIC Boost::headers) # Boost.Geometry, for polygons

# The library finds assets at run time (asset_path.h); the repository's own programs link this to
# read the source tree's assets/.
add_library(bodyfit_repository_assets INTERFACE)
target_sources(bodyfit_repository_assets INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/assets/repository_assets.cpp)
target_compile_definitions(bodyfit_repository_assets INTERFACE
  BODYFIT_REPOSITORY_ASSETS="${CMAKE_CURRENT_SOURCE_DIR}/assets")

enable_testing() # before assets/generators, which adds a ctest
add_subdirectory(assets/generators)
add_subdirectory(modules)
include(cmake/install.cmake)

if(BODYFIT_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(tests/fuzz) # the parsers' fuzz targets and their regression inputs
endif()
if(BODYFIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
