cmake_minimum_required(VERSION 3.25)
project(spinfin VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPINFIN_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(SPINFIN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer (+ float-cast-overflow)" OFF)
option(SPINFIN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPINFIN_MPI "Build the MPI plugin: `mpirun -n R spinfin study ...` (needs Open MPI; docs/studies.md)" OFF)
option(SPINFIN_BUILD_BENCH "Build the spinfin_bench Google Benchmark executable" ON)
option(SPINFIN_PYTHON "Build the Python module spinfin into build/python when pybind11 and Python 3 are found (tools/python/)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(NLopt REQUIRED)
find_package(CLI11 QUIET)
find_package(Boost 1.74 REQUIRED)

# Warnings and sanitizers are attached to every spinfin target through this interface target.
add_library(spinfin_options INTERFACE)
target_compile_options(spinfin_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(SPINFIN_WERROR)
  target_compile_options(spinfin_options INTERFACE -Werror)
endif()
if(SPINFIN_SANITIZE)
  # float-cast-overflow (a double too large for the integer it is cast to) is not part of GCC's
  # `undefined` group; it is what a grid count like 2:1e6:1e-6 used to hit.
  set(SPINFIN_SANITIZERS address,undefined,float-cast-overflow)
  target_compile_options(spinfin_options INTERFACE -fsanitize=${SPINFIN_SANITIZERS} -fno-omit-frame-pointer
                         -fno-sanitize-recover=all)
  target_link_options(spinfin_options INTERFACE -fsanitize=${SPINFIN_SANITIZERS})
endif()
target_include_directories(spinfin_options INTERFACE ${PROJECT_SOURCE_DIR})

configure_file(engine/core/version.hpp.in ${PROJECT_BINARY_DIR}/generated/spinfin/version.hpp @ONLY)
target_include_directories(spinfin_options INTERFACE ${PROJECT_BINARY_DIR}/generated)

# The Python module (tools/python/): not under the sanitizers, an ASan library cannot load into a
# plain python. Its libraries must be position-independent to link into the extension.
set(SPINFIN_PYTHON_MODULE OFF)
if(SPINFIN_PYTHON AND NOT SPINFIN_SANITIZE)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)  # the system Python (numpy, pandas, matplotlib), not a user's pyenv
  endif()
  find_package(Python3 QUIET COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    set(SPINFIN_PYTHON_MODULE ON)
  endif()
endif()

add_subdirectory(engine)
add_subdirectory(studies)
add_subdirectory(tools)
if(SPINFIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
