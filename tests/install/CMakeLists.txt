# Installs legik into a scratch prefix and builds a tiny outside project against it with
# find_package(legik): proves the installed package config, headers and libraries work.
add_test(NAME install.find_package_consumer
         COMMAND ${CMAKE_COMMAND}
           -DLEGIK_BUILD_DIR=${PROJECT_BINARY_DIR}
           -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
           -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
           -DLITTLEDOG_URDF=${PROJECT_SOURCE_DIR}/robots/littledog/littledog.urdf
           -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600 LABELS install)
