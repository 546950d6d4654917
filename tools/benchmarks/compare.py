"""The performance targets, each measured by the current path and by the previous one in the
same run, with their ratio (run by tools/benchmark.sh, from the repository's top folder).

  1. a whole D-Bug0 paper run, and one optimisation at its busiest tick: dbug0_benchmark's
     PaperRun/dbug0 against PaperRun/dbug0_reference, and the busiest tick's vector (SIMD lanes)
     against reference (--previous-implementation: one whole scalar rollout per candidate); each also
     with a second thread taking part of every generation, as `dbugsim run` does;
  4. `dbugsim run` of the Bug0+ paper scenario as a whole process, against the same binary with
     the drawing library (and so SDL) loaded at start, as the CLI linked it before;
  5. the paper experiment's 90 runs (30 x 3 planners) on 2 cores, against --previous-implementation with
     the drawing library loaded at start.
  3. a D-Bug0 tick (a run's mean: sensing, optimisation, physics, contacts) in worlds of 7, 98
     and 994 obstacles at the paper's local density (dbug0_benchmark's WorldTick), against 7;
     no previous path is kept selectable (docs/performance.md gives the latest figures; git's history the earlier ones).
"""

import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

BUILD = "build"


def google_benchmark(binary, json_path):
    subprocess.run([f"{BUILD}/{binary}", "--benchmark_repetitions=3",
                    "--benchmark_report_aggregates_only=true",
                    f"--benchmark_out={json_path}", "--benchmark_out_format=json"] + sys.argv[1:],
                   check=True)
    with open(json_path) as f:
        runs = json.load(f)["benchmarks"]
    # Medians of the repetitions, in seconds.
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    times = {r["name"]: r["real_time"] * scale[r["time_unit"]]
             for r in runs if r.get("aggregate_name") == "median"}
    ticks = {r["name"]: r["per_tick"] for r in runs
             if r.get("aggregate_name") == "median" and "per_tick" in r}
    return times, ticks


def wall(command, env, repeat):
    """The median wall time of a command over repeat runs, its output discarded."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run(command, env=env, check=True, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    with tempfile.TemporaryDirectory() as scratch:
        dbug0, world = google_benchmark("dbug0_benchmark", os.path.join(scratch, "dbug0.json"))
        current = dict(os.environ)
        previous = dict(os.environ, LD_PRELOAD=os.path.abspath(f"{BUILD}/libdbugsim_draw.so"))
        run = [f"{BUILD}/dbugsim", "run", "scenarios/paper.yaml", "--planner", "bug0+"]
        start_now = wall(run, current, 30)
        start_before = wall(run, previous, 30)

        def experiment(reference):
            out = os.path.join(scratch, "experiment")
            shutil.rmtree(out, ignore_errors=True)
            return [f"{BUILD}/dbugsim"] + (["--previous-implementation"] if reference else []) + [
                "experiment", "scenarios/paper.yaml", "--jobs", "2", "--out", out]
        experiment_now = statistics.median(wall(experiment(False), current, 1) for _ in range(3))
        experiment_before = statistics.median(
            wall(experiment(True), previous, 1) for _ in range(3))

    rows = [
        ("1. D-Bug0 paper run (planning + simulation)", dbug0["PaperRun/dbug0_median"],
         dbug0["PaperRun/dbug0_reference_median"], "< 10 ms"),
        ("   the same on two threads (as dbugsim run)",
         dbug0["PaperRun/dbug0_two_threads/real_time_median"],
         dbug0["PaperRun/dbug0_reference_median"], "< 10 ms"),
        ("1. one optimisation at the busiest tick",
         dbug0["Dbug0OptimisationAtBusiestTick/vector_median"],
         dbug0["Dbug0OptimisationAtBusiestTick/reference_median"], "< 250 us"),
        ("   the same on two threads",
         dbug0["Dbug0OptimisationAtBusiestTick/vector_two_threads/real_time_median"],
         dbug0["Dbug0OptimisationAtBusiestTick/reference_median"], "< 250 us"),
        ("4. dbugsim run, Bug0+ paper scene, process", start_now, start_before, "< 10 ms"),
        ("5. paper experiment, 90 runs, 2 cores", experiment_now, experiment_before, "< 1 s"),
    ]

    def shown(seconds):
        if seconds < 1e-3:
            return f"{seconds * 1e6:.0f} us"
        if seconds < 1.0:
            return f"{seconds * 1e3:.1f} ms"
        return f"{seconds:.2f} s"

    print()
    print(f"{'target':<46} {'current':>10} {'previous':>10} {'ratio':>7}  goal")
    for name, now, before, goal in rows:
        print(f"{name:<46} {shown(now):>10} {shown(before):>10} {before / now:>6.1f}x  {goal}")
    tick = [world[f"WorldTick/{tiles}_median"] for tiles in (1, 14, 142)]
    print(f"3. D-Bug0 tick at 7 / 98 / 994 obstacles: {shown(tick[0])} / {shown(tick[1])} / "
          f"{shown(tick[2])}; 994 against 7: {tick[2] / tick[0]:.1f}x (goal: at most 3x)")


if __name__ == "__main__":
    main()
