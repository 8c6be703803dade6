cmake_minimum_required(VERSION 3.25)
project(legik VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Prioritized floating-base inverse kinematics for legged robots")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LEGIK_BUILD_SIM "Build the MuJoCo simulation layer and the legik command" ON)
option(LEGIK_BUILD_TESTS "Build the tests" ON)
option(LEGIK_BUILD_BENCH "Build the benchmarks" ON)
option(LEGIK_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer (any report aborts)" OFF)
option(LEGIK_FUZZ "Also build the libFuzzer targets in fuzz/ (clang; implies LEGIK_SANITIZE)" OFF)

include(GNUInstallDirs)
add_compile_options(-Wall -Wextra)
if(LEGIK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LEGIK_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(LEGIK_SANITIZE ON)
endif()
if(LEGIK_SANITIZE)
  # -fno-sanitize-recover=all: a UBSan finding aborts like an ASan one, so a test or a fuzz run fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(LEGIK_FUZZ)
  # Coverage feedback for libFuzzer from the libraries too (the fuzz targets add the runtime).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# ---------------------------------------------------------------- legik::core (Eigen only)
file(GLOB_RECURSE LEGIK_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(legik_core ${LEGIK_CORE_SOURCES})
add_library(legik::core ALIAS legik_core)
set_target_properties(legik_core PROPERTIES EXPORT_NAME core OUTPUT_NAME legik_core)
target_include_directories(legik_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(legik_core PUBLIC Eigen3::Eigen)

# ---------------------------------------------------------------- legik::urdf (urdfdom)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB LEGIK_URDF_SOURCES CONFIGURE_DEPENDS src/urdf/*.cpp)
add_library(legik_urdf ${LEGIK_URDF_SOURCES})
add_library(legik::urdf ALIAS legik_urdf)
set_target_properties(legik_urdf PROPERTIES EXPORT_NAME urdf OUTPUT_NAME legik_urdf)
target_link_libraries(legik_urdf PUBLIC legik_core PRIVATE PkgConfig::URDFDOM nlohmann_json::nlohmann_json)

install(TARGETS legik_core legik_urdf EXPORT legikTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/legik DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY robots DESTINATION ${CMAKE_INSTALL_DATADIR}/legik)

# ---------------------------------------------------------------- legik::sim (MuJoCo) and the CLI
if(LEGIK_BUILD_SIM)
  find_package(mujoco REQUIRED)
  # Debian's mujocoConfig names /usr/include/libqhull_r/, which may not exist: keep only real dirs.
  get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_mj_keep)
  foreach(_d IN LISTS _mj_inc)
    if(EXISTS "${_d}")
      list(APPEND _mj_keep "${_d}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_keep}")
  find_package(CLI11 REQUIRED)

  file(GLOB LEGIK_SIM_SOURCES CONFIGURE_DEPENDS src/sim/*.cpp)
  add_library(legik_sim ${LEGIK_SIM_SOURCES})
  add_library(legik::sim ALIAS legik_sim)
  target_link_libraries(legik_sim PUBLIC legik_core legik_urdf mujoco::mujoco nlohmann_json::nlohmann_json)
  target_compile_definitions(legik_sim PRIVATE LEGIK_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  file(GLOB LEGIK_APP_SOURCES CONFIGURE_DEPENDS apps/*.cpp)
  add_executable(legik ${LEGIK_APP_SOURCES})
  target_link_libraries(legik PRIVATE legik_sim CLI11::CLI11)
  target_compile_definitions(legik PRIVATE
    LEGIK_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    LEGIK_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_walk.py")
endif()

# ---------------------------------------------------------------- package config
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/legikConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/legikConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/legik)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/legikConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(EXPORT legikTargets NAMESPACE legik:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/legik)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/legikConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/legikConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/legik)

if(LEGIK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LEGIK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(LEGIK_FUZZ)
  add_subdirectory(fuzz)
endif()
