"""dbugsim.gym's throughput (docs/performance.md, "Learning"): environment steps per second with
a random policy in CrowdNav's circle crossing (5 humans, holonomic robot), for NavEnv in a Python
loop and VectorNavEnv at several batch sizes, each on 1 thread and on every core, in one run, and
the memory each environment takes.

    PYTHONPATH=build/python /usr/bin/python3 tools/benchmarks/gym_benchmark.py [--seconds S]
"""
import argparse
import ctypes
import os
import time

import numpy as np

import dbugsim.gym as nav


class _Mallinfo2(ctypes.Structure):
    _fields_ = [(name, ctypes.c_size_t) for name in (
        "arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks", "fsmblks", "uordblks",
        "fordblks", "keepcost")]


def allocated_bytes():
    """What glibc's malloc has handed out and not had back (mallinfo2: uordblks + hblkhd)."""
    libc = ctypes.CDLL("libc.so.6")
    libc.mallinfo2.restype = _Mallinfo2
    info = libc.mallinfo2()
    return info.uordblks + info.hblkhd


def single(seconds):
    env = nav.NavEnv()
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (4096, 2)).astype(np.float32)
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for k in range(1000):
            _, _, terminated, truncated, _ = env.step(actions[(steps + k) % 4096])
            if terminated or truncated:
                env.reset()
        steps += 1000
    return steps / (time.perf_counter() - start)


def batch(count, threads, seconds):
    before = allocated_bytes()
    env = nav.VectorNavEnv(count, threads=threads, copy=False)
    env.reset(seed=0)
    memory = (allocated_bytes() - before) / count
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (64, count, 2)).astype(np.float32)
    steps, calls, start = 0, 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        env.step(actions[calls % 64])
        calls += 1
        steps += count
    return steps / (time.perf_counter() - start), memory


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3.0, help="per measurement")
    args = parser.parse_args()
    cores = os.cpu_count() or 1
    print(f"CrowdNav circle crossing, 5 humans, random actions; {cores} cores")
    loop = single(args.seconds)
    print(f"NavEnv, a Python loop: {loop:,.0f} steps/s ({1e6 / loop:.1f} us a step)")
    print("| N | threads | steps/s | us a step per thread | x the Python loop | memory per env |")
    print("|---|---|---|---|---|---|")
    for count in (1, 16, 256):
        for threads in sorted({1, min(cores, count)}):
            rate, memory = batch(count, threads, args.seconds)
            print(f"| {count} | {threads} | {rate:,.0f} | {1e6 * threads / rate:.2f} | "
                  f"{rate / loop:.1f} | {memory / 1024:,.0f} KiB |")


if __name__ == "__main__":
    main()
