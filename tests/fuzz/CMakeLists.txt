# tests/fuzz — fuzzing the input readers (docs/testing.md).
# Every folder corpus/<name>/ is the seed corpus of one target <name> (fuzz_entries.cpp):
#   - every build: fuzz/CorpusReplay.* replays every corpus file through its reader (GCC too);
#   - VBI_FUZZ=ON (clang): fuzz_<name> is a libFuzzer binary, and the test fuzz_<name> runs it
#     for VBI_FUZZ_SECONDS, new inputs kept in <build>/fuzz/<name>/corpus, crashes written
#     beside it (crash-<sha1>), the seed folder left untouched.
# The option validators of the CLI (src/vbi/commandline/option_checks.cpp) are compiled in too: the
# option_values target feeds them.
add_library(vbi_fuzz_entries STATIC fuzz_entries.cpp )
target_link_libraries(vbi_fuzz_entries PUBLIC vbi)  # every layer, with the studies registered (their experiment keys)
target_include_directories(vbi_fuzz_entries PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_include_directories(vbi_fuzz_entries SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
target_compile_options(vbi_fuzz_entries PRIVATE -Wall -Wextra)

add_executable(fuzz_corpus_replay_test corpus_replay_test.cpp)
target_link_libraries(fuzz_corpus_replay_test PRIVATE vbi_fuzz_entries GTest::gtest_main)
gtest_discover_tests(fuzz_corpus_replay_test WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                     DISCOVERY_TIMEOUT 60 TEST_PREFIX "fuzz/" PROPERTIES LABELS replay)

if(VBI_FUZZ)
  set(VBI_FUZZ_SECONDS 20 CACHE STRING "How long each fuzz_<name> test fuzzes [s]")
  file(GLOB names LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/corpus
       ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*)
  add_custom_target(vbi_fuzzers)
  foreach(name ${names})
    add_executable(fuzz_${name} fuzz_target.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE VBI_FUZZ_TARGET="${name}")
    target_link_libraries(fuzz_${name} PRIVATE vbi_fuzz_entries)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(vbi_fuzzers fuzz_${name})
    set(work ${CMAKE_BINARY_DIR}/fuzz/${name})
    file(MAKE_DIRECTORY ${work}/corpus)
    # -timeout: one input taking longer is a hang; -rss_limit_mb: runaway memory is a bug too.
    add_test(NAME fuzz_${name}
             COMMAND fuzz_${name} ${work}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                     -max_total_time=${VBI_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                     -artifact_prefix=${work}/ -print_final_stats=1)
    math(EXPR limit "${VBI_FUZZ_SECONDS} * 3 + 60")
    set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT ${limit})
  endforeach()
endif()
