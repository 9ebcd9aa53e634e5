# One GoogleTest executable per folder of tests/ (tests/sim/radar -> test_sim_radar), from its
# *_test.cpp files, registered with ctest by gtest_discover_tests.
# Labels: tests in tests/e2e are "e2e", the rest "unit"; any test whose name contains "Slow"
# is "slow" instead. `ctest -L unit` runs the fast ones.
include(GoogleTest)

file(GLOB_RECURSE test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(test_dirs)
foreach(f ${test_files})
  get_filename_component(d ${f} DIRECTORY)
  list(APPEND test_dirs ${d})
endforeach()
list(REMOVE_DUPLICATES test_dirs)

# `unit_tests` builds every test executable but the e2e one, and nothing else (the e2e tests
# also need the programs): what `ctest -L unit` runs. `sanitized_tests` leaves out those that
# link libtorch as well: the sanitizer build (tools/sanitize.sh) builds and runs the rest, whose
# logic is ours (libtorch is not instrumented there anyway); ctest lists a test executable that
# was not built only as <target>_NOT_BUILT, without the unit label.
add_custom_target(unit_tests)
add_custom_target(sanitized_tests)

foreach(dir ${test_dirs})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${dir})
  string(REPLACE "/" "_" name "test_${rel}")
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  add_executable(${name} ${sources})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    MILLIMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MILLIMAP_BINARY="$<TARGET_FILE:millimap>"
    MILLIMAP_PYTHON3="${MILLIMAP_DEBIAN_PYTHON3}")
  # opencv_imgcodecs: an independent reader of the images the project writes with libpng.
  target_link_libraries(${name} PRIVATE millimap_pipeline millimap_config millimap_fixtures
    millimap_features millimap_mapping millimap_sim GTest::gtest GTest::gmock GTest::gtest_main
    opencv_imgcodecs)
  set(links_torch OFF)
  if(rel MATCHES "^models" AND NOT rel MATCHES "^models/features")
    # The library's torch header, compiled once: each copy is 0.6 to 0.7 GB on disk.
    target_link_libraries(${name} PRIVATE millimap_models torch)
    target_precompile_headers(${name} REUSE_FROM millimap_models)
    set(links_torch ON)
  elseif(rel MATCHES "^tools/(experiments|training)")
    target_link_libraries(${name} PRIVATE millimap_experiments millimap_training)
    set(links_torch ON)
  endif()
  if(rel MATCHES "^tools/benchmarks")
    target_link_libraries(${name} PRIVATE millimap_benchmarks)
  endif()
  if(rel MATCHES "^sim/recording/import")
    target_link_libraries(${name} PRIVATE millimap_ros1_import PkgConfig::ZSTD PkgConfig::LZ4
      SQLite::SQLite3)
  endif()
  if(rel MATCHES "^e2e")
    add_dependencies(${name} millimap millimap-models)
    set(label e2e)
  else()
    set(label unit)
    add_dependencies(unit_tests ${name})
    if(NOT links_torch)
      add_dependencies(sanitized_tests ${name})
    endif()
  endif()
  millimap_configure_target(${name})
  gtest_discover_tests(${name} TEST_FILTER "-*Slow*" PROPERTIES LABELS ${label}
    DISCOVERY_TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  gtest_discover_tests(${name} TEST_FILTER "*Slow*" PROPERTIES LABELS slow
    DISCOVERY_TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# The Python module's test (tests/python), where the module is built (tools/python): against
# the programs, so e2e.
if(TARGET millimap_python)
  add_test(NAME python.MillimapModule
    COMMAND ${MILLIMAP_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/python/millimap_module_test.py)
  set(python_test_environment "PYTHONPATH=$<TARGET_FILE_DIR:millimap_python>"
    "MILLIMAP_BINARY=$<TARGET_FILE:millimap>" "MILLIMAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  set_tests_properties(python.MillimapModule PROPERTIES LABELS e2e
    ENVIRONMENT "${python_test_environment}")
endif()
