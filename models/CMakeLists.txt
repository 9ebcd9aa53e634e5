# millimap_models: libtorch networks, losses, training, inference, SOI classifiers.
# The only target that compiles against torch; its public headers that tools/ includes are
# torch-free. torch headers come through one precompiled header to keep rebuilds quick.
millimap_library(millimap_models ${CMAKE_CURRENT_SOURCE_DIR}
  PUBLIC_DEPS millimap_mapping opencv_core opencv_ml
  PRIVATE_DEPS torch)
target_precompile_headers(millimap_models PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal/torch_pch.h)
