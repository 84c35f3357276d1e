# Golden cases: bake (and later render) outputs compared with tests/golden/<case>/ref/.
add_golden_test(NAME star_field CONFIG scene.yaml)
add_golden_test(NAME bake_small CONFIG scene.yaml)
add_golden_test(NAME render_times CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME render_terrain CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME render_grass CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
add_golden_test(NAME render_water CONFIG scene.yaml THRESHOLDS thresholds.txt RENDER)
