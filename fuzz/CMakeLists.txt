# libFuzzer targets (docs/robustness.md), built with clang in the sanitizer build (the preset
# asan of CMakePresets.json, build-asan/), which runs the whole test suite too.
# `make fuzz` and `make fuzz-smoke` build and run them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SALTO_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

# everything the fuzzers run is instrumented for coverage, ASan and UBSan; UBSan aborts so that
# libFuzzer reports it like a crash. The tests link the same instrumented library: the
# sanitizer runtime answers its coverage hooks when libFuzzer is not linked.
set(SALTO_FUZZ_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
foreach(library salto_core salto_io)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link ${SALTO_FUZZ_SANITIZE})
endforeach()
target_compile_options(salto_app PRIVATE -fsanitize=fuzzer-no-link ${SALTO_FUZZ_SANITIZE})

# the CSV files the seeds name, gathered in one folder that ParseDive resolves them against
file(GLOB SALTO_FUZZ_CSV CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/tests/bad/*.csv ${PROJECT_SOURCE_DIR}/examples/*.csv)
file(COPY ${SALTO_FUZZ_CSV} DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/csv)

function(salto_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${SALTO_FUZZ_SANITIZE})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${SALTO_FUZZ_SANITIZE})
  target_link_libraries(${name} PRIVATE salto::salto)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

salto_fuzzer(dive_file_fuzzer)
target_compile_definitions(dive_file_fuzzer PRIVATE
  SALTO_FUZZ_CSV_DIR="${CMAKE_CURRENT_BINARY_DIR}/csv")

# the body readers: .bioMod models and Yeadon measurement files
salto_fuzzer(biomod_fuzzer)
salto_fuzzer(yeadon_file_fuzzer)

# the salto command's own parser: salto_app (apps/app.hpp), instrumented like the library
salto_fuzzer(command_line_fuzzer)
target_link_libraries(command_line_fuzzer PRIVATE salto_app nlohmann_json::nlohmann_json)
