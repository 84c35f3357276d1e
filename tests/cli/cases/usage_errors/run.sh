# cli.usage_errors: bad command lines exit 2 with a message (and a suggestion where one is close),
# print nothing on stdout and create no cache. ref/case.log holds the messages.
for args in "" "bkae" "--cache x bogus" "bake --no-such-flag" "--progress sometimes bake" "bake --jobs 0" "bake --only sky_dom" "info"; do
  run 2 $args
  record err.txt
  [[ ! -s out.txt ]] || fail "dusk $args wrote to stdout"
done
[[ ! -e cache ]] || fail "a usage error created the cache"
