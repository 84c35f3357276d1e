# cli.diff_pairs: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
make_pairs
run 0 diff same.exr ref.exr
contains out.txt "PASS"
run 0 diff offset_small.exr ref.exr --json
json out.txt "r=d['results'][0]; assert d['verdict']=='PASS' and abs(r['mean']-0.002)<2e-4 and r['fail_pixels']==0, r"
run 3 diff offset_big.exr ref.exr
contains out.txt "FAIL"
contains out.txt "max error 0.0498"
run 3 diff onepixel.exr ref.exr --json
json out.txt "r=d['results'][0]; assert r['fail_pixels']==1 and r['max']['x']==7 and r['max']['y']==3 and abs(r['max']['b'][0]-0.5)<1e-3, r['max']"
run 0 diff onepixel.exr ref.exr --hardfail 1 --failpercent 0.1
contains out.txt "WARN"
run 3 diff box.exr ref.exr --json
json out.txt "r=d['results'][0]; assert r['fail_pixels']==100 and r['max']['error']<0.012, r"
run 0 diff box.exr ref.exr --failpercent 10
contains out.txt "WARN"
# WARN without any failing pixel (OIIO 2.4's idiff says PASS here).
run 0 diff offset_small.exr ref.exr --warn 0.001 --json
json out.txt "r=d['results'][0]; assert d['verdict']=='WARN' and r['fail_pixels']==0 and r['warn_pixels']==1200, r"
run 3 diff wider.exr ref.exr
contains out.txt "size mismatch: A is 41x30, B is 40x30"
run 3 diff rgba.exr ref.exr
contains out.txt "channel mismatch"
run 0 diff rgba.exr ref.exr --channels R,G,B
run 0 diff rgba.exr rgba.exr --alpha ignore --json
json out.txt "assert d['results'][0]['channels']==['R','G','B']"
# 8-bit PNG against half EXR: 0.5 quantizes to 128/255, 0.00196 away.
run 0 diff ref8.png ref.exr --json
json out.txt "r=d['results'][0]; assert abs(r['max']['error']-abs(128/255-0.5))<1e-4, r['max']"
run 1 diff missing.exr ref.exr
contains err.txt "missing.exr"
echo "not an image" > bad.png
run 1 diff bad.png ref.exr
contains err.txt "bad.png"
run 2 diff ref.exr
run 2 diff ref.exr ref.exr --fail -1
run 2 diff ref.exr ref.exr --frames 1-3
contains err.txt "--frames needs frame patterns"
run 3 diff offset_big.exr ref.exr --out d.exr
run 0 info d.exr --json
json out.txt "p=d['parts'][0]; assert (p['width'],p['height'])==(40,30)"
run 3 diff offset_big.exr ref.exr --out d.png --metric flip
[[ -s d.png ]] || fail "no FLIP map written"
