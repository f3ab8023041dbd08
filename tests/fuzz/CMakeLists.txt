# libFuzzer harnesses, built with the clang sanitizer build (make sanitize, make fuzz). In the
# test suite each runs once over its seed corpus and over every input that once crashed
# (regressions/), so a fixed crash stays fixed.
function(mpct_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  get_filename_component(kind ${source} NAME_WE)
  string(REPLACE "Fuzz" "" kind ${kind})
  string(TOLOWER ${kind} kind)
  add_test(NAME ${name}_corpus
           COMMAND ${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${kind} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${kind})
endfunction()

mpct_fuzzer(mpct_fuzz_expression FuzzExpression.cpp mpct_expr)
mpct_fuzzer(mpct_fuzz_problem FuzzProblem.cpp mpct_model)
mpct_fuzzer(mpct_fuzz_document FuzzDocument.cpp mpct_model)
mpct_fuzzer(mpct_fuzz_project FuzzProject.cpp mpct_store)
mpct_fuzzer(mpct_fuzz_names FuzzNames.cpp mpct_export mpct_device)
target_compile_definitions(mpct_fuzz_names PRIVATE MPCT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
