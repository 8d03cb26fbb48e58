#!/bin/sh
# Calibration of the illustrative flat design (issue 6 item 7; axisym/README.md, "Calibration").
# The one geometric scale is the membrane thickness: the proposal's 0.5 mm (tip) to 1.5 mm (rim),
# ../shared/reference/illustrative-designs.md, times s. The flanges move out with the membrane
# surfaces, so that the gaps at rest (1.36 mm at the tip, 2.75 mm at the rim) stay those of the
# proposal, and the holder stays 0.25 mm proud of the rim on both sides.
#
#   scripts/flat-calibration.sh OUTDIR s1 [s2 ...]
#
# writes OUTDIR/s<s>/design.yaml and case.yaml for every s and runs `wmbp sweep` over
# H = 50, 55, 60 mmHg ($HEADS, e.g. HEADS=50,55) at the in-vitro operating point (120 Hz, 1.06 mm; the case defaults), then
# prints one table of Q [l/min] (last period, and the mean over the later half of the periods)
# against the in-vitro points (data/validation/flat-hq-invitro.yaml).
# Extra `wmbp sweep` options (e.g. "-j 1", "--vary mesh.refinement=1.6") go in $SWEEP_OPTIONS;
# $WMBP names another wmbp binary. One s takes about 25 min on 2 cores (13 min with HEADS=50,55).
set -eu
[ $# -ge 2 ] || { echo "usage: $0 OUTDIR s1 [s2 ...]" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
wmbp="${WMBP:-$root/build/wmbp}"
reference="$root/data/validation/flat-hq-invitro.yaml"
out=$1; shift
numerics=$(sed -n '/^numerics:/,/^[^ ]/p' "$root/data/cases/pump/flat-default.yaml" | sed '$d')
mkdir -p "$out"
for s in "$@"; do
  dir="$out/s$s"; mkdir -p "$dir"
  # Membrane half-thickness grows by (s - 1) t(r) / 2: at the lower flange's inner radius r = 4
  # (t = 0.5 - 1/17 on the proposal's taper) and at r = 22 (t = 1.5).
  awk -v s="$s" 'BEGIN {
    d4 = (s - 1) * (0.5 - 1 / 17) / 2; d22 = (s - 1) * 0.75; holder = 0.75 * s + 0.25
    printf "# The flat proposal with the membrane thickness x %s, gaps kept (scripts/flat-calibration.sh).\n", s
    printf "description: flat design, membrane thickness x %s\n", s
    printf "outlet: {radius: 4, z: 0}\n"
    printf "lower_flange: {inner_z: %.9f, cone_outer_radius: 22, outer_z: %.9f}\n", 12.5 - d4, 10.5 - d22
    printf "upper_flange: {inner_radius: 4, inner_z: %.9f, outer_radius: 22, outer_z: %.9f}\n", 15.5 + d4, 17.5 + d22
    printf "housing: {inner_radius: 26, top_z: 44}\n"
    printf "inlet: {radius: 6, top_z: 54}\n"
    printf "stator: {radius: 19, top_z: 38, corner_radius: 1}\n"
    printf "magnet_ring: {inner_radius: 19.5, outer_radius: 22.5, bottom_z: 24, top_z: 32, corner_radius: 0}\n"
    printf "membrane: {inner_radius: 5, outer_radius: 22, mid_z: 14, thickness_inner: %.6f, thickness_outer: %.6f}\n", 0.5 * s, 1.5 * s
    printf "holder: {shape: annulus, inner_radius: 22, outer_radius: 24, bottom_z: %.6f, top_z: %.6f}\n", 14 - holder, 14 + holder
  }' > "$dir/design.yaml"
  # The numerics of data/cases/pump/flat-default.yaml, no field files.
  printf 'name: flat-s%s\nmodel: axisym\ndesign: design.yaml\n%s\noutput: {fields_every: 0}\nsweep: {reference: %s}\n' \
    "$s" "$numerics" "$reference" > "$dir/case.yaml"
  # shellcheck disable=SC2086
  "$wmbp" sweep "$dir/case.yaml" --vary operating_point.H_mmHg="${HEADS:-50,55,60}" ${SWEEP_OPTIONS:-} -o "$dir/sweep" > "$dir/sweep.log" 2>&1 || true
done
echo "s, H [mmHg], Q [l/min], in vitro [l/min], error, Q later periods [l/min], error"
for s in "$@"; do
  # The in-vitro points: lines "- {H_mmHg: 50, Q_l_min: 1.834}" of the reference file.
  awk -F, -v s="$s" 'FNR == NR { if (match($0, /H_mmHg: *[0-9.]+, *Q_l_min: *[-0-9.]+/)) {
                                   split(substr($0, RSTART, RLENGTH), f, /[:,] */); ref[f[2] + 0] = f[4] + 0 }
                                 next }
    FNR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    { h = $col["operating_point.H_mmHg"]; q = $col["flow_rate_l_min"]; m = $col["flow_rate_later_periods_mean_l_min"]
      r = ref[h + 0]
      if ($col["status"] != "ok") printf "%s, %s, %s, %.3f, -, -, -\n", s, h, $col["status"], r
      else printf "%s, %s, %.3f, %.3f, %+.1f %%, %.3f, %+.1f %%\n", s, h, q, r, 100 * (q - r) / r, m, 100 * (m - r) / r }' \
    "$reference" "$out/s$s/sweep/sweep.csv"
done
