# cli.info_exr: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
command -v oiiotool >/dev/null || fail "oiiotool (openimageio-tools) is needed"
oiiotool --pattern constant:color=0.5,0.25,1 64x32 3 -d half --compression piz --attrib:type=int dusk:seed 7 \
  --attrib dusk:generator test -o a.exr || fail "oiiotool failed"
oiiotool --pattern constant:color=1 64x32 1 --chnames Y -o b.exr || fail "oiiotool failed"
oiiotool a.exr b.exr --siappend -o multi.exr || fail "oiiotool failed"
run 0 info a.exr
contains out.txt "64x32"
contains out.txt "piz"
contains out.txt "dusk:seed = 7"
contains out.txt "B half, G half, R half"
run 0 info multi.exr --json
json out.txt "p=d['parts']; assert len(p)==2 and (p[0]['width'],p[0]['height'])==(64,32) and p[1]['channels']==['Y float'] and p[0]['attributes']['dusk:generator']=='test', p"
