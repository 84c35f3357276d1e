# cli.diff_nan: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
oiiotool --pattern constant:color=0.5,0.5,0.5 8x8 3 -d float -o a.exr
oiiotool --pattern constant:color=nan,0.5,0.5 1x1 3 a.exr --paste +2+2 -d float -o nan.exr || fail "oiiotool could not make a NaN image"
oiiotool --pattern constant:color=inf,0.5,0.5 1x1 3 a.exr --paste +2+2 -d float -o inf.exr || fail "oiiotool could not make an Inf image"
run 3 diff nan.exr a.exr --json
json out.txt "r=d['results'][0]; assert r['nonfinite']['a_pixels']==1 and r['fail_pixels']==1, r"
run 0 diff nan.exr nan.exr --json
json out.txt "r=d['results'][0]; assert r['nonfinite']['a_pixels']>=1 and r['nonfinite']['differing_pixels']==0 and d['verdict']=='PASS', r"
run 3 diff nan.exr inf.exr --json
json out.txt "r=d['results'][0]; assert r['nonfinite']=={'a_pixels':1,'b_pixels':1,'differing_pixels':1}, r['nonfinite']"
run 3 diff nan.exr a.exr
contains out.txt "NaN/Inf: 1 pixels in A, 0 in B, 1 differing"
