# Each case: NAME, the pattern stderr must show, then the mjnav arguments. The checker
# requires a non-zero exit, the pattern, and no output folder left behind.
set(MJNAV_CLI_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)
function(mjnav_cli_failure name pattern)
  add_test(NAME cli.${name}
           COMMAND bash ${MJNAV_CLI_CHECK} "${pattern}" $<TARGET_FILE:mjnav> ${ARGN})
endfunction()

set(OUT ${CMAKE_BINARY_DIR}/cli_test_out)
mjnav_cli_failure(cell_out_of_range "--cell" scenes generate --out ${OUT}/cell --cell 0.6)
mjnav_cli_failure(views_not_allowed "--views" scenes generate --out ${OUT}/views --views 5)
mjnav_cli_failure(count_zero "--count" scenes generate --out ${OUT}/count --count 0)
mjnav_cli_failure(rooms_out_of_range "--rooms 2:9" scenes generate --out ${OUT}/rooms --rooms 2:9)
mjnav_cli_failure(unwritable_out "--out ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt/x: cannot create directory"
                  scenes generate --out ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt/x --catalog primitives)
mjnav_cli_failure(unknown_catalog "--catalog /nonexistent" catalog list --catalog /nonexistent)
mjnav_cli_failure(missing_scene "/nonexistent: not a scene folder" scenes info /nonexistent)
mjnav_cli_failure(unknown_category "--category Spaceship" catalog list --category Spaceship)

add_test(NAME cli.generate_resume_same_bytes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generate_resume.sh $<TARGET_FILE:mjnav> ${OUT}/resume)
