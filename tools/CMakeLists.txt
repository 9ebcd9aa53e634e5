# The config layer: YAML files into validated option structs, in one place (tools/config).
file(GLOB config_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/config/*.cpp)
add_library(millimap_config STATIC ${config_sources})
target_include_directories(millimap_config PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(millimap_config PRIVATE MILLIMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(millimap_config PUBLIC millimap_mapping millimap_model_options millimap_sim
  millimap_core)
millimap_configure_target(millimap_config)

# Synthetic fixtures for the benchmarks and the tests (the box room of the mapping tests).
millimap_library(millimap_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures
  PUBLIC_DEPS millimap_mapping)

# Benchmarks against a peer library (tools/benchmarks): our occupancy grid against OctoMap's
# OcTree (`millimap bench mapping`). Apart from millimap_pipeline so that only this library,
# the program and its test link OctoMap.
millimap_library(millimap_benchmarks ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks
  PUBLIC_DEPS millimap_mapping PRIVATE_DEPS millimap_fixtures octomap)
target_include_directories(millimap_benchmarks SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})

# Drawing for pages and reports: line plots and one self-contained HTML page (tools/figures).
millimap_library(millimap_figures ${CMAKE_CURRENT_SOURCE_DIR}/figures
  PUBLIC_DEPS millimap_core opencv_core opencv_imgproc)

# The pipeline the commands run (tools/pipeline): scenarios simulated and scored, the smoke
# stress test, the frozen evaluation suite, the report page, their gates and provenance.
millimap_library(millimap_pipeline ${CMAKE_CURRENT_SOURCE_DIR}/pipeline
  PUBLIC_DEPS millimap_config millimap_figures millimap_mapping millimap_sim)
add_dependencies(millimap_pipeline millimap_version)

# The paper's experiments, end to end (tools/experiments): the reconstruction tables and the
# surface-classification table; beside them the models' speed benchmarks and the self-check.
# They run networks, so they link libtorch through millimap_models, whose public headers are
# torch-free.
millimap_library(millimap_experiments ${CMAKE_CURRENT_SOURCE_DIR}/experiments
  PUBLIC_DEPS millimap_pipeline millimap_models millimap_config millimap_mapping millimap_sim)

# A training run of the reconstruction cGAN or the upsampler, data-parallel and resumable
# (tools/training), for `millimap train`; libtorch through millimap_models.
millimap_library(millimap_training ${CMAKE_CURRENT_SOURCE_DIR}/training
  PUBLIC_DEPS millimap_models millimap_config)
add_dependencies(millimap_training millimap_version)

# The command-line frame both programs share: global flags, error handling, exit status.
millimap_library(millimap_cli ${CMAKE_CURRENT_SOURCE_DIR}/cli
  PUBLIC_DEPS millimap_core CLI11::CLI11)
add_dependencies(millimap_cli millimap_version)

# The millimap program: one subcommand per file in tools/commands, each a thin shell over
# library calls. It links no libtorch: the commands that need it are forwarded to
# millimap-models (tools/commands/model_forwarding.h).
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(millimap ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${command_sources})
target_include_directories(millimap PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(millimap PRIVATE millimap_cli millimap_pipeline millimap_benchmarks
  millimap_figures millimap_config millimap_features millimap_mapping millimap_sim)
millimap_configure_target(millimap)

# millimap-models: the subcommands that need libtorch (tools/model_commands), started by
# `millimap` for them. Built beside it; `millimap` finds it in its own folder.
file(GLOB model_command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model_commands/*.cpp)
add_executable(millimap-models ${model_command_sources})
target_include_directories(millimap-models PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(millimap-models PRIVATE millimap_cli millimap_experiments millimap_training
  millimap_models millimap_config millimap_mapping millimap_sim)
millimap_configure_target(millimap-models)
add_dependencies(millimap millimap-models)

# millimap-import: the `import` subcommands (tools/import_commands), started by `millimap` for
# them: the ROS 1 libraries load only there.
file(GLOB import_command_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/import_commands/*.cpp)
add_executable(millimap-import ${import_command_sources})
target_include_directories(millimap-import PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(millimap-import PRIVATE millimap_cli millimap_ros1_import millimap_mapping
  millimap_sim)
millimap_configure_target(millimap-import)
add_dependencies(millimap millimap-import)

# The millimap Python module (tools/python), when pybind11 is installed.
add_subdirectory(python)
