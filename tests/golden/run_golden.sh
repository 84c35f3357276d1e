#!/usr/bin/env bash
# One golden case: run_golden.sh DUSK CASE CONFIG REF_DIR WORK_DIR [THRESHOLDS_FILE] [bake|render]
# Bakes CONFIG and exports its assets to WORK_DIR/out (or renders its frames there), then compares
# their images with REF_DIR.
set -uo pipefail
dusk=$1 case=$2 config=$3 ref=$4 work=$5 thresholds=${6:-} mode=${7:-bake}

if [[ ! -d "$ref" ]]; then
  echo "golden $case: no references in $ref; create them on purpose with scripts/update-goldens.sh $case" >&2
  exit 1
fi
args=()
if [[ -n "$thresholds" ]]; then
  # Each line: a dusk diff option and its value, then "# why". Blank and comment lines are skipped.
  while IFS= read -r line || [[ -n "$line" ]]; do
    [[ "$line" =~ ^[[:space:]]*(#|$) ]] && continue
    if [[ "$line" != *"#"* ]]; then
      echo "golden $case: $thresholds: '$line' has no comment saying why it overrides the default" >&2
      exit 1
    fi
    read -r -a words <<< "${line%%#*}"
    args+=("${words[@]}")
  done < "$thresholds"
fi

rm -rf "$work"
mkdir -p "$work"
if [[ $mode == render ]]; then
  # The scene's output pattern is relative: render inside the work directory, then gather.
  (cd "$work" && "$dusk" --cache "$work/cache" render "$config" -q --progress never) || { echo "golden $case: dusk render $config failed" >&2; exit 1; }
  mkdir -p "$work/out"
  find "$work" -path "$work/cache" -prune -o -path "$work/out" -prune -o -type f -name '*.exr' -exec mv {} "$work/out/" \;
elif ! "$dusk" --cache "$work/cache" bake "$config" --export "$work/out" -q --progress never; then
  echo "golden $case: dusk bake $config failed" >&2
  exit 1
fi
"$dusk" diff "$work/out" "$ref" --out "$work/diff" "${args[@]}" | tee "$work/diff.txt"
rc=${PIPESTATUS[0]}
if [[ $rc -ne 0 ]]; then
  echo "golden $case: FAILED (exit $rc); output kept in $work/out, difference images in $work/diff, report in $work/diff.txt" >&2
  exit 1
fi
rm -rf "$work/cache"
