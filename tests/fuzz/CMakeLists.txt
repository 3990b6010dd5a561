# One libFuzzer target for every file format (fuzz_formats.cpp; the environment variable
# WBGRASP_FUZZ_FORMAT picks the parser at run time, so the parsers are compiled once). Clang only
# (-fsanitize=fuzzer); with ASan and UBSan. scripts/fuzz.sh builds it in build/fuzz and runs it
# once per format on that format's seed corpus of shipped files.
add_executable(fuzz_formats fuzz_formats.cpp)
target_link_libraries(fuzz_formats PRIVATE wbgrasp::core)
target_compile_options(fuzz_formats PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                                            -fno-omit-frame-pointer -O1 -g1)
target_link_options(fuzz_formats PRIVATE -fsanitize=fuzzer,address,undefined)
set_target_properties(fuzz_formats PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
