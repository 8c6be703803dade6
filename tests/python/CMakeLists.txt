# The Python module's tests: pytest under the interpreter the module was built for, one ctest per
# file. run_pytest.py reports "skipped" (exit 77) with the reason when pytest or numpy is missing.
add_executable(legik_kinematics_reference kinematics_reference.cpp)
target_link_libraries(legik_kinematics_reference PRIVATE legik::core legik::urdf nlohmann_json::nlohmann_json)

set(_env "PYTHONPATH=${LEGIK_PYTHON_BUILD_DIR}"
         "LEGIK_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
         "LEGIK_KINEMATICS_REFERENCE=$<TARGET_FILE:legik_kinematics_reference>")
if(LEGIK_BUILD_SIM)
  list(APPEND _env "LEGIK_CLI=$<TARGET_FILE:legik>")
endif()
file(GLOB _legik_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_file IN LISTS _legik_python_tests)
  get_filename_component(_name ${_file} NAME_WE)
  string(REGEX REPLACE "^test_" "" _name ${_name})
  add_test(NAME python.${_name}
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py ${_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${_name} PROPERTIES ENVIRONMENT "${_env}" SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()

# The module imports from an installation prefix (not the build tree) and the quick start runs there.
if(LEGIK_BUILD_SIM)
  add_test(NAME python.install
           COMMAND ${CMAKE_COMMAND}
             -DLEGIK_BUILD_DIR=${PROJECT_BINARY_DIR}
             -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
             -DPYTHON=${Python_EXECUTABLE}
             -DPYTHON_DIR=${LEGIK_PYTHON_INSTALL_DIR}
             -DQUICK_START=${CMAKE_CURRENT_SOURCE_DIR}/quick_start.py
             -DINSTALLED_IMPORT=${CMAKE_CURRENT_SOURCE_DIR}/installed_import.py
             -P ${CMAKE_CURRENT_SOURCE_DIR}/check_python_install.cmake)
  set_tests_properties(python.install PROPERTIES TIMEOUT 600)
endif()
