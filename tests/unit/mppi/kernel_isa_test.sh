#!/usr/bin/env bash
# The MPPI kernels give the same bits whatever vector ISA they were compiled for. Each argument is
# a probe binary named kernel_isa_probe_<level>; a level the CPU lacks is left out (and said so),
# x86-64 (SSE2, 4 lanes) and x86-64-v3 (AVX2, 8 lanes) always run.
set -euo pipefail
flags=$(grep -m1 '^flags' /proc/cpuinfo)
has() { for f in "$@"; do [[ " $flags " == *" $f "* ]] || return 1; done; }
reference="" compared=0
for probe in "$@"; do
  level=${probe##*kernel_isa_probe_}
  case $level in
    x86-64-v4) has avx512f avx512bw avx512cd avx512dq avx512vl || { echo "$level: not on this CPU"; continue; } ;;
    x86-64-v3) has avx2 fma bmi2 movbe || { echo "$level: this CPU is below the project's level"; exit 1; } ;;
  esac
  got=$("$probe")
  echo "$level: $got"
  reference=${reference:-$got}
  [ "$got" = "$reference" ] || { echo "FAIL: $level gives other bits than ${1##*_probe_}"; exit 1; }
  compared=$((compared + 1))
done
[ "$compared" -ge 3 ] || { echo "FAIL: only $compared builds compared"; exit 1; }
echo "the same bits from $compared ISA levels"
