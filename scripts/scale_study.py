#!/usr/bin/env python3
"""Summarizes scripts/scale_study.sh's runs: OUT/uavs-N.json and OUT/uavs-N-static.json (one
`skyweave bench swarm` line each, with simple and static endpoint discovery) -> OUT/scale_study.png
(five panels against the UAV processes N, log scales, a line per endpoint discovery: slots/s,
UAV-slots/s = N x slots/s, start-up = wall time less stepping, peak RSS of the env, the BS and the
largest UAV process, and the role processes' CPU per UAV-slot) and OUT/scale_study.md (the same
figures as a table, and the CPU of OUT/cpu.txt)."""
import json
import os
import re
import sys

from learning_curves import save_png


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: scale_study.py OUT")
    out = sys.argv[1]
    rows = []  # (endpoint discovery, N, bench line)
    for name in os.listdir(out):
        m = re.fullmatch(r"uavs-(\d+)(-static)?\.json", name)
        if not m:
            continue
        with open(os.path.join(out, name)) as f:
            lines = [line for line in f if line.strip()]
        if not lines:
            continue
        b = json.loads(lines[-1])
        n = int(m.group(1))
        endpoints = "static" if m.group(2) else "simple"
        if b.get("uavs") != n or not b.get("slots"):
            print(f"{name}: not a finished bench swarm of {n} UAVs: left out", file=sys.stderr)
            continue
        if b.get("endpoint_discovery", "simple") != endpoints:
            print(f"{name}: ran {b.get('endpoint_discovery')} endpoint discovery: left out",
                  file=sys.stderr)
            continue
        rows.append((endpoints, n, b))
    if not rows:
        sys.exit(f"{out}: no uavs-N.json")
    rows.sort(key=lambda r: (r[0], r[1]))
    cpu = ""
    if os.path.isfile(os.path.join(out, "cpu.txt")):
        with open(os.path.join(out, "cpu.txt")) as f:
            model, *cores = f.read().split("\n")
        cpu = f"{model}, {cores[0]} cores" if cores and cores[0] else model

    def per_uav_slot_us(b):
        cpu_us = b.get("cpu_us_per_slot")
        return cpu_us / b["uavs"] if isinstance(cpu_us, (int, float)) else float("nan")

    lines = [f"CPU: {cpu}" if cpu else "CPU: not recorded", "",
             "| endpoints | N | slots/s | UAV-slots/s | slot p50 | start-up | "
             "RSS env / bs / uav | CPU per UAV-slot | datagrams dropped |",
             "|---|---|---|---|---|---|---|---|---|"]
    for endpoints, n, b in rows:
        rss = b.get("rss_mb_by_role") or {}
        rss_text = " / ".join(f"{rss[r]:.0f}" if isinstance(rss.get(r), (int, float)) else "-"
                              for r in ("env", "bs", "uav"))
        lines.append(f"| {endpoints} | {n} | {b['slots_per_s']:.1f} | "
                     f"{n * b['slots_per_s']:,.0f} | "
                     f"{b['slot_latency_us']['p50'] / 1000:.2f} ms | {b['startup_s']:.1f} s | "
                     f"{rss_text} MiB | {per_uav_slot_us(b):.0f} µs | "
                     f"{b.get('udp_receive_buffer_errors')} |")
    with open(os.path.join(out, "scale_study.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 5, figsize=(17, 3.6))
    series = {}
    for endpoints, n, b in rows:
        series.setdefault(endpoints, []).append((n, b))
    styles = {"simple": "-", "static": "--"}
    for endpoints, points in series.items():
        ns = [n for n, _ in points]
        style = styles.get(endpoints, ":")
        panels = [
            ("slots/s", [b["slots_per_s"] for _, b in points]),
            ("UAV-slots/s", [n * b["slots_per_s"] for n, b in points]),
            ("start-up (s)", [b["startup_s"] for _, b in points]),
            (None, None),
            ("CPU per UAV-slot (µs)", [per_uav_slot_us(b) for _, b in points]),
        ]
        for ax, (label, values) in zip(axes, panels):
            if label is None:
                for color, role in zip(("C0", "C1", "C2"), ("env", "bs", "uav")):
                    ax.plot(ns, [(b.get("rss_mb_by_role") or {}).get(role, float("nan"))
                                 for _, b in points], marker="o", linestyle=style, color=color,
                            label=f"{role}, {endpoints}")
                ax.set_ylabel("peak RSS per process (MiB)")
            else:
                ax.plot(ns, values, marker="o", linestyle=style, color="C0",
                        label=f"{endpoints} endpoint discovery")
                ax.set_ylabel(label)
    for ax in axes:
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xlabel("UAV processes N")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.suptitle("lockstep swarm, hover policy, `skyweave bench swarm --floor none`" +
                 (f" ({cpu})" if cpu else ""))
    save_png(fig, os.path.join(out, "scale_study.png"))


if __name__ == "__main__":
    main()
