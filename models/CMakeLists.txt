# millimap_features: classifier features of any Recording (the SOI of a range profile, the
# stops, grouped folds, classification reports), free of torch so that the simulator's tests and
# light commands can use them.
millimap_library(millimap_features ${CMAKE_CURRENT_SOURCE_DIR}/features
  PUBLIC_DEPS millimap_recording millimap_core)

# millimap_model_options: the option structs of the networks and their training, and the model
# sidecar's text, free of torch so that the config layer (tools/config) can fill them.
millimap_library(millimap_model_options ${CMAKE_CURRENT_SOURCE_DIR}/options
  PUBLIC_DEPS millimap_core)

# millimap_models: libtorch networks, losses, training, inference (models/reconstruction); the
# surface classifiers (models/semantic: the CNN in libtorch, the baselines in OpenCV's ml module).
# The only target that compiles against torch; its public headers are torch-free. torch headers
# come through one precompiled header to keep rebuilds quick.
file(GLOB_RECURSE models_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER models_sources EXCLUDE REGEX "/models/(features|options)/")
add_library(millimap_models STATIC ${models_sources})
target_include_directories(millimap_models PUBLIC ${PROJECT_SOURCE_DIR})
# opencv_ml: the surface classifier's baselines (KNN, SVM, random forest, MLP).
target_link_libraries(millimap_models PUBLIC millimap_features millimap_model_options
  millimap_mapping millimap_recording millimap_sim opencv_core
  PRIVATE opencv_ml opencv_imgproc torch)
target_precompile_headers(millimap_models PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal/torch_pch.h)
millimap_configure_target(millimap_models)
