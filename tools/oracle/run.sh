#!/bin/sh
# tools/oracle/run.sh — rebuild the hit-routine oracle and regenerate
# tests/data/oracle/*.txt.  Needs gcc (or $CC), GMP and MPFR
# (apt-get install libgmp-dev libmpfr-dev); the test suite itself does not.
#
#   sh tools/oracle/run.sh
#
# 1. builds gen_oracle (MPFR, 1024 bits) and check_oracle (exact GMP
#    rationals + Sturm sequences, independent code),
# 2. generates the data into a temporary directory,
# 3. checks it independently — any disagreement aborts and leaves the
#    committed data untouched,
# 4. installs it into tests/data/oracle/.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cc=${CC:-gcc}
flags="-std=c99 -O2 -Wall -Wextra -Wpedantic"
work=$(mktemp -d "${TMPDIR:-/tmp}/rt-oracle.XXXXXX")
trap 'rm -rf "$work"' EXIT INT TERM

$cc $flags "$here/gen_oracle.c" -o "$work/gen_oracle" -lmpfr -lgmp -lm
$cc $flags "$here/check_oracle.c" -o "$work/check_oracle" -lgmp -lm
mkdir "$work/data"
"$work/gen_oracle" "$work/data"
"$work/check_oracle" "$work/data"
mkdir -p "$root/tests/data/oracle"
cp "$work/data"/*.txt "$root/tests/data/oracle/"
echo "run.sh: oracle data regenerated and checked in $root/tests/data/oracle" >&2
