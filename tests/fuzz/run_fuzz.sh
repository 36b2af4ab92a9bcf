#!/bin/sh
# run_fuzz.sh SOURCE_DIR BUILD_DIR build|las|ascii
#   build: configure and compile the clang fuzz build, write the corpus.
#   las/ascii: run that fuzzer for a bounded number of runs over the corpus.
# Exits 77 (CTest: skipped) when clang++ or libFuzzer is not available.
set -eu
src=$1 out=$2 what=$3
command -v clang++ >/dev/null 2>&1 || { echo "clang++ not found: fuzzing skipped"; exit 77; }
case $what in
  build)
    printf 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }\n' >"$out.probe.cpp"
    if ! clang++ -fsanitize=fuzzer,address "$out.probe.cpp" -o "$out.probe" 2>/dev/null; then
      rm -f "$out.probe.cpp"; echo "clang++ has no libFuzzer runtime: fuzzing skipped"; exit 77
    fi
    rm -f "$out.probe.cpp" "$out.probe"
    cmake -S "$src/tests/fuzz" -B "$out" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
    cmake --build "$out" -j2
    rm -rf "$out/corpus"
    "$out/make_corpus" "$out/corpus"
    ;;
  las|ascii)
    bin="$out/fuzz_$what"
    [ -x "$bin" ] || { echo "$bin was not built (its reader is not in this tree): skipped"; exit 77; }
    work="$out/work_$what"
    rm -rf "$work"; mkdir -p "$work"
    # -rss_limit_mb keeps a lying header from hiding behind a big allocation; -timeout catches hangs.
    "$bin" -runs=20000 -max_total_time=60 -timeout=10 -rss_limit_mb=1024 -max_len=4096 \
      -artifact_prefix="$out/crash_$what-" "$work" "$out/corpus/$what"
    ;;
esac
