# cli.export: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
two_assets
run 0 bake two.yaml --export exported
for f in icosphere_l2.drc icosphere_l2.glb icosphere_f12.drc icosphere_f12.glb index.json; do
  [[ -f exported/$f ]] || fail "exported/$f missing"
done
json exported/index.json "assert [a['asset'] for a in d['assets']]==['small','fine'] and d['assets'][0]['files'][1]['path']=='icosphere_l2.glb'"
run 0 info exported/icosphere_l2.glb --json
json out.txt "assert d['faces']==20*4**2 and d['compression']=='draco' and d['format']=='glb', d"
run 0 info exported/icosphere_f12.glb --json
json out.txt "assert d['faces']==20*12*12 and d['compression']=='none' and abs(d['bounds']['max'][1]-1)<1e-3, d"
run 0 info exported/icosphere_f12.drc
contains out.txt "faces: $((20 * 12 * 12))"
contains out.txt "POSITION"
no_temp_files exported
