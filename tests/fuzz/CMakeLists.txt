# The fuzz corpus (tests/fuzz/corpus, made by scripts/fuzz_corpus): mutated case files and --set
# values, each run by the program under a time limit; any exit status other than 0, 2 or 3 (or
# 143 from the limit's own SIGTERM), any signal, sanitizer report or hang fails.  The corpus is
# split into shards that run side by side.
set(PARTICULA_FUZZ_SHARDS 12)
if(PARTICULA_SANITIZE)
  set(fuzz_limit 20)
else()
  set(fuzz_limit 4)
endif()
math(EXPR last "${PARTICULA_FUZZ_SHARDS} - 1")
foreach(shard RANGE ${last})
  add_test(NAME fuzz.corpus.${shard}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.sh" $<TARGET_FILE:particula>
                   "${CMAKE_CURRENT_SOURCE_DIR}/corpus" ${shard} ${PARTICULA_FUZZ_SHARDS})
  set_tests_properties(fuzz.corpus.${shard} PROPERTIES LABELS unit TIMEOUT 600
                       ENVIRONMENT "PARTICULA_FUZZ_LIMIT=${fuzz_limit}")
endforeach()
