#!/usr/bin/env python3
"""skyweave experiment draw: ROOT/figures/FIGURE.png from the tables in ROOT/tables/.

  experiment_draw.py ROOT FIGURE...

ROOT is OUT/NAME of an experiment; the tables (and every number, interval and test in them) are
written by `skyweave experiment draw` (launcher/figures/); this script only draws them. One function
per figure, named as in launcher/figures/figures.h. Bands are the tables' 95 % Student t intervals
over seeds.

Exit codes: 0 done, 1 matplotlib missing or a picture cannot be written, 2 a table is missing or
malformed (named FILE:LINE). Written paths are printed on stdout.
"""
import csv
import math
import os
import sys

try:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
except ImportError:
    Figure = None

PNG_DPI = 120
U2B_MARKER = dict(marker="o", facecolors="none")
COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown",
           "tab:pink", "tab:gray"]


class TableError(Exception):
    """A table is missing or malformed (exit 2)."""


def read_table(root, name):
    """The rows of ROOT/tables/NAME as dicts; numbers stay strings until number() reads them."""
    path = os.path.join(root, "tables", name)
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except FileNotFoundError:
        raise TableError(f"{path}: no such file") from None
    for i, row in enumerate(rows, start=2):
        if None in row or None in row.values():
            raise TableError(f"{path}:{i}: wrong number of cells")
    return rows


def number(row, key):
    """The cell as a float; an empty cell (no value) is NaN."""
    text = row[key]
    if text == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        raise TableError(f"not a number in column {key}: {text!r}") from None


def by(rows, key):
    """{value of key: [rows]} in order of first appearance."""
    out = {}
    for r in rows:
        out.setdefault(r[key], []).append(r)
    return out


def band(ax, rows, x, label, colour, scale=1.0, floor=None):
    """The mean and its interval; with floor, a lower bound below floor * mean is drawn at it (a
    t interval of a variance can reach below 0, which a log axis cannot show)."""
    xs = [number(r, x) for r in rows]
    mean = [number(r, "mean") * scale for r in rows]
    low = [number(r, "low") * scale for r in rows]
    if floor is not None:
        low = [max(lo, floor * m) for lo, m in zip(low, mean)]
    high = [number(r, "high") * scale for r in rows]
    ax.plot(xs, mean, color=colour, label=f"{label} (n={rows[0]['n']})" if rows else label)
    ax.fill_between(xs, low, high, color=colour, alpha=0.2, linewidth=0)


def bands(ax, rows, x, scale=1.0, only=None, floor=None):
    for k, (variant, group) in enumerate(by(rows, "variant").items()):
        if only is None or variant in only:
            band(ax, group, x, variant, COLOURS[k % len(COLOURS)], scale, floor)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)


def panel(ax, title, xlabel, ylabel=None):
    ax.set_title(title, fontsize=9)
    ax.set_xlabel(xlabel)
    if ylabel:
        ax.set_ylabel(ylabel)


def figure(panels, width=5.0, height=4.0, columns=None):
    """A figure of `panels` panels in rows of `columns` (default: one row)."""
    columns = columns or panels
    rows = (panels + columns - 1) // columns
    fig = Figure(figsize=(width * columns, height * rows))
    return fig, [fig.add_subplot(rows, columns, i + 1) for i in range(panels)]


def save(fig, root, name):
    os.makedirs(os.path.join(root, "figures"), exist_ok=True)
    path = os.path.join(root, "figures", name + ".png")
    fig.tight_layout()
    FigureCanvasAgg(fig)
    fig.savefig(path + ".tmp", dpi=PNG_DPI, format="png")  # whole, then renamed: never half a PNG
    os.replace(path + ".tmp", path)
    print(path)


def per_uav(ax, rows, variant, column, scale=1.0):
    """One line per UAV of the variant: column (times scale) against the slot."""
    for k, (uav, group) in enumerate(by([r for r in rows if r["variant"] == variant],
                                        "uav").items()):
        ax.plot([number(r, "slot") for r in group], [number(r, column) * scale for r in group],
                color=COLOURS[k % len(COLOURS)], label=f"UAV {uav}")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)


def scene(ax, rows, variant):
    """The BS, the GUs and the area of one variant's scenario."""
    for r in rows:
        if r["variant"] != variant:
            continue
        x, y = number(r, "x"), number(r, "y")
        if r["kind"] == "bs":
            ax.scatter([x], [y], marker="^", s=80, color="black", zorder=3)
            ax.annotate("BS", (x, y), fontsize=7, xytext=(-14, -10), textcoords="offset points")
        elif r["kind"] == "gu":
            ax.scatter([x], [y], marker="s", s=20, color="gray", zorder=3)
            ax.annotate(f"GU{r['id']}", (x, y), fontsize=6, xytext=(3, 3),
                        textcoords="offset points")
    area = {r["id"]: (number(r, "x"), number(r, "y")) for r in rows
            if r["variant"] == variant and r["kind"] == "area"}
    if "min" in area and "max" in area:
        ax.set_xlim(area["min"][0] - 50, area["max"][0] + 50)
        ax.set_ylim(area["min"][1] - 50, area["max"][1] + 50)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def paths(ax, rows, variant, hop_markers):
    """Each UAV's path; with hop_markers, hollow circles for U2B slots, filled for U2U."""
    for k, (uav, group) in enumerate(by([r for r in rows if r["variant"] == variant],
                                        "uav").items()):
        colour = COLOURS[k % len(COLOURS)]
        xs = [number(r, "x") for r in group]
        ys = [number(r, "y") for r in group]
        ax.plot(xs, ys, color=colour, linewidth=1, label=f"UAV {uav}")
        if hop_markers:
            u2b = [r for r in group if r["next_hop"] == "0"]
            u2u = [r for r in group if r["next_hop"] != "0"]
            ax.scatter([number(r, "x") for r in u2b], [number(r, "y") for r in u2b], s=14,
                       edgecolors=colour, **U2B_MARKER)
            ax.scatter([number(r, "x") for r in u2u], [number(r, "y") for r in u2u], s=14,
                       color=colour, marker="o")
        else:
            ax.scatter(xs[-1:], ys[-1:], color=colour, s=20)
    ax.legend(fontsize=7)


# ---- the figures ------------------------------------------------------------------------------


def fig3_trajectories(root):
    rows, sc = read_table(root, "fig3_paths.csv"), read_table(root, "fig3_scene.csv")
    variants = list(by(rows, "variant"))
    shown = [v for v in ("bo", "layered", "bo_maddpg", "bo_maddpg_same") if v in variants]
    shown = shown or variants
    fig, axes = figure(len(shown), 4.6, 4.6, columns=2)  # 2 x 2 as the paper's
    for ax, v in zip(axes, shown):
        scene(ax, sc, v)
        paths(ax, rows, v, hop_markers=False)
        seed = next(r["seed"] for r in rows if r["variant"] == v)
        ax.set_title(f"{v} (seed {seed}, last evaluation)", fontsize=9)
    save(fig, root, "fig3_trajectories")


def fig4_sensed(root):
    per_slot = read_table(root, "fig4_sensed.csv")
    total = read_table(root, "fig4_cumulative.csv")
    fig, axes = figure(4, columns=2)
    for k, (case, same) in enumerate((("case I (random starts)", False),
                                      ("case II (one start)", True))):
        variants = [v for v in by(total, "variant") if v.endswith("_same") == same]
        bands(axes[k], per_slot, "slot", 1e-6, only=variants)
        panel(axes[k], f"sensed data per slot, {case}", "slot", "Mbit")
        bands(axes[2 + k], total, "slot", 1e-6, only=variants)
        panel(axes[2 + k], f"cumulative sensed data, {case}", "slot", "Mbit")
    save(fig, root, "fig4_sensed")


def fig5_convergence(root):
    reward, variance = read_table(root, "fig5_reward.csv"), read_table(root, "fig5_variance.csv")
    fig, axes = figure(2)
    bands(axes[0], reward, "episode")
    panel(axes[0], "(a) evaluation reward", "training episodes", "reward (sum over UAVs)")
    bands(axes[1], variance, "episode", floor=0.01)
    panel(axes[1], "(b) variance of the training reward, sliding window\n"
          "(band floored at 1 % of the mean on the log axis)", "training episode")
    axes[1].set_yscale("log")
    save(fig, root, "fig5_convergence")


def fig6_formation(root):
    rows = read_table(root, "fig6_paths.csv")
    variant = next(iter(by(rows, "variant")))
    fig, axes = figure(2)
    paths(axes[0], rows, variant, hop_markers=True)
    axes[0].set_aspect("equal")
    panel(axes[0], "(a) formation: hollow = U2B, filled = U2U", "x (m)", "y (m)")
    per_uav(axes[1], rows, variant, "buffer_bits", 1e-6)
    panel(axes[1], "(b) the UAVs' buffers", "slot", "Mbit")
    save(fig, root, "fig6_formation")


def fig7_costs(root):
    rows = read_table(root, "fig7_costs.csv")
    variant = next(iter(by(rows, "variant")))
    fig, axes = figure(2)
    for col, ax, title in (("cost_c", axes[0], "(a) cost c_i(t), eq. 13"),
                           ("balance_b", axes[1], "(b) load balance b_i(t), eq. 12 (s)")):
        per_uav(ax, rows, variant, col)
        panel(ax, title, "slot")
        ax.set_yscale("symlog")
    save(fig, root, "fig7_costs")


def fig8_strategies(root):
    reward, buffer = read_table(root, "fig8_reward.csv"), read_table(root, "fig8_max_buffer.csv")
    fig, axes = figure(2)
    bands(axes[0], reward, "episode")
    panel(axes[0], "(a) evaluation reward per formation strategy", "training episodes")
    bands(axes[1], buffer, "slot", 1e-6)
    panel(axes[1], "(b) largest UAV buffer, last evaluation", "slot", "Mbit")
    save(fig, root, "fig8_strategies")


def fig9_completion(root):
    remaining, completion = (read_table(root, "fig9_remaining.csv"),
                             read_table(root, "fig9_completion.csv"))
    fig, axes = figure(2)
    bands(axes[0], remaining, "slot", 1e-6)
    panel(axes[0], "(a) data remaining at GUs and UAVs, last evaluation", "slot", "Mbit")
    for k, (strategy, group) in enumerate(by(completion, "strategy").items()):
        xs = [number(r, "workload_bits_per_gu") / 1e6 for r in group]
        colour = COLOURS[k % len(COLOURS)]
        axes[1].plot(xs, [number(r, "mean") for r in group], marker="o", color=colour,
                     label=strategy)
        axes[1].fill_between(xs, [number(r, "low") for r in group],
                             [number(r, "high") for r in group], color=colour, alpha=0.2,
                             linewidth=0)
    panel(axes[1], "(b) completion slot (T + 1 if not completed)", "workload per GU (Mbit)", "slot")
    axes[1].legend(fontsize=7)
    axes[1].grid(alpha=0.3)
    save(fig, root, "fig9_completion")


def regime_map(root):
    rows, versus = (read_table(root, "regime_completion.csv"),
                    read_table(root, "regime_eda_vs_non_coop.csv"))
    regimes = list(by(rows, "regime"))
    strategies = list(by(rows, "strategy"))
    cells = {(r["regime"], r["strategy"]): number(r, "mean") for r in rows}
    matrix = [[cells.get((g, s), math.nan) for s in strategies] for g in regimes]
    gaps = {r["regime"]: number(r, "gap_mean") for r in versus}
    fig = Figure(figsize=(3.0 + 1.3 * len(strategies), 1.2 + 0.32 * len(regimes)))
    ax = fig.add_subplot(1, 1, 1)
    image = ax.imshow(matrix, aspect="auto", cmap="viridis_r")
    fig.colorbar(image, ax=ax, label="completion slot (mean over seeds)")
    ax.set_xticks(range(len(strategies)), strategies, fontsize=8)
    ax.set_yticks(range(len(regimes)),
                  [f"{g}  (EDA-NF - non-coop: {gaps.get(g, math.nan):+.1f})" for g in regimes],
                  fontsize=7)
    for i, row in enumerate(matrix):
        best = min((v for v in row if not math.isnan(v)), default=math.nan)
        for j, v in enumerate(row):
            if not math.isnan(v):
                ax.text(j, i, f"{v:.0f}", ha="center", va="center", fontsize=7,
                        color="white" if v == best else "black",
                        fontweight="bold" if v == best else "normal")
    ax.set_title("completion slot per strategy and regime (bold: the soonest)", fontsize=9)
    save(fig, root, "regime_map")



def against(ax, rows, x, group, scale=1.0):
    """Per value of `group`, the mean against `x` with its interval as error bars."""
    for k, (name, g) in enumerate(by(rows, group).items()):
        xs = [number(r, x) for r in g]
        mean = [number(r, "mean") * scale for r in g]
        err = [[m - number(r, "low") * scale for m, r in zip(mean, g)],
               [number(r, "high") * scale - m for m, r in zip(mean, g)]]
        ax.errorbar(xs, mean, yerr=err, marker="o", capsize=3, color=COLOURS[k % len(COLOURS)],
                    label=f"{name} (n={g[0]['n']})")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)


def latency_study(root):
    reward, curves, completion = (read_table(root, "latency_reward.csv"),
                                  read_table(root, "latency_curves.csv"),
                                  read_table(root, "latency_completion.csv"))
    fig, axes = figure(3)
    bands(axes[0], [r for r in curves if "(swarm)" in r["variant"]], "episode")
    panel(axes[0], "(a) BO-MADDPG evaluation reward, swarm", "training episodes", "reward")
    against(axes[1], reward, "u2b_ms", "entry")
    panel(axes[1], "(b) BO-MADDPG final reward", "u2b report latency (ms)", "reward")
    against(axes[2], completion, "u2b_ms", "entry")
    panel(axes[2], "(c) EDA-NF completion, nearest-GU tours (T + 1 if not)",
          "u2b report latency (ms)", "slot")
    for ax in axes[1:]:
        ax.set_xscale("symlog", linthresh=50)
    save(fig, root, "latency_study")


def swarm_overhead(root):
    topics, summary = read_table(root, "overhead_topics.csv"), read_table(root, "overhead.csv")
    fig, axes = figure(2)
    learning = [r for r in topics if r["algo"] == "bo_maddpg"]
    for k, (topic, g) in enumerate(by(learning, "topic").items()):
        axes[0].plot([number(r, "uavs") for r in g], [number(r, "bytes_per_slot") for r in g],
                     marker="o", color=COLOURS[k % len(COLOURS)],
                     label=topic.replace("skyweave/", ""))
    axes[0].set_yscale("log")
    axes[0].legend(fontsize=7)
    axes[0].grid(alpha=0.3)
    panel(axes[0], "(a) BO-MADDPG bytes written per slot, by topic", "UAVs N", "bytes / slot")
    for k, (algo, g) in enumerate(by(summary, "algo").items()):
        xs = [number(r, "uavs") for r in g]
        colour = COLOURS[k % len(COLOURS)]
        axes[1].plot(xs, [number(r, "planner_us_p50") for r in g], marker="o", color=colour,
                     label=f"{algo} p50")
        axes[1].plot(xs, [number(r, "planner_us_p99") for r in g], marker="x", linestyle="--",
                     color=colour, label=f"{algo} p99")
    axes[1].legend(fontsize=7)
    axes[1].grid(alpha=0.3)
    panel(axes[1], "(b) a UAV's decision per slot (wall time)", "UAVs N", "µs")
    save(fig, root, "swarm_overhead")


FIGURES = {f.__name__: f for f in (fig3_trajectories, fig4_sensed, fig5_convergence,
                                   fig6_formation, fig7_costs, fig8_strategies, fig9_completion,
                                   regime_map, latency_study, swarm_overhead)}


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    if Figure is None:
        print("skyweave experiment draw: error: matplotlib is missing "
              "(apt install python3-matplotlib)", file=sys.stderr)
        return 1
    root, names = argv[1], argv[2:]
    status = 0
    for name in names:
        if name not in FIGURES:
            print(f"skyweave experiment draw: error: no drawing for figure {name} "
                  f"(known: {', '.join(FIGURES)})", file=sys.stderr)
            status = 2
            continue
        try:
            FIGURES[name](root)
        except TableError as e:
            print(f"skyweave experiment draw: error: {name}: {e}", file=sys.stderr)
            status = 2
        except OSError as e:
            print(f"skyweave experiment draw: error: {name}: {e}", file=sys.stderr)
            status = max(status, 1)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
