# add_golden_test(NAME <case> CONFIG <scene.yaml> [THRESHOLDS <file>] [RENDER])
#
# Registers ctest `golden.<case>`: bakes the scene into a scratch cache, exports its assets (or,
# with RENDER, renders its frames with `dusk render`), and compares every image against
# tests/golden/<case>/ref/ with `dusk diff` (directory mode: a missing
# or extra image fails). THRESHOLDS is a file of `dusk diff` options, one per line, each with a
# comment saying why the default is not right for this case. On failure the output and the
# difference images stay under <build>/golden/<case>/ and their paths are printed.
# scripts/update-goldens.sh rewrites the references, on purpose only.
function(add_golden_test)
  cmake_parse_arguments(ARG "RENDER" "NAME;CONFIG;THRESHOLDS" "" ${ARGN})
  set(mode bake)
  if(ARG_RENDER)
    set(mode render)
  endif()
  set(case_dir ${PROJECT_SOURCE_DIR}/tests/golden/${ARG_NAME})
  get_filename_component(config ${ARG_CONFIG} ABSOLUTE BASE_DIR ${case_dir})
  set(thresholds "")
  if(ARG_THRESHOLDS)
    get_filename_component(thresholds ${ARG_THRESHOLDS} ABSOLUTE BASE_DIR ${case_dir})
  endif()
  add_test(NAME golden.${ARG_NAME}
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/golden/run_golden.sh $<TARGET_FILE:dusk> ${ARG_NAME} ${config}
                   ${case_dir}/ref ${CMAKE_BINARY_DIR}/golden/${ARG_NAME} "${thresholds}" ${mode})
  set_tests_properties(golden.${ARG_NAME} PROPERTIES LABELS golden TIMEOUT 600)
endfunction()
