"""Campaigns of heelwave cases on Dask, gathered into pandas.

Cases are ``heelwave batch`` lines (dicts or JSON text: an ``id``, a ``command``, a
``scenario``, ``options``; or a ``grid`` that expands into cases). :func:`run_on_dask` cuts
them into chunks and maps them over a ``dask.distributed`` client, where each worker process
runs its chunks through one :class:`heelwave.Session` (the set-up of a hull and loading is
computed once per worker). Nothing here queues or schedules: Dask does.

    from dask.distributed import Client, LocalCluster
    client = Client(LocalCluster(n_workers=2, threads_per_worker=1))  # or Client("tcp://host:8786")
    out = run_on_dask(client, [grid_line])
    frame = to_frame(out)                     # one row per case
    frame.to_parquet("campaign.parquet")
    limiting_kg(frame, limit_deg=30, by=["scenario.wave.omega_rad_s"])

See docs/campaigns.md for the same on a real cluster and as a Slurm job array.
"""

import math

import heelwave

_SESSION = None


def _session():
    """This process's session (one per Dask worker process)."""
    global _SESSION
    if _SESSION is None:
        _SESSION = heelwave.Session()
    return _SESSION


def run_chunk(lines):
    """A Dask task: run case lines on this process's session, one thread (Dask gives the
    parallelism), and return the output dicts."""
    return _session().batch(lines, threads=1)


def case_lines(cases):
    """Every case of ``cases`` (dicts or JSON lines, grids expanded) as a JSON line, in order."""
    import json

    out = []
    for case in cases:
        for c in heelwave.expand(case):
            out.append(json.dumps(c, allow_nan=False))
    return out


def run_on_dask(client, cases, chunk_size=4):
    """Run ``cases`` on a ``dask.distributed`` client in chunks of ``chunk_size`` cases and
    return the output dicts in the cases' order (``line`` is the case's position, from 1).

    A chunk is one Dask task: larger chunks spread Dask's per-task cost over more cases,
    smaller ones balance the load better (BENCHMARKS.md measures both)."""
    lines = case_lines(cases)
    chunks = [lines[i : i + chunk_size] for i in range(0, len(lines), chunk_size)]
    futures = client.map(run_chunk, chunks, pure=False)
    out = []
    for part in client.gather(futures):
        out.extend(part)
    for i, o in enumerate(out):
        o["line"] = i + 1
    return out


def to_frame(outputs, fields=None):
    """A pandas table of output dicts: one row per case, with ``id``, ``command``, ``ok``,
    ``error``, a column per ``set`` label (named by its field, e.g.
    ``scenario.loading.kg_m``), and the result's scalar fields (or only ``fields``).

    A ``probability`` result's thresholds become columns too (with ``fields``, when
    ``exceedance`` is among them): ``exceedance.NAME.probability``, ``.lower``, ``.upper``
    and ``.threshold_deg``, NAME the threshold's name (``30°``, ``40°``, ``deck edge``,
    ``downflooding``, ``vanishing`` or a given angle)."""
    import pandas as pd

    rows = []
    for o in outputs:
        row = {"id": o.get("id"), "command": o.get("command"), "ok": o.get("ok")}
        row["error"] = o.get("error")
        row.update(o.get("set") or {})
        result = o.get("result") or {}
        for k, v in result.items():
            if fields is not None and k not in fields:
                continue
            if v is None or isinstance(v, (bool, int, float, str)):
                row[k] = v
            elif k == "exceedance" and isinstance(v, list):
                for e in v:
                    for part in ("probability", "lower", "upper", "threshold_deg"):
                        row[f"exceedance.{e['name']}.{part}"] = e.get(part)
        rows.append(row)
    return pd.DataFrame(rows)


def limiting_kg(
    frame,
    limit_deg,
    by=(),
    kg="scenario.loading.kg_m",
    angle="dynamic_angle_deg",
):
    """The limiting KG of a campaign table: for each group of ``by`` columns, the largest KG
    up to which the dynamic angle stays under ``limit_deg`` at every crest position (every
    row of the group at that KG). A capsize, or a case without a dynamic angle, counts as
    over the limit. Between the last KG of the grid under the limit and the first over it,
    the KG is interpolated linearly on the worst angle over the crest positions.

    Returns a pandas table: the ``by`` columns, ``kg_limit_m`` (NaN when even the smallest
    KG of the grid is over the limit), ``kg_under_m`` and ``kg_over_m`` (the grid's bracket;
    ``kg_over_m`` NaN when every KG is under), ``worst_angle_deg`` at ``kg_under_m``."""
    import numpy as np
    import pandas as pd

    by = list(by)
    f = frame.copy()
    a = pd.to_numeric(f[angle], errors="coerce").astype(float)
    over = f["capsized"].fillna(True).astype(bool) if "capsized" in f else False
    f["_angle"] = np.where(over | a.isna() | ~f["ok"].astype(bool), np.inf, a)
    worst = f.groupby(by + [kg], sort=True)["_angle"].max().reset_index()
    rows = []
    groups = worst.groupby(by, sort=True) if by else [((), worst)]
    for key, g in groups:
        g = g.sort_values(kg)
        kgs, angles = g[kg].to_numpy(float), g["_angle"].to_numpy(float)
        bad = np.nonzero(angles >= limit_deg)[0]
        row = dict(zip(by, key if isinstance(key, tuple) else (key,)))
        if len(bad) == 0:
            lim, under, over_kg, w = kgs[-1], kgs[-1], math.nan, angles[-1]
        elif bad[0] == 0:
            lim, under, over_kg, w = math.nan, math.nan, kgs[0], math.nan
        else:
            i = bad[0]
            under, over_kg, w = kgs[i - 1], kgs[i], angles[i - 1]
            if math.isfinite(angles[i]):
                t = (limit_deg - angles[i - 1]) / (angles[i] - angles[i - 1])
                lim = under + t * (over_kg - under)
            else:
                lim = under
        row.update(
            kg_limit_m=lim, kg_under_m=under, kg_over_m=over_kg, worst_angle_deg=w
        )
        rows.append(row)
    return pd.DataFrame(rows)
