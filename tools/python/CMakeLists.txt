# The Python package spinfin (README "From Python"): the extension spinfin._core and copies of the
# package's .py/.pyi files, together in build/python/spinfin (importable with build/python on the
# path; tools/setup.sh puts it there with a .pth file).
set(SPINFIN_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/spinfin)
pybind11_add_module(spinfin_python MODULE NO_EXTRAS core.cpp plain_csv.cpp)
target_link_libraries(spinfin_python PRIVATE spinfin_commands)
set_target_properties(spinfin_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${SPINFIN_PYTHON_DIR})

file(GLOB SPINFIN_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/spinfin/*)
set(copies)
foreach(f IN LISTS SPINFIN_PYTHON_FILES)
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${SPINFIN_PYTHON_DIR}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${SPINFIN_PYTHON_DIR}/${name}
                     DEPENDS ${f} VERBATIM)
  list(APPEND copies ${SPINFIN_PYTHON_DIR}/${name})
endforeach()
add_custom_target(spinfin_python_files ALL DEPENDS ${copies})
add_dependencies(spinfin_python spinfin_python_files)
