cmake_minimum_required(VERSION 3.25)
project(navfeat VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the simulator, SLAM and the network are all hot loops.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(NAVFEAT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(NAVFEAT_NATIVE "Build with -march=native" OFF)
option(NAVFEAT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra)
if(NAVFEAT_NATIVE)
  add_compile_options(-march=native)
endif()
if(NAVFEAT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(box2d REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)
if(NAVFEAT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
# SuiteSparse 5 on Debian ships no CMake config: find CHOLMOD by hand.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(navfeat_cholmod INTERFACE)
target_include_directories(navfeat_cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(navfeat_cholmod INTERFACE ${CHOLMOD_LIBRARY} ${SUITESPARSE_CONFIG_LIBRARY})

enable_testing()
include(GoogleTest)
include(cmake/NavfeatModule.cmake)

# Where tests find the shipped data and the third-party data beside the repo.
set(NAVFEAT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(NAVFEAT_SHARED_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared CACHE PATH "third-party data (maps, logs)")

# Dependencies point one way: common -> slam -> dataset -> train -> infer,
# common -> sim -> dataset (sim writes CARMEN logs with slam/log; it never runs the SLAM),
# and common -> nn -> train, infer (the engine knows nothing of datasets or maps).
add_subdirectory(common)
add_subdirectory(nn)
add_subdirectory(slam)
add_subdirectory(sim)
add_subdirectory(dataset)
add_subdirectory(train)
add_subdirectory(infer)
