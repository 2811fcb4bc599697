cmake_minimum_required(VERSION 3.25)
project(gda VERSION 0.1.0 LANGUAGES CXX)

# Options default on when gda is the top-level project (as llama.cpp and Beast do).
set(GDA_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(GDA_BUILD_TESTS "Build the test binaries" ${GDA_TOP_LEVEL})
option(GDA_BUILD_BENCH "Build the benchmark binaries" ${GDA_TOP_LEVEL})
option(GDA_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(GDA_FUZZ "Build libFuzzer targets (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(GDA_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # Every library the fuzzers link is instrumented for coverage and checked
  # by the address and undefined-behaviour sanitizers, not only the harnesses.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GDA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(OpenCVParts REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Beast and Asio are header-only
find_package(SQLite3 REQUIRED)

# Every target sees the repository root, so includes read "agent/world/world.h".
include_directories(${PROJECT_SOURCE_DIR})
# Where the built-in world lives; binaries fall back to it when --data-dir is not given.
add_compile_definitions(GDA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_subdirectory(agent)
add_subdirectory(server)

if(GDA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(GDA_FUZZ)
  add_subdirectory(fuzz)  # libFuzzer targets: -DGDA_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
endif()
if(GDA_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()
