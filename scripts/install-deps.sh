#!/usr/bin/env bash
# Installs exactly the Debian 12 packages that building and testing xenoscope needs, and nothing when
# they are all present (idempotent). Without root it prints the one apt line to run and exits 1.
set -euo pipefail

packages=(
  cmake g++ make
  libglm-dev libopenexr-dev libopenimageio-dev libembree-dev libtinygltf-dev libtbb-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libhwy-dev  # Google Highway: the shaders' SIMD lanes (shaders_cpp/lanes)
  libsquish-dev libstb-dev  # BC3 encoder references (tests, bench)
  openimageio-tools  # OpenImageIOConfig.cmake references its binaries (iconvert ...)
  zlib1g-dev         # report data deflate, raw-dump crc32
  libpng-dev         # the display PNG writer (core/png_encode.h)
  chromium           # the report's browser tests (headless)
  libxml2-utils  # xmllint: the golden tests check the JUnit XML with a strict parser
  bsdutils       # script(1): a pseudo-terminal for the bake progress test (Essential, listed to be explicit)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

line="apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "xenoscope: missing Debian packages; run as root:" >&2
  echo "  sudo apt-get update && sudo $line" >&2
  exit 1
fi

echo "xenoscope: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# shellcheck disable=SC2086
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
