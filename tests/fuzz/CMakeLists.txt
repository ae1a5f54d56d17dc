# The loader fuzz target (clang, libFuzzer). Configured by scripts/fuzz.sh
# with -DANTENNA_FUZZ=ON and clang++ as the compiler.
add_executable(problem_fuzzer problem_fuzzer.cc)
target_link_libraries(problem_fuzzer PRIVATE antenna_io)
target_compile_options(problem_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(problem_fuzzer PRIVATE -fsanitize=fuzzer)
