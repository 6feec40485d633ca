# The command line (thin main + one file per subcommand) and the benchmark executable. The
# subcommands are a library: the Python module (tools/python/) runs the same ones in process.
file(GLOB SPINFIN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/spinfin/*.cpp)
list(FILTER SPINFIN_CLI_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(spinfin_commands STATIC ${SPINFIN_CLI_SOURCES})
target_link_libraries(spinfin_commands PUBLIC spinfin_studies spinfin_engine nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
if(TARGET CLI11::CLI11)
  target_link_libraries(spinfin_commands PUBLIC CLI11::CLI11)
endif()
if(SPINFIN_PYTHON_MODULE)
  set_target_properties(spinfin_commands PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
add_executable(spinfin spinfin/main.cpp)
target_link_libraries(spinfin PRIVATE spinfin_commands)
set_target_properties(spinfin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The optional MPI plugin (issue 16): the only part that links MPI, loaded by tools/spinfin/mpi_world.cpp.
if(SPINFIN_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (the C++ bindings are deprecated)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(spinfin_mpi MODULE mpi/mpi_plugin.cpp)
  target_link_libraries(spinfin_mpi PRIVATE spinfin_options MPI::MPI_CXX)
  set_target_properties(spinfin_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} PREFIX "lib")
  add_dependencies(spinfin spinfin_mpi)
endif()
# report/plot scripts are found in the source tree (or under $SPINFIN_HOME).
target_compile_definitions(spinfin_commands PRIVATE SPINFIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(SPINFIN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB SPINFIN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  add_executable(spinfin_bench ${SPINFIN_BENCH_SOURCES})
  target_link_libraries(spinfin_bench PRIVATE spinfin_studies spinfin_engine benchmark::benchmark_main)
  set_target_properties(spinfin_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

# The mutation fuzzer (issue 11 item 8): its parts are a library so the tests can check the
# mutators and verdicts; CI runs a fixed budget of it (tests/CMakeLists.txt).
file(GLOB SPINFIN_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*.cpp)
list(FILTER SPINFIN_FUZZ_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(spinfin_fuzzing STATIC ${SPINFIN_FUZZ_SOURCES})
target_link_libraries(spinfin_fuzzing PUBLIC spinfin_studies spinfin_engine nlohmann_json::nlohmann_json)
add_executable(spinfin_fuzz fuzz/main.cpp)
target_link_libraries(spinfin_fuzz PRIVATE spinfin_fuzzing)
if(TARGET CLI11::CLI11)
  target_link_libraries(spinfin_fuzz PRIVATE CLI11::CLI11)
endif()
set_target_properties(spinfin_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(spinfin_fuzz PRIVATE SPINFIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SPINFIN_EXE="$<TARGET_FILE:spinfin>")
add_dependencies(spinfin_fuzz spinfin)

# The integrator comparison of docs/performance.md (issue 15 item 3).
add_executable(spinfin_integrators integrators/main.cpp)
target_link_libraries(spinfin_integrators PRIVATE spinfin_studies spinfin_engine)
set_target_properties(spinfin_integrators PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(spinfin_integrators PRIVATE SPINFIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(SPINFIN_PYTHON_MODULE)  # the Python package spinfin, into build/python (tools/python/README.md)
  add_subdirectory(python)
endif()
