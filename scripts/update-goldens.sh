#!/usr/bin/env bash
# Rewrites the golden references of one case (or of every case) from the current build:
#   scripts/update-goldens.sh [CASE]
# Only run it on purpose, after looking at the new images; commit tests/golden/<case>/ref/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
dusk=${BUILD_DIR:-build}/cli/dusk
cases=("$@")
if [[ ${#cases[@]} -eq 0 ]]; then
  for d in tests/golden/*/; do [[ -f "$d/scene.yaml" ]] && cases+=("$(basename "$d")"); done
fi
for c in "${cases[@]}"; do
  dir=tests/golden/$c
  [[ -f "$dir/scene.yaml" ]] || { echo "update-goldens: no case $c ($dir/scene.yaml)" >&2; exit 2; }
  tmp=$(mktemp -d)
  if grep -q '^render:' "$dir/scene.yaml"; then
    scene=$(realpath "$dir/scene.yaml")
    (cd "$tmp" && "$OLDPWD/$dusk" --cache "$tmp/cache" render "$scene" -q --progress never)
    mkdir -p "$tmp/out"
    find "$tmp" -path "$tmp/cache" -prune -o -path "$tmp/out" -prune -o -type f -name '*.exr' -exec mv {} "$tmp/out/" \;
  else
    "$dusk" --cache "$tmp/cache" bake "$dir/scene.yaml" --export "$tmp/out" -q --progress never
  fi
  rm -rf "$dir/ref"
  mkdir -p "$dir/ref"
  find "$tmp/out" -maxdepth 1 -type f \( -name '*.exr' -o -name '*.png' \) -exec cp {} "$dir/ref/" \;
  rm -rf "$tmp"
  echo "update-goldens: $c: $(ls "$dir/ref" | tr '\n' ' ')"
done
