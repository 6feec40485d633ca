# The physics library. Sources are picked up by folder so that adding a model is adding files.
file(GLOB_RECURSE SPINFIN_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spinfin_engine STATIC ${SPINFIN_ENGINE_SOURCES})
target_link_libraries(spinfin_engine PUBLIC spinfin_options Eigen3::Eigen Boost::headers TBB::tbb)
if(SPINFIN_PYTHON_MODULE)  # linked into the Python extension too (tools/python/)
  set_target_properties(spinfin_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(spinfin_engine PRIVATE -fno-semantic-interposition)  # -fPIC as fast as the executables' code
endif()
