# Study definition, designs, scheduler, output, optimizer. Knows the engine only through its interface.
file(GLOB_RECURSE SPINFIN_STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(SPINFIN_STUDIES_SOURCES)
  add_library(spinfin_studies STATIC ${SPINFIN_STUDIES_SOURCES})
else()
  add_library(spinfin_studies INTERFACE)
endif()
if(SPINFIN_STUDIES_SOURCES)
  target_link_libraries(spinfin_studies PUBLIC spinfin_engine nlohmann_json::nlohmann_json TBB::tbb NLopt::nlopt)
else()
  target_link_libraries(spinfin_studies INTERFACE spinfin_engine nlohmann_json::nlohmann_json TBB::tbb NLopt::nlopt)
endif()
# oneTBB 2021.8's flow graph (trajectory.csv written during the flight) frees a finished task by
# running its base-class destructor and then downcasting the pointer for the deallocation
# (graph_task::destruct_and_deallocate in detail/_flow_graph_impl.h): UBSan's vptr check reports
# that inside TBB's header. Only that check is off, and only for this file.
if(SPINFIN_SANITIZE AND SPINFIN_STUDIES_SOURCES)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/scenario/flight_output.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
if(SPINFIN_PYTHON_MODULE AND SPINFIN_STUDIES_SOURCES)  # linked into the Python extension too (tools/python/)
  set_target_properties(spinfin_studies PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(spinfin_studies PRIVATE -fno-semantic-interposition)  # -fPIC as fast as the executables' code
endif()
