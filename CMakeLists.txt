cmake_minimum_required(VERSION 3.24)
project(northfinder VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Operator software of a rate-biased ring-laser-gyro north finder")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Executables land in build/bin, libraries beside them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(NF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(NF_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(NF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
# PROJ (libproj-dev, proj-data): the map grids of geodesy/.
find_package(PROJ 9.1 REQUIRED CONFIG)
# Qt is found from the start; core/ never links it (the layering rule).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts SerialPort Positioning Sql Test LinguistTools)
# Qt SerialBus (qt6-serialbus-dev): the Modbus RTU turntable driver and its simulated drive.
find_package(Qt6 6.4 REQUIRED COMPONENTS SerialBus)
# AUTOMOC and AUTOUIC on every target, and GNUInstallDirs.
qt_standard_project_setup()

add_subdirectory(core)
add_subdirectory(geodesy)
add_subdirectory(survey)
add_subdirectory(devices)
add_subdirectory(app)
add_subdirectory(ui)
add_subdirectory(resources)
add_subdirectory(apps)
add_subdirectory(tools)
add_subdirectory(translations)

# Installation and the .deb (cmake/install.cmake, cmake/packaging.cmake).
include(cmake/install.cmake)
include(cmake/packaging.cmake)

if(NF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
