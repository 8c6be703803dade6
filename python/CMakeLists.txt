# The `legik` Python package: legik/__init__.py plus the compiled legik._legik, laid out in
# <build>/python/legik so that PYTHONPATH=<build>/python imports it from the build tree, and
# installed to LEGIK_PYTHON_INSTALL_DIR (relative to the prefix) by `cmake --install`.
file(GLOB LEGIK_PYTHON_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(NOT LEGIK_BUILD_SIM)
  list(REMOVE_ITEM LEGIK_PYTHON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/sim_bindings.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/src/walk_fields.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/src/walk_arguments.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/src/study_bindings.cpp)
endif()
# NO_EXTRAS: no link-time optimization (it only slows the link of glue code) and no stripping.
pybind11_add_module(legik_python MODULE NO_EXTRAS ${LEGIK_PYTHON_SOURCES})
set(LEGIK_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "PYTHONPATH of the build tree's legik package")
set_target_properties(legik_python PROPERTIES OUTPUT_NAME _legik
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/legik)
target_link_libraries(legik_python PRIVATE legik_core legik_urdf)
if(LEGIK_BUILD_SIM)
  target_link_libraries(legik_python PRIVATE legik_sim)
  target_compile_definitions(legik_python PRIVATE LEGIK_PYTHON_WITH_SIM)
endif()
configure_file(legik/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/legik/__init__.py @ONLY)

# Where the interpreter looks for packages, relative to an installation prefix: Debian's
# interpreter uses lib/python3/dist-packages (its deb_system scheme), others their platlib
# (e.g. lib/python3.11/site-packages).
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
    "import sysconfig; s = 'deb_system' if 'deb_system' in sysconfig.get_scheme_names() else sysconfig.get_default_scheme(); print(sysconfig.get_path('platlib', s, vars={'platbase': '/P', 'base': '/P'})[3:])"
  OUTPUT_VARIABLE _legik_site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _legik_site_rc)
if(NOT _legik_site_rc EQUAL 0 OR _legik_site STREQUAL "")
  set(_legik_site ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
endif()
set(LEGIK_PYTHON_INSTALL_DIR ${_legik_site} CACHE STRING "Install directory of the legik Python package, relative to the prefix")
install(TARGETS legik_python LIBRARY DESTINATION ${LEGIK_PYTHON_INSTALL_DIR}/legik)
# legik.data_directory(): robots/ and scripts/ relative to the installed package, else the source tree.
file(RELATIVE_PATH _legik_data_from_package /${LEGIK_PYTHON_INSTALL_DIR}/legik /${LEGIK_INSTALL_DATA_DIR})
target_compile_definitions(legik_python PRIVATE LEGIK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                LEGIK_DATA_DIR_FROM_PACKAGE="${_legik_data_from_package}")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/legik/__init__.py DESTINATION ${LEGIK_PYTHON_INSTALL_DIR}/legik)

execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _legik_numpy OUTPUT_QUIET ERROR_QUIET)
if(NOT _legik_numpy EQUAL 0)
  message(WARNING "${Python_EXECUTABLE} has no numpy: the legik module will build but needs numpy to run "
                  "(Debian: apt-get install python3-numpy)")
endif()
