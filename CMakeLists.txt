cmake_minimum_required(VERSION 3.22)
project(eros VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EROS_DOUBLE_PRECISION "Link Bullet's float64 build (BT_USE_DOUBLE_PRECISION)" ON)
option(EROS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EROS_BUILD_TESTS "Build the Catch2 tests" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(EROS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Debian's BulletConfig.cmake holds relative include paths; pkg-config works.
find_package(PkgConfig REQUIRED)
if(EROS_DOUBLE_PRECISION)
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
else()
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
endif()
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)  # urdfdom's own XML parser, used to name URDF errors
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(cxxopts REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(engine)
add_subdirectory(robot_model)
add_subdirectory(evaluator)
add_subdirectory(cli)

if(EROS_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
