cmake_minimum_required(VERSION 3.20)
project(mmgkit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The static libraries are linked into the Python extension module (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MMGKIT_BUILD_TESTS "Build the GoogleTest suites and benchmarks" ON)
option(MMGKIT_BUILD_BENCHMARKS "Build tests/bench (with MMGKIT_BUILD_TESTS)" ON)
option(MMGKIT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(MMGKIT_BUILD_PYTHON "Build the Python package mmgkit (pybind11; see docs/python.md)" ON)
option(MMGKIT_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; see docs/fuzzing.md)" OFF)

if(MMGKIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MMGKIT_FUZZ needs clang++ (libFuzzer): configure with CXX=clang++")
  endif()
  # Every target of ours gets the coverage hooks and the sanitizers, so that the fuzzer sees
  # and checks the library code it drives; a sanitizer report stops the run at once.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.71 REQUIRED COMPONENTS program_options)

# Warnings for our own targets only (not for third-party headers).
add_library(mmgkit_warnings INTERFACE)
target_compile_options(mmgkit_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${MMGKIT_WARNINGS_AS_ERRORS}>:-Werror>)

# One library per folder: mmgkit_NAME with alias mmgkit::NAME, headers in NAME/include,
# installed and exported. Dependencies are added with target_link_libraries by the folder.
function(mmgkit_add_library name)
  add_library(mmgkit_${name} ${ARGN})
  add_library(mmgkit::${name} ALIAS mmgkit_${name})
  set_target_properties(mmgkit_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(mmgkit_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(mmgkit_${name} PRIVATE $<BUILD_INTERFACE:mmgkit_warnings>)
  # identify (Ceres) is a package component of its own, so that find_package(mmgkit) needs
  # Ceres only when that component is asked for.
  set(export mmgkitTargets)
  if(name STREQUAL "identify")
    set(export mmgkitIdentifyTargets)
  endif()
  install(TARGETS mmgkit_${name} EXPORT ${export})
  install(DIRECTORY include/ DESTINATION include)
endfunction()

add_subdirectory(simulate)
add_subdirectory(database)
add_subdirectory(estimators)
add_subdirectory(identify)
add_subdirectory(apps)
if(MMGKIT_BUILD_PYTHON)
  add_subdirectory(python)  # skips itself, with a message, without pybind11 or Python 3 headers
endif()

if(MMGKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MMGKIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Exported package: find_package(mmgkit) gives mmgkit::simulate, ::database, ...
include(CMakePackageConfigHelpers)
install(EXPORT mmgkitTargets NAMESPACE mmgkit:: DESTINATION lib/cmake/mmgkit)
install(EXPORT mmgkitIdentifyTargets NAMESPACE mmgkit:: DESTINATION lib/cmake/mmgkit)
configure_package_config_file(cmake/mmgkitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mmgkitConfig.cmake INSTALL_DESTINATION lib/cmake/mmgkit)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mmgkitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mmgkitConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/mmgkitConfigVersion.cmake DESTINATION lib/cmake/mmgkit)
install(DIRECTORY data/ DESTINATION share/mmgkit)
