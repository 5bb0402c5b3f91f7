#!/bin/sh
# The twin's sensitivity study (docs/experiment.md): one parameter changed at a time (two
# values each besides the default), each run compared with `shakebox experiment`, and a
# table of stripes, coarsening and sticking spheres written to OUT/sensitivity.md.
#
#   examples/experiment_sensitivity.sh --from-start OUT [shakebox binary]
#       the protocol from its start (examples/experiment.toml): 10 s of fluidisation, then
#       the recording's first 300 s at 3 Hz / 1 cm.
#   examples/experiment_sensitivity.sh TWIN_RUN SNAPSHOT_STEP OUT [shakebox binary]
#       60 s at 3 Hz / 1 cm from a twin run's full snapshot at a turning point of the
#       recording (examples/experiment_sensitivity.toml).
#
# JOBS=N runs N variants at once (one thread each); a variant whose run completed is not
# run again, so the script can be started again after an interruption.
set -eu
here=$(dirname "$0")
if [ "${1:-}" = --from-start ]; then
  mode=start; out=$2; sb=${3:-build/shakebox}
  config="$here/experiment.toml"
  set --
  base="--set run.duration=310"
  recording_start=10
else
  mode=state; twin=$1; step=$2; out=$3; sb=${4:-build/shakebox}
  config="$here/experiment_sensitivity.toml"
  snapshot=$(printf '%s/snapshots/snapshot_%08d.h5' "$twin" "$step")
  [ -f "$snapshot" ] || { echo "no snapshot $snapshot" >&2; exit 2; }
  base="--set system.initial_state=$snapshot"
  recording_start=0
fi
jobs=${JOBS:-1}
variants='default walls.friction=0.3 walls.friction=1.0 material.friction=0.3 material.friction=1.0
          material.rolling_friction=8.5e-5 material.rolling_friction=8.5e-4
          material.tangential_damping=0.0007 material.tangential_damping=0.07'
mkdir -p "$out"

completed() { [ -f "$1/summary.json" ] && grep -q '"completed"' "$1/summary.json"; }

running=0
for v in $variants; do
  dir="$out/$(echo "$v" | tr '=' '_')"
  completed "$dir" && continue
  change=""
  [ "$v" = default ] || change="--set $v"
  # shellcheck disable=SC2086 # base and change are option lists
  "$sb" run "$config" --out "$dir" --overwrite --quiet --threads 1 $base $change &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait; running=0; fi
done
wait

table="$out/sensitivity.md"
if [ "$mode" = start ]; then
  printf '| variant | stripes at 10 s | at 100 s | at 300 s | drift 10-200 s (cm) | stripes in end zones | in stripes keeping place | outside keeping place | spheres on others |\n|---|---|---|---|---|---|---|---|---|\n' > "$table.tmp"
else
  printf '| variant | stripes at 60 s | in stripes keeping place | outside keeping place | spheres on others |\n|---|---|---|---|---|\n' > "$table.tmp"
fi
for v in $variants; do
  dir="$out/$(echo "$v" | tr '=' '_')"
  completed "$dir" || { echo "$dir: run did not complete" >&2; exit 1; }
  "$sb" experiment "$dir" --recording-start "$recording_start" --out "$dir/experiment" > /dev/null
  /usr/bin/python3 - "$dir/experiment" "$v" "$mode" >> "$table.tmp" <<'PY'
import csv, json, os, sys
folder, variant, mode = sys.argv[1:4]
j = json.load(open(os.path.join(folder, "experiment.json")))
rows = [(float(r["time_s"]), int(r["stripes"])) for r in csv.DictReader(open(os.path.join(folder, "stripes.csv")))]
def stripes_near(t, half_width=2.5):
    # the median over +-2.5 s: a single frame's count flickers where a band is near the threshold
    near = sorted(n for s, n in rows if abs(s - t) <= half_width)
    return near[len(near) // 2] if near else "-"
fmt = lambda x, scale=1.0: "-" if x is None else f"{x * scale:.3g}"
m, jo = j["moving_with_floor"], j["jump_overs"]
tail = [fmt(m["share_in_stripes"]), fmt(m["share_outside_stripes"]), f"{jo['most_spheres_on_others_in_a_frame']:g}"]
if mode == "start":
    cells = [stripes_near(10.0), stripes_near(100.0), stripes_near(j["recorded_s"] - 2.5),
             fmt(j["drift"]["from_10_to_200_s_m"], 100.0), fmt(j["end_zones"]["share_of_stripes_in_end_zones"])]
else:
    cells = [stripes_near(j["recorded_s"] - 2.5)]
print("| " + " | ".join([variant] + [str(c) for c in cells] + tail) + " |")
PY
done
mv "$table.tmp" "$table"
cat "$table"
