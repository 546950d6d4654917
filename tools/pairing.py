"""The benchmark's pairing of two planners' episodes (game/eval/benchmark.h), for the tools/
scripts that pair runs the benchmark did not run side by side."""
import math


def better(a, b):
    """+1 if episode row a beats b, -1 if b beats a, 0 for a tie: a success beats a failure,
    the sooner of two successes wins."""
    sa, sb = a["outcome"] == "success", b["outcome"] == "success"
    if sa != sb:
        return 1 if sa else -1
    if sa and float(a["time_to_goal_s"]) != float(b["time_to_goal_s"]):
        return 1 if float(a["time_to_goal_s"]) < float(b["time_to_goal_s"]) else -1
    return 0


def sign_test(wins, losses):
    """The exact two-sided binomial test of wins against losses with p = 1/2."""
    n, k = wins + losses, min(wins, losses)
    if n == 0:
        return 1.0
    return min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n)
