# Fuzz targets (docs/fuzzing.md). Each target is one source file defining
#   extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
# and is built one of two ways:
#   FRACDEM_FUZZ=ON (clang, scripts/fuzz): fuzz_<NAME>, a libFuzzer binary; the
#     kernel and plugins are then built with -fsanitize=fuzzer-no-link (and the
#     sanitizers) through CMAKE_CXX_FLAGS, which scripts/fuzz sets.
#   otherwise (the normal g++ build): replay_<NAME>, the target linked with
#     replay_main.cpp, which runs every file of the corpus folders.
# Either way ctest runs Fuzz.<Name>ReplaysCorpusAndRegressions over the corpus
# folders and tests/fuzz/regressions/<NAME>/, so every saved crash is replayed
# by scripts/test (and under the sanitizers by scripts/test-sanitize).
option(FRACDEM_FUZZ "Build the fuzz targets as libFuzzer binaries (needs clang; scripts/fuzz)" OFF)
if(FRACDEM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FRACDEM_FUZZ=ON needs clang for libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(scripts/fuzz does), or leave it OFF for the replay programs")
endif()

set(FRACDEM_FUZZ_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# fracdem_add_fuzz_target(NAME SOURCE CORPUS_DIRS...): SOURCE relative to this
# folder; CORPUS_DIRS are seed folders (absolute); tests/fuzz/regressions/NAME/
# (which must exist, a .gitkeep will do) is added to them. Also writes
# <build>/fuzz/NAME.corpus, the folder list scripts/fuzz seeds libFuzzer with.
function(fracdem_add_fuzz_target NAME SOURCE)
  set(regressions ${FRACDEM_FUZZ_SOURCE_DIR}/regressions/${NAME})
  if(NOT IS_DIRECTORY ${regressions})
    message(FATAL_ERROR "fuzz target ${NAME}: create ${regressions}/ (a .gitkeep will do)")
  endif()
  set(dirs ${ARGN} ${regressions})
  foreach(d IN LISTS dirs)
    if(NOT IS_DIRECTORY ${d})
      message(FATAL_ERROR "fuzz target ${NAME}: corpus folder ${d} does not exist")
    endif()
  endforeach()
  # scene_loader -> SceneLoader, for the test name.
  string(REPLACE "_" ";" words ${NAME})
  set(camel "")
  foreach(w IN LISTS words)
    string(SUBSTRING ${w} 0 1 head)
    string(TOUPPER ${head} head)
    string(SUBSTRING ${w} 1 -1 tail)
    string(APPEND camel ${head}${tail})
  endforeach()
  set(test Fuzz.${camel}ReplaysCorpusAndRegressions)

  if(FRACDEM_FUZZ)
    set(target fuzz_${NAME})
    add_executable(${target} ${SOURCE})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    # libFuzzer runs every file of the folders once with -runs=0; the first
    # folder is the one it may write to, an empty one of the build, and a
    # crash file goes to the build too, never into the source tree.
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/${NAME}_replay_corpus)
    set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/${NAME}_replay_artifacts)
    file(MAKE_DIRECTORY ${scratch} ${artifacts})
    add_test(NAME ${test} COMMAND ${target} -runs=0 -timeout=20 -artifact_prefix=${artifacts}/ ${scratch} ${dirs})
  else()
    set(target replay_${NAME})
    add_executable(${target} ${SOURCE} ${FRACDEM_FUZZ_SOURCE_DIR}/replay_main.cpp)
    add_test(NAME ${test} COMMAND ${target} ${dirs})
  endif()
  target_link_libraries(${target} PRIVATE fracdem_kernel_private)
  # The catalog finds the build's plugins next to libfracdem.so: build them all.
  get_property(plugins GLOBAL PROPERTY FRACDEM_PLUGINS)
  add_dependencies(${target} fracdem_kernel ${plugins})
  # A hang ends the replay after 20 s (FRACDEM_REPLAY_TIMEOUT; libFuzzer: -timeout).
  set_tests_properties(${test} PROPERTIES TIMEOUT 120 LABELS fuzz ENVIRONMENT OMP_NUM_THREADS=1)

  string(REPLACE ";" "\n" lines "${dirs}")
  file(WRITE ${PROJECT_BINARY_DIR}/fuzz/${NAME}.corpus "${lines}\n")
endfunction()

# The scene loader and model building (fuzz_scene_loader.cpp), seeded with every
# shipped scene, every bad scene of the input tests and hand-made hostile scenes.
fracdem_add_fuzz_target(scene_loader fuzz_scene_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/seeds/scene_loader
  ${PROJECT_SOURCE_DIR}/scenes
  ${PROJECT_SOURCE_DIR}/tests/input/bad_scenes
  ${PROJECT_SOURCE_DIR}/tests/input/scenes)

# The checkpoint reader and restore (fuzz_checkpoint_reader.cpp), seeded with
# real checkpoints of its scene (make_checkpoint_seeds writes them).
fracdem_add_fuzz_target(checkpoint_reader fuzz_checkpoint_reader.cpp ${CMAKE_CURRENT_SOURCE_DIR}/seeds/checkpoint_reader)
