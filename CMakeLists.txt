cmake_minimum_required(VERSION 3.20)
project(salto VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(SALTO_BUILD_TESTS "Build the tests" ON)
option(SALTO_BUILD_BENCH "Build the benchmarks" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra)

# The shape terms of a move are evaluated for many stage times at once in loops the compiler
# vectorises: with this processor's vector width (AVX2 where there is one) a dive takes about a
# sixth less time (docs/performance.md). Everything of the project is compiled alike, so that
# Eigen's alignment agrees across the library, the fronts and the tests. Products are never fused
# into multiply-adds, so that results do not depend on whether the processor has FMA.
option(SALTO_NATIVE "Compile for this machine's processor (-march=native); OFF for any x86-64" ON)
if(SALTO_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-ffp-contract=off)

# the library: core (no I/O) plus the io/ layer the fronts share
# every .cpp under src/ belongs to the library: the folder tree is the architecture
file(GLOB_RECURSE SALTO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(salto ${SALTO_SOURCES})
add_library(salto::salto ALIAS salto)
target_include_directories(salto
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(salto PUBLIC Eigen3::Eigen Threads::Threads PRIVATE Boost::headers yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
set_target_properties(salto PROPERTIES POSITION_INDEPENDENT_CODE ON)


add_subdirectory(web)  # the 3D view's assets (salto simulate --html), linked into salto_app
# the command line as a library (apps/app.hpp: BuildApp, RunApp), every apps/*.cpp but main():
# the salto command and the command-line fuzzer (fuzz/) link the same parser
file(GLOB SALTO_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
list(REMOVE_ITEM SALTO_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/apps/main.cpp)
add_library(salto_app STATIC ${SALTO_APP_SOURCES})
target_include_directories(salto_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps)
target_link_libraries(salto_app PUBLIC salto::salto CLI11::CLI11
                      PRIVATE salto_viewer nlohmann_json::nlohmann_json fmt::fmt)
add_executable(salto_cli apps/main.cpp)
set_target_properties(salto_cli PROPERTIES OUTPUT_NAME salto RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/apps)
target_link_libraries(salto_cli PRIVATE salto_app)

install(TARGETS salto_cli RUNTIME DESTINATION bin)

if(SALTO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SALTO_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(salto_bench bench/simulate_bench.cpp)
  set_target_properties(salto_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  target_link_libraries(salto_bench PRIVATE salto::salto benchmark::benchmark)
  target_compile_definitions(salto_bench PRIVATE SALTO_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

  # salto against Simbody at equal final accuracy: the cross-engine tests' model builder
  # (tests/simbody/, every .cpp there but the tests), compiled into the benchmark
  find_package(Simbody QUIET)
  if(Simbody_FOUND)
    file(GLOB SALTO_SIMBODY_MODEL CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/simbody/*.cpp)
    list(FILTER SALTO_SIMBODY_MODEL EXCLUDE REGEX "_test\\.cpp$")
    add_executable(salto_simbody_bench bench/simbody_bench.cpp ${SALTO_SIMBODY_MODEL})
    set_target_properties(salto_simbody_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
    target_include_directories(salto_simbody_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests ${Simbody_INCLUDE_DIR})
    target_link_libraries(salto_simbody_bench PRIVATE salto::salto nlohmann_json::nlohmann_json ${Simbody_LIBRARIES})
    target_compile_definitions(salto_simbody_bench PRIVATE SALTO_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  else()
    message(WARNING "Simbody not found: bench/simbody_bench.cpp is not built")
  endif()
endif()

option(SALTO_BUILD_PYTHON "Build the Python module (Debian's pybind11 and /usr/bin/python3)" ON)
if(SALTO_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# libFuzzer targets, clang only (fuzz/CMakeLists.txt, docs/robustness.md)
if(SALTO_FUZZ)
  add_subdirectory(fuzz)
endif()
