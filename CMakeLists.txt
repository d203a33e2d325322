cmake_minimum_required(VERSION 3.16)
project(cstab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CSTAB_BUILD_TESTS "Build the Catch2 test suite" ON)
option(CSTAB_BUILD_BENCH "Build the benchmarks (Google Benchmark)" ON)
option(CSTAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# include(CTest) must come before find_package(CGAL): CGAL caches BUILD_TESTING=OFF.
include(CTest)

if(CSTAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Eigen after CGAL would lose its target: find it first, in config mode.
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)  # the C library (nlopt.hpp wraps it); never also nlopt_cxx
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # Debian ships no CMake config for Ipopt
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(lib)
add_subdirectory(apps)
if(CSTAB_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(CSTAB_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ skipped")
  endif()
endif()
