#!/usr/bin/env bash
# Runs the README's test command N times (with --no-fail-fast, so that one failing test binary
# does not hide the others) and reports every test that failed at least once: a table of runs
# and failures per test, then each failure's output.
#
#   bash scripts/flake-hunt.sh N [OUT_DIR]
#
# The logs of every run stay in OUT_DIR (default target/flake-hunt). Exit status: 0 when no test
# failed in any run, 2 when some did, 1 when the runs could not be made. Build first (the first
# run builds the tests and its time is not a test's).
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:?usage: flake-hunt.sh N [OUT_DIR]}"
out="${2:-target/flake-hunt}"
case "$runs" in '' | *[!0-9]*) echo "N must be a whole number of runs" >&2; exit 1 ;; esac
# The test command is read from the README's table, so that the hunt runs what a newcomer runs.
command=$(sed -n 's/^| run the tests | `\(.*\)` |$/\1/p' README.md)
if [ -z "$command" ]; then
    echo "README.md: no row '| run the tests | \`COMMAND\` |' in its table" >&2
    exit 1
fi
mkdir -p "$out"
rm -f "$out"/run-*.log "$out"/failures.tsv
echo "flake hunt: $runs runs of \`$command --no-fail-fast\`, logs in $out" >&2
for i in $(seq 1 "$runs"); do
    log="$out/run-$i.log"
    start=$(date +%s)
    set +e
    $command --no-fail-fast >"$log" 2>&1
    status=$?
    set -e
    echo "run $i: exit $status, $(($(date +%s) - start)) s" >&2
    # "test NAME ... FAILED" lines, with the test binary ("Running tests/cli/main.rs (…)") before them.
    awk -v run="$i" '
        /^     Running / { bin = $2 }
        /^     Running unittests / { bin = "unittests " $3 }
        / \.\.\. FAILED$/ { name = $2; print bin "\t" name "\t" run }
    ' "$log" >>"$out/failures.tsv"
    if [ "$status" -ne 0 ] && ! grep -q "test result:" "$log"; then
        echo "run $i did not reach the tests (a build error?): see $log" >&2
        exit 1
    fi
done
if [ ! -s "$out/failures.tsv" ]; then
    echo "no test failed in $runs runs"
    exit 0
fi
echo
echo "| test binary | test | failed in | of runs |"
echo "|---|---|---|---|"
sort "$out/failures.tsv" | awk -F'\t' -v runs="$runs" '
    { key = $1 "\t" $2; n[key]++ }
    END { for (k in n) { split(k, p, "\t"); print "| " p[1] " | " p[2] " | " n[k] " | " runs " |" } }
' | sort
echo
# Each failure's output: the "---- NAME stdout ----" block of the first run it failed in.
cut -f2,3 "$out/failures.tsv" | sort -u -k1,1 | while IFS=$'\t' read -r name run; do
    echo "## $name (run $run)"
    awk -v name="$name" '
        $0 == "---- " name " stdout ----" { on = 1 }
        on && /^---- / && $0 != "---- " name " stdout ----" { on = 0 }
        on && /^failures:$/ { on = 0 }
        on { print }
    ' "$out/run-$run.log"
    echo
done
exit 2
