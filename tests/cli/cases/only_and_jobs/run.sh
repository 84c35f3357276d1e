# cli.only_and_jobs: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
two_assets
run 0 bake two.yaml --only fine --json
json out.txt "assert [a['asset'] for a in d['assets']]==['fine'] and d['assets'][0]['status']=='baked'"
run 0 bake two.yaml --jobs 2 --json
json out.txt "assert [(a['asset'],a['status']) for a in d['assets']]==[('small','baked'),('fine','cached')], d['assets']"
run 0 bake two.yaml --only small,fine --json
json out.txt "assert all(a['status']=='cached' for a in d['assets']) and len(d['assets'])==2"
