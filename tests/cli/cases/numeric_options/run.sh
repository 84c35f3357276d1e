# cli.numeric_options: every number option of every command refuses NaN, infinities (where
# infinity is no documented value) and out-of-range numbers with exit 2, naming the option; -0
# is 0. A usage error must come before any work: the diff images here do not exist, so an
# accepted value goes on to exit 1 (unreadable input), never 0.
check() {  # check OPTION VALUE EXPECTED_RC COMMAND...
  local option=$1 value=$2 expected=$3; shift 3
  run "$expected" "$@" "$option" "$value"
  if [[ $expected == 2 ]]; then contains err.txt "$option"; fi
}
# sun: -0 is a valid value of each (0 is in every range).
for option in --lat --lon --elevation --pressure --temperature --delta-t; do
  sun=(sun --date 2026-06-21)
  [[ $option == --lat ]] || sun+=(--lat 0)
  [[ $option == --lon ]] || sun+=(--lon 0)
  check $option nan 2 "${sun[@]}"
  check $option inf 2 "${sun[@]}"
  check $option -inf 2 "${sun[@]}"
  check $option 1e308 2 "${sun[@]}"
  check $option -0 0 "${sun[@]}"
done
# diff: thresholds (hardfail and hardwarn take inf: off), percentages, scales, FLIP.
diff=(diff missing_a.exr missing_b.exr)
for option in --fail --warn --failpercent --warnpercent --flip-fail; do
  check $option nan 2 "${diff[@]}"
  check $option inf 2 "${diff[@]}"
  check $option 1e308 2 "${diff[@]}"
  check $option -0 1 "${diff[@]}"
done
for option in --hardfail --hardwarn; do
  check $option nan 2 "${diff[@]}"
  check $option -inf 2 "${diff[@]}"
  check $option inf 1 "${diff[@]}"
  check $option -0 1 "${diff[@]}" --fail 0 --warn 0  # not below --fail / --warn
done
for option in --scale --out-scale --ppd; do
  check $option nan 2 "${diff[@]}"
  check $option inf 2 "${diff[@]}"
  check $option -0 2 "${diff[@]}"
  check $option 1e308 2 "${diff[@]}"
done
# Integers: --jobs (global), --samples (render).
for value in nan inf -0 0 99999999999999999999 1.5; do
  check --jobs $value 2 bake
  check --samples $value 2 render
done
