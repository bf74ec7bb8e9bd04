"""Studies over many variants of one scenario: a grid (``sweep``) or a seeded random draw
(``monte_carlo``), run on this machine's cores (``engine="local"``) or as one Ray task per
variant on the cluster ``ray.init()`` connected to (``engine="ray"``).

The variants are made in the library (the same keys as ``servolab sweep``, ``KEY[N]``
included; the same draw for the same seed), and every variant's summary is made by the same
library call whichever engine ran it, so both engines give identical summaries.
"""

from __future__ import annotations

from typing import Any, Dict, List, Mapping, Sequence, Tuple, Union

from . import _servolab

Variant = Tuple[List[Tuple[str, float]], str]

ENGINES = ("local", "ray")


def _setup(scenario: Any) -> "_servolab.Setup":
    if isinstance(scenario, _servolab.Setup):
        return scenario
    return _servolab._resolve(scenario)


def _run_one(text: str, base_dir: str, variant: Variant, index: int) -> Dict[str, Any]:
    """One variant, in a Ray worker: the scenario rebuilt from its text, then the same
    library call as the local engine."""
    setup = _servolab.Setup.from_toml(text, base_dir)
    return _servolab.run_variants(setup, [variant], index)[0]


def _run(setup: "_servolab.Setup", variants: Sequence[Variant], engine: str) -> List[Dict[str, Any]]:
    if engine == "local":
        return _servolab.run_variants(setup, list(variants), 0)
    if engine == "ray":
        try:
            import ray
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("engine='ray' needs Ray: pip install 'servolab[ray]'") from e
        if not ray.is_initialized():
            ray.init()
        task = ray.remote(_run_one)
        text, base_dir = setup.toml, str(setup.base_dir)
        text_ref = ray.put(text)
        refs = [task.remote(text_ref, base_dir, v, i) for i, v in enumerate(variants)]
        return ray.get(refs)
    raise _servolab.InputError(f"engine: expected one of {', '.join(ENGINES)}, found {engine!r}")


class Study:
    """The results of a sweep or a Monte-Carlo study: one summary per variant (the entry of
    ``servolab sweep``'s summary.json: ``variant``, ``params``, ``completed``, ``failure``,
    ``error``, ``warnings`` and per joint the design's prediction beside the simulation)."""

    def __init__(self, setup, kind: str, variants: Sequence[Variant], runs: List[Dict[str, Any]], meta: Dict[str, Any]):
        self.setup = setup
        self.kind = kind
        self.variants = list(variants)
        self.runs = runs
        self.meta = meta

    def __len__(self) -> int:
        return len(self.runs)

    def __iter__(self):
        return iter(self.runs)

    def __getitem__(self, i: int) -> Dict[str, Any]:
        return self.runs[i]

    @property
    def failed(self) -> List[Dict[str, Any]]:
        """The variants that did not complete (diverged, or could not run)."""
        return [r for r in self.runs if not r["completed"]]

    @property
    def completed(self) -> List[Dict[str, Any]]:
        """The variants that ran to their end."""
        return [r for r in self.runs if r["completed"]]

    @property
    def summary(self) -> Dict[str, Any]:
        """The study as one dict: its kind, scenario, parameters, counts and runs."""
        return {
            "kind": self.kind,
            "scenario": self.setup.name,
            **self.meta,
            "variants": len(self.runs),
            "completed": len(self.completed),
            "failed": len(self.failed),
            "runs": self.runs,
        }

    def to_pandas(self):
        """One row per variant and joint: the variant's number and parameters, the joint,
        and the joint's metrics (``kp``, ``kd``, ``ki``, ``overshoot``, ``ess_simulated``,
        ``status``, ``peak_voltage``, …), plus ``completed``, ``failure`` and ``error``."""
        try:
            import pandas as pd
        except ImportError as e:
            raise ImportError("to_pandas() needs pandas: pip install pandas (or servolab[pandas])") from e
        rows = []
        for r in self.runs:
            base = {"variant": r["variant"], **r["params"], "completed": r["completed"],
                    "failure": r.get("failure"), "error": r.get("error")}
            joints = r.get("joints") or []
            if not joints:
                rows.append(base)
            for j in joints:
                row = dict(base)
                for k, v in j.items():
                    if not isinstance(v, (dict, list)):
                        row[k] = v
                rows.append(row)
        return pd.DataFrame(rows)

    def __repr__(self) -> str:
        return f"<servolab.Study {self.kind} of '{self.setup.name}': {len(self.runs)} variants, {len(self.failed)} failed>"


def sweep(scenario: Any, grid: Mapping[str, Union[Sequence[float], str]], engine: str = "local") -> Study:
    """Every variant of ``grid`` (``{key: values}``; values a list or a ``servolab sweep
    --values`` string such as ``"1:1000:4:log"``; the first key varying slowest) of
    ``scenario`` (a ``Setup``, a path or TOML text), run on ``engine``: ``"local"`` (every
    core here) or ``"ray"`` (one Ray task per variant on the cluster ``ray.init()``
    connected to; started locally when none is)."""
    if engine not in ENGINES:
        raise _servolab.InputError(f"engine: expected one of {', '.join(ENGINES)}, found {engine!r}")
    setup = _setup(scenario)
    variants = _servolab.sweep_variants(setup, dict(grid))
    params = [{"key": k, "values": list(v) if not isinstance(v, str) else v} for k, v in grid.items()]
    return Study(setup, "sweep", variants, _run(setup, variants, engine), {"params": params})


def monte_carlo(
    scenario: Any,
    distributions: Mapping[str, Tuple],
    n: int,
    seed: int = 1,
    engine: str = "local",
) -> Study:
    """``n`` variants of ``scenario`` with each key of ``distributions`` drawn from
    ``("normal", mean, sd)`` or ``("uniform", lo, hi)``, reproducibly from ``seed`` (variant
    i's values depend only on the seed and i: the same on every engine and machine), run on
    ``engine`` as in ``sweep``."""
    if engine not in ENGINES:
        raise _servolab.InputError(f"engine: expected one of {', '.join(ENGINES)}, found {engine!r}")
    setup = _setup(scenario)
    variants = _servolab.monte_carlo_variants(setup, dict(distributions), int(n), int(seed))
    dists = {k: list(v) for k, v in distributions.items()}
    return Study(setup, "monte-carlo", variants, _run(setup, variants, engine), {"distributions": dists, "seed": seed, "n": n})
