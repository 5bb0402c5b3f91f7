#!/usr/bin/env bash
# The thesis' simulation campaign (sections 3.5.4-3.5.5) as one script: the nine-sample
# ensembles of every variant on the same settled samples, the packing-fraction series,
# the comparison, the phase-diagram sweep and (only with --long) the 2500-s run.
#
#   examples/campaign.sh [--out out/thesis] [--jobs N] [--only STEP[,STEP...]]
#                        [--sweep-grid thesis|coarse] [--long]
#
# STEP is one of: reference frictionless confined undamped periodic-y packing compare
# sweep long-run. A step whose output is already complete is skipped, so an interrupted
# campaign is resumed by running the script again. --sweep-grid coarse runs 3 x 3 points
# of the phase diagram (omega 5, 17, 29 rad/s; A 0.01, 0.025, 0.04 m) instead of the
# thesis' 9 x 8. SHAKEBOX names the program (default: build/shakebox, then shakebox on
# PATH).
set -euo pipefail

out=out/thesis
jobs=0
only=""
long=0
grid=thesis
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --only) only=",$2,"; shift 2 ;;
    --long) long=1; shift ;;
    --sweep-grid) grid="$2"; shift 2 ;;
    -h|--help) sed -n 2,14p "$0"; exit 0 ;;
    *) echo "campaign.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

here="$(cd "$(dirname "$0")" && pwd)"
if [[ -z "${SHAKEBOX:-}" ]]; then
  if [[ -x "$here/../build/shakebox" ]]; then SHAKEBOX="$here/../build/shakebox"; else SHAKEBOX=shakebox; fi
fi

wanted() { [[ -z "$only" || "$only" == *",$1,"* ]]; }
stamp() { echo "[$(date -u +%H:%M:%S)] $*"; }

samples="--samples-dir $out/samples --prepare-config $here/reference.toml"
for variant in reference frictionless confined undamped periodic-y; do
  wanted "$variant" || continue
  if [[ -f "$out/$variant/ensemble.json" ]]; then stamp "$variant: done, skipped"; continue; fi
  stamp "$variant: nine samples"
  "$SHAKEBOX" ensemble "$here/$variant.toml" --samples 9 $samples --jobs "$jobs" \
      --no-sample-figures --quiet --out "$out/$variant"
done

if wanted packing; then
  for n in 1000 2000 4000 8000; do
    if [[ -f "$out/packing-$n/ensemble.json" ]]; then stamp "packing-$n: done, skipped"; continue; fi
    stamp "packing-$n: one sample"
    "$SHAKEBOX" ensemble "$here/packing-$n.toml" --samples 1 --samples-dir "$out/samples-$n" \
        --jobs "$jobs" --quiet --out "$out/packing-$n"
  done
fi

if wanted compare; then
  dirs=()
  for variant in reference confined frictionless periodic-y undamped; do
    [[ -f "$out/$variant/ensemble.json" ]] && dirs+=("$out/$variant")
  done
  if [[ ${#dirs[@]} -gt 0 ]]; then
    stamp "compare: ${#dirs[@]} variants"
    "$SHAKEBOX" compare "${dirs[@]}" --out "$out/compare"
  fi
fi

if wanted sweep; then
  case "$grid" in
    thesis) axes=(--vary shaking.angular_frequency=5:29:3 --vary shaking.amplitude=0.005:0.04:0.005) ;;
    coarse) axes=(--vary shaking.angular_frequency=5:29:12 --vary shaking.amplitude=0.01:0.04:0.015) ;;
    *) echo "campaign.sh: --sweep-grid is thesis or coarse, not '$grid'" >&2; exit 2 ;;
  esac
  stamp "sweep: $grid grid, 15 s each"
  "$SHAKEBOX" sweep "$here/reference.toml" "${axes[@]}" --duration 15 --jobs "$jobs" --quiet \
      --out "$out/sweep-$grid"
fi

if [[ $long -eq 1 ]] && wanted long-run; then
  if [[ -f "$out/long-run/checkpoint.bin" && ! -f "$out/long-run/summary.json" ]]; then
    stamp "long-run: resuming"
    "$SHAKEBOX" run --resume "$out/long-run" --quiet
  elif [[ ! -f "$out/long-run/summary.json" ]]; then
    stamp "long-run: 2500 s"
    "$SHAKEBOX" run "$here/long-run.toml" --out "$out/long-run" --checkpoint-every 10min --quiet
  fi
  "$SHAKEBOX" long-run "$out/long-run"
fi
stamp "campaign: finished"
