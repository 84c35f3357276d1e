# cli.render_utc: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# A UTC timeline with the real sun: the frames' sun is the one `dusk sun` gives for each instant.
run 0 render utc.yaml --json
json out.txt "assert d['frames']==3, d"
for f in 0 1 2; do
  run 0 info renders/times.000$f.exr --json
  cp out.txt info$f.json
  local utc=$(python3 -c "import json; print(json.load(open('info$f.json'))['parts'][0]['attributes']['dusk:utc'])")
  [[ $utc == 2026-06-21T0$((2 + f)):00:00Z ]] || fail "frame $f utc $utc"
  local hh=${utc:11:2} mm=${utc:14:2}
  run 0 sun --lat 37.97 --lon 23.72 --elevation 70 --date 2026-06-21 --time $hh:$mm:00 --tz Z --json
  json out.txt "a=json.load(open('info$f.json'))['parts'][0]['attributes']; assert abs(float(a['dusk:sun_elevation'])-d['elevation_deg'])<1e-3 and abs(float(a['dusk:sun_azimuth'])-d['azimuth_deg'])<1e-3, (a, d['elevation_deg'], d['azimuth_deg'])"
done
# Athens at the June solstice: sunrise about 03:02 UTC, so the first frame is before it, the last after.
json info0.json "assert float(d['parts'][0]['attributes']['dusk:sun_elevation']) < -5"
json info2.json "assert float(d['parts'][0]['attributes']['dusk:sun_elevation']) > 5"
run 2 render bad_frames.yaml
contains err.txt "render.frames: the UTC timeline has 3 frames"
run 2 render bad_model.yaml
contains err.txt "render.sun.model: a UTC timeline uses the real sun"
run 2 render bad_utc.yaml
contains err.txt "render.time.utc_end: \"2026-06-21 04:00\" is not an ISO 8601 UTC time"
run 2 render bad_key.yaml
contains err.txt "render.sun.declination: only for model orbit"
