#!/usr/bin/env bash
# Shows that the float batch loops of modified Schlick in schlickbrdf_bench use packed AVX
# instructions: disassembles the out-of-line copies that bench/cpu_vector.cpp instantiates
# (compiled with the bench's flags, -O3 -march=native, no -ffast-math) and counts the packed
# single-precision divides, square roots, multiplies and adds on ymm/zmm registers. Exit status 1
# when brdf_batch<modified_schlick, float> or brdf_batch<modified_schlick_half, float> has no
# packed vdivps (the half-vector loop's square roots are packed too: batch.hpp, packed_sqrt).
#   bench/check_vectorized.sh [path/to/schlickbrdf_bench]
set -euo pipefail
bin="${1:-build/bin/schlickbrdf_bench}"
status=0
# model ids: 0 modified_schlick, 1 modified_schlick_half, 2 schlick (for comparison;
# bench/cpu_vector.cpp instantiates all three). brdf_batch of a half-vector model is a jump to
# detail::half_brdf_batch, whose body is the loop (the fourth field: the nested namespace).
for case in brdf_batch:0:modified_schlick lobe_batch:0:modified_schlick half_brdf_batch:1:modified_schlick_half:6detail \
            brdf_batch:2:schlick; do
  IFS=: read -r fn id name ns <<<"$case"
  sym=$(nm "$bin" | awk -v f="$fn" -v id="$id" -v ns="${ns:-}" \
    '$3 ~ ("^_ZN11schlickbrdf" ns length(f) f "ILNS_5modelE" id "EfEEv") {print $3}' | head -n 1)
  if [ -z "$sym" ]; then
    echo "$fn<$name, float>: symbol not found in $bin" >&2
    exit 1
  fi
  asm=$(objdump -d --no-show-raw-insn "--disassemble=$sym" "$bin")
  div=$(grep -cE 'vdivps.*%[yz]mm' <<<"$asm" || true)
  sqrt=$(grep -cE 'vsqrtps.*%[yz]mm' <<<"$asm" || true)
  mul=$(grep -cE 'vmulps.*%[yz]mm' <<<"$asm" || true)
  fma=$(grep -cE 'vf(n)?m(add|sub)[0-9]+ps.*%[yz]mm' <<<"$asm" || true)
  scalar_div=$(grep -cE 'vdivss' <<<"$asm" || true)
  calls=$(grep -cE '\bcall' <<<"$asm" || true)
  # The main vector loop: the instructions between the first packed load and its backward jump.
  body=$(awk '/vmovups \(.*%[yz]mm/ && !start {start=1} start {n++} start && /[[:space:]]j(ne|nz|b)[[:space:]]/ {print n; exit}' <<<"$asm")
  echo "$fn<$name, float>: packed vdivps ${div}, vsqrtps ${sqrt}, vmulps ${mul}, FMA ${fma} on ymm/zmm;" \
       "scalar vdivss ${scalar_div} (remainder loop); calls ${calls}; main loop ${body:-?} instructions"
  [ "$fn" != lobe_batch ] && [ "$id" != 2 ] && [ "$div" -eq 0 ] && status=1
done
exit $status
