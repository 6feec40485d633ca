# One GoogleTest executable; test files mirror engine/ and studies/ one file per unit.
find_package(GTest REQUIRED)
find_package(PNG REQUIRED)  # tests/support/png.cpp decodes the figures to check that data are drawn
include(GoogleTest)
file(GLOB_RECURSE SPINFIN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(spinfin_tests ${SPINFIN_TEST_SOURCES})
target_link_libraries(spinfin_tests PRIVATE spinfin_fuzzing spinfin_studies spinfin_engine nlohmann_json::nlohmann_json GTest::gtest_main PNG::PNG)
# CLI tests run the real executable; paths are passed in so tests work from any build folder.
target_compile_definitions(spinfin_tests PRIVATE
  SPINFIN_EXE="$<TARGET_FILE:spinfin>"
  SPINFIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Wall-time bounds in tests (a search that must not take 30 s) are meant for an optimised build;
# under ASan + UBSan at -O1 the same work takes 3-5x as long, so such bounds are scaled by this.
if(SPINFIN_SANITIZE)
  target_compile_definitions(spinfin_tests PRIVATE SPINFIN_TEST_SLOWDOWN=5)
else()
  target_compile_definitions(spinfin_tests PRIVATE SPINFIN_TEST_SLOWDOWN=1)
endif()
add_dependencies(spinfin_tests spinfin)
if(SPINFIN_MPI)  # tests/tools/test_cli_mpi.cpp: mpirun through the plugin
  target_compile_definitions(spinfin_tests PRIVATE SPINFIN_MPI_TESTS=1)
endif()
gtest_discover_tests(spinfin_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The fuzz campaign CI runs (issue 11 item 8): a fixed budget, seed 1, about a minute; every
# failure leaves a reproducer in build/fuzz/reproducers. Longer campaigns: spinfin_fuzz --help.
add_dependencies(spinfin_tests spinfin_fuzz)
add_test(NAME fuzz.readers_and_commands
         COMMAND spinfin_fuzz --seed 1 --inputs 3000 --commands 300 --work ${PROJECT_BINARY_DIR}/fuzz)
set_tests_properties(fuzz.readers_and_commands PROPERTIES TIMEOUT 900)

# The Python package's tests (tools/python/tests, pytest): every function against the CLI's
# output, Ctrl-C and resume, a leak check; only where the module is built (not under sanitizers).
if(SPINFIN_PYTHON_MODULE)
  add_dependencies(spinfin_tests spinfin_python)
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tools/python/tests)
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SPINFIN_EXE=$<TARGET_FILE:spinfin>;SPINFIN_SOURCE_DIR=${PROJECT_SOURCE_DIR};SPINFIN_TEST_EVALUATORS=1")
endif()
