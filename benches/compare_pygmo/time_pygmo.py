"""Wall time of one whole pygmo NSGA-II run on CEC2009 UF1 (n = 30) at the
2025 paper's budget: population 100, 50 generations (5,100 evaluations).

What is timed, per repetition: creating the population (100 evaluations)
and ``algorithm.evolve`` for 50 generations, in-process, one thread —
the same scope as ``crates/lab/examples/paper_run_time.rs``. Problem and
algorithm objects are built outside the timed region, as the Rust side
builds the problem outside it. Prints the median, min and max in ms.

Usage: python time_pygmo.py [REPETITIONS] [PROB_ID]
"""

import statistics
import sys
import time

import pygmo as pg


def main() -> None:
    repetitions = int(sys.argv[1]) if len(sys.argv) > 1 else 50
    prob_id = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    problem = pg.problem(pg.cec2009(prob_id=prob_id, is_constrained=False, dim=30))
    times_ms = []
    evaluations = 0
    for rep in range(repetitions):
        algorithm = pg.algorithm(pg.nsga2(gen=50, seed=1000 + rep))
        start = time.perf_counter()
        pop = pg.population(problem, size=100, seed=rep)
        pop = algorithm.evolve(pop)
        times_ms.append((time.perf_counter() - start) * 1e3)
        evaluations = pop.problem.get_fevals()
    print(
        f"pygmo {pg.__version__} nsga2 on UF{prob_id} (n = 30): {evaluations} evaluations; "
        f"{repetitions} runs: median {statistics.median(times_ms):.3f} ms, "
        f"min {min(times_ms):.3f} ms, max {max(times_ms):.3f} ms"
    )
    print(f"median_ms={statistics.median(times_ms):.6f}")


if __name__ == "__main__":
    main()
