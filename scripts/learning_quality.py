#!/usr/bin/env python3
"""Learning-quality measures of one run directory (docs/learning_quality.md), stdlib only:

  scripts/learning_quality.py RUN_DIR [BLOCKS]

Per block of training episodes (BLOCKS equal blocks, default 4): from slots.csv the UAV-slots on
the area's border, in a corner, near the BS, pressed against the border (started and ended on it,
moved < 5 m, executed |a| >= 0.5), the sensing slots per episode and the reward per episode; from
decisions.csv (bo_maddpg) the actor candidate's saturation and the critic's scores, and the share
of BO and actor targets on the border; the share of training episodes that drained each GU (GU
positions from RUN_DIR/config.yaml); then eval.csv. The area is the paper's [-1000, 1000]^2 with
the BS at (1000, 1000) and v_max t_f = 50 m.
"""
import csv
import math
import os
import re
import sys

EDGE = 999.999  # |x| or |y| at least this: on the border
REACH = 50.0  # v_max t_f, m
COVERAGE = 250.0  # m


def rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def pct(x, n):
    return 100.0 * x / n if n else float('nan')


def quant(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, int(q * len(v)))] if v else float('nan')


def blocks_of(episodes, count):
    eps = sorted(episodes)
    edges = [eps[0] + (i * len(eps)) // count for i in range(count)] + [eps[-1] + 1]
    return [(edges[i], edges[i + 1]) for i in range(count) if edges[i] < edges[i + 1]]


def on_border(x, y):
    return max(abs(x), abs(y)) >= EDGE


def clamp(v):
    return max(-1000.0, min(1000.0, v))


def main():
    run = sys.argv[1]
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 4
    slots = rows(os.path.join(run, 'slots.csv'))
    dec = rows(os.path.join(run, 'decisions.csv'))
    ev = rows(os.path.join(run, 'eval.csv'))
    if not slots:
        sys.exit(f'{run}: no slots.csv')
    blocks = blocks_of({int(r['episode']) for r in slots}, count)
    block = lambda e: next(i for i, (lo, hi) in enumerate(blocks) if lo <= e < hi)
    decisions = {(r['episode'], r['slot'], r['uav']): r for r in dec}

    # Slots: border, corner, near the BS, pressed, sources, sensing, reward.
    acc = [dict(n=0, border=0, corner=0, bs=0, pressed=0, actor=0, bo=0, sensed=0, reward=0.0,
                dn=0, bo_border=0, actor_border=0) for _ in blocks]
    end = {}
    for r in slots:
        e, uav, slot = int(r['episode']), r['uav'], int(r['slot'])
        x, y = float(r['x']), float(r['y'])
        start = end.get((e, uav), (1000.0, 1000.0)) if slot > 0 else (1000.0, 1000.0)
        end[(e, uav)] = (x, y)
        a = acc[block(e)]
        a['n'] += 1
        a['border'] += on_border(x, y)
        a['corner'] += min(abs(x), abs(y)) >= EDGE
        a['bs'] += math.hypot(x - 1000.0, y - 1000.0) < COVERAGE
        a['actor'] += r['action_src'] == 'actor'
        a['bo'] += r['action_src'] == 'bo'
        a['sensed'] += int(r['sensed_bits']) > 0
        a['reward'] += float(r['reward'])
        big = True
        d = decisions.get((r['episode'], r['slot'], uav))
        if d:
            cands = {'bo': (float(d['bo_ax']), float(d['bo_ay'])),
                     'actor': (float(d['actor_ax']), float(d['actor_ay']))}
            for name, (cx, cy) in cands.items():
                s = REACH / max(1.0, math.hypot(cx, cy))
                a[name + '_border'] += on_border(clamp(start[0] + s * cx), clamp(start[1] + s * cy))
            a['dn'] += 1
            big = math.hypot(*cands[d['action_src'] if d['action_src'] in cands else 'actor']) >= 0.5
        moved = math.hypot(x - start[0], y - start[1])
        a['pressed'] += on_border(*start) and on_border(x, y) and moved < 5.0 and big
    print(f'{run}: {len({int(r["episode"]) for r in slots})} training episodes')
    print('episodes   border%  corner%  nearBS%  pressed%  actor%   bo%  sensing/ep  reward/ep'
          '  bo_target_on_border%  actor_target_on_border%')
    for (lo, hi), a in zip(blocks, acc):
        ne, n, dn = hi - lo, a['n'], a['dn']
        print(f'{lo:4d}-{hi - 1:4d}  {pct(a["border"], n):6.1f}  {pct(a["corner"], n):6.1f}'
              f'  {pct(a["bs"], n):6.1f}  {pct(a["pressed"], n):7.1f}  {pct(a["actor"], n):5.1f}'
              f'  {pct(a["bo"], n):5.1f}  {a["sensed"] / ne:9.2f}  {a["reward"] / ne:9.1f}'
              f'  {pct(a["bo_border"], dn):19.1f}  {pct(a["actor_border"], dn):22.1f}')

    if dec:
        print('episodes   max|a_k|>=0.99%  both>=0.99%  |a|>1%  |a|p50  q_actor p1/p50/p99  q_bo p50')
        for lo, hi in blocks:
            sel = [r for r in dec if lo <= int(r['episode']) < hi]
            ax = [abs(float(r['actor_ax'])) for r in sel]
            ay = [abs(float(r['actor_ay'])) for r in sel]
            norm = [math.hypot(p, q) for p, q in zip(ax, ay)]
            qa = [float(r['q_actor']) for r in sel]
            qb = [float(r['q_bo']) for r in sel]
            n = len(sel)
            print(f'{lo:4d}-{hi - 1:4d}  {pct(sum(max(p, q) >= 0.99 for p, q in zip(ax, ay)), n):14.1f}'
                  f'  {pct(sum(min(p, q) >= 0.99 for p, q in zip(ax, ay)), n):10.1f}'
                  f'  {pct(sum(v > 1.0 for v in norm), n):6.1f}  {quant(norm, .5):5.2f}'
                  f'  {quant(qa, .01):6.1f}/{quant(qa, .5):5.1f}/{quant(qa, .99):5.1f}'
                  f'  {quant(qb, .5):7.1f}')

    # GUs drained per training episode: the served GU is the nearest one with data in coverage.
    text = open(os.path.join(run, 'config.yaml')).read()
    block_text = text.split('gus:', 1)[1].split('data_bits', 1)[0]
    gus = [tuple(map(float, m)) for m in re.findall(r'\[(-?[\d.e+-]+), (-?[\d.e+-]+)\]', block_text)]
    if gus:
        drained = {}
        for r in slots:
            if int(r['sensed_bits']) <= 0:
                continue
            x, y = float(r['x']), float(r['y'])
            done = drained.setdefault(int(r['episode']), set())
            near = [k for k in range(len(gus))
                    if k not in done and math.hypot(gus[k][0] - x, gus[k][1] - y) <= COVERAGE]
            if near:
                done.add(min(near, key=lambda k: math.hypot(gus[k][0] - x, gus[k][1] - y)))
        print('GU      x      y  to_BS  % of the training episodes of each block that drained it')
        for m, (x, y) in sorted(enumerate(gus), key=lambda g: math.hypot(g[1][0] - 1000, g[1][1] - 1000)):
            cells = [pct(sum(m in drained.get(e, ()) for e in range(lo, hi)), hi - lo)
                     for lo, hi in blocks]
            print(f'{m:2d} {x:6.0f} {y:6.0f} {math.hypot(x - 1000, y - 1000):6.0f}  '
                  + '  '.join(f'{c:5.1f}' for c in cells))

    if ev:
        print('eval: episode  reward  delivered_Mbit  completion_slot')
        for r in ev:
            print(f'{int(r["episode"]):13d}  {float(r["reward_total"]):6.1f}'
                  f'  {float(r["delivered_bits"]) / 1e6:14.1f}  {r["completion_slot"] or "-":>15}')


if __name__ == '__main__':
    main()
