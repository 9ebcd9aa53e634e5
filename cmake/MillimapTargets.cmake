# Shared settings for every project target: warnings, sanitizers, include root.

function(millimap_configure_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(MILLIMAP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(MILLIMAP_SANITIZE)
    # Every report is fatal (-fno-sanitize-recover=all), so a run is clean or fails. -O1 -g1
    # (line tables, all a report's stack needs) override the build type's -O2 -g: the
    # AddressSanitizer documentation suggests -O1, and it compiles this tree in about 60 % of
    # the time (simulate_command.cpp: 27 s against 43 s).
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined
      -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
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
