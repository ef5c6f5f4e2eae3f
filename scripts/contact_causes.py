#!/usr/bin/python3
"""What the planner knew of each obstacle it touched, on the crowds suite.

Usage: contact_causes.py GAPLAN BENCH.json [--data DIR] [--planner NAME] [--from-run K] [--closing]

For every run of BENCH.json (a `gaplan bench --suite crowds` result; its `robot` and
`sensing` keys are honoured) in which the planner had a contact, the run is made
again (`gaplan gen` with the same flags, `gaplan run --trace`) and each contact
episode is put in one class by what the planner was told at the cycle it began:

  appeared    the pedestrian's recorded track begins within that step (or at its
              start): nobody could have seen it at planning time (only the oracle,
              which reads the future)
  unreported  it existed at planning time but was not among the obstacles the planner
              got (a detection not yet arrived: latency, dropout, a track not yet born)
  unknown-v   it was reported at rest while it walks (a track born this cycle: the
              Kalman filter starts at rest, its velocity uncertain)
  seen        reported with a velocity

Contacts are found on the recorded positions at 20 instants a step against the
robot's straight move (a unicycle's arc is short against a pedestrian's radius), so
the totals can differ by an episode or two from the simulator's exact count.
Prints one line per class: episodes, then the share of all classified. --from-run K
counts only the runs numbered K and on (windows no choice was made on). --closing also
splits the seen and unknown-v episodes by who closed the gap faster over the step the
contact began in: the pedestrian (its recorded velocity along the line to the robot)
or the robot (its move along that line); a replayed pedestrian does not make way.
"""
import collections
import json
import math
import os
import subprocess
import sys
import tempfile


def position(track, t):
    """The recorded track's position at t (linear between samples), None outside it."""
    if t < track[0][0] - 1e-9 or t > track[-1][0] + 1e-9:
        return None
    for a, b in zip(track, track[1:]):
        if a[0] - 1e-9 <= t <= b[0] + 1e-9:
            u = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 0.0
            return (a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2]))
    return (track[0][1], track[0][2])


def classify(scenario, trace, counts):
    dt = scenario['time_step']
    rr = scenario['robot']['radius']
    tracks = {o['id']: (o['radius'], o['track']) for o in scenario['obstacles']}
    touching = set()
    for k, s in enumerate(trace):
        t, here = s['t'], s['robot']
        there = trace[k + 1]['robot'] if k + 1 < len(trace) else here
        now = set()
        if s['contact']:
            for i, (rad, tr) in tracks.items():
                for j in range(21):
                    u = j / 20.0
                    p = position(tr, t + u * dt)
                    q = (here[0] + u * (there[0] - here[0]), here[1] + u * (there[1] - here[1]))
                    if p and math.hypot(p[0] - q[0], p[1] - q[1]) < rad + rr:
                        now.add(i)
                        break
        for i in now - touching:
            seen = {o['id']: o for o in s['obstacles']}
            p0 = position(tracks[i][1], t)
            if p0 is None:
                counts['appeared'] += 1
            elif i not in seen:
                # A track that starts at t itself is not yet seen at t.
                counts['appeared' if tracks[i][1][0][0] > t - 1e-6 else 'unreported'] += 1
            else:
                p1 = position(tracks[i][1], min(t + dt, tracks[i][1][-1][0]))
                walking = p1 is not None and math.hypot(p1[0] - p0[0], p1[1] - p0[1]) / dt > 0.2
                at_rest = seen[i]['v'][0] == 0 and seen[i]['v'][1] == 0
                counts['unknown-v' if walking and at_rest else 'seen'] += 1
                # Who closed the gap: both moves over the step, along the line robot -> pedestrian.
                d = math.hypot(p0[0] - here[0], p0[1] - here[1]) or 1e-12
                ux, uy = (p0[0] - here[0]) / d, (p0[1] - here[1]) / d
                ped = -((p1[0] - p0[0]) * ux + (p1[1] - p0[1]) * uy) if p1 else 0.0
                robot = (there[0] - here[0]) * ux + (there[1] - here[1]) * uy
                counts['closing:pedestrian' if ped > robot else 'closing:robot'] += 1
        touching = now


def main():
    args = sys.argv[1:]
    if len(args) < 2:
        sys.exit(__doc__)
    gaplan, bench_file = args[0], args[1]
    data = args[args.index('--data') + 1] if '--data' in args else None
    bench = json.load(open(bench_file))
    if bench['suite'] != 'crowds':
        sys.exit('error: contact_causes.py reads a crowds bench')
    name = args[args.index('--planner') + 1] if '--planner' in args else next(iter(bench['planners']))
    from_run = int(args[args.index('--from-run') + 1]) if '--from-run' in args else 0
    variant = name.split(':')
    flags = ['--robot', bench.get('robot', 'holonomic'), '--sensing', bench.get('sensing', 'exact')]
    counts = collections.Counter()
    with tempfile.TemporaryDirectory() as tmp:
        sc, tr = os.path.join(tmp, 's.json'), os.path.join(tmp, 't.jsonl')
        for row in bench['planners'][name]['rows']:
            for r in row['per_run']:
                if r['collisions'] == 0 or r['run'] < from_run:
                    continue
                gen = [gaplan, 'gen', '--suite', 'crowds', '--scene', row['label'], '--run', str(r['run']),
                       '--seed', str(bench['seed']), '--out', sc] + flags + (['--data', data] if data else [])
                subprocess.run(gen, check=True)
                run = [gaplan, 'run', sc, '--planner', variant[0], '--trace', tr]
                for kv in variant[1:]:
                    run += ['--param', kv]
                subprocess.run(run, check=True, stdout=subprocess.DEVNULL)
                classify(json.load(open(sc)), [json.loads(line) for line in open(tr)], counts)
    total = sum(v for k, v in counts.items() if not k.startswith('closing:'))
    print(f'{name}: {total} contact episodes classified')
    for c in ('appeared', 'unreported', 'unknown-v', 'seen'):
        print(f'  {c:10s} {counts[c]:4d}  {100.0 * counts[c] / total if total else 0:5.1f} %')
    if '--closing' in args:
        acted = counts['seen'] + counts['unknown-v']
        for c in ('pedestrian', 'robot'):
            n = counts['closing:' + c]
            print(f'  of seen and unknown-v, closed faster by the {c}: {n} ({100.0 * n / acted if acted else 0:.1f} %)')


if __name__ == '__main__':
    main()
