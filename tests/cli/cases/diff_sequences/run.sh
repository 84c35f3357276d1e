# cli.diff_sequences: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
mkdir -p renders ref
for f in 1 2 3 4; do
  oiiotool --pattern constant:color=0.$f,0.2,0.3 16x8 3 -d half -o ref/shot.000$f.exr
  cp ref/shot.000$f.exr renders/shot.000$f.exr
done
oiiotool --pattern constant:color=0.9,0.2,0.3 16x8 3 -d half -o renders/shot.0003.exr   # a different frame 3
rm renders/shot.0004.exr                                                                 # frame 4 missing
run 3 diff 'renders/shot.####.exr' 'ref/shot.####.exr' --jobs 2
contains out.txt "FAIL  shot.0003.exr"
contains out.txt "missing in A: shot.0004.exr"
contains out.txt "4 frames compared: 2 PASS, 0 WARN, 2 FAIL"
run 0 diff 'renders/shot.%04d.exr' 'ref/shot.%04d.exr' --frames 1-2 --json
json out.txt "assert d['mode']=='sequence' and d['summary']=={'total':2,'pass':2,'warn':0,'fail':0}, d['summary']"
run 3 diff renders ref --json --out diffs
json out.txt "r={x['name']:x['verdict'] for x in d['results']}; assert r=={'shot.0001.exr':'PASS','shot.0002.exr':'PASS','shot.0003.exr':'FAIL','shot.0004.exr':'FAIL'}, r; assert [x for x in d['results'] if x['name']=='shot.0004.exr'][0]['missing_in']=='A'"
[[ -f diffs/shot.0003.diff.exr ]] || fail "no difference image for frame 3 in diffs/"
mkdir extra && cp ref/shot.0001.exr extra/ && cp ref/shot.0001.exr extra/only_here.exr
run 3 diff extra ref
contains out.txt "missing in B: only_here.exr"
