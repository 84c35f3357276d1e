# cli.bake_and_cache: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
run 0 bake
contains out.txt "sky_dome"
contains out.txt "baked"
for col in asset generator key status time size path; do contains out.txt "$col"; done
run 0 bake
contains out.txt "cached"
lacks out.txt " baked "
run 0 bake --json
json out.txt "a=d['assets'][0]; assert a['status']=='cached' and a['generator']=='icosphere' and len(a['key'])==32, a"
json out.txt "import os; assert all(os.path.isfile(f['path']) for f in d['assets'][0]['files'])"
run 0 --json bake --force
json out.txt "assert d['assets'][0]['status']=='baked'"
run 0 bake -q
[[ ! -s out.txt && ! -s err.txt ]] || fail "-q must print nothing"
key=$(python3 -c "import json; print(json.load(open('out.txt'))['assets'][0]['key'])" 2>/dev/null || true)
run 0 bake --json
key=$(python3 -c "import json; print(json.load(open('out.txt'))['assets'][0]['key'])")
for ext in drc glb json; do [[ -f cache/icosphere/$key.$ext ]] || fail "cache/icosphere/$key.$ext missing"; done
json cache/icosphere/$key.json "assert d['key']=='$key' and d['recipe']['generator']=='icosphere' and 'dusk_version' in d and 'baked_at' in d and len(d['files'])==2"
run 0 --cache other bake
[[ -d other/icosphere ]] || fail "--cache was not used"
XDG_CACHE_HOME="$WORK/xdg" DUSK_CACHE= "$DUSK" bake -q || fail "bake with XDG_CACHE_HOME failed"
[[ -d xdg/dusk/icosphere ]] || fail "XDG_CACHE_HOME/dusk was not used"
no_temp_files cache
