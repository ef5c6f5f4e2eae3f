#!/usr/bin/env bash
# Reproduces every number in docs/tuning-log.md (the log of how the defaults were chosen,
# formerly BENCHMARKS.md) into out/bench/ (long: it runs every pass's variants; each
# section's numbers are those of the build it names). BENCHMARKS.md's tables come from
# scripts/benchmarks_user.sh.
# Usage: scripts/benchmarks.sh [BUILD_DIR]   (default build/release; run `make build` first)
set -euo pipefail
cd "$(dirname "$0")/.."
b=${1:-build/release}
g=$b/apps/gaplan
out=out/bench
mkdir -p "$out"
all=ga,ga-paper,straight,astar,dwa,vo,oracle
{ uname -srm; lscpu | grep -E 'Model name|^CPU\(s\)'; g++ --version | head -1; git rev-parse --short HEAD; } > "$out/machine.txt"

# Table 1 on a seed no default was tuned on (tuning used seed 1), every planner.
$g bench --suite table1 --runs 30 --seed 2026 --planner $all --jobs 2 --quiet \
  --json "$out/table1.json" --svg "$out/svg" --convergence > "$out/table1.txt"
# The same on the tuning seed and one more, GA only.
for s in 1 7 31337; do
  $g bench --suite table1 --runs 30 --seed $s --planner ga,ga-paper --jobs 2 --quiet > "$out/table1-seed$s.txt"
done
# Real crowds.
$g bench --suite crowds --runs 30 --planner $all --jobs 2 --quiet --json "$out/crowds.json" --svg "$out/svg" \
  > "$out/crowds.txt"
# Ablation: paper fitness vs space-time, with and without each addition.
abl=ga,ga:fitness=paper,ga:warm_start=false,ga:warm_start_paths=0,ga:max_wait=0,ga:smooth_lookahead=0,ga:safety_filter=false,ga:beyond_horizon=true
abl=$abl,ga:warm_start=false:max_wait=0:smooth_lookahead=0:safety_filter=false,ga-paper
$g bench --suite table1 --runs 30 --seed 2026 --planner $abl --jobs 2 --quiet > "$out/ablation-table1.txt"
$g bench --suite crowds --runs 30 --planner $abl --jobs 2 --quiet > "$out/ablation-crowds.txt"
# Search matters: the GA against its own initial population (generations=0 turns
# evolution off), on the report seeds and the crowds; and the convergence figure.
for s in 2026 31337; do
  $g bench --suite table1 --runs 30 --seed $s --planner ga,ga:generations=0 --jobs 2 --quiet \
    --json "$out/search-table1-seed$s.json" > "$out/search-table1-seed$s.txt"
done
$g bench --suite crowds --runs 30 --planner ga,ga:generations=0 --jobs 2 --quiet --json "$out/search-crowds.json" \
  > "$out/search-crowds.txt"
scripts/contact_totals.py "$out/search-crowds.json" > "$out/search-crowds-totals.txt"
scripts/contact_free.py "$out/search-crowds.json" > "$out/search-crowds-contact-free.txt"
$g bench --suite clutter --runs 13 --seed 777 --planner ga,ga:generations=0 --jobs 2 --quiet \
  --json "$out/search-clutter-777.json" > "$out/search-clutter-777.txt"
scripts/contact_free.py "$out/search-clutter-777.json" > "$out/search-clutter-777-contact-free.txt"
# The final approach on table1 (approach_steps; its fresh seeds 31337 and 777 included).
for s in 1 2026 4242 31337 777; do
  $g bench --suite table1 --runs 30 --seed $s --planner ga,ga:approach_steps=0,oracle --jobs 2 --quiet \
    --json "$out/approach-table1-seed$s.json" > "$out/approach-table1-seed$s.txt"
done
$g bench --suite table1 --runs 30 --seed 2026 --rows 200 --planner ga --jobs 2 --quiet \
  --convergence --convergence-svg "$out/figure2-ga-200.svg" > "$out/convergence-ga-200.txt"
# ga-paper: every reading the paper leaves open (picked on seed 1, checked on 2026).
scripts/ga_paper_readings.sh "$g" 1 > "$out/ga-paper-readings-seed1.txt"
scripts/ga_paper_readings.sh "$g" 2026 > "$out/ga-paper-readings-seed2026.txt"
# Speed: the whole suite, GA alone, and the micro-benchmarks (medians of 5).
/usr/bin/time -f "%e s wall" $g bench --suite table1 --runs 30 --seed 2026 --planner ga --jobs 2 --quiet \
  > /dev/null 2> "$out/suite-time.txt"
$b/bench/gaplan_microbench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  > "$out/micro.txt" 2>&1
scripts/goal_knowledge.sh "$g" 20 > "$out/goal-knowledge.txt"

# Static maps (issue 15): BARN's cluttered corridors, the same with crossing discs, a floor
# plan with a dead end; 13 runs a row (52 and 26 worlds), every planner; the contact-free
# summary per planner (scripts/contact_free.py) is what the tuning log's tables show.
# (dwa is left out of rooms: 8-11 ms a cycle over up to 1,500 steps a run.)
for s in clutter clutter-dynamic rooms; do
  p=ga,astar,dwa,vo,straight,oracle
  [ "$s" = rooms ] && p=ga,astar,vo,straight,oracle
  $g bench --suite $s --runs 13 --seed 2026 --planner $p --jobs 2 --quiet --json "$out/$s.json" > "$out/$s.txt"
  scripts/contact_free.py "$out/$s.json" > "$out/$s-contact-free.txt"
done
$g bench --suite clutter --runs 13 --seed 31337 --planner ga,astar,vo --jobs 2 --quiet --json "$out/clutter-31337.json" \
  > "$out/clutter-31337.txt"
scripts/contact_free.py "$out/clutter-31337.json" > "$out/clutter-31337-contact-free.txt"
for s in clutter-dynamic rooms; do
  $g bench --suite $s --runs 13 --seed 31337 --planner ga,astar,vo,oracle --jobs 2 --quiet --json "$out/$s-31337.json" \
    > "$out/$s-31337.txt"
  scripts/contact_free.py "$out/$s-31337.json" > "$out/$s-31337-contact-free.txt"
done
# The reroute's fresh seed, with it off beside it.
$g bench --suite clutter-dynamic --runs 13 --seed 777 --planner ga,ga:reroute_patience=0,astar,dwa,vo,straight,oracle \
  --jobs 2 --quiet --json "$out/clutter-dynamic-777.json" > "$out/clutter-dynamic-777.txt"
scripts/contact_free.py "$out/clutter-dynamic-777.json" > "$out/clutter-dynamic-777-contact-free.txt"
# Robot models (issue 11): the unicycle at each suite's TurtleBot- or Jackal-like limits
# (bench --robot unicycle) beside today's holonomic robot, on two seeds no default was
# tuned on; the crowds' 150 windows. Rows per planner: reached, steps, contact episodes.
rp=ga,astar,dwa,vo,straight
for s in 2026 4242; do
  for r in holonomic unicycle; do
    $g bench --suite table1 --runs 30 --seed $s --robot $r --planner $rp --jobs 2 --quiet \
      --json "$out/robot-table1-$r-seed$s.json" > "$out/robot-table1-$r-seed$s.txt"
  done
done
for r in holonomic unicycle; do
  $g bench --suite crowds --runs 30 --robot $r --planner $rp --jobs 2 --quiet --json "$out/robot-crowds-$r.json" \
    > "$out/robot-crowds-$r.txt"
done
for s in clutter clutter-dynamic rooms; do
  for r in holonomic unicycle; do
    $g bench --suite $s --runs 3 --seed 2026 --robot $r --planner ga,astar,vo,straight --jobs 2 --quiet \
      --json "$out/robot-$s-$r.json" > "$out/robot-$s-$r.txt"
  done
done
for f in "$out"/robot-*-holonomic*.json; do scripts/robot_table.py "$f" "${f/holonomic/unicycle}" > "${f%.json}-vs-unicycle.md"; done
# Sensing (issue 11): the noisy preset on the crowds and on table1 (tuned on seed 1, checked
# on 4242), exact-sensing crowds (the tracker replaces the last-sighting difference), and
# the tracker's velocity error on the ETH/UCY tracks.
sp=ga,astar,dwa,vo,straight
$g bench --suite crowds --runs 30 --planner $sp --jobs 2 --quiet --json "$out/sensing-crowds-exact.json" \
  > "$out/sensing-crowds-exact.txt"
for s in 1 4242; do
  $g bench --suite crowds --runs 30 --seed $s --planner $sp --jobs 2 --quiet --sensing noisy \
    --json "$out/sensing-crowds-noisy-seed$s.json" > "$out/sensing-crowds-noisy-seed$s.txt"
  $g bench --suite table1 --runs 30 --seed $s --rows 200 --planner $sp --jobs 2 --quiet --sensing noisy \
    --json "$out/sensing-table1-noisy-seed$s.json" > "$out/sensing-table1-noisy-seed$s.txt"
done
for f in sensing-crowds-exact sensing-crowds-noisy-seed1 sensing-crowds-noisy-seed4242 sensing-table1-noisy-seed1 \
  sensing-table1-noisy-seed4242; do
  scripts/contact_totals.py "$out/$f.json" > "$out/$f-totals.txt"
done
$g tracker-error > "$out/tracker-error.txt"
# The look-ahead command check, the grown gap and the turn cost (issue 11): the GA as a
# unicycle on table1 on two seeds no default was tuned on (31337, 777), exact and noisy;
# the crowds (only the sensor noise changes with --seed: 1 and 4242 were looked at, 777
# not) with each addition switched off beside it; what the GA knew of whom it touched.
for s in 31337 777; do
  $g bench --suite table1 --runs 30 --seed $s --robot unicycle --planner ga --jobs 2 --quiet \
    --json "$out/escape-table1-unicycle-seed$s.json" > "$out/escape-table1-unicycle-seed$s.txt"
  for r in holonomic unicycle; do
    $g bench --suite table1 --runs 30 --seed $s --rows 200 --robot $r --sensing noisy --planner ga --jobs 2 --quiet \
      --json "$out/escape-table1-noisy-$r-seed$s.json" > "$out/escape-table1-noisy-$r-seed$s.txt"
  done
done
ev=ga,ga:escape_cycles=0,ga:command_sigmas=0,ga:turn_cost=1
for r in holonomic unicycle; do
  $g bench --suite crowds --runs 30 --robot $r --planner $ev --jobs 2 --quiet --json "$out/escape-crowds-$r.json" \
    > "$out/escape-crowds-$r.txt"
  scripts/contact_totals.py "$out/escape-crowds-$r.json" > "$out/escape-crowds-$r-totals.txt"
  scripts/contact_causes.py $g "$out/escape-crowds-$r.json" --planner ga > "$out/escape-crowds-$r-causes.txt"
  for s in 1 4242 777; do
    $g bench --suite crowds --runs 30 --seed $s --robot $r --sensing noisy --planner $ev,dwa --jobs 2 --quiet \
      --json "$out/escape-crowds-noisy-$r-seed$s.json" > "$out/escape-crowds-noisy-$r-seed$s.txt"
    scripts/contact_totals.py "$out/escape-crowds-noisy-$r-seed$s.json" > "$out/escape-crowds-noisy-$r-seed$s-totals.txt"
    scripts/contact_causes.py $g "$out/escape-crowds-noisy-$r-seed$s.json" --planner ga \
      > "$out/escape-crowds-noisy-$r-seed$s-causes.txt"
  done
done
# The first step's way on and the map without inflation (issues 10 and 11): table1's high
# density on the tuning seeds (1, 2026) at 300 runs, each change undone beside it; five
# seeds no choice was made on at 30 runs, with the oracle; the crowds, exact and noisy;
# the static suites.
wv=ga,ga:escape_cycles=0,ga:inflation=0.1,ga:inflation=0.1:escape_cycles=0,ga:skip_waits=2
for s in 1 2026; do
  $g bench --suite table1 --rows 200 --runs 300 --seed $s --planner $wv,oracle --jobs 2 --quiet \
    --json "$out/wayon-table1-300-seed$s.json" > "$out/wayon-table1-300-seed$s.txt"
done
for s in 31337 777 9001 5150 27182; do
  $g bench --suite table1 --runs 30 --seed $s --planner ga,ga:inflation=0.1,oracle --jobs 2 --quiet \
    --json "$out/wayon-table1-seed$s.json" > "$out/wayon-table1-seed$s.txt"
done
for r in holonomic unicycle; do
  $g bench --suite crowds --runs 30 --robot $r --planner $wv --jobs 2 --quiet --json "$out/wayon-crowds-$r.json" \
    > "$out/wayon-crowds-$r.txt"
  scripts/contact_totals.py "$out/wayon-crowds-$r.json" > "$out/wayon-crowds-$r-totals.txt"
done
for s in 1 4242 777; do
  $g bench --suite crowds --runs 30 --seed $s --sensing noisy --planner $wv --jobs 2 --quiet \
    --json "$out/wayon-crowds-noisy-seed$s.json" > "$out/wayon-crowds-noisy-seed$s.txt"
  scripts/contact_totals.py "$out/wayon-crowds-noisy-seed$s.json" > "$out/wayon-crowds-noisy-seed$s-totals.txt"
done
# Noisy crowds on a seed nothing was looked at on before, both models, every baseline.
for r in holonomic unicycle; do
  $g bench --suite crowds --runs 30 --seed 9001 --robot $r --sensing noisy --planner ga,dwa,vo,astar,straight \
    --jobs 2 --quiet --json "$out/wayon-crowds-noisy-$r-seed9001.json" > "$out/wayon-crowds-noisy-$r-seed9001.txt"
  scripts/contact_totals.py "$out/wayon-crowds-noisy-$r-seed9001.json" > "$out/wayon-crowds-noisy-$r-seed9001-totals.txt"
done
for su in clutter clutter-dynamic rooms; do
  $g bench --suite $su --runs 30 --seed 2026 --planner $wv --jobs 2 --quiet --json "$out/wayon-$su.json" \
    > "$out/wayon-$su.txt"
  scripts/contact_free.py "$out/wayon-$su.json" > "$out/wayon-$su-free.txt"
done
# Who each planner touches on the crowds (issue 11's contact targets): every model and
# sensing, ga beside dwa and vo (the oracle reads the recorded future), each episode put
# in a class by what the planner knew when it began.
for r in holonomic unicycle; do for se in exact noisy; do
  $g bench --suite crowds --runs 30 --robot $r --sensing $se --planner ga,dwa,vo,oracle --jobs 2 --quiet \
    --json "$out/causes-crowds-$r-$se.json" > "$out/causes-crowds-$r-$se.txt"
  scripts/contact_totals.py "$out/causes-crowds-$r-$se.json" > "$out/causes-crowds-$r-$se-totals.txt"
  for p in ga dwa vo; do
    scripts/contact_causes.py $g "$out/causes-crowds-$r-$se.json" --planner $p > "$out/causes-crowds-$r-$se-$p.txt"
  done
done; done
# A way on brakes to rest short of the walls (the unicycle's command check): the static
# suites and the crowds as a unicycle (the build before: check out e8c6015, run the same).
for su in clutter clutter-dynamic rooms; do
  $g bench --suite $su --runs 30 --seed 2026 --robot unicycle --planner ga --jobs 2 --quiet \
    --json "$out/brake-$su-unicycle.json" > "$out/brake-$su-unicycle.txt"
  scripts/contact_totals.py "$out/brake-$su-unicycle.json" > "$out/brake-$su-unicycle-totals.txt"
  scripts/contact_free.py "$out/brake-$su-unicycle.json" > "$out/brake-$su-unicycle-free.txt"
  # Fresh seeds (the fixes were made on 2026).
  for s in 777 9001; do
    $g bench --suite $su --runs 30 --seed $s --robot unicycle --planner ga --jobs 2 --quiet \
      --json "$out/brake-$su-unicycle-seed$s.json" > "$out/brake-$su-unicycle-seed$s.txt"
    scripts/contact_totals.py "$out/brake-$su-unicycle-seed$s.json" > "$out/brake-$su-unicycle-seed$s-totals.txt"
    scripts/contact_free.py "$out/brake-$su-unicycle-seed$s.json" > "$out/brake-$su-unicycle-seed$s-free.txt"
  done
done
for se in exact noisy; do
  $g bench --suite crowds --runs 30 --robot unicycle --sensing $se --planner ga --jobs 2 --quiet \
    --json "$out/brake-crowds-unicycle-$se.json" > "$out/brake-crowds-unicycle-$se.txt"
  scripts/contact_totals.py "$out/brake-crowds-unicycle-$se.json" > "$out/brake-crowds-unicycle-$se-totals.txt"
done
for s in 1 31337; do
  $g bench --suite table1 --rows 200 --runs 30 --seed $s --robot unicycle --planner ga --jobs 2 --quiet \
    --json "$out/brake-table1-unicycle-seed$s.json" > "$out/brake-table1-unicycle-seed$s.txt"
done
# Restarts and the wait repair (issue 10, fourth pass): table1's high density with both
# (the default), with restarts alone and with neither (the build before), on the six seeds
# the choices were made on (60 runs each) and on eight no choice was made on (30 runs, the
# suite's count). Where there is a covariance (pedestrian tracks always, noisy sensing)
# or a static map, ga runs as the build before (checked run by run); beside it
# ga:trust_uncertain=true, with and without the wait repair. The speed.
old=ga:restarts=0:skip_waits=0
same() {  # BENCH.json: are ga and $old the same, run for run?
  /usr/bin/env python3 - "$1" "$old" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))["planners"]
strip = lambda row: [{k: v for k, v in r.items() if k != "plan_ms"} for r in row["per_run"]]
same = all(strip(a) == strip(b) for a, b in zip(p["ga"]["rows"], p[sys.argv[2]]["rows"]))
print("ga and", sys.argv[2], "run for run:", "the same" if same else "DIFFERENT")
PY
}
scripts/one_cycle.py $g "$out" > "$out/one-cycle.txt"
# The choices and what was tried beside them (each with the restart alone, skip_waits=0,
# where it was tried so).
tv=ga,ga:skip_waits=0,$old,ga:restarts=2:skip_waits=0,ga:restart_keep=3:skip_waits=0,ga:restart_keep=10:skip_waits=0
tv=$tv,ga:restart_keep=3,ga:skip_waits=2,ga:skip_waits=3
tv=$tv,$old:stall_generations=4,$old:stall_generations=5,$old:stall_generations=6,$old:mutation_radius=2
tv=$tv,$old:mutation_radius=3,$old:mutation_radius=6,$old:max_iter=15,$old:elite=5,$old:side_seeds=12
for s in 1 2026 31337 9001 777 5150; do
  $g bench --suite table1 --rows 200 --runs 60 --seed $s --planner $tv \
    --jobs 2 --quiet --json "$out/restart-table1-tune-seed$s.json" > "$out/restart-table1-tune-seed$s.txt"
done
scripts/table1_seeds.py "$out"/restart-table1-tune-seed*.json > "$out/restart-table1-tune.md"
for s in 101 202 303 404 505 606 707 808; do
  $g bench --suite table1 --rows 200 --runs 30 --seed $s --planner ga,ga:skip_waits=0,$old --jobs 2 --quiet \
    --json "$out/restart-table1-fresh-seed$s.json" > "$out/restart-table1-fresh-seed$s.txt"
done
scripts/table1_seeds.py "$out"/restart-table1-fresh-seed*.json > "$out/restart-table1-fresh.md"
scripts/table1_seeds.py "$out"/restart-table1-tune-seed*.json "$out"/restart-table1-fresh-seed*.json \
  > "$out/restart-table1-all14.md"
# Where the build before lost steps to the oracle: driving further, or waiting.
for s in 606 101 31337; do
  $g bench --suite table1 --rows 200 --runs 30 --seed $s --planner $old,oracle --jobs 2 --quiet \
    --json "$out/restart-driven-seed$s.json" > /dev/null
done
scripts/table1_seeds.py --driven "$out"/restart-driven-seed*.json > "$out/restart-driven.txt"
ru=ga,$old,ga:trust_uncertain=true,ga:trust_uncertain=true:skip_waits=0
for n in 30 90; do
  $g bench --suite crowds --runs $n --planner $ru,ga:generations=0 --jobs 2 --quiet \
    --json "$out/restart-crowds-$n.json" > "$out/restart-crowds-$n.txt"
done
# side_seeds 12 (tried on table1 above): what it does to the search on 450 crowd windows.
$g bench --suite crowds --runs 90 --planner $old,$old:generations=0,$old:side_seeds=12,$old:side_seeds=12:generations=0 \
  --jobs 2 --quiet --json "$out/restart-crowds-sides.json" > "$out/restart-crowds-sides.txt"
scripts/contact_totals.py "$out/restart-crowds-sides.json" > "$out/restart-crowds-sides-totals.txt"
# The 300 windows of the 450 that the 150 do not hold (never looked at before this pass).
scripts/contact_totals.py "$out/restart-crowds-90.json" --from-run 30 > "$out/restart-crowds-90-new-totals.txt"
for s in 1 4242 777; do
  $g bench --suite crowds --runs 30 --seed $s --sensing noisy --planner $ru --jobs 2 --quiet \
    --json "$out/restart-crowds-noisy-seed$s.json" > "$out/restart-crowds-noisy-seed$s.txt"
done
$g bench --suite crowds --runs 30 --robot unicycle --planner $ru --jobs 2 --quiet \
  --json "$out/restart-crowds-unicycle.json" > "$out/restart-crowds-unicycle.txt"
for f in restart-crowds-30 restart-crowds-90 restart-crowds-noisy-seed1 restart-crowds-noisy-seed4242 \
  restart-crowds-noisy-seed777 restart-crowds-unicycle; do
  scripts/contact_totals.py "$out/$f.json" > "$out/$f-totals.txt"
  scripts/contact_free.py "$out/$f.json" > "$out/$f-free.txt"
  same "$out/$f.json" > "$out/$f-same.txt"
done
for s in 1 4242; do
  $g bench --suite table1 --rows 200 --runs 30 --seed $s --sensing noisy --planner $ru --jobs 2 --quiet \
    --json "$out/restart-table1-noisy-seed$s.json" > "$out/restart-table1-noisy-seed$s.txt"
  same "$out/restart-table1-noisy-seed$s.json" > "$out/restart-table1-noisy-seed$s-same.txt"
done
scripts/table1_seeds.py "$out"/restart-table1-noisy-seed*.json > "$out/restart-table1-noisy.md"
for su in clutter clutter-dynamic rooms; do for r in holonomic unicycle; do
  $g bench --suite $su --runs 30 --seed 2026 --robot $r --planner ga,$old --jobs 2 --quiet \
    --json "$out/restart-$su-$r.json" > "$out/restart-$su-$r.txt"
  same "$out/restart-$su-$r.json" > "$out/restart-$su-$r-same.txt"
done; done
for s in 1 31337; do
  $g bench --suite table1 --runs 30 --seed $s --robot unicycle --planner ga,$old --jobs 2 --quiet \
    --json "$out/restart-table1-unicycle-seed$s.json" > "$out/restart-table1-unicycle-seed$s.txt"
done
rm -f "$out/restart-speed.txt"
for k in 1 2 3; do for p in ga $old ga:restarts=2:skip_waits=0; do
  /usr/bin/time -f "%e s wall" -a -o "$out/restart-speed.txt" \
    $g bench --suite table1 --runs 30 --planner $p --jobs 2 --quiet --json "$out/restart-speed-$k.json" > /dev/null
  /usr/bin/env python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['planners'][sys.argv[2]]['rows'][-1]
print(sys.argv[2], r['label'], 'median', r['plan_ms']['median'], 'p99', r['plan_ms']['p99'])" \
    "$out/restart-speed-$k.json" "$p" >> "$out/restart-speed.txt"
done; done
echo "wrote $out/"
