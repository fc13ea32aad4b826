# Installation: `cmake --install BUILD --prefix PREFIX` puts the libraries, their headers, the
# bodyfit command, the assets and a CMake package there, so that a program outside this
# repository builds with find_package(bodyfit) and links bodyfit::bodyfit3d or bodyfit::bodyfit2d.
include(CMakePackageConfigHelpers)

set(BODYFIT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/bodyfit)
set(BODYFIT_INSTALL_ASSETSDIR ${CMAKE_INSTALL_DATADIR}/bodyfit/assets)

install(TARGETS bodyfit3d bodyfit2d EXPORT bodyfitTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(folder shared for_3D_build for_2D_build)
  install(DIRECTORY src/${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bodyfit/${folder}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(TARGETS bodyfit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT bodyfitTargets NAMESPACE bodyfit:: DESTINATION ${BODYFIT_INSTALL_CMAKEDIR})

# The assets the project ships (found at run time by assetPath(): see asset_path.h).
file(GLOB BODYFIT_ASSET_FILES CONFIGURE_DEPENDS assets/*.stl)
install(FILES ${BODYFIT_ASSET_FILES} assets/README.md DESTINATION ${BODYFIT_INSTALL_ASSETSDIR})

configure_package_config_file(cmake/bodyfitConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/bodyfitConfig.cmake
                              INSTALL_DESTINATION ${BODYFIT_INSTALL_CMAKEDIR}
                              PATH_VARS BODYFIT_INSTALL_ASSETSDIR)
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/bodyfitConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/bodyfitConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/bodyfitConfigVersion.cmake
        DESTINATION ${BODYFIT_INSTALL_CMAKEDIR})
