#!/usr/bin/env bash
# Installs every Debian package that building, testing and running millimap need.
# Non-interactive and idempotent; the only install step of the project.
set -euo pipefail

packages=(
  build-essential cmake ninja-build git pkg-config
  ccache                            # compiler cache: rebuilds on the same machine reuse objects
  libembree-dev libtbb-dev          # ray tracing (Embree 3) and its task scheduler
  libeigen3-dev                     # linear algebra
  libopencv-dev                     # images, contours, ml baselines
  nlohmann-json3-dev                # the one JSON writer
  libpng-dev                        # PNG maps and patches (OpenCV's codecs load ~140 libraries)
  libtorch-dev                      # networks (only models/ links it)
  libgloo-dev                       # headers of libtorch's Gloo backend (data-parallel training)
  libassimp-dev                     # mesh import
  libyaml-cpp-dev                   # configs and floor plans
  libcli11-dev                      # the millimap command line
  libspdlog-dev libfmt-dev          # logging
  libgtest-dev libgmock-dev         # tests
  liboctomap-dev                    # peer for the mapping benchmark
  librosbag-storage-dev             # ROS 1 bags: the reference reader, every chunk compression
  libsensor-msgs-dev libnav-msgs-dev libtf2-msgs-dev  # ROS 1 message classes
  libzstd-dev liblz4-dev            # MCAP chunk compressions (ROS 2 bags)
  libsqlite3-dev                    # ROS 2 .db3 bags
  python3-rosbag python3-genpy      # the tests' independent writer of ROS 1 bag fixtures
  python3-sensor-msgs python3-nav-msgs python3-tf2-msgs python3-geometry-msgs python3-std-msgs
  slurm-wlm munge                   # the one-node Slurm cluster of tools/slurm-local.sh (test)
  chromium                          # headless, the report's browser test (tests/e2e)
  pybind11-dev python3-dev python3-numpy  # the millimap Python module (tools/python)
  python3-matplotlib                # the README's Python example plots with it
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${packages[@]}"
