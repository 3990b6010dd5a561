# libFuzzer targets, one per file format, from one source (fuzz_format.cpp, WBGRASP_FUZZ_FORMAT
# picks the parser). Clang only (-fsanitize=fuzzer); with ASan and UBSan. scripts/fuzz.sh builds
# them in build/fuzz and runs each on its seed corpus of shipped files.
set(_formats object stream sequence robot database labels coefficients urdf)
set(_i 1)
foreach(_f ${_formats})
  add_executable(fuzz_${_f} fuzz_format.cpp)
  target_link_libraries(fuzz_${_f} PRIVATE wbgrasp::core)
  target_compile_definitions(fuzz_${_f} PRIVATE WBGRASP_FUZZ_FORMAT=${_i})
  target_compile_options(fuzz_${_f} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                                            -fno-omit-frame-pointer -O1 -g1)
  target_link_options(fuzz_${_f} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(fuzz_${_f} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  math(EXPR _i "${_i} + 1")
endforeach()
