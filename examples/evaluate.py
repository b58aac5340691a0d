#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Replays sensor logs on a map bundle with the libfloor runtime's localizer and plots the CDF of
the horizontal error against each log's ground truth, per log and pooled.

    PYTHONPATH=build/default/python examples/evaluate.py BUNDLE LOG... [-o error-cdf.png]

Logs in any format the runtime reads (native, ILC, IPIN). Each log is one replay() (the
defaults of floor-localize replay); the figures printed are its own, the pooled ones are over
every scored point of every log.
"""

import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np

import libfloor_rt as rt


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("bundle", help="map bundle (.floorbundle)")
    parser.add_argument("logs", nargs="+", help="sensor logs with ground truth")
    parser.add_argument("-o", "--output", default="error-cdf.png", help="the plot (PNG, SVG or PDF by its suffix)")
    parser.add_argument("--particles", type=int, default=5000)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    try:
        bundle = rt.Bundle(args.bundle)
        logs = [rt.read_log(path) for path in args.logs]
    except ValueError as error:  # BundleError, LogError: the message names the file
        sys.exit(f"evaluate.py: {error}")

    figure, axes = plt.subplots(figsize=(7, 4.5))
    pooled = []
    print(f"{'log':<40} {'points':>7} {'median':>8} {'p75':>8} {'p90':>8} {'floor':>7}")
    for path, log in zip(args.logs, logs):
        result = rt.replay(bundle, log, particles=args.particles, seed=args.seed)
        figures = result["ground_truth"]
        if figures is None:
            print(f"{pathlib.Path(path).name:<40} no ground truth: not scored")
            continue
        errors = np.sort(result["errors"][:, 1])
        pooled.append(errors)
        print(f"{pathlib.Path(path).name:<40} {figures['points']:>7} {figures['median_m']:>7.2f}m "
              f"{figures['p75_m']:>7.2f}m {figures['p90_m']:>7.2f}m {100 * figures['floor_hit_rate']:>6.1f}%")
        axes.step(errors, np.arange(1, len(errors) + 1) / len(errors), where="post", alpha=0.5, linewidth=1,
                  label=pathlib.Path(path).name if len(args.logs) <= 8 else None)
    if not pooled:
        sys.exit("evaluate.py: no log has ground truth: nothing to plot")

    everything = np.sort(np.concatenate(pooled))
    median, p75, p90 = np.quantile(everything, [0.5, 0.75, 0.9])
    print(f"{'pooled':<40} {len(everything):>7} {median:>7.2f}m {p75:>7.2f}m {p90:>7.2f}m")
    axes.step(everything, np.arange(1, len(everything) + 1) / len(everything), where="post", color="black", linewidth=2,
              label=f"pooled ({len(pooled)} logs): median {median:.2f} m, p90 {p90:.2f} m")
    axes.set_xlabel("horizontal error (m)")
    axes.set_ylabel("share of ground-truth points")
    axes.set_ylim(0, 1)
    axes.set_xlim(left=0)
    axes.grid(alpha=0.3)
    axes.legend(loc="lower right", fontsize="small")
    axes.set_title(f"{bundle.building_id}: error CDF, {args.particles} particles, seed {args.seed}")
    figure.tight_layout()
    figure.savefig(args.output)
    print(f"plot: {args.output}")


if __name__ == "__main__":
    main()
