# cli.schema_docs: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# docs/config.md is exactly what `dusk schema --markdown` prints.
run 0 schema --markdown
diff -u "$SRC/docs/config.md" out.txt >docs.diff || { head -40 docs.diff >&2; fail "docs/config.md is out of date: run 'dusk schema --markdown > docs/config.md'"; }
# The JSON Schema, checked by a real validator (python-jsonschema from PyPI): every scene dusk
# accepts here passes it, and scenes with an unknown key, a value out of range or a bad type fail.
run 0 schema --json
cp out.txt scene.schema.json
local venv="${DUSK_TEST_VENV:-$HOME/.cache/dusk-test/flip-venv}"
venv="${venv%/*}/schema-venv"
if [[ ! -x "$venv/bin/python" ]] || ! "$venv/bin/python" -c "import jsonschema, yaml" 2>/dev/null; then
  rm -rf "$venv"
  if ! { python3 -m venv "$venv" && "$venv/bin/pip" install -q jsonschema==4.23.0 pyyaml; } >pip.log 2>&1; then
    echo "SKIP: cannot install jsonschema from PyPI into $venv: $(tail -1 pip.log)"
    exit 77
  fi
fi
local scenes=("$SRC/configs/island.yaml" "$SRC"/tests/golden/*/scene.yaml)
for bad in typo range type; do run 2 render "$bad.yaml" --frames 0; done
"$venv/bin/python" "$TESTS/dusk_test.py" schema scene.schema.json "${scenes[@]}" -- typo.yaml range.yaml type.yaml \
  || fail "the JSON Schema disagrees with dusk"
