#!/usr/bin/env bash
# No instruction whose result depends on the CPU's maker or model: the reciprocal and
# reciprocal-square-root estimates (SSE/AVX rcp*, rsqrt*, AVX-512 rcp14/rsqrt14/rcp28/rsqrt28).
# -ffast-math emits them for vectorised division and sqrt; AMD and Intel round them differently,
# so a binary holding one gives different trajectories on different machines of the same ISA level.
set -euo pipefail
pattern='[[:space:]]v?(rcp|rsqrt)(14|28)?[ps][sdh][[:space:]]'
status=0
for file in "$@"; do
  hits=$(objdump -d --no-show-raw-insn "$file" | grep -cE "$pattern" || true)
  echo "$file: $hits"
  if [ "$hits" -gt 0 ]; then
    objdump -d --no-show-raw-insn "$file" | grep -E "$pattern|>:$" | grep -B1 -E "$pattern" | head -20
    status=1
  fi
done
exit $status
