#!/usr/bin/env python3
"""Summarizes scripts/learning_curves.sh's runs: OUT/ALGO-SEED/eval.csv ->
OUT/learning_curves.png (evaluation reward by training episode, each seed thin, the seed mean
bold, smoothed over 10 episodes) and OUT/learning_curves.md (mean evaluation reward over the first
and the last 50 evaluations, per run)."""
import csv
import os
import re
import sys


def read_eval(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return [int(r["episode"]) for r in rows], [float(r["reward_total"]) for r in rows]


def smooth(values, window=10):
    out = []
    for i in range(len(values)):
        chunk = values[max(0, i - window + 1):i + 1]
        out.append(sum(chunk) / len(chunk))
    return out


def save_png(fig, png):
    """Writes the figure whole or not at all (a temporary file, then a rename) and names it."""
    fig.tight_layout()
    fig.savefig(png + ".tmp.png", dpi=110)
    os.replace(png + ".tmp.png", png)
    print(png)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: learning_curves.py OUT")
    out = sys.argv[1]
    runs = {}
    for name in sorted(os.listdir(out)):
        m = re.fullmatch(r"(.+)-(\d+)", name)
        path = os.path.join(out, name, "eval.csv")
        if m and os.path.isfile(path):
            runs.setdefault(m.group(1), []).append((int(m.group(2)), *read_eval(path)))
    if not runs:
        sys.exit(f"{out}: no ALGO-SEED/eval.csv")

    lines = ["| algorithm | seed | evaluations | mean eval reward, first 50 | last 50 | higher |",
             "|---|---|---|---|---|---|"]
    for algo, seeds in runs.items():
        for seed, _, rewards in seeds:
            first, last = rewards[:50], rewards[-50:]
            a, b = sum(first) / len(first), sum(last) / len(last)
            lines.append(f"| {algo} | {seed} | {len(rewards)} | {a:.1f} | {b:.1f} | "
                         f"{'yes' if b > a else 'no'} |")
    with open(os.path.join(out, "learning_curves.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(runs), figsize=(6 * len(runs), 4), sharey=True, squeeze=False)
    for ax, (algo, seeds) in zip(axes[0], runs.items()):
        n = min(len(r) for _, _, r in seeds)
        for seed, episodes, rewards in seeds:
            ax.plot(episodes[:n], smooth(rewards[:n]), linewidth=0.8, alpha=0.6, label=f"seed {seed}")
        mean = [sum(r[i] for _, _, r in seeds) / len(seeds) for i in range(n)]
        ax.plot(seeds[0][1][:n], smooth(mean), color="black", linewidth=2, label="mean")
        ax.set_title(f"{algo}: evaluation reward (10-episode average)")
        ax.set_xlabel("training episodes")
        ax.grid(alpha=0.3)
        ax.legend()
    axes[0][0].set_ylabel("episode reward (sum over UAVs)")
    save_png(fig, os.path.join(out, "learning_curves.png"))


if __name__ == "__main__":
    main()
