"""servolab: robot manipulator dynamics, DC-motor drives, joint control design and
closed-loop simulation, from Python.

A thin layer over the Rust library (the same numbers, messages and files as the
``servolab`` command line):

- models: ``load``, ``Model``, ``Data``, ``builtins``;
- dynamics, Pinocchio-style: ``rnea``, ``crba``, ``aba``, ``coriolis``, ``gravity``,
  ``rnea_derivatives``, ``aba_derivatives``, ``fk``,
  ``jacobian``, ``ik`` and the batches ``rnea_batch``, ``aba_batch``, ``crba_batch``,
  ``gravity_batch`` over (N, nv) arrays on every core;
- design: ``tune`` (the dict of ``servolab tune --json``), ``joints``, ``lqr`` (python-control's
  ``lqr(A, B, Q, R)``);
- coupled vs independent: ``linearize`` (``servolab linearize --json``), ``couple``;
- simulation: ``Setup``, ``run`` -> ``Run``, ``compare``, ``playback``;
- studies: ``sweep`` and ``monte_carlo`` -> ``Study``, on this machine (``engine="local"``)
  or as Ray tasks on a cluster (``engine="ray"``).

Bad input raises ``servolab.InputError`` (a ``ValueError``) with the CLI's one-line message.
"""

from ._servolab import (
    InputError,
    Model,
    Data,
    Setup,
    Run,
    Comparison,
    Playback,
    __version__,
    load,
    builtins,
    rnea,
    rnea_derivatives,
    aba_derivatives,
    crba,
    aba,
    coriolis,
    gravity,
    fk,
    jacobian,
    ik,
    rnea_batch,
    aba_batch,
    crba_batch,
    gravity_batch,
    tune,
    joints,
    lqr,
    linearize,
    couple,
    run,
    compare,
    playback,
)
from ._study import Study, sweep, monte_carlo

__all__ = [
    "InputError",
    "Model",
    "Data",
    "Setup",
    "Run",
    "Comparison",
    "Playback",
    "Study",
    "__version__",
    "load",
    "builtins",
    "rnea",
    "rnea_derivatives",
    "aba_derivatives",
    "crba",
    "aba",
    "coriolis",
    "gravity",
    "fk",
    "jacobian",
    "ik",
    "rnea_batch",
    "aba_batch",
    "crba_batch",
    "gravity_batch",
    "tune",
    "joints",
    "lqr",
    "linearize",
    "couple",
    "run",
    "compare",
    "playback",
    "sweep",
    "monte_carlo",
]
