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

# The stripe count against time per variant (a running median over 5 s of frames), with
# the experiment's counts, next to the table.
/usr/bin/python3 - "$out" $variants <<'PY'
import csv, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
out, variants = sys.argv[1], sys.argv[2:]
fig, ax = plt.subplots(figsize=(8, 4.5), dpi=130)
last = 0.0
for v in variants:
    rows = list(csv.DictReader(open(os.path.join(out, v.replace("=", "_"), "experiment", "stripes.csv"))))
    t = np.array([float(r["time_s"]) for r in rows])
    n = np.array([int(r["stripes"]) for r in rows])
    centres = np.arange(2.5, t[-1], 1.0)
    median = [np.median(n[(t >= c - 2.5) & (t < c + 2.5)]) if np.any((t >= c - 2.5) & (t < c + 2.5)) else np.nan
              for c in centres]
    last = max(last, t[-1])
    ax.plot(centres, median, lw=2.0 if v == "default" else 1.2, label=v)
ax.plot([10, 100, 1400, 3400], [12, 9, 5, 4], "ks", label="experiment (thesis 2.2.6)")
ax.set_xlim(0, last)
ax.set_xlabel("t since the recording start [s]")
ax.set_ylabel("stripes (1.6 x mean, median over 5 s)")
ax.set_title("The twin's sensitivity: one parameter changed at a time")
ax.legend(fontsize=7, ncol=2)
fig.tight_layout()
fig.savefig(os.path.join(out, "sensitivity_stripes.png"))
PY
