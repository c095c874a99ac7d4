"""lithe.run and lithe.load_results: studies from Python, without a subprocess."""

import csv
import json
import os

import numpy as np

from . import _lithe


def _yaml_value(value):
    # JSON is YAML: --set takes YAML values.
    return json.dumps(value) if not isinstance(value, str) else value


def run(spec, out=None, *, set=None, plugin_path=None, quiet=True, **overrides):
    """Runs an experiment spec, as ``lithe run`` does (docs/specs.md), and returns its summary.

    Args:
        spec: a spec file's path, or the spec as a dict (the YAML's structure).
        out: the results folder (default: results/<spec name>); rerunning resumes.
        set: overrides, as ``--set``: {"train.episodes": 10, ...}.
        quiet: no progress lines on stderr.
        **overrides: more overrides, ``__`` for the dots: ``train__runs=1``.

    Returns:
        a dict: out, summary (one dict per activity: runs, mean_reward, final_reward,
        success_rate, ...), runs_total, runs_done, runs_resumed, runs_redone (of runs_done: found
        complete with other inputs, or damaged), references_total, references_done,
        references_resumed (the random policy and planner per scratch activity, counted apart),
        failures, missing, figures.

    Raises:
        lithe.SpecError for a bad spec (file:line:col: key: message), KeyboardInterrupt on
        Ctrl-C (the finished runs are kept; rerun to resume).
    """
    sets = dict(set or {})
    sets.update({k.replace("__", "."): v for k, v in overrides.items()})
    assignments = [f"{k}={_yaml_value(v)}" for k, v in sets.items()]
    plugin_path = [plugin_path] if isinstance(plugin_path, str) else list(plugin_path or [])
    if isinstance(spec, dict):
        return _lithe.run_study(json.dumps(spec), True, os.fspath(out or ""), assignments,
                                plugin_path, quiet)
    return _lithe.run_study(os.fspath(spec), False, os.fspath(out or ""), assignments,
                            plugin_path, quiet)


def _read_csv(path, frame):
    if frame:
        import pandas
        return pandas.read_csv(path)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    columns = {}
    for key in (rows[0].keys() if rows else []):
        values = [r[key] for r in rows]
        try:
            columns[key] = np.array([float(v) for v in values])
        except ValueError:
            columns[key] = np.array(values, dtype=object)
    return columns


def load_results(folder, *, dataframe=None):
    """Reads a results folder that ``lithe run`` / ``lithe.run`` wrote.

    Returns a dict: everything in results.json (the schema of docs/specs.md, as Python objects),
    plus "curves" (curves.csv: a pandas DataFrame when pandas is importable, else a dict of
    numpy columns) and "episodes" ({run folder: its episodes.csv, the same way}).
    ``dataframe=False`` forces numpy columns.
    """
    if dataframe is None:
        try:
            import pandas  # noqa: F401
            dataframe = True
        except ImportError:
            dataframe = False
    path = os.path.join(folder, "results.json")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no results.json (has the study finished? run it again "
                                "with the same out to resume)")
    with open(path) as f:
        results = json.load(f)
    curves = os.path.join(folder, "curves.csv")
    if os.path.exists(curves):
        results["curves"] = _read_csv(curves, dataframe)
    episodes = {}
    for root, _dirs, files in os.walk(folder):
        if "episodes.csv" in files:
            episodes[os.path.relpath(root, folder)] = _read_csv(os.path.join(root, "episodes.csv"),
                                                                dataframe)
    results["episodes"] = dict(sorted(episodes.items()))
    return results
