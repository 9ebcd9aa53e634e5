#!/usr/bin/env bash
# Shared by tools/test.sh and tools/sanitize.sh (sourced): the compiler cache and a stage timer.
#   millimap_cmake_args  the cmake arguments every build of the project takes: ccache as the
#                        compiler launcher when it is installed (tools/install-deps.sh installs
#                        it), its cache in the user's home (~/.cache/ccache), so builds on the
#                        same machine reuse each other's objects, paths taken relative to the
#                        checkout (CCACHE_BASEDIR) and the folder not hashed (CCACHE_NOHASHDIR),
#                        so that clones in other folders share them
#   millimap_stage NAME COMMAND...  runs COMMAND and prints "stage NAME: S s, D free"

millimap_cmake_args=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
  export CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-20G}"
  # Sourced from the checkout's root (tools/test.sh, tools/sanitize.sh cd there first).
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(pwd)}"
  # Nor the working directory, which ccache hashes for builds with debug info (the sanitizer
  # build's -g1); their objects then name the sources where they were first compiled.
  export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-true}"
  # The torch units include a precompiled header (models/), which ccache caches only with this
  # sloppiness (ccache manual, "Precompiled headers"); without it each build compiles them all.
  sloppiness=pch_defines,time_macros,include_file_mtime,include_file_ctime
  export CCACHE_SLOPPINESS="${CCACHE_SLOPPINESS:-${sloppiness}}"
  millimap_cmake_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

millimap_stage() {
  local name=$1
  shift
  local start
  start=$(date +%s)
  "$@"
  local status=$?
  echo "stage ${name}: $(( $(date +%s) - start )) s, $(df -h . | awk 'NR == 2 {print $4}') free"
  return ${status}
}
