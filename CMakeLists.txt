cmake_minimum_required(VERSION 3.22)
project(ltlmp VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Robot manipulation planning under linear temporal logic")

# Tests, benchmarks and apps only when ltlmp is the top-level project, so that
# add_subdirectory(ltlmp) from an embedding project builds the libraries alone.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(LTLMP_TOP_LEVEL ON)
else()
  set(LTLMP_TOP_LEVEL OFF)
endif()

option(LTLMP_BUILD_TESTS "Build ltlmp's Catch2 tests" ${LTLMP_TOP_LEVEL})
option(LTLMP_BUILD_BENCH "Build ltlmp's google-benchmark suites" ${LTLMP_TOP_LEVEL})
option(LTLMP_BUILD_APPS "Build the ltlmp command-line tool" ${LTLMP_TOP_LEVEL})
option(LTLMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LTLMP_BUILD_VIEWER "Build ltlmp::viewer (needs three.js: Debian's libjs-three)" ON)
option(LTLMP_TSAN "Build with ThreadSanitizer (the tsan preset: tests/concurrency only)" OFF)
option(LTLMP_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; the fuzz preset)" OFF)
option(LTLMP_WERROR "Treat warnings in ltlmp's own code as errors" ON)
# Unity batches for the tests, the CLI and the Python module (docs/building.md,
# "Build time"): their files share Catch2, CLI11, pybind11 and the libraries'
# headers, parsed once per batch instead of once per file. The libraries
# themselves are built file by file (their files are what users embed).
option(LTLMP_UNITY "Build tests, CLI and Python module in unity batches" ON)
set(LTLMP_UNITY_BATCH 8 CACHE STRING "Source files per unity translation unit")
# On by default; skipped with a message when pybind11 or the Python headers
# are missing (python/CMakeLists.txt), and in sanitizer builds (an ASan
# module needs libasan preloaded into the interpreter).
option(LTLMP_PYTHON "Build the Python module ltlmp (python/; Debian's pybind11-dev, python3-dev)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(LtlmpOptions)      # ltlmp_warnings / ltlmp_sanitizers interface targets
include(LtlmpLibrary)      # ltlmp_add_library()

# Every library's third-party dependency is found here, once (Debian 12
# packages; see scripts/setup-debian.sh and docs/building.md).
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(SQLite3 REQUIRED)   # ltlmp::sweep: Planner Arena's database

# Libraries, bottom up (no arrow points up): each directory defines one
# target ltlmp::NAME. A library directory that does not exist yet is skipped.
set(LTLMP_LIBRARIES ltl automaton search bgl scene abstraction product motion plan_file planner sceneinit sweep)
if(LTLMP_BUILD_VIEWER)
  list(APPEND LTLMP_LIBRARIES viewer)
endif()
# For working on a few modules alone: -DLTLMP_ONLY="ltl;automaton".
set(LTLMP_ONLY "" CACHE STRING "Build only these libraries (default: all)")
if(LTLMP_ONLY)
  set(LTLMP_LIBRARIES ${LTLMP_ONLY})
endif()
foreach(lib IN LISTS LTLMP_LIBRARIES)
  if(EXISTS ${PROJECT_SOURCE_DIR}/libs/${lib}/CMakeLists.txt)
    add_subdirectory(libs/${lib})
  endif()
endforeach()

if(LTLMP_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(LTLMP_PYTHON AND NOT LTLMP_ONLY)
  if(LTLMP_SANITIZE)
    message(STATUS "ltlmp: Python module skipped in the sanitizer build")
  else()
    if(LTLMP_BUILD_TESTS)
      enable_testing()
    endif()
    add_subdirectory(python)
  endif()
endif()

if(LTLMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(LTLMP_FUZZ)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_subdirectory(fuzz)
  else()
    message(STATUS "ltlmp: fuzz targets skipped: libFuzzer needs clang (the fuzz preset sets clang++), "
                   "not ${CMAKE_CXX_COMPILER_ID}")
  endif()
endif()

if(LTLMP_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Package config so that find_package(ltlmp) + ltlmp::NAME works from an
# installed tree.
install(EXPORT ltlmpTargets NAMESPACE ltlmp:: FILE ltlmpTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ltlmp)
configure_package_config_file(cmake/ltlmpConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ltlmpConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ltlmp)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ltlmpConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ltlmpConfig.cmake
              ${PROJECT_BINARY_DIR}/ltlmpConfigVersion.cmake
              cmake/LtlmpDependencies.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ltlmp)
