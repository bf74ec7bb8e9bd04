#!/usr/bin/env python3
"""Pinocchio reference dynamics for every URDF of the PyPI package example-robot-data.

Finds every .urdf file that the installed example-robot-data distribution ships
(xacro files are skipped) and writes, into
crates/servolab/tests/data/example-robot-data/ (or --out DIR):
    NAME.urdf              the file with every <visual> and <collision> removed,
                           everything else kept (comments included)
    NAME.pinocchio.jsonl   line 1: header; then one line per state with
                           q, qd, qdd, tau_in (inputs) and tau, mass, coriolis,
                           gravity, qdd_out (Pinocchio outputs), in the format of
                           tests/data/random/ (see tools/reference/README.md)
    manifest.json          one entry per URDF found: whether Pinocchio built it,
                           nv, joint type counts, and why it has no jsonl if so
    LICENSE                the licence of example-robot-data (from its dist-info)
    LICENSE.PKG            the licence a description folder ships, if any
NAME is <description folder>--<file stem>, e.g. ur_description--ur5_robot.

Each stripped file is built with pinocchio.buildModelFromUrdf(path, False):
fixed base, <mimic> ignored (mimic joints are independent joints).  A model
whose build fails gets the error text in the manifest and no jsonl.  A model
with a joint that is not revolute, prismatic or continuous (in the URDF or in
Pinocchio's model) is marked "unsupported" and gets no jsonl.  A model whose
mass matrix has a zero diagonal entry (a DoF that moves no inertia: aba is NaN)
gets its states without qdd_out and is listed under "singular_mass_matrix".

States (N_STATES per model, seed zlib.crc32(NAME)): per state, q for every
DoF, then qd, qdd, tau_in, each drawn from numpy's default_rng.  q is uniform
within [lower, upper] if both are finite, lower < upper and the range is at
most 2 pi + 1e-9 (prismatic: 10 m), else in [-pi, pi] (prismatic: [-1, 1]);
a continuous joint's q is the angle in [-pi, pi] (nv entries, header
"q_convention": "angles"), passed to Pinocchio as (cos, sin).  qd, qdd and
tau_in are uniform in [-1, 1].

Run with the Python that has Pinocchio 4.1.0 (PyPI `pin`) and example-robot-data:
    ~/.cache/servolab-peers/venv/bin/python tools/reference/gen_erd.py
    ~/.cache/servolab-peers/venv/bin/python tools/reference/gen_erd.py --check-only

Checks, on every state of every model (the script exits non-zero if one fails):
aba(q, qd, rnea(q, qd, qdd)) = qdd to 1e-8 relative; rnea(q, qd, 0) - g = C qd
to 1e-9 relative; all outputs finite; crba symmetric; stripping changed no
element, attribute, text or comment outside <visual>/<collision>; the shipped
file gives the same joints and bitwise the same outputs; names unique and
filesystem-safe; the number of URDFs found equals EXPECTED_URDFS.  It prints a summary.  Nothing in the
Rust build or tests runs this script: its outputs are committed as data.
"""

from __future__ import annotations

import argparse
import collections
import importlib.metadata
import io
import json
import math
import os
import re
import sys
import tempfile
import xml.etree.ElementTree as ET
import zlib
from pathlib import Path

import numpy as np
import pinocchio as pin

GENERATOR = "tools/reference/gen_erd.py"
DIST = "example-robot-data"
EXPECTED_URDFS = 69
N_STATES = 4                # all models: the folder stays under 6 MB (budget 20 MB)
TOOL_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_OUT = TOOL_ROOT / "crates" / "servolab" / "tests" / "data" / "example-robot-data"
NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*--[A-Za-z0-9][A-Za-z0-9._-]*$")

PI = math.pi
REVOLUTE = {"JointModelRX", "JointModelRY", "JointModelRZ", "JointModelRevoluteUnaligned"}
PRISMATIC = {"JointModelPX", "JointModelPY", "JointModelPZ", "JointModelPrismaticUnaligned"}
CONTINUOUS = {"JointModelRUBX", "JointModelRUBY", "JointModelRUBZ", "JointModelRevoluteUnboundedUnaligned"}
URDF_OK = {"revolute", "prismatic", "continuous", "fixed"}

ABA_TOL = 1e-8
CORIOLIS_TOL = 1e-9


# --------------------------------------------------------------------------- #
# Finding and stripping the URDFs
# --------------------------------------------------------------------------- #


def find_urdfs():
    """(path inside the distribution, absolute path) of every shipped .urdf, sorted."""
    dist = importlib.metadata.distribution(DIST)
    out = []
    for f in dist.files or []:
        p = str(f)
        if p.endswith(".urdf") and "robots" in p.split("/")[:-1]:
            out.append((p, Path(dist.locate_file(f)).resolve()))
    return sorted(out), dist


def model_name(inner: str) -> str:
    """<description folder>--<file stem>: the folder right below the package's robots/
    (the first "robots" in the path: some description folders have a robots/ of their own)."""
    parts = inner.split("/")
    i = parts.index("robots")
    return f"{parts[i + 1]}--{Path(parts[-1]).stem}"


class _Builder(ET.TreeBuilder):
    """TreeBuilder that keeps comments, also those before and after the root element."""

    def __init__(self):
        super().__init__(insert_comments=True, insert_pis=True)
        self.depth = 0
        self.seen_root = False
        self.prolog: list[str] = []
        self.epilog: list[str] = []

    def start(self, tag, attrs):
        self.seen_root = True
        self.depth += 1
        return super().start(tag, attrs)

    def end(self, tag):
        self.depth -= 1
        return super().end(tag)

    def comment(self, text):
        if self.depth == 0:
            (self.epilog if self.seen_root else self.prolog).append(text)
        return super().comment(text)


def _is_blank(s):
    return s is None or s.strip() == ""


def strip_visual_collision(raw: bytes) -> tuple[str, int]:
    """The URDF with every <visual>/<collision> removed; returns (text, removed count)."""
    # keep the namespace prefixes the file uses (last declaration of a URI wins)
    for _, (prefix, uri) in ET.iterparse(io.BytesIO(raw), events=["start-ns"]):
        if prefix and not re.match(r"ns\d+$", prefix):
            ET.register_namespace(prefix, uri)
    b = _Builder()
    parser = ET.XMLParser(target=b)
    parser.feed(raw)
    root = parser.close()
    removed = 0

    def walk(parent):
        nonlocal removed
        children = list(parent)
        prev = None  # the element before the current one that is kept
        for child in children:
            if child.tag in ("visual", "collision"):
                # the whitespace before it now leads to what came after it
                if prev is None:
                    if _is_blank(parent.text) and _is_blank(child.tail):
                        parent.text = child.tail
                    else:
                        parent.text = (parent.text or "") + (child.tail or "")
                else:
                    if _is_blank(prev.tail) and _is_blank(child.tail):
                        prev.tail = child.tail
                    else:
                        prev.tail = (prev.tail or "") + (child.tail or "")
                parent.remove(child)
                removed += 1
            else:
                walk(child)
                prev = child

    walk(root)
    parts = ['<?xml version="1.0" encoding="utf-8"?>\n']
    parts += [f"<!--{c}-->\n" for c in b.prolog]
    parts.append(ET.tostring(root, encoding="unicode"))
    parts.append("\n")
    parts += [f"<!--{c}-->\n" for c in b.epilog]
    return "".join(parts), removed


def signature(raw: bytes, drop: bool) -> list:
    """Every element and comment in document order (tag, attributes, stripped text and
    tail), optionally without <visual>/<collision> subtrees: stripping must keep the rest."""
    b = _Builder()
    parser = ET.XMLParser(target=b)
    parser.feed(raw)
    root = parser.close()
    out = [("prolog", tuple(b.prolog)), ("epilog", tuple(b.epilog))]

    def walk(e):
        if drop and e.tag in ("visual", "collision"):
            return
        tag = "#comment" if e.tag is ET.Comment else ("#pi" if e.tag is ET.PI else e.tag)
        out.append((tag, tuple(sorted(e.attrib.items())), (e.text or "").strip()))
        for c in e:
            walk(c)
            if not (drop and c.tag in ("visual", "collision")):
                out.append(("#tail", (c.tail or "").strip()))

    walk(root)
    return out


def urdf_joint_types(text: str):
    root = ET.fromstring(text.encode("utf-8"))
    types = collections.Counter(j.get("type", "?") for j in root.iter("joint") if j.get("type") is not None)
    mimic = sum(1 for _ in root.iter("mimic"))
    return dict(sorted(types.items())), mimic, {j.get("name"): j.get("type") for j in root.iter("joint")
                                                if j.get("type") is not None}


# --------------------------------------------------------------------------- #
# Pinocchio
# --------------------------------------------------------------------------- #


class Pin:
    """A Pinocchio model plus conversions between angle-q and Pinocchio's q."""

    def __init__(self, path: Path):
        self.model = pin.buildModelFromUrdf(str(path), False)   # mimic=False: independent joints
        assert not any(j.shortname() == "JointModelMimic" for j in self.model.joints)
        self.data = self.model.createData()
        m = self.model
        self.names = list(m.names)[1:]
        self.nq, self.nv = m.nq, m.nv
        self.joints = [m.joints[i] for i in range(1, m.njoints)]
        self.kinds = [j.shortname() for j in self.joints]

    def unsupported(self, urdf_types: dict[str, str]) -> str | None:
        why = []
        for name, j, kind in zip(self.names, self.joints, self.kinds):
            ok = (kind in REVOLUTE | PRISMATIC and j.nq == j.nv == 1) or (kind in CONTINUOUS and j.nq == 2 and j.nv == 1)
            if not ok:
                why.append(f"{name}: {kind} (nq={j.nq}, nv={j.nv})")
            elif kind in CONTINUOUS and urdf_types.get(name) != "continuous":
                why.append(f"{name}: {kind} but URDF type {urdf_types.get(name)}")
        return "; ".join(why) or None

    def dof_name(self, iv: int) -> str:
        return next(n for n, j in zip(self.names, self.joints) if j.idx_v == iv)

    def q_pin(self, q_angles):
        """angles (nv) -> Pinocchio q (nq); a continuous joint takes (cos, sin)."""
        q = np.zeros(self.nq)
        for j in self.joints:
            if j.nq == 2:
                q[j.idx_q], q[j.idx_q + 1] = math.cos(q_angles[j.idx_v]), math.sin(q_angles[j.idx_v])
            else:
                q[j.idx_q] = q_angles[j.idx_v]
        return q

    def sample_ranges(self):
        """Per-DoF (lower, upper) for the random q, and the DoFs that fell back to the default."""
        m = self.model
        lo, hi = np.zeros(self.nv), np.zeros(self.nv)
        fallback = []
        for name, j, kind in zip(self.names, self.joints, self.kinds):
            iv = j.idx_v
            if kind in CONTINUOUS:
                lo[iv], hi[iv] = -PI, PI
                continue
            a, b = float(m.lowerPositionLimit[j.idx_q]), float(m.upperPositionLimit[j.idx_q])
            # 1e-9 slack: files write +-3.14159265359, whose span exceeds 2 pi by 4e-13.
            # lower == upper (urdfdom's 0, 0 for a <limit> without lower/upper) is no range.
            span = 10.0 if kind in PRISMATIC else 2 * PI
            if math.isfinite(a) and math.isfinite(b) and a < b and b - a <= span + 1e-9:
                lo[iv], hi[iv] = a, b
            else:
                d = 1.0 if kind in PRISMATIC else PI
                lo[iv], hi[iv] = -d, d
                fallback.append(f"{name} [{a!r}, {b!r}]")
        return lo, hi, fallback

    def outputs(self, q_angles, qd, qdd, tau_in):
        m, d = self.model, self.data
        q = self.q_pin(q_angles)
        tau = np.array(pin.rnea(m, d, q, qd, qdd), copy=True)
        M = np.array(pin.crba(m, d, q), copy=True)
        M_full = np.triu(M) + np.triu(M, 1).T
        C = np.array(pin.computeCoriolisMatrix(m, d, q, qd), copy=True)
        g = np.array(pin.computeGeneralizedGravity(m, d, q), copy=True)
        qdd_out = np.array(pin.aba(m, d, q, qd, tau_in), copy=True)
        return {"tau": tau, "mass": M_full, "mass_raw": M, "coriolis": C, "gravity": g, "qdd_out": qdd_out}

    def checks(self, st, res, stats) -> list[str]:
        """The sanity checks on one state; accumulates maxima in stats, returns failures."""
        m, d = self.model, self.data
        q_a, qd, qdd, _ = st
        q = self.q_pin(q_a)
        fails = []
        for k in ("tau", "mass", "coriolis", "gravity", "qdd_out"):
            if k in res and not np.all(np.isfinite(res[k])):
                fails.append(f"non-finite {k}")
        if self.nv == 0:
            return fails
        M = res["mass_raw"]
        e = float(np.abs(M - M.T).max() / max(1.0, np.abs(M).max()))
        stats["M_sym"] = max(stats.get("M_sym", 0.0), e)
        if e > 1e-12:
            fails.append(f"crba not symmetric ({e:.1e})")
        # aba(q, qd, rnea(q, qd, qdd)) = qdd (where aba is defined)
        if "qdd_out" in res:
            a = np.array(pin.aba(m, d, q, qd, res["tau"]), copy=True)
            e = float(np.abs(a - qdd).max() / max(1.0, np.abs(qdd).max()))
            stats["aba_rnea"] = max(stats.get("aba_rnea", 0.0), e)
            if not e <= ABA_TOL:
                fails.append(f"aba(rnea(qdd)) != qdd ({e:.1e})")
        # rnea(q, qd, 0) - g = C qd
        r0 = np.array(pin.rnea(m, d, q, qd, np.zeros(self.nv)), copy=True)
        lhs = r0 - res["gravity"]
        e = float(np.abs(lhs - res["coriolis"] @ qd).max() / max(1.0, np.abs(r0).max()))
        stats["Cqd"] = max(stats.get("Cqd", 0.0), e)
        if not e <= CORIOLIS_TOL:
            fails.append(f"rnea(q, qd, 0) - g != C qd ({e:.1e})")
        if "qdd_out" in res:
            stats["cond_M"] = max(stats.get("cond_M", 0.0), float(np.linalg.cond(res["mass"])))
        return fails


def captured(fn, *a):
    """Runs fn(*a) with the C-level stdout/stderr (urdfdom's messages) going to a file.
    Returns (result or exception, captured text)."""
    sys.stdout.flush()
    sys.stderr.flush()
    with tempfile.TemporaryFile() as f:
        saved = os.dup(1), os.dup(2)
        os.dup2(f.fileno(), 1)
        os.dup2(f.fileno(), 2)
        try:
            res = fn(*a)
        except Exception as e:  # Pinocchio raises ValueError/RuntimeError
            res = e
        finally:
            sys.stdout.flush()
            sys.stderr.flush()
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])
        f.seek(0)
        text = f.read().decode("utf-8", "replace")
    return res, " ".join(text.split())


def tolist(x):
    return np.asarray(x, dtype=float).tolist()


# --------------------------------------------------------------------------- #
# Main
# --------------------------------------------------------------------------- #


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    ap.add_argument("--check-only", action="store_true",
                    help="run the checks, leave the data files alone (stripped URDFs go to a temp dir)")
    args = ap.parse_args()

    tmp = tempfile.TemporaryDirectory() if args.check_only else None
    out = Path(tmp.name) if tmp else args.out
    out.mkdir(parents=True, exist_ok=True)

    urdfs, dist = find_urdfs()
    version = dist.version
    failures: list[str] = []
    if pin.__version__ != "4.1.0":
        failures.append(f"pinocchio {pin.__version__}, the data says 4.1.0")
    if len(urdfs) != EXPECTED_URDFS:
        failures.append(f"found {len(urdfs)} URDFs, expected {EXPECTED_URDFS}")
    names = [model_name(inner) for inner, _ in urdfs]
    for n, c in collections.Counter(names).items():
        if c > 1:
            failures.append(f"duplicate name {n}")
    for n in names:
        if not NAME_RE.match(n):
            failures.append(f"name not filesystem-safe: {n!r}")
    if failures:
        print("FAILED:", *failures, sep="\n  ", file=sys.stderr)
        return 1

    written: dict[str, bytes] = {}
    manifest = []
    counts = collections.Counter()
    for (inner, src), name in zip(urdfs, names):
        entry = {"name": name, "urdf": inner}
        text, removed = strip_visual_collision(src.read_bytes())
        urdf_path = out / f"{name}.urdf"
        urdf_path.write_text(text, encoding="utf-8")
        written[urdf_path.name] = text.encode("utf-8")
        if signature(text.encode("utf-8"), False) != signature(src.read_bytes(), True):
            failures.append(f"{name}: stripping changed more than <visual>/<collision>")
        jtypes, n_mimic, urdf_types = urdf_joint_types(text)
        entry["removed_visual_collision"] = removed
        entry["joint_types"] = jtypes
        if n_mimic:
            entry["mimic_tags"] = n_mimic
        p, messages = captured(Pin, urdf_path)
        if messages:
            entry["parser_messages"] = messages
        if isinstance(p, Exception):
            msg = str(p).replace(str(out.resolve()) + "/", "").replace(str(out) + "/", "").strip()
            entry["pinocchio"] = f"{type(p).__name__}: {msg}" + (f" [{messages}]" if messages else "")
            entry["nv"] = None
            counts["failed"] += 1
            manifest.append(entry)
            print(f"{name:55s} PINOCCHIO FAILED: {entry['pinocchio']}")
            continue
        entry["pinocchio"] = "ok"
        entry["nq"], entry["nv"] = p.nq, p.nv
        entry["pinocchio_joint_kinds"] = dict(sorted(collections.Counter(p.kinds).items()))
        counts["built"] += 1
        bad_urdf = sorted({t for t in jtypes if t not in URDF_OK})
        why = p.unsupported(urdf_types)
        if bad_urdf:
            why = "; ".join(filter(None, [f"URDF joint type {', '.join(bad_urdf)}", why]))
        if why:
            entry["unsupported"] = why
            counts["unsupported"] += 1
            manifest.append(entry)
            print(f"{name:55s} nq={p.nq:3d} nv={p.nv:3d} UNSUPPORTED: {why}")
            continue

        seed = zlib.crc32(name.encode("utf-8"))
        rng = np.random.default_rng(seed)
        lo, hi, fallback = p.sample_ranges()
        if fallback:
            entry["q_default_range"] = fallback
        n_states = N_STATES
        header = {"model": name, "urdf": inner, "joints": p.names, "source": "pinocchio 4.1.0",
                  "nq": p.nq, "nv": p.nv}
        if p.nq != p.nv:
            header["q_convention"] = "angles"
        header["example_robot_data"] = version
        header["generator"] = f"{GENERATOR} (seed {seed})"
        lines = [json.dumps(header)]
        stats: dict[str, float] = {}
        sts = [(rng.uniform(lo, hi), rng.uniform(-1, 1, p.nv), rng.uniform(-1, 1, p.nv), rng.uniform(-1, 1, p.nv))
               for _ in range(n_states)]
        ress = [p.outputs(*st) for st in sts]
        # a DoF that moves no mass makes M singular and aba undefined (NaN): those states
        # carry no qdd_out, the rest is compared as usual
        massless = sorted({p.dof_name(int(i)) for r in ress for i in np.flatnonzero(np.diag(r["mass"]) <= 0.0)},
                          key=p.names.index)
        if massless:
            entry["singular_mass_matrix"] = massless
            for r in ress:
                del r["qdd_out"]
        for st, res in zip(sts, ress):
            for f in p.checks(st, res, stats):
                failures.append(f"{name}: {f}")
        # the shipped file (meshes not loaded) gives bitwise the same model and outputs
        orig, _ = captured(Pin, src)
        if isinstance(orig, Exception) or orig.names != p.names or orig.kinds != p.kinds:
            failures.append(f"{name}: the shipped URDF builds differently ({orig})")
        else:
            for st, res in zip(sts, ress):
                r2 = orig.outputs(*st)
                if any(not np.array_equal(r2[k], res[k]) for k in res):
                    failures.append(f"{name}: the shipped URDF gives other outputs")
                    break
        for st, res in zip(sts, ress):
            rec = {"q": tolist(st[0]), "qd": tolist(st[1]), "qdd": tolist(st[2]), "tau_in": tolist(st[3]),
                   "tau": tolist(res["tau"]), "mass": tolist(res["mass"]), "coriolis": tolist(res["coriolis"]),
                   "gravity": tolist(res["gravity"])}
            if "qdd_out" in res:
                rec["qdd_out"] = tolist(res["qdd_out"])
            lines.append(json.dumps(rec))
        body = ("\n".join(lines) + "\n").encode("utf-8")
        jsonl = out / f"{name}.pinocchio.jsonl"
        jsonl.write_bytes(body)
        written[jsonl.name] = body
        entry["states"] = n_states
        entry["jsonl"] = jsonl.name
        manifest.append(entry)
        s = " ".join(f"{k}={v:.1e}" for k, v in stats.items())
        print(f"{name:55s} nq={p.nq:3d} nv={p.nv:3d} {len(body):9d} B  {s}"
              + (f"  default q range: {len(fallback)}" if fallback else ""))

    # licences: the distribution's, and those the description folders ship
    lic = [f for f in dist.files or [] if ".dist-info/" in str(f) and Path(str(f)).name.upper().startswith("LICEN")]
    if len(lic) != 1:
        failures.append(f"expected one licence file in the dist-info, found {[str(f) for f in lic]}")
    else:
        body = Path(dist.locate_file(lic[0])).read_bytes()
        (out / "LICENSE").write_bytes(body)
        written["LICENSE"] = body
    pkg_lic = {}
    for f in dist.files or []:
        parts = str(f).split("/")
        if len(parts) >= 3 and parts[-3] == "robots" and parts[-1].upper().startswith("LICEN"):
            body = Path(dist.locate_file(f)).read_bytes()
            (out / f"LICENSE.{parts[-2]}").write_bytes(body)
            written[f"LICENSE.{parts[-2]}"] = body
            pkg_lic[parts[-2]] = f"LICENSE.{parts[-2]}"
    for entry in manifest:
        pkg = entry["name"].split("--")[0]
        if pkg in pkg_lic:
            entry["license"] = pkg_lic[pkg]

    body = (json.dumps(manifest, indent=1) + "\n").encode("utf-8")
    (out / "manifest.json").write_bytes(body)
    written["manifest.json"] = body

    # remove data files of an earlier run that this run did not write
    if not args.check_only:
        for f in out.iterdir():
            if f.name not in written and ("--" in f.name or f.name.startswith("LICENSE")) \
                    and (f.name.endswith((".urdf", ".pinocchio.jsonl")) or f.name.startswith("LICENSE")):
                print(f"removing stale {f.name}")
                f.unlink()

    total = sum(len(b) for b in written.values())
    print(f"\nexample-robot-data {version}, pinocchio {pin.__version__}")
    print(f"found {len(urdfs)}, built {counts['built']}, unsupported {counts['unsupported']}, "
          f"failed {counts['failed']}, with jsonl {counts['built'] - counts['unsupported']}")
    print(f"wrote {len(written)} files, {total} bytes ({total / 1e6:.2f} MB)"
          + (" (to a temp dir: --check-only)" if args.check_only else f" to {out}"))
    if tmp:
        tmp.cleanup()
    if failures:
        print("FAILED:", *failures, sep="\n  ", file=sys.stderr)
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
