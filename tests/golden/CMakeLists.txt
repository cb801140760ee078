# Golden tests of the emitted code (cases.txt): the real rtgen binary's output for
# a few representative plans, compared byte for byte with the committed files in
# expected/. scripts/update_golden.sh regenerates them when a change of the output
# is intended, so the change is reviewed as a git diff.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt golden_lines REGEX "^[a-z0-9_]+ ")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt)
foreach(line ${golden_lines})
  string(REGEX MATCH "^[a-z0-9_]+" golden_case "${line}")
  add_test(NAME golden.${golden_case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden_test.sh $<TARGET_FILE:rtgen> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/out ${golden_case})
endforeach()
