# cli.concurrent: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
cat > big.yaml <<'YAML'
bake:
  dome:
    generator: icosphere
    level: 7
  grid:
    generator: icosphere
    method: frequency
    frequency: 96
YAML
for round in 1 2 3; do
  pids=()
  for p in 1 2 3; do
    "$DUSK" bake big.yaml --force --jobs 2 -q >/dev/null 2>"err$p.txt" & pids+=($!)
  done
  "$DUSK" bake big.yaml -q 2>reader.txt || fail "a reader failed during concurrent bakes: $(cat reader.txt)"
  for pid in "${pids[@]}"; do wait "$pid" || fail "a concurrent bake failed (round $round): $(cat err*.txt)"; done
  run 0 bake big.yaml --json
  json out.txt "assert all(a['status']=='cached' for a in d['assets']), d"
  lacks err.txt "warning"
  no_temp_files cache
done
