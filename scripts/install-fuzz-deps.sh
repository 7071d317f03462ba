#!/usr/bin/env bash
# The extra Debian 12 packages of the `fuzz` preset only (README "Fuzzing"): clang 14 and its runtime
# libraries (libclang_rt.fuzzer, ASan, UBSan: libclang-rt-14-dev; libfuzzer-14-dev adds the standalone
# libFuzzer headers). Not part of scripts/install-deps.sh: the default build and test suite need none of it.
# Idempotent; without root it prints the one apt line to run and exits 1.
set -euo pipefail

packages=(clang-14 libclang-rt-14-dev libfuzzer-14-dev)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

line="apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "xenoscope: missing Debian packages for fuzzing; run as root:" >&2
  echo "  sudo apt-get update && sudo $line" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
