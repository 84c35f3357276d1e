# cli.diff_multipart: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
printf 'seed: 1\nbake:\n  c: {generator: cloud_volume, method: report, size: 16, cells: 4, layers: 2, atlas: false}\n' > a.yaml
sed 's/seed: 1/seed: 2/' a.yaml > b.yaml
run 0 bake a.yaml --export ea
run 0 bake b.yaml --export eb
run 0 diff ea/clouds_report_16.volume.exr ea/clouds_report_16.volume.exr --json
json out.txt "r=d['results'][0]; assert len(r['parts'])==16 and r['pixels']==16*16*16, r['pixels']"
run 3 diff ea/clouds_report_16.volume.exr eb/clouds_report_16.volume.exr --json --out d.exr
json out.txt "r=d['results'][0]; assert r['max']['part'].startswith('slice_') and r['fail_pixels']>0, r['max']"
run 0 info d.exr --json
json out.txt "assert len(d['parts'])==16"
oiiotool --pattern constant:color=0.5 16x16 1 --chnames Y -d half -o one.exr
run 3 diff ea/clouds_report_16.volume.exr one.exr
contains out.txt "part mismatch: A has 16 parts"
