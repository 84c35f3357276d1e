# cli.sun: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# The SPA report's example: Golden, Colorado, 2003-10-17 12:30:30 UTC-7.
local golden=(sun --lat 39.742476 --lon -105.1786 --elevation 1830.14 --date 2003-10-17 --time 12:30:30 --tz -07:00
              --pressure 820 --temperature 11 --delta-t 67)
run 0 "${golden[@]}" --json
json out.txt "assert abs(d['zenith_deg'] - 50.111622) < 1e-5 and abs(d['azimuth_deg'] - 194.340241) < 1e-5, d"
json out.txt "assert abs(d['elevation_deg'] - 39.888378) < 1e-5 and d['delta_t_source'] == 'given'"
json out.txt "assert d['sunrise'] == '2003-10-17T06:12:43-07:00', d['sunrise']"
json out.txt "assert d['solar_noon'].startswith('2003-10-17T11:46:') and d['sunset'].startswith('2003-10-17T17:1'), d"
json out.txt "ev = [d[k] for k in ('astronomical_dawn','nautical_dawn','civil_dawn','golden_hour_morning_start','sunrise','golden_hour_morning_end','solar_noon','golden_hour_evening_start','sunset','golden_hour_evening_end','civil_dusk','nautical_dusk','astronomical_dusk')]; assert ev == sorted(ev), ev"
run 0 "${golden[@]}"
for word in "sunrise" "06:12:43" "solar noon" "civil twilight begins" "golden hour" "azimuth 194.3402°"; do contains out.txt "$word"; done
# Defaults: ΔT from the model, sea level, noon UTC.
run 0 sun --lat 51.4779 --lon 0 --date 2026-06-21 --json
json out.txt "assert d['delta_t_source'].startswith('Espenak') and 60 < d['delta_t_s'] < 90 and d['time'] == '2026-06-21T12:00:00+00:00'"
json out.txt "assert d['sunrise'].startswith('2026-06-21T03:4') and d['sunset'].startswith('2026-06-21T20:2'), d"
# Polar day: no sunrise, no sunset, the sun up at midnight.
run 0 sun --lat 78.2 --lon 15.6 --date 2026-06-21 --time 00:00 --tz +02:00 --json
json out.txt "assert d['sunrise'] is None and d['sunset'] is None and d['elevation_deg'] > 0 and d['solar_noon'] is not None"
run 0 sun --lat 78.2 --lon 15.6 --date 2026-06-21 --tz +02:00
contains out.txt "none (the sun stays up)"
# Bad input: exit 2 with what is allowed.
run 2 sun --lat 39 --lon -105 --date 2026-02-30
contains err.txt "--date 2026-02-30: no such day"
run 2 sun --lat 39 --lon -105 --date 2026-6-1
contains err.txt "expected YYYY-MM-DD"
run 2 sun --lat 39 --lon -105 --date 2026-06-01 --tz 7
contains err.txt "expected ±HH:MM"
run 2 sun --lat 39 --lon -105 --date 2026-06-01 --time 25:00
contains err.txt "hours 0-23"
run 2 sun --lat 91 --lon -105 --date 2026-06-01
contains err.txt "--lat"
run 2 sun --lon -105 --date 2026-06-01
contains err.txt "--lat is required"
