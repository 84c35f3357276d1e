# cli.render: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
run 0 render scene.yaml --json
json out.txt "assert d['frames']==3 and d['skipped']==0 and d['resolution']==[320,180], d"
for f in 0000 0001 0002; do [[ -f renders/times.$f.exr && -f previews/times.$f.png ]] || fail "frame $f missing"; done
run 0 info renders/times.0001.exr --json
json out.txt "p=d['parts'][0]; assert sorted(c.split()[0] for c in p['channels'])==['A','B','G','R','Z'] and p['compression']=='zip' and p['attributes']['dusk:frame']=='1' and abs(float(p['attributes']['dusk:time_of_day'])-18.0)<1e-4, p"
exrheader renders/times.0001.exr > header.txt
contains header.txt "worldToCamera"
contains header.txt "worldToNDC"
# The same config gives the same bytes.
mkdir again && (cd again && "$DUSK" render ../scene.yaml -q) || fail "second render failed"
cmp renders/times.0002.exr again/renders/times.0002.exr || fail "two renders of one config differ"
cmp previews/times.0000.png again/previews/times.0000.png || fail "two previews of one config differ"
# OSMesa and EGL agree within the golden thresholds.
mkdir egl && (cd egl && "$DUSK" render ../scene.yaml --gl egl -q) || fail "EGL render failed"
run 0 diff egl/renders renders --failpercent 1 --hardfail 1000
# --resume skips complete frames and redoes a damaged one.
truncate -s 100 renders/times.0001.exr
run 0 render scene.yaml --resume --json
json out.txt "assert d['frames']==1 and d['skipped']==2, d"
# --samples: jittered samples averaged; one sample is the plain render.
mkdir aa && (cd aa && "$DUSK" render ../scene.yaml --frames 0 --samples 4 -q && "$DUSK" render ../scene.yaml --frames 2 --samples 1 -q) || fail "--samples render failed"
cmp aa/renders/times.0002.exr renders/times.0002.exr || fail "--samples 1 is not the plain render"
run 3 diff aa/renders/times.0000.exr renders/times.0000.exr --json
json out.txt "r=d['results'][0]; assert 0 < r['fail_percent'] < 30, r['fail_percent']"
run 0 info aa/renders/times.0000.exr --json
json out.txt "assert d['parts'][0]['attributes']['dusk:samples']=='4'"
run 0 render scene.yaml --frames 2 --resolution 64x36 --json
json out.txt "assert d['frames']==1 and d['resolution']==[64,36], d"
no_temp_files renders
# Clouds: without them the noon sky is another image; the wind direction is recorded.
run 0 info renders/times.0000.exr --json
json out.txt "assert 'dusk:wind_direction' in d['parts'][0]['attributes']"
mkdir clear && (cd clear && "$DUSK" render ../clear.yaml --frames 0 -q) || fail "render without clouds failed"
run 3 diff clear/renders/times.0000.exr renders/times.0000.exr --json
json out.txt "r=d['results'][0]; assert r['fail_percent'] > 5, r['fail_percent']"
