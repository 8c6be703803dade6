# Decides LEGIK_BUILD_PYTHON: ON by default when pybind11 and a Python with its development
# headers are found. The interpreter is Python_EXECUTABLE if given (-DPython_EXECUTABLE=...),
# else Debian's /usr/bin/python3, which has Debian's numpy and pytest (a `python3` earlier on
# PATH, e.g. pyenv's, may lack them).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the legik module is built for")
endif()
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python_FOUND AND pybind11_FOUND)
  set(_legik_python_default ON)
else()
  set(_legik_python_default OFF)
endif()
option(LEGIK_BUILD_PYTHON "Build the legik Python module (pybind11)" ${_legik_python_default})
if(LEGIK_BUILD_PYTHON)
  if(NOT Python_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "LEGIK_BUILD_PYTHON needs pybind11 and Python development headers "
                        "(Debian: apt-get install pybind11-dev python3-dev; or -DPython_EXECUTABLE=...)")
  endif()
  message(STATUS "legik Python module for ${Python_EXECUTABLE} (Python ${Python_VERSION}, pybind11 ${pybind11_VERSION})")
elseif(NOT _legik_python_default)
  message(STATUS "legik Python module: off (pybind11 or Python development headers not found)")
endif()
