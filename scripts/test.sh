#!/usr/bin/env bash
# Install the dependencies, build, and run the tests: the optimised build runs the default
# (fast) set, then an ASan+UBSan build (clang) runs the same set again, less eight long
# verification runs that the optimised build has just passed (Hertz contact, the calibration
# round trip, the default indentation, the fit chain, the two muscle fits, the quick
# validation scoreboard and the tube test's full hold: 2-20 minutes each under the
# sanitizers; their code paths run under ASan in shorter tests, the tube test's in the one
# whose skin tears), three study checks (MPI ranks, which OpenMPI's own allocations keep out
# of ASan; workers and threshold, 3 min each there: the threads, store and scheduler run under
# ASan in the resume and report checks), and the two LS-DYNA command-line runs (their reader
# and import run under ASan in the unit tests). `--all` also runs the slow validation runs
# (ctest -L slow). The sources are checked against clang-format, the headers' Doxygen
# comments (scripts/check_docs.sh), the functions' length (scripts/check_function_length.sh)
# and the module layers (scripts/check_layers.sh) first. This is the README's test command
# and what CI runs. The ASan+UBSan build is clang's, so that it also builds the readers'
# libFuzzer harnesses: each then runs 30 s (scripts/fuzz.sh, two at once on two cores).
set -euo pipefail
cd "$(dirname "$0")/.."

labels=(-L fast)
if [ "${1:-}" = "--all" ]; then labels=(); fi

bash scripts/install-deps.sh
bash scripts/check_format.sh
bash scripts/check_docs.sh
bash scripts/check_function_length.sh
cmake --preset release
bash scripts/check_layers.sh
cmake --build --preset release
ctest --preset release "${labels[@]}"

cmake --preset sanitize
cmake --build --preset sanitize
ctest --preset sanitize
bash scripts/fuzz.sh 30
