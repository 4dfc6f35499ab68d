# shr register --shard I/N and shr merge, shr maps and reconstruct --shard, on cli_dataset (6
# samples; the FNV-1a of their ids puts 3 in each of 2 shards, 2 in each of 3, none in shard 0
# of 1000).
set(cli_shards ${SHR_TEST_OUTPUT_DIR}/cli_shards)
add_test(NAME cli.shard.registers_the_shards
         COMMAND sh -c "rm -rf ${cli_shards} && mkdir -p ${cli_shards} && cd ${cli_shards} && ${shr} register ${cli_dataset} --threads 1 --csv one.csv --json one.json > one.txt && ${shr} register ${cli_dataset} --threads 1 --shard 0/2 --csv s0.csv --json s0.json && ${shr} register ${cli_dataset} --threads 2 --shard 1/2 --csv s1.csv --json s1.json && ${shr} register ${cli_dataset} --quiet --shard 1/2 --seed 5 --json seed5.json && ${shr} register ${cli_dataset} --quiet --shard 0/3 --json s0of3.json")
set_tests_properties(cli.shard.registers_the_shards PROPERTIES FIXTURES_REQUIRED cli_dataset FIXTURES_SETUP cli_shards
                     PASS_REGULAR_EXPRESSION "shard 0/2: 3 of the dataset's 6 entries.*shard 1/2: 3 of the dataset's 6 entries")
# The merge of the shards (given out of order) is the one run: the same table, the same CSV and
# JSON, rows in the same order. The registration's time (time_ms) is measured, so it is left out
# of that comparison; the next test shows the merge copies it, and every other number, exactly.
add_test(NAME cli.shard.merge_gives_one_runs_table_csv_and_json
         COMMAND sh -c "cd ${cli_shards} && ${shr} merge s1.json s0.json --csv merged.csv --json merged.json > merged.txt && cut -d, -f1-16,18 one.csv > one.cut && cut -d, -f1-16,18 merged.csv > merged.cut && cmp one.cut merged.cut && grep -v '^read and registered\\|^wrote' one.txt > one.table && grep -v '^merged\\|^wrote' merged.txt > merged.table && diff one.table merged.table && grep -v '\"command\"\\|\"time_ms\"' one.json > one.cut.json && grep -v '\"command\"\\|\"time_ms\"' merged.json > merged.cut.json && diff one.cut.json merged.cut.json && grep -c '^ *25%' merged.table")
# The tables' lines of cli_dataset's one level (25 %): the scores', FP-net's and FP-net+SHR's.
set_tests_properties(cli.shard.merge_gives_one_runs_table_csv_and_json PROPERTIES FIXTURES_REQUIRED cli_shards
                     PASS_REGULAR_EXPRESSION "^3\n$")
add_test(NAME cli.shard.merge_keeps_every_number
         COMMAND sh -c "cd ${cli_shards} && ${shr} register ${cli_dataset} --threads 1 --quiet --shard 0/1 --csv all.csv --json all.json && ${shr} merge all.json --quiet --csv all.merged.csv && cmp all.csv all.merged.csv && ${shr} merge s0.json s1.json --quiet --csv both.csv && tail -n +2 s0.csv > rows && tail -n +2 s1.csv >> rows && sort rows > rows.sorted && tail -n +2 both.csv | sort > both.sorted && cmp rows.sorted both.sorted && wc -l < both.sorted")
set_tests_properties(cli.shard.merge_keeps_every_number PROPERTIES FIXTURES_REQUIRED cli_shards
                     PASS_REGULAR_EXPRESSION "^ *30\n$")
# Every sample in exactly one shard, for N = 1, 2, 3; shard 0 of 1000 gets none and says so.
add_test(NAME cli.shard.shards_partition_the_dataset
         COMMAND sh -c "cd ${cli_shards} && grep ',FP(All),' one.csv | cut -d, -f1 | sort > ids && for n in 1 2 3; do rm -f ids.$n; i=0; while [ $i -lt $n ]; do ${shr} register ${cli_dataset} --quiet --shard $i/$n --csv p.csv --json p.json || exit 1; grep ',FP(All),' p.csv | cut -d, -f1 >> ids.$n; i=$((i+1)); done; sort ids.$n | cmp - ids || exit 1; done; ${shr} register ${cli_dataset} --shard 0/1000 --json empty.json && ${shr} merge empty.json 2>&1; echo exit=$?")
set_tests_properties(cli.shard.shards_partition_the_dataset PROPERTIES FIXTURES_REQUIRED cli_shards
                     PASS_REGULAR_EXPRESSION "shard 0/1000: 0 of the dataset's 6 entries \\(none: an empty result\\)\nwrote empty.json \\(0 rows\\)\nshr: shard 1/1000 is missing[^\n]*\nexit=1\n$")
# Each case "NAME;ARGUMENTS;EXPECTED" of a refusal: `shr COMMAND ARGUMENTS` in DIR (after
# FIXTURE) prints EXPECTED (a regular expression) and exits with STATUS.
function(shr_refusal_tests prefix command dir fixture status)
  list(LENGTH ARGN length)
  math(EXPR last "${length} - 1")
  foreach(i RANGE 0 ${last} 3)  # the cases' three fields come as one list
    math(EXPR j "${i} + 1")
    math(EXPR k "${i} + 2")
    list(GET ARGN ${i} name)
    list(GET ARGN ${j} arguments)
    list(GET ARGN ${k} expected)
    add_test(NAME cli.shard.${prefix}_refuses_${name}
             COMMAND sh -c "cd ${dir} && ${shr} ${command} ${arguments} 2>&1; echo exit=$?")
    set_tests_properties(cli.shard.${prefix}_refuses_${name} PROPERTIES FIXTURES_REQUIRED ${fixture}
                         PASS_REGULAR_EXPRESSION "${expected}.*exit=${status}\n$")
  endforeach()
endfunction()
shr_refusal_tests(merge merge ${cli_shards} cli_shards 1
  "a_missing_shard;s0.json;^shr: shard 1/2 is missing \\(1 of the 2 shards of s0.json's run given\\)"
  "a_duplicate_shard;s0.json s1.json s0.json;^shr: s0.json: shard 0/2 again \\(s0.json is it too\\)"
  "shards_of_other_settings;s0.json seed5.json;^shr: seed5.json: not a shard of the run of s0.json: its setting 'seed' is '5', not '[0-9]+'"
  "shards_of_another_count;s0.json s0of3.json;^shr: s0of3.json: not a shard of the run of s0.json: shard 0/3, of 2 shards there"
  "an_output_that_is_a_shard;s0.json s1.json --json ./s1.json;^shr: --json ./s1.json: is the shard s1.json, an input of the merge")
foreach(bad "3_of_2;3/2;the shards of 2 are 0/2 to 1/2" "0_of_0;0/0;has no shards" "a_of_b;a/b;is not a shard I/N"
            "minus_1_of_2;-1/2;is not a shard I/N")
  list(GET bad 0 name)
  list(GET bad 1 value)
  list(GET bad 2 expected)
  add_test(NAME cli.shard.refuses_${name}
           COMMAND sh -c "${shr} register ${cli_dataset} --shard=${value} --json ${SHR_TEST_OUTPUT_DIR}/cli_bad_shard.json 2>&1; echo exit=$?")
  set_tests_properties(cli.shard.refuses_${name} PROPERTIES FIXTURES_REQUIRED cli_dataset
                       PASS_REGULAR_EXPRESSION "--shard: [^\n]*${expected}[^\n]*\n.*exit=2\n$")
endforeach()
# 23 files: 6 samples and dataset.json, one sample without maps (its eyes under the patch,
# YuNet finds no face: not found).
add_test(NAME cli.shard.maps_and_reconstruct_write_what_one_run_writes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sharded_datasets.sh ${shr} ${shr_test_python}
                 ${cli_dataset} ${SHR_TEST_OUTPUT_DIR}/cli_sharded_datasets)
set_tests_properties(cli.shard.maps_and_reconstruct_write_what_one_run_writes PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "maps: 2 shards wrote the files of one run, byte for byte \\(23 files\\)\nall 2 shards: reconstructed 6 samples.*reconstruct: 2 shards wrote the samples and dataset.json of one run\n31\nshr: --out rec.two: holds the samples of another run of shr reconstruct \\(--iterations 1 here, 5 there\\). choose another folder, or remove that one\n$")
# shr train-visibility: 2 shards' observations merged fit the model of one run, byte for byte,
# and report the same.
set(cli_vis_shards ${SHR_TEST_OUTPUT_DIR}/cli_visibility_shards)
add_test(NAME cli.shard.train_visibility_merged_fits_one_runs_model
         COMMAND sh -c "rm -rf ${cli_vis_shards} && mkdir -p ${cli_vis_shards} && cd ${cli_vis_shards} && ${shr} train-visibility ${cli_dataset} --out one.json > one.txt && ${shr} train-visibility ${cli_dataset} --shard 1/2 --observations o1.json && ${shr} train-visibility ${cli_dataset} --shard 0/2 --observations o0.json && ${shr} train-visibility --merge o1.json o0.json --out merged.json > merged.txt && cmp one.json merged.json && grep -v '^wrote' one.txt > one.report && grep -v '^wrote' merged.txt | diff one.report - && cp ${cli_dataset}/000000.fp.npy bad.npy && sed 's/o0.npy/bad.npy/' o0.json > bad.json && echo same model and report")
set_tests_properties(cli.shard.train_visibility_merged_fits_one_runs_model PROPERTIES
                     FIXTURES_REQUIRED cli_dataset FIXTURES_SETUP cli_vis_shards
                     PASS_REGULAR_EXPRESSION "shard 1/2: 3 of the 6 entries observed. wrote o1.json\n.*shard 0/2: 3 of the 6 entries observed. wrote o0.json\n.*same model and report\n$")
shr_refusal_tests(train_visibility train-visibility ${cli_vis_shards} cli_vis_shards [12]
  "a_missing_shard;--merge o0.json --out x.json;shard 1/2 is missing \\(1 of the 2 shards of o0.json's run given\\)"
  "a_shard_twice;--merge o0.json o1.json o0.json --out x.json;o0.json: shard 0/2 again \\(o0.json is it too\\)"
  "merge_with_a_dataset;${cli_dataset} --merge o0.json --out x.json;--merge: takes the shards' observations in place of DATASET and --shard"
  "shard_without_observations;${cli_dataset} --shard 0/2;--shard: and --observations go together"
  "not_observations;--merge one.json --out x.json;one.json: field 'format' is"
  "rows_of_another_width;--merge bad.json --out x.json;bad.npy: not rows of 25 columns")
add_test(NAME cli.shard.needs_json COMMAND sh -c "${shr} register ${cli_dataset} --shard 0/2 2>&1; echo exit=$?")
set_tests_properties(cli.shard.needs_json PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "--shard requires --json.*exit=2\n$")
