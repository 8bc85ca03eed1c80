#!/usr/bin/env python3
"""Reference runs of a LAMMPS `fix rigid` body of disks against grains (README.md here).

  rigid.py case    CASE OUT.lmp               the case's index variables for in.rigid.lmp
  rigid.py data    CASE OUT.data [--perturb]  its initial state as a LAMMPS data file
  rigid.py fixture CASE REF.dump TWIN.dump OUT.txt --lammps-version TEXT

Standard library only; no randomness (every position is written out below).
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from fixture_tools import g17, read_dump  # noqa: E402  (tests/lammps/, the pair fixtures' tools)

FORMAT = "granseis-lammps-rigid-fixture"
FORMAT_VERSION = 1
PERTURB_REL = 1e-15  # the twin: grain 1's x, y moved by 1e-15 * max(|coordinate|, 2.5 mm)

# The law of every pair (grain-grain and grain-member) and of the floor: the paper's normal
# law and damping; k_t, x_gammat, mu_t and the rolling terms small enough for dt = 2e-6 s to be
# explicitly stable (tests/lammps/README.md, "Why the changes"), mu_t = 0.3 so the Coulomb
# cap is active in part of the contact.
LAW = dict(k_n="1e6", eta_n0="5e5", k_t="10", x_gammat="10", mu_t="0.3",
           k_r="10", gamma_r="10", mu_r="1")


def body_motion(members, v, omega):
    """Member velocities of a rigid motion (V, Omega) about the members' mean (equal masses)."""
    cx = sum(m[1] for m in members) / len(members)
    cy = sum(m[2] for m in members) / len(members)
    out = []
    for (r, x, y) in members:
        out.append((r, x, y, v[0] - omega * (y - cy), v[1] + omega * (x - cx), omega))
    return out


def case_hit():
    """A body of 8 disks (r = 0.5 mm: a row of 7 and one above its middle) moving down at
    0.05 m/s and turning at 3 rad/s meets a spinning grain (R = 2.5 mm) coming up off-centre."""
    members = [(0.5e-3, (k - 3) * 0.8e-3, 0.0) for k in range(7)] + [(0.5e-3, 0.0, 0.8e-3)]
    grains = [(2.5e-3, 0.7e-3, -3.05e-3, 0.0, 0.03, 10.0)]
    params = dict(y_boundary="p", rho_grain="2.5e4", rho_member="2.5e5", gravity="0",
                  has_wall="0", skin="1e-3", dt="2e-6", steps="4000", dump_every="10", **LAW)
    box = (-0.02, 0.02, -0.02, 0.02)
    return box, grains, body_motion(members, (0.0, -0.05), 3.0), params


def case_pile():
    """A tilted body of 9 disks (r = 1 mm, 1.9 mm apart) falls from rest onto 11 grains on the
    floor (6 of R = 2.5 mm in a row, 5 of R = 2 mm in its hollows) under g = 10, periodic in x."""
    s = 5.05e-3
    grains = [(2.5e-3, (k + 0.5) * s, 2.49e-3, 0.0, 0.0, 0.0) for k in range(6)]
    y2 = 2.49e-3 + math.sqrt((2.5e-3 + 2.0e-3 - 0.01e-3) ** 2 - (0.5 * s) ** 2)
    grains += [(2.0e-3, (k + 1) * s, y2, 0.0, 0.0, 0.0) for k in range(5)]
    top = y2 + 2.0e-3
    # 1.3 mm off the row's middle and tilted by 0.05 rad, so that it lands on one end first.
    members = [(1.0e-3, 3 * s + 1.3e-3 + (k - 4) * 1.9e-3, top + 1.2e-3 + 0.05 * k * 1.9e-3)
               for k in range(9)]
    params = dict(y_boundary="f", rho_grain="2.5e4", rho_member="2.5e4", gravity="10",
                  has_wall="1", skin="1e-3", dt="2e-6", steps="15000", dump_every="50", **LAW)
    box = (0.0, 6 * s, 0.0, 0.05)
    return box, grains, body_motion(members, (0.0, 0.0), 0.0), params


CASES = {"rigid_hit": case_hit, "rigid_pile": case_pile}


def write_case(case, out):
    _, _, _, params = CASES[case]()
    with open(out, "w") as f:
        f.write(f"# {case}: written by rigid.py\n")
        for k, v in params.items():
            f.write(f"variable {k} index {v}\n")


def write_data(case, out, perturb):
    box, grains, members, params = CASES[case]()
    rows, vels = [], []
    for n, (r, x, y, vx, vy, w) in enumerate(grains, start=1):
        if perturb and n == 1:
            x += PERTURB_REL * max(abs(x), 2.5e-3)
            y += PERTURB_REL * max(abs(y), 2.5e-3)
        rows.append((n, 1, r, params["rho_grain"], x, y))
        vels.append((n, vx, vy, w))
    for n, (r, x, y, vx, vy, w) in enumerate(members, start=len(grains) + 1):
        rows.append((n, 2, r, params["rho_member"], x, y))
        vels.append((n, vx, vy, w))
    lines = [f"granseis rigid reference case {case}", "", f"{len(rows)} atoms", "2 atom types", "",
             f"{g17(box[0])} {g17(box[1])} xlo xhi", f"{g17(box[2])} {g17(box[3])} ylo yhi",
             "-0.005 0.005 zlo zhi", "", "Atoms # sphere", ""]
    lines += [f"{n} {t} {g17(2 * r)} {rho} {g17(x)} {g17(y)} 0" for (n, t, r, rho, x, y) in rows]
    lines += ["", "Velocities", ""]
    lines += [f"{n} {g17(vx)} {g17(vy)} 0 0 0 {g17(w)}" for (n, vx, vy, w) in vels]
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_fixture(case, ref, twin, out, version):
    box, grains, members, params = CASES[case]()
    lx = box[1] - box[0]
    frames, drift = [], [0.0, 0.0, 0.0]
    for (step, rows), (step2, rows2) in zip(read_dump(ref), read_dump(twin)):
        if step != step2:
            raise SystemExit("twin dumps out of step")
        for a, b in zip(rows, rows2):
            dx = float(a["x"]) - float(b["x"])
            dx -= lx * round(dx / lx)
            drift[0] = max(drift[0], abs(dx), abs(float(a["y"]) - float(b["y"])))
            drift[1] = max(drift[1], abs(float(a["vx"]) - float(b["vx"])),
                           abs(float(a["vy"]) - float(b["vy"])))
            drift[2] = max(drift[2], abs(float(a["omegaz"]) - float(b["omegaz"])))
        frames.append((step, rows))
    if not frames or frames[-1][0] != int(params["steps"]):
        raise SystemExit(f"{ref}: run incomplete")
    h = [f"# {FORMAT} {FORMAT_VERSION}: written by tests/lammps/rigid/regenerate.sh. Do not edit.",
         f"format {FORMAT} {FORMAT_VERSION}", f"case {case}",
         f"description {' '.join(CASES[case].__doc__.split())}",
         f"lammps_version {version}", "units si",
         f"box {' '.join(g17(b) for b in box)}", f"periodic_y {1 if params['y_boundary'] == 'p' else 0}"]
    h += [f"{k} {v}" for k, v in params.items()]
    h.append(f"twin_drift {g17(drift[0])} {g17(drift[1])} {g17(drift[2])}")
    h.append(f"natoms {len(frames[0][1])}")
    h.append("# atom id type radius mass x y vx vy omegaz (LAMMPS's values at step 0; type 2 = member)")
    for r in frames[0][1]:
        h.append("atom " + " ".join(r[c] for c in ("id", "type", "radius", "mass", "x", "y", "vx", "vy", "omegaz")))
    h.append(f"nframes {len(frames)}")
    for step, rows in frames:
        h.append(f"frame {step}")
        h += [" ".join(r[c] for c in ("id", "x", "y", "vx", "vy", "omegaz")) for r in rows]
    h.append("end")
    with open(out, "w") as f:
        f.write("\n".join(h) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("what", choices=("case", "data", "fixture"))
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("files", nargs="+")
    ap.add_argument("--perturb", action="store_true")
    ap.add_argument("--lammps-version", default="unknown")
    a = ap.parse_args()
    if a.what == "case":
        write_case(a.case, a.files[0])
    elif a.what == "data":
        write_data(a.case, a.files[0], a.perturb)
    else:
        write_fixture(a.case, a.files[0], a.files[1], a.files[2], a.lammps_version)


if __name__ == "__main__":
    sys.exit(main())
