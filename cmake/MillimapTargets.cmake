# Shared settings for every project target: warnings, sanitizers, include root.

function(millimap_configure_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(MILLIMAP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(MILLIMAP_SANITIZE)
    # Every report is fatal (-fno-sanitize-recover=all), so a run is clean or fails.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined
      -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# millimap_library(NAME DIR [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# A static library from every .cpp under DIR (tests live in tests/, not here).
function(millimap_library name dir)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  millimap_configure_target(${name})
endfunction()
