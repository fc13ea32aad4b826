# The Python module `bodyfit` (pybind11): generate() and read(), numpy arrays in and out; see
# README.md here. Built into this folder of the build tree, installed under
# BODYFIT_PYTHON_INSTALL_DIR.
option(BODYFIT_BUILD_PYTHON "Build the Python module (needs python3-dev, python3-pybind11, python3-numpy)" ON)
if(NOT BODYFIT_BUILD_PYTHON)
  return()
endif()

# Debian's interpreter, which has the packages' numpy and pytest, rather than whichever python3
# comes first in PATH (a pyenv or virtual environment may lack them).
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built and tested for")
endif()
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(bodyfit_python MODULE bodyfit_module.cpp particle_csv_reader.cpp)
target_link_libraries(bodyfit_python PRIVATE bodyfit_generator)
target_compile_options(bodyfit_python PRIVATE -Wall -Wextra)
set_target_properties(bodyfit_python PROPERTIES OUTPUT_NAME bodyfit
                                                LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Debian's python3 looks in lib/python3.X/dist-packages under both /usr/local (the default prefix)
# and /usr; lib/python3/dist-packages only under /usr.
if(DEFINED PYTHON_VERSION_MAJOR)
  set(bodyfit_python_version ${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR})
else() # pybind11 in FindPython mode
  set(bodyfit_python_version ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR})
endif()
set(BODYFIT_PYTHON_INSTALL_DIR lib/python${bodyfit_python_version}/dist-packages CACHE PATH
    "Where `cmake --install` puts the Python module, relative to the prefix")
install(TARGETS bodyfit_python LIBRARY DESTINATION ${BODYFIT_PYTHON_INSTALL_DIR})

if(BODYFIT_BUILD_TESTS)
  # pytest on the built module; the CLI-comparison tests run the built command on the same mesh.
  add_test(NAME python_module
           COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_module PROPERTIES
    LABELS "python" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};BODYFIT_CLI=$<TARGET_FILE:bodyfit_cli>;BODYFIT_ASSETS=${CMAKE_SOURCE_DIR}/assets;PYTHONDONTWRITEBYTECODE=1")
endif()
