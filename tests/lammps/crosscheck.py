#!/usr/bin/env python3
"""Independent re-implementation of the reference cases, to check fixtures against the notes.

  crosscheck.py [CASE ...] [--no-setup-zero] [--wall-lever-reduced]

Written from ../../../shared/reference/lammps-granular-notes.md and the findings in README.md
(not from LAMMPS code). Steps every fixture's initial state with the contact law below, in pure
Python (all pairs, O(N^2)), and prints the worst deviation from LAMMPS relative to 2.5 mm,
0.1 m/s and max(|omega|, 1 rad/s), plus how often each cap was active. The two flags switch
off one finding each, to show that the fixtures detect it. Runs in ~6 s for all cases.
"""

import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def load(path):
    hdr, init, frames = {}, [], {}
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w or w[0].startswith("#"):
                continue
            if w[0] == "initial":
                init.append([float(v) for v in w[1:]])
            elif w[0] == "frame":
                n = int(hdr["natoms"])
                frames[int(w[1])] = [[float(v) for v in f.readline().split()] for _ in range(n)]
            elif w[0] == "end":
                break
            else:
                hdr[w[0]] = " ".join(w[1:])
    return hdr, init, frames


class Law:
    """hertz + viscoelastic + linear_history + sds, with history per contact key."""

    def __init__(self, p, dt, setup_zero):
        self.p, self.dt, self.setup_zero = p, dt, setup_zero
        self.hist = {}
        self.caps = {"c": 0, "t": 0, "r": 0}

    def _spring(self, h, i, k, eta, v, crit, n, update):
        """History h[i:i+2] projected/rescaled, advanced by v*dt, force capped at crit."""
        nx, ny = n
        if update:
            mag = math.hypot(h[i], h[i + 1])
            dot = h[i] * nx + h[i + 1] * ny
            if abs(dot) * k > 1e-10 * crit:
                h[i] -= dot * nx
                h[i + 1] -= dot * ny
                pm = math.hypot(h[i], h[i + 1])
                s = mag / pm if pm > 0 else 0.0
                h[i] *= s
                h[i + 1] *= s
            h[i] += v[0] * self.dt
            h[i + 1] += v[1] * self.dt
        fx = -k * h[i] - eta * v[0]
        fy = -k * h[i + 1] - eta * v[1]
        f = math.hypot(fx, fy)
        capped = f > crit
        if capped:
            if self.setup_zero and math.hypot(h[i], h[i + 1]) == 0.0:
                return 0.0, 0.0, capped
            h[i] = -(crit * fx / f + eta * v[0]) / k
            h[i + 1] = -(crit * fy / f + eta * v[1]) / k
            fx *= crit / f
            fy *= crit / f
        return fx, fy, capped

    def contact(self, key, n, delta, reff, meff, vrel, w_t, w_rel, update):
        """Returns F_n (along n, on i), F_t, F_r vectors. w_t = R_i w_i + R_j w_j."""
        p = self.p
        nx, ny = n
        a = math.sqrt(reff * delta)
        vn = vrel[0] * nx + vrel[1] * ny
        etan = p["eta_n0"] * a * meff
        fn = p["k_n"] * a * delta - etan * vn
        tx, ty = -ny, nx                                   # e_z x n
        vt = (vrel[0] - vn * nx - w_t * tx, vrel[1] - vn * ny - w_t * ty)
        vr = (reff * w_rel * tx, reff * w_rel * ty)
        h = self.hist.setdefault(key, [0.0, 0.0, 0.0, 0.0])
        ftx, fty, ct = self._spring(h, 0, p["k_t"], p["x_gammat"] * etan, vt,
                                    p["mu_t"] * abs(fn), n, update)
        frx, fry, cr = self._spring(h, 2, p["k_r"], p["gamma_r"], vr, p["mu_r"] * abs(fn), n,
                                    update)
        self.caps["c"] += 1
        self.caps["t"] += ct
        self.caps["r"] += cr
        return fn, (ftx, fty), (frx, fry)


def run(case, setup_zero=True, wall_lever_full=True):
    hdr, init, frames = load(os.path.join(HERE, "fixtures", case + ".txt"))
    p = {k: float(hdr[k]) for k in ("k_n", "eta_n0", "k_t", "x_gammat", "mu_t", "k_r",
                                     "gamma_r", "mu_r", "gravity", "dt", "steps")}
    dt, nsteps = p["dt"], int(p["steps"])
    box = [float(v) for v in hdr["box"].split()]
    # the two-body boxes are periodic too, but far larger than any excursion
    lx = box[1] - box[0] if case == "pile" else 0.0
    wall_y = float(hdr["wall"].split()[1]) if hdr["wall"] != "none" else None
    n = len(init)
    rad = [a[1] for a in init]
    m = [a[2] for a in init]
    x, y, vx, vy, w = ([a[k] for a in init] for k in range(3, 8))
    inertia = [0.4 * m[i] * rad[i] ** 2 for i in range(n)]
    law = Law(p, dt, setup_zero)

    def forces(update):
        fx = [0.0] * n
        fy = [-m[i] * p["gravity"] for i in range(n)]
        tq = [0.0] * n
        for i in range(n):
            for j in range(i + 1, n):
                dx, dy = x[i] - x[j], y[i] - y[j]
                if lx:
                    dx -= lx * round(dx / lx)
                r2 = dx * dx + dy * dy
                if r2 >= (rad[i] + rad[j]) ** 2:
                    law.hist.pop((i, j), None)
                    continue
                r = math.sqrt(r2)
                nv = (dx / r, dy / r)
                delta = rad[i] + rad[j] - r
                reff = rad[i] * rad[j] / (rad[i] + rad[j])
                meff = m[i] * m[j] / (m[i] + m[j])
                fn, ft, fr = law.contact((i, j), nv, delta, reff, meff,
                                         (vx[i] - vx[j], vy[i] - vy[j]),
                                         rad[i] * w[i] + rad[j] * w[j], w[i] - w[j], update)
                gx, gy = fn * nv[0] + ft[0], fn * nv[1] + ft[1]
                fx[i] += gx; fy[i] += gy; fx[j] -= gx; fy[j] -= gy
                nft = nv[0] * ft[1] - nv[1] * ft[0]
                nfr = nv[0] * fr[1] - nv[1] * fr[0]
                tq[i] += -(rad[i] - delta / 2) * nft + reff * nfr
                tq[j] += -(rad[j] - delta / 2) * nft - reff * nfr
            if wall_y is not None:
                r = y[i] - wall_y
                if r >= rad[i]:
                    law.hist.pop(("wall", i), None)
                    continue
                delta = rad[i] - r
                fn, ft, fr = law.contact(("wall", i), (0.0, 1.0), delta, rad[i], m[i],
                                         (vx[i], vy[i]), rad[i] * w[i], w[i], update)
                fx[i] += ft[0]; fy[i] += fn + ft[1]
                lever = rad[i] if wall_lever_full else rad[i] - delta / 2
                # n = +e_y: n x F = -F_x; torque -lever (n x F_t) + R (n x F_r)
                tq[i] += lever * ft[0] - rad[i] * fr[0]
        return fx, fy, tq

    fx, fy, tq = forces(False)
    worst = [0.0, 0.0, 0.0]
    for step in range(1, nsteps + 1):
        for i in range(n):
            vx[i] += 0.5 * dt * fx[i] / m[i]; vy[i] += 0.5 * dt * fy[i] / m[i]
            w[i] += 0.5 * dt * tq[i] / inertia[i]
            x[i] += dt * vx[i]; y[i] += dt * vy[i]
        fx, fy, tq = forces(True)
        for i in range(n):
            vx[i] += 0.5 * dt * fx[i] / m[i]; vy[i] += 0.5 * dt * fy[i] / m[i]
            w[i] += 0.5 * dt * tq[i] / inertia[i]
        if step in frames:
            for i, row in enumerate(frames[step]):
                ddx = x[i] - row[1]
                if lx:
                    ddx -= lx * round(ddx / lx)
                worst[0] = max(worst[0], abs(ddx) / 2.5e-3, abs(y[i] - row[2]) / 2.5e-3)
                worst[1] = max(worst[1], abs(vx[i] - row[3]) / 0.1, abs(vy[i] - row[4]) / 0.1)
                worst[2] = max(worst[2], abs(w[i] - row[5]) / max(1.0, abs(row[5])))
    print(f"{case:14s} worst relative deviation x {worst[0]:.1e} v {worst[1]:.1e} "
          f"omega {worst[2]:.1e}; caps t/r/contacts {law.caps['t']}/{law.caps['r']}/"
          f"{law.caps['c']}")
    return max(worst)


def main(argv):
    flags = [a for a in argv if a.startswith("--")]
    cases = [a for a in argv if not a.startswith("--")] or \
        ["head_on", "oblique_spin", "oblique_slide", "wall", "pile"]
    worst = max(run(c, setup_zero="--no-setup-zero" not in flags,
                    wall_lever_full="--wall-lever-reduced" not in flags) for c in cases)
    return 0 if worst < 1e-10 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
