# The `millimap` Python module: pybind11 bindings of the libraries (Recordings, scenes, the radar
# simulator, datasets), built into build/python/ so that PYTHONPATH=build/python imports it.
# Built when pybind11 is present (tools/install-deps.sh installs pybind11-dev) and not in the
# sanitizer build, whose runtime an interpreter would have to preload.
if(NOT MILLIMAP_PYTHON OR MILLIMAP_SANITIZE)
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE ${MILLIMAP_DEBIAN_PYTHON3})
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: the millimap Python module is not built")
  return()
endif()

# A shared module can only hold position-independent code, so the libraries it wraps are built
# with -fPIC; -fno-semantic-interposition keeps GCC inlining within them as it does without it
# (their symbols are not interposed: the programs link them statically).
set(wrapped_libraries millimap_core millimap_recording millimap_sim millimap_mapping
  millimap_config millimap_model_options)
set_target_properties(${wrapped_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(library ${wrapped_libraries})
  target_compile_options(${library} PRIVATE -fno-semantic-interposition)
endforeach()

file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(millimap_python ${python_sources})
set_target_properties(millimap_python PROPERTIES OUTPUT_NAME millimap
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_include_directories(millimap_python PRIVATE ${PROJECT_SOURCE_DIR}
  ${PROJECT_BINARY_DIR}/generated)
add_dependencies(millimap_python millimap_version)
# The static libraries' symbols stay inside the module.
target_link_options(millimap_python PRIVATE -Wl,--exclude-libs,ALL)
target_link_libraries(millimap_python PRIVATE millimap_config millimap_mapping millimap_sim)
millimap_configure_target(millimap_python)
