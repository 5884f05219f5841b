#!/usr/bin/env python3
"""Summarizes scripts/latency_study.sh's runs: OUT/u2bLATENCY-SEED/{eval.csv,summary.json} ->
OUT/latency_study.png (evaluation reward by training episode, one curve per report latency, the
mean over seeds, smoothed over 5 evaluations) and OUT/latency_study.md (per latency: mean
evaluation reward over the last third of the evaluations, the policy lag and the report age at
the BS, means over the seeds of their p50 and p99)."""
import json
import os
import re
import sys

# The same eval.csv reader, moving average and figure writer.
from learning_curves import read_eval, save_png, smooth


def mean(values):
    return sum(values) / len(values)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: latency_study.py OUT")
    out = sys.argv[1]
    runs = {}  # latency -> [(seed, episodes, rewards, summary)]
    for name in sorted(os.listdir(out)):
        m = re.fullmatch(r"u2b(\d+)-(\d+)", name)
        if not m:
            continue
        run = os.path.join(out, name)
        if not (os.path.isfile(os.path.join(run, "eval.csv")) and
                os.path.isfile(os.path.join(run, "summary.json"))):
            continue
        # A run still going or killed (docs/outputs.md, state.json) is no result yet.
        state_file = os.path.join(run, "state.json")
        if os.path.isfile(state_file):
            with open(state_file) as f:
                state = json.load(f).get("state")
            if state != "complete":
                print(f"{run}: state.json says {state}: left out", file=sys.stderr)
                continue
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f)
        episodes, rewards = read_eval(os.path.join(run, "eval.csv"))
        runs.setdefault(int(m.group(1)), []).append((int(m.group(2)), episodes, rewards, summary))
    if not runs:
        sys.exit(f"{out}: no u2bLATENCY-SEED run")

    def figure(seeds, key, q):
        values = [s[3][key][q] for s in seeds if s[3].get(key)]
        return mean(values) if values else float("nan")

    lines = ["| u2b latency | seeds | mean eval reward, last third | policy lag p50 / p99 (slots) | "
             "report age p50 (slots) | formations on stale reports |",
             "|---|---|---|---|---|---|"]
    for latency in sorted(runs):
        seeds = runs[latency]
        last = [mean(r[-max(1, len(r) // 3):]) for _, _, r, _ in seeds]
        stale = mean([s[3]["formations_on_stale_reports"] for s in seeds])
        lines.append(f"| {latency} ms | {len(seeds)} | {mean(last):.1f} | "
                     f"{figure(seeds, 'policy_lag_slots', 'p50'):.1f} / "
                     f"{figure(seeds, 'policy_lag_slots', 'p99'):.1f} | "
                     f"{figure(seeds, 'report_age_slots', 'p50'):.1f} | {stale:.0f} |")
    with open(os.path.join(out, "latency_study.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for latency in sorted(runs):
        seeds = runs[latency]
        n = min(len(r) for _, _, r, _ in seeds)
        curve = [mean([r[i] for _, _, r, _ in seeds]) for i in range(n)]
        ax.plot(seeds[0][1][:n], smooth(curve, window=5), linewidth=1.5, label=f"u2b {latency} ms")
    ax.set_title("evaluation reward by report latency (realtime, slot 100 ms; seed mean)")
    ax.set_xlabel("training episodes")
    ax.set_ylabel("episode reward (sum over UAVs)")
    ax.grid(alpha=0.3)
    ax.legend()
    save_png(fig, os.path.join(out, "latency_study.png"))


if __name__ == "__main__":
    main()
