#!/usr/bin/env python3
"""Initial states and fixture conversion for the LAMMPS reference runs (tests/lammps/README.md).

  fixture_tools.py data    CASE OUT.data [--perturb]   write the LAMMPS data file of a case
  fixture_tools.py fixture CASE RAW.dump PERTURBED.dump DATA OUT.txt [--lammps-version TEXT]

Only the Python standard library is used; the pile's random start comes from random.Random(seed)
(Mersenne Twister, stable across Python 3 versions), so the data files are bit-reproducible.
"""

import argparse
import math
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
FORMAT = "granseis-lammps-fixture"
FORMAT_VERSION = 1

# Size of the perturbation of the twin run: atom 1's x and y are each moved by
# 1e-15 * max(|coordinate|, R_big) (a few units in the last place).
PERTURB_REL = 1e-15
R_BIG = 2.5e-3
R_SMALL = 2.0e-3
PILE_SEED = 20261214


def read_case(case):
    """Index-style variables of cases/<case>.lmp, as strings, plus its leading comment."""
    path = os.path.join(HERE, "cases", case + ".lmp")
    params, comment = {}, []
    with open(path) as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0].startswith("#"):
                comment.append(line.strip().lstrip("#").strip())
            elif words[0] == "variable" and words[2] == "index":
                params[words[1]] = words[3]
    return params, " ".join(c for c in comment if not c.startswith("frames kept"))


# ---- initial states --------------------------------------------------------------------------
# Each returns (box, atoms); box = (xlo, xhi, ylo, yhi); atom = (id, R, x, y, vx, vy, omega_z).

def state_two_body(case):
    box = (-0.05, 0.05, -0.05, 0.05)
    if case == "head_on":
        # along (0.8, 0.6): centre distance 4.52 mm (gap 20 um), closing at 0.1 m/s
        return box, [(1, R_BIG, -0.001808, -0.001356, 0.04, 0.03, 0.0),
                     (2, R_SMALL, 0.001808, 0.001356, -0.04, -0.03, 0.0)]
    # oblique_*: centre distance 4.50494 mm (gap 4.9 um), normal ~25 degrees off x,
    # relative velocity (0.1, 0.02) m/s, spins +30 and -45 rad/s.
    return box, [(1, R_BIG, 0.0, 0.0, 0.06, 0.01, 30.0),
                 (2, R_SMALL, 0.00408, 0.00191, -0.04, -0.01, -45.0)]


def state_wall():
    box = (-0.1, 0.1, 0.0, 0.1)
    return box, [(1, R_BIG, -0.05, 0.002505, 0.05, -0.05, 40.0),
                 (2, R_SMALL, 0.05, 0.00199, -0.03, 0.0, 0.0)]


def state_pile():
    """10 x 10 triangular lattice, spacing 4.9 mm, jittered; even rows start on the seam."""
    rng = random.Random(PILE_SEED)
    ncol, nrow, s = 10, 10, 4.9e-3
    lx = ncol * s
    box = (0.0, lx, 0.0, 0.1)
    atoms = []
    for k in range(nrow):
        for i in range(ncol):
            radius = R_BIG if rng.random() < 2.5 / 3.5 else R_SMALL
            jx = rng.uniform(-1e-5, 1e-5)
            jy = rng.uniform(-1e-5, 1e-5)
            x = i * s + (0.5 * s if k % 2 else 0.0) + jx
            y = R_BIG - 1e-5 + k * s * math.sqrt(3.0) / 2.0 + (jy if k else 0.0)
            vx = rng.uniform(-0.05, 0.05)
            vy = rng.uniform(-0.05, 0.05)
            w = rng.uniform(-20.0, 20.0)
            if i == 0 and k % 2 == 0:
                # on the seam: make it cross (moves towards the other side at 0.03 m/s)
                vx = -0.03 if jx > 0 else 0.03
            x = x % lx
            atoms.append((len(atoms) + 1, radius, x, y, vx, vy, w))
    return box, atoms


def initial_state(case):
    if case in ("head_on", "oblique_spin", "oblique_slide"):
        return state_two_body(case)
    if case == "wall":
        return state_wall()
    if case == "pile":
        return state_pile()
    raise SystemExit(f"unknown case {case}")


def g17(v):
    return "%.17g" % v


def write_data(case, out, perturb):
    params, _ = read_case(case)
    box, atoms = initial_state(case)
    rho = float(params["rho"])
    lines = [f"granseis reference case {case}{' (perturbed twin)' if perturb else ''}", "",
             f"{len(atoms)} atoms", "1 atom types", "",
             f"{g17(box[0])} {g17(box[1])} xlo xhi",
             f"{g17(box[2])} {g17(box[3])} ylo yhi",
             "-0.005 0.005 zlo zhi", "", "Atoms # sphere", ""]
    for (i, r, x, y, _, _, _) in atoms:
        if perturb and i == 1:
            x = x + PERTURB_REL * max(abs(x), R_BIG)
            y = y + PERTURB_REL * max(abs(y), R_BIG)
        lines.append(f"{i} 1 {g17(2.0 * r)} {g17(rho)} {g17(x)} {g17(y)} 0")
    lines += ["", "Velocities", ""]
    for (i, _, _, _, vx, vy, w) in atoms:
        lines.append(f"{i} {g17(vx)} {g17(vy)} 0 0 0 {g17(w)}")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


# ---- dump reading and fixture writing ---------------------------------------------------------

def read_dump(path):
    """Yield (step, rows) with rows = list of dicts keyed by the dump's column names."""
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                return
            if not line.startswith("ITEM: TIMESTEP"):
                raise SystemExit(f"{path}: unexpected line {line!r}")
            step = int(f.readline())
            f.readline()
            n = int(f.readline())
            for _ in range(4):
                f.readline()
            cols = f.readline().split()[2:]
            rows = [dict(zip(cols, f.readline().split())) for _ in range(n)]
            yield step, rows


def write_fixture(case, raw, twin, data, out, lammps_version):
    params, description = read_case(case)
    box, _ = initial_state(case)
    keep_all = int(params["keep_all_until"])
    stride = int(params["keep_stride"])
    steps = int(params["steps"])
    lx = box[1] - box[0]
    fields = ("x", "y", "vx", "vy", "omegaz")

    frames, crossings, natoms = [], 0, None
    last_ix = {}
    for (step, rows), (step2, rows2) in zip(read_dump(raw), read_dump(twin)):
        if step != step2:
            raise SystemExit("twin dumps out of step")
        natoms = len(rows)
        for r in rows:
            # cell of the unwrapped x: LAMMPS wraps x only when it rebuilds neighbour lists
            cell = math.floor((float(r["x"]) - box[0]) / lx) + int(r["ix"])
            if r["id"] in last_ix and cell != last_ix[r["id"]]:
                crossings += abs(cell - last_ix[r["id"]])
            last_ix[r["id"]] = cell
        if step == 0:
            initial = rows
        if not (step <= keep_all or step % stride == 0):
            continue
        dpos = dvel = dome = 0.0
        for a, b in zip(rows, rows2):
            dx = float(a["x"]) - float(b["x"])
            if case == "pile":
                dx -= lx * round(dx / lx)
            dpos = max(dpos, abs(dx), abs(float(a["y"]) - float(b["y"])))
            dvel = max(dvel, abs(float(a["vx"]) - float(b["vx"])),
                       abs(float(a["vy"]) - float(b["vy"])))
            dome = max(dome, abs(float(a["omegaz"]) - float(b["omegaz"])))
        frames.append((step, dpos, dvel, dome, rows))
    if not frames or frames[-1][0] != steps:
        raise SystemExit(f"{raw}: run incomplete")

    h = []
    h.append(f"# {FORMAT} {FORMAT_VERSION}: reference trajectory from LAMMPS for granseis tests.")
    h.append("# Written by tests/lammps/regenerate.sh; see tests/lammps/README.md. Do not edit.")
    h.append(f"format {FORMAT} {FORMAT_VERSION}")
    h.append(f"case {case}")
    h.append(f"description {description}")
    h.append(f"lammps_version {lammps_version}")
    h.append("lammps_input tests/lammps/in.granular.lmp with tests/lammps/cases/" + case + ".lmp")
    h.append("units si")
    h.append("dimension 2")
    h.append(f"box {g17(box[0])} {g17(box[1])} {g17(box[2])} {g17(box[3])}")
    h.append(f"periodic_x 1")
    h.append(f"periodic_y {1 if params['y_boundary'] == 'p' else 0}")
    h.append(f"pair_model hertz {params['k_n']} {params['eta_n0']} damping viscoelastic "
             f"tangential linear_history {params['k_t']} {params['x_gammat']} {params['mu_t']} "
             f"rolling sds {params['k_r']} {params['gamma_r']} {params['mu_r']}")
    for key in ("rho", "k_n", "eta_n0", "k_t", "x_gammat", "mu_t", "k_r", "gamma_r", "mu_r",
                "gravity", "dt", "steps", "skin"):
        h.append(f"{key} {params[key]}")
    h.append("mass_rule sphere 4/3*pi*R^3*rho")
    h.append("inertia_factor 0.4")
    if params["has_wall"] != "0":
        h.append(f"wall yplane {params['wall_y']} same_model_as_pair")
    else:
        h.append("wall none")
    h.append("integrator fix nve/sphere + fix enforce2d; gravity by fix gravity along -y")
    h.append(f"seam_crossings {crossings}")
    h.append(f"perturbation twin run with atom 1's x and y each moved by {PERTURB_REL:g}*max(|coordinate|,{R_BIG:g} m)")
    h.append(f"natoms {natoms}")
    h.append("initial_columns id radius mass x y vx vy omegaz")
    for r in initial:
        h.append("initial " + " ".join(r[c] for c in ("id", "radius", "mass") + fields))
    h.append(f"frames_kept every step to {keep_all}, then every {stride}")
    h.append(f"nframes {len(frames)}")
    h.append("frame_columns step max_abs_dpos max_abs_dvel max_abs_domega ; then natoms rows "
             "id x y vx vy omegaz")
    h.append("# max_abs_d*: largest |difference| over atoms between this run and its twin")
    body = []
    for (step, dpos, dvel, dome, rows) in frames:
        body.append(f"frame {step} {dpos:.3e} {dvel:.3e} {dome:.3e}")
        for r in rows:
            body.append(" ".join(r[c] for c in ("id",) + fields))
    with open(out, "w") as f:
        f.write("\n".join(h + body) + "\nend\n")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    d = sub.add_parser("data")
    d.add_argument("case")
    d.add_argument("out")
    d.add_argument("--perturb", action="store_true")
    x = sub.add_parser("fixture")
    x.add_argument("case")
    x.add_argument("raw")
    x.add_argument("twin")
    x.add_argument("data")
    x.add_argument("out")
    x.add_argument("--lammps-version", default="unknown")
    a = p.parse_args()
    if a.cmd == "data":
        write_data(a.case, a.out, a.perturb)
    else:
        write_fixture(a.case, a.raw, a.twin, a.data, a.out, a.lammps_version)
    return 0


if __name__ == "__main__":
    sys.exit(main())
