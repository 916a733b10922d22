# libFuzzer harnesses, one per reader of files (ROBUSTNESS.md). Built in the sanitizer tree only
# (SWEEPWATCH_BUILD_FUZZERS needs clang++ and SWEEPWATCH_SANITIZE=address,undefined: the top-level
# CMakeLists.txt compiles everything with -fsanitize=fuzzer-no-link as well). For each harness H:
#   fuzz_H                       the harness (libFuzzer's main, -fsanitize=fuzzer)
#   fuzz.regression.H.FILE       ctest: runs regressions/H/FILE once (every input that ever failed)
#   fuzz.run.H                   ctest, label `fuzz`: a bounded run from the seeds
#   fuzz-long                    target: every harness in turn for SWEEPWATCH_FUZZ_LONG_SECONDS
#   fuzzers                      target: every harness and the generated seeds (what ctest -L fuzz needs)
# Working corpora grow in BUILD/fuzz/corpus/H; what a run finds lands in BUILD/fuzz/findings/H/.

set(SWEEPWATCH_FUZZ_SECONDS 20 CACHE STRING "Duration of each bounded fuzz run in ctest (label fuzz), seconds")
set(SWEEPWATCH_FUZZ_LONG_SECONDS 600 CACHE STRING "Duration of each harness in the fuzz-long target, seconds")

set(harnesses bvh upper_body_text keypoint_json recording_jsonl trajectory_csv robot_sweep_cache scenario suite body_profile urdf datagram dds_sample)

# Seeds from the repository, by path from its root: linked into BUILD/fuzz/seeds/H, not copied.
set(seeds_bvh data/mocap/cmu/07_01.bvh data/mocap/cmu/62_08.bvh data/mocap/cmu/79_13.bvh data/mocap/bvh11/scaled_131_01.bvh)
set(seeds_upper_body_text
  data/skeleton/openpose_realsense_assembly/Task1/Human1/trial1.txt
  data/skeleton/openpose_realsense_assembly/Task2/Human2/trial1.txt)
set(seeds_recording_jsonl tests/data/truncated.jsonl tests/data/golden/task3-walks-out-of-the-way-clear.events.jsonl)
set(seeds_trajectory_csv
  data/robot/ur5_recorded/Movement_No1/log_q_actual.csv
  data/robot/ur5_recorded/Movement_No2/log_q_actual.csv
  data/robot/ur5_recorded/Movement_No1/log_tool_vector.csv)
set(seeds_scenario
  scenarios/fig7-still-robot-touched.yaml
  scenarios/task1-mixing-across-clear.yaml
  scenarios/task2-hammering-in-front-collision.yaml
  scenarios/task3-walks-out-of-the-way-clear.yaml)
set(seeds_suite evaluation/suite.yaml)
# Written once from the first frames of data/mocap/cmu/07_01.bvh and the built-in UR5 (they do not
# change with the code): fuzz/seeds/.
set(seeds_keypoint_json fuzz/seeds/keypoint_json/openpose.json fuzz/seeds/keypoint_json/coco17.json)
set(seeds_urdf fuzz/seeds/urdf/ur5.urdf)
set(seeds_datagram fuzz/seeds/datagram/skeleton.json fuzz/seeds/datagram/joint_state.json fuzz/seeds/datagram/verdict.json)
# One sample of each DDS type as `play` and `watch` write it (the type byte, then the CDR
# payload), written once (they change only with idl/) by serialising to_dds of a made-up frame,
# joint state and slow verdict with the generated type support.
set(seeds_dds_sample fuzz/seeds/dds_sample/skeleton_frame.bin fuzz/seeds/dds_sample/joint_state.bin fuzz/seeds/dds_sample/verdict.bin)
# Formats that follow the code's own version get seeds written by fuzz_make_seeds at build time
# (make_seeds.cpp): recording_jsonl (a recording besides the files above), robot_sweep_cache,
# body_profile.
set(generated_seeds recording_jsonl robot_sweep_cache body_profile)

# libFuzzer truncates longer seeds to -max_len: the bundled recordings are 0.1–1 MB, their heads
# (hierarchy, first rows) are what the mutations work on; 0 leaves libFuzzer's choice.
set(max_len_bvh 16384)
set(max_len_upper_body_text 8192)
set(max_len_trajectory_csv 8192)
set(max_len_recording_jsonl 4096)
set(max_len_datagram 4097)  # one past kMaxDatagramBytes: the oversize refusal is reached too

set(fuzz_options -rss_limit_mb=2048 -timeout=10)
# A third-party leak is suppressed (the file says which and why); the harnesses' own are findings.
set(fuzz_env LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp)

add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE sweepwatch::core sweepwatch_warnings)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated_seeds)
add_custom_command(OUTPUT ${generated_dir}/stamp
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 $<TARGET_FILE:fuzz_make_seeds> ${generated_dir} ${PROJECT_SOURCE_DIR}/data
  COMMAND ${CMAKE_COMMAND} -E touch ${generated_dir}/stamp
  DEPENDS fuzz_make_seeds
  COMMENT "Writing the generated fuzz seeds"
  VERBATIM)
add_custom_target(fuzz_seeds ALL DEPENDS ${generated_dir}/stamp)

set(long_commands)
foreach(h IN LISTS harnesses)
  add_executable(fuzz_${h} fuzz_${h}.cpp)
  target_link_libraries(fuzz_${h} PRIVATE sweepwatch::core sweepwatch_warnings)
  if(h STREQUAL "dds_sample")
    target_link_libraries(fuzz_${h} PRIVATE sweepwatch::dds)
  endif()
  target_compile_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${h} PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(fuzz_${h} fuzz_seeds)

  set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds/${h})
  set(corpus_dir ${CMAKE_CURRENT_BINARY_DIR}/corpus/${h})
  set(findings_dir ${CMAKE_CURRENT_BINARY_DIR}/findings/${h})
  file(MAKE_DIRECTORY ${seed_dir} ${corpus_dir} ${findings_dir})
  foreach(s IN LISTS seeds_${h})
    string(REPLACE "/" "_" link ${s})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${s} ${seed_dir}/${link} SYMBOLIC)
  endforeach()
  set(corpora ${corpus_dir} ${seed_dir})
  if(h IN_LIST generated_seeds)
    list(APPEND corpora ${generated_dir}/${h})
  endif()
  set(run_options ${fuzz_options} -artifact_prefix=${findings_dir}/ -print_final_stats=1)
  if(DEFINED max_len_${h})
    list(APPEND run_options -max_len=${max_len_${h}})
  endif()

  add_test(NAME fuzz.run.${h} COMMAND fuzz_${h} -max_total_time=${SWEEPWATCH_FUZZ_SECONDS} ${run_options} ${corpora})
  math(EXPR test_timeout "${SWEEPWATCH_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz.run.${h} PROPERTIES LABELS fuzz TIMEOUT ${test_timeout} ENVIRONMENT "${fuzz_env}")

  file(GLOB regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h}/*)
  foreach(r IN LISTS regressions)
    get_filename_component(name ${r} NAME)
    add_test(NAME fuzz.regression.${h}.${name} COMMAND fuzz_${h} ${fuzz_options} ${r})
    set_tests_properties(fuzz.regression.${h}.${name} PROPERTIES LABELS fuzz-regression TIMEOUT 120 ENVIRONMENT "${fuzz_env}")
  endforeach()

  list(APPEND long_commands COMMAND ${CMAKE_COMMAND} -E env ${fuzz_env} $<TARGET_FILE:fuzz_${h}> -max_total_time=${SWEEPWATCH_FUZZ_LONG_SECONDS} ${run_options} ${corpora})
endforeach()

list(TRANSFORM harnesses PREPEND fuzz_ OUTPUT_VARIABLE harness_targets)
add_custom_target(fuzzers DEPENDS ${harness_targets} fuzz_seeds)

# cmake --build BUILD --target fuzz-long [-DSWEEPWATCH_FUZZ_LONG_SECONDS=... at configure time]:
# every harness in turn, one core; stops at the first harness that finds something.
add_custom_target(fuzz-long ${long_commands}
  COMMENT "Fuzzing each harness for ${SWEEPWATCH_FUZZ_LONG_SECONDS} s (findings in ${CMAKE_CURRENT_BINARY_DIR}/findings)"
  USES_TERMINAL VERBATIM)
