#!/usr/bin/env bash
# Install the Debian packages plga-bench builds against. Idempotent: installs only what is missing,
# naming each package. Run as root or with sudo available.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libbullet-dev            # physics (Bullet 3.24, found through CMake's FindBullet)
  libosmesa6-dev           # offscreen OpenGL rendering (Mesa llvmpipe)
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev  # images and PNG (the parts of libopencv-dev we use)
  libeigen3-dev            # linear algebra
  libyaml-cpp-dev          # scenario and experiment files
  catch2                   # tests
  libcurl4-openssl-dev     # HTTP client for language-model backends
  nlohmann-json3-dev       # records and caches
  libssl-dev               # SHA-256 for cache keys and checksums
  wordnet-base             # lexical knowledge of the offline language model
  libbenchmark-dev         # bench/perf microbenchmarks
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: installed ${#missing[@]} package(s)"
