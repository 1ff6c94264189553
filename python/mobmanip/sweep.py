"""Grids of simulations in parallel processes, as a table (docs/python.md, "Sweeps").

``sweep(world, params={"speed": [0.1, 0.3], "step_height": "0.10:0.20:0.05"}, seeds=[1, 2])`` runs every
grid point with every seed (one mobmanip.run each, in a pool of worker processes) and returns one row per
run: the grid values, the seed, and the run's summary flattened as scripts/sweep.py writes it
(final_pose_x, goals_reached, goal_<name>_reached, ...). Values are given as scripts/sweep.py's spec files
give them: a list, a "start:stop:step" range, a "a,b" string or a scalar; the grid and the flattening are
the sweep tool's own code (sweep_grid.py).
"""

from __future__ import annotations

import itertools
import os
from typing import Any, Iterable, Mapping, Optional

from . import sweep_grid

# keys that are run() arguments rather than --set keys
_RUN_KEYS = ("world", "rover", "duration", "dt")


def _grid_points(params: Mapping[str, Any]) -> list:
    keys = list(params)
    try:
        values = [sweep_grid.parse_values(k, params[k], "params") for k in keys]
    except sweep_grid.SpecError as e:
        raise ValueError(str(e)) from None
    return [dict(zip(keys, combo)) for combo in itertools.product(*values)]


def _run_point(job: tuple) -> dict:
    """One run in a worker: the row of the table (a failed run is a row with its error)."""
    base, point, seed = job
    import mobmanip  # a spawned worker imports the package here

    args = dict(base)
    overrides = {}
    for key, value in point.items():
        if key in _RUN_KEYS:
            args[key] = float(value) if key in ("duration", "dt") else value
        else:
            overrides[key] = value
    row = dict(point)
    row["seed"] = seed
    try:
        summary = mobmanip.run(seed=seed, overrides=overrides, **args)
    except Exception as e:  # noqa: BLE001 -- every failure is a row, as in the sweep tool
        row["error"] = "%s: %s" % (type(e).__name__, e)
        return row
    row["error"] = ""
    row["outcome"] = summary.get("outcome", "")
    row.update(sweep_grid.flatten_summary(summary))
    return row


def sweep(world: str, params: Optional[Mapping[str, Any]] = None, seeds: Iterable[Optional[int]] = (None,),
          duration: Optional[float] = None, rover: Optional[str] = None, processes: Optional[int] = None,
          as_frame: Optional[bool] = None):
    """Runs the grid ``params`` x ``seeds`` on ``world`` in ``processes`` worker processes (default: the
    machine's cores) and returns the table: a pandas DataFrame when pandas is installed (or as_frame=True),
    else a list of dicts, one per run in grid order. Grid keys are --set keys or world, rover, duration,
    dt. A run that fails is a row with its error (the ``error`` column; empty for runs that finished).

    Raises:
        ValueError: a malformed grid (the message names the key), or no runs.
    """
    points = _grid_points(params or {})
    seeds = list(seeds)
    if not seeds:
        raise ValueError("seeds: no seeds given")
    base = {"world": world, "duration": duration, "rover": rover}
    jobs = [(base, point, seed) for point in points for seed in seeds]
    workers = max(1, min(processes or os.cpu_count() or 1, len(jobs)))
    if workers == 1:
        rows = [_run_point(job) for job in jobs]
    else:
        import concurrent.futures  # here: they cost the package's import time otherwise
        import multiprocessing

        # spawned workers: no state of this process (GL contexts, threads) is inherited
        context = multiprocessing.get_context("spawn")
        with concurrent.futures.ProcessPoolExecutor(workers, mp_context=context) as pool:
            rows = list(pool.map(_run_point, jobs))
    if as_frame is False:
        return rows
    try:
        import pandas
    except ImportError:
        if as_frame:
            raise
        return rows
    return pandas.DataFrame(rows)
