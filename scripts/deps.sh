#!/usr/bin/env bash
# Installs the Debian 12 packages dusk needs to build and test, and only the missing ones.
# Idempotent and silent when everything is present; runs `apt-get update` only when it installs.
#   scripts/deps.sh [more packages]   (scripts/fuzz.sh adds clang and libFuzzer)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache git python3 python3-venv
  libopenimageio-dev openimageio-tools libpng-dev
  libopenexr-dev openexr
  libopencolorio-dev
  libglm-dev
  libosmesa6-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libdraco-dev draco
  libyaml-cpp-dev libcli11-dev libfmt-dev libspdlog-dev nlohmann-json3-dev libxxhash-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

sudo=()
if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
echo "deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq >/dev/null
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
