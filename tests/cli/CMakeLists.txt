# End-to-end tests of the dusk executable (tests/cli/cli_test.sh CASE).
set(cases version help usage_errors config_errors runtime_errors bake_and_cache corrupt_cache only_and_jobs
          export info_exr progress concurrent schema_docs
          diff_pairs diff_nan diff_idiff_agreement diff_sequences diff_flip_agreement golden_harness interop diff_multipart determinism gl_info render render_errors render_lod render_lod_popping render_options render_grass_water render_camera_effects render_post render_utc sun)
foreach(c IN LISTS cases)
  add_test(NAME cli.${c} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:dusk> ${PROJECT_SOURCE_DIR} ${c})
  set_tests_properties(cli.${c} PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77
                       ENVIRONMENT "DUSK_TEST_VENV=${CMAKE_BINARY_DIR}/flip-venv;DUSK_TEST_NPM=${CMAKE_BINARY_DIR}/npm-tools;DUSK_TEST_REPROJECT=$<TARGET_FILE:dusk_test_reproject>")
endforeach()
