# Optional parts built on the core library: each subfolder with a CMakeLists.txt is one module.
file(GLOB BODYFIT_MODULES LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(module ${BODYFIT_MODULES})
  if(IS_DIRECTORY ${module} AND EXISTS ${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
