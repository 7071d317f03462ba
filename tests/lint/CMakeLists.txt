# Source-tree lints, run by the default suite and by the tsan preset (label `lint`; no build needed).
add_test(NAME lint_parallel_loops
         COMMAND ${CMAKE_COMMAND} -DXS_SOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/parallel_loops.cmake)
# The lint can fail: on its fixture it must name the raw loop's file and line.
add_test(NAME lint_parallel_loops_finds_raw_loop
         COMMAND ${CMAKE_COMMAND} -DXS_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixture -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/parallel_loops.cmake)
set_tests_properties(lint_parallel_loops_finds_raw_loop PROPERTIES
                     PASS_REGULAR_EXPRESSION "raw_loop\\.cpp:3: raw TBB 'tbb::parallel_for'")
set_tests_properties(lint_parallel_loops lint_parallel_loops_finds_raw_loop PROPERTIES LABELS lint)
