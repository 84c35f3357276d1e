# End-to-end tests of the dusk executable: one ctest per folder of tests/cli/cases (run by
# tests/cli/harness.sh; see there for what a case is).
file(GLOB case_dirs CONFIGURE_DEPENDS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/cases ${CMAKE_CURRENT_SOURCE_DIR}/cases/*)
foreach(c IN LISTS case_dirs)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/cases/${c})
    continue()
  endif()
  add_test(NAME cli.${c} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness.sh $<TARGET_FILE:dusk> ${PROJECT_SOURCE_DIR} ${c})
  set_tests_properties(cli.${c} PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77
                       ENVIRONMENT "DUSK_TEST_VENV=${CMAKE_BINARY_DIR}/flip-venv;DUSK_TEST_NPM=${CMAKE_BINARY_DIR}/npm-tools;DUSK_TEST_REPROJECT=$<TARGET_FILE:dusk_test_reproject>")
endforeach()
