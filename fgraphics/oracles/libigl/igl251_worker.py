"""Runs inside the isolated libigl 2.5.1 environment (numpy and igl only; it cannot import fgraphics):
``python igl251_worker.py IN.npz OUT.npy [REPEATS]`` writes ``igl.dqs(V, W, vQ, vT)``; with REPEATS it also
prints the median wall time of that many calls, measured in this process (for the benchmarks)."""

import statistics
import sys
import time

import numpy as np


def main(source: str, target: str, repeats: int = 0) -> None:
    import igl  # libigl 2.5.1 there (imported here, so that collecting this module elsewhere needs no igl)

    data = np.load(source)
    V, W, Q, T = (np.ascontiguousarray(data[k], dtype=np.float64) for k in ("V", "W", "Q", "T"))
    U = igl.dqs(V, W, Q, T)
    np.save(target, np.asarray(U, dtype=np.float64))
    if repeats:
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            igl.dqs(V, W, Q, T)
            times.append(time.perf_counter() - start)
        print(statistics.median(times))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) > 3 else 0)
