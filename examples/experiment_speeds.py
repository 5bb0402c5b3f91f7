#!/usr/bin/python3
"""The speeds in a twin's full snapshot that the time step must resolve (docs/experiment.md):
the fastest sphere against the floor and the fastest approach of two neighbours (centres
closer than 1.05 times the largest diameter), each with its 99.9th percentile, beside the
2 A omega the recording's step is made for.

    /usr/bin/python3 examples/experiment_speeds.py RUN/snapshots/snapshot_N.h5 [...]
"""
import sys

import h5py
import numpy as np


def last(dataset):
    value = dataset[()]
    return value[-1] if value.ndim == 3 else value


def neighbour_pairs(position, reach):
    """Pairs (i, j), i < j, closer than reach; row by row, enough for a few thousand spheres."""
    pairs = []
    for i in range(len(position) - 1):
        d = position[i + 1:] - position[i]
        close = np.nonzero(np.einsum("ij,ij->i", d, d) < reach * reach)[0]
        pairs.extend((i, i + 1 + j) for j in close)
    return np.array(pairs, dtype=np.int64).reshape(-1, 2)


def main(files):
    for name in files:
        with h5py.File(name, "r") as f:
            g = f["particles/trajectory"]
            position = last(g["position_m/value"])
            velocity = last(g["velocity/value"])
            time = f["observables/tray_velocity/time"][-1]
            tray = float(f["observables/tray_velocity/value"][-1])
            radius = g["radius"][()]  # per sphere, fixed
        reach = 1.05 * 2.0 * float(np.max(radius))
        against_floor = np.linalg.norm(velocity - np.array([tray, 0.0, 0.0]), axis=1)
        pairs = neighbour_pairs(position, reach)
        d = position[pairs[:, 1]] - position[pairs[:, 0]]
        n = d / np.linalg.norm(d, axis=1)[:, None]
        approach = np.abs(np.einsum("ij,ij->i", velocity[pairs[:, 1]] - velocity[pairs[:, 0]], n))
        print(f"{name}: t = {time:.3f} s, tray velocity {tray:.3f} m/s; fastest sphere against the floor "
              f"{against_floor.max():.3f} m/s (99.9 %: {np.quantile(against_floor, 0.999):.3f}); fastest approach "
              f"of neighbours {approach.max():.3f} m/s (99.9 %: {np.quantile(approach, 0.999):.3f}); "
              f"{len(pairs)} neighbour pairs")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
