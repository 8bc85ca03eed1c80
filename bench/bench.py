#!/usr/bin/env python3
"""granseis benchmark harness (issue 6): `make bench` / `make bench-quick`.

One invocation, on this machine:
  1. beds: the paper's settled 7770-disk bed (bin/gs-pack + bin/gs-relax, cached in
     build/bench/) and a settled 1000-disk tile for the size sweep (dem_bench tile, cached);
  2. the paper bed, grains + floor (slider dropped), from rest with zero contact history:
       granseis exact mode, gamma_r reduced      1 and 2 threads   } like for like
       LAMMPS, same table, gamma_r reduced       1 and 2 MPI ranks }
       granseis stable mode, the paper's table   1 and 2 threads   (what the paper runs)
     same dt (the bed's 0.05/omega_n), same step count; repetitions interleaved, medians;
  3. gs-shear itself (slider, spring, series output) on the relaxed state, 1 and 2 threads;
  4. a size sweep: the tile repeated along x to ~1e3, 1e4, 1e5, 1e6 disks (granseis, and
     LAMMPS on the same beds);
  5. the analysis tools: gs-events on a 1e8-sample series, gs-synth + gs-shuffle (100) +
     gs-stats on a 1e6-event catalog;
  6. an estimate of the paper's wall time from the measured speed;
and writes OUT.txt (for people) and OUT.json (for programs). Benchmarks report, never gate.
Standard library only.
"""
import argparse
import datetime
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "bin")
DRV = os.path.join(ROOT, "build", "release", "bench")
CACHE = os.path.join(ROOT, "build", "bench")
LMP_IN = os.path.join(ROOT, "bench", "in.bench.lmp")
PAPER_N = 7770


def log(msg):
    print("bench: " + msg, file=sys.stderr, flush=True)


def sh(cmd, env=None, cwd=None, check=True):
    """Runs cmd (list) under /usr/bin/time -v; returns (stdout, stderr, wall_s, max_rss_kb)."""
    full = ["/usr/bin/time", "-v"] + cmd
    e = dict(os.environ)
    if env:
        e.update(env)
    t0 = time.monotonic()
    p = subprocess.run(full, env=e, cwd=cwd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr)
    rss = int(m.group(1)) if m else None
    if check and p.returncode != 0:
        raise RuntimeError("command failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stderr[-3000:]))
    return p.stdout, p.stderr, wall, rss, p.returncode


def cpu_seconds(time_v_stderr):
    """User + system seconds from /usr/bin/time -v's report (None if absent)."""
    u = re.search(r"User time \(seconds\): ([0-9.]+)", time_v_stderr)
    s = re.search(r"System time \(seconds\): ([0-9.]+)", time_v_stderr)
    return float(u.group(1)) + float(s.group(1)) if u and s else None


def loadavg():
    with open("/proc/loadavg") as f:
        return [float(v) for v in f.read().split()[:3]]


def machine():
    info = {}
    out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    for key, name in (("Model name", "cpu_model"), ("CPU(s)", "cpus"), ("Core(s) per socket", "cores_per_socket"),
                      ("Thread(s) per core", "threads_per_core"), ("L2 cache", "l2"), ("L3 cache", "l3"),
                      ("Hypervisor vendor", "hypervisor")):
        m = re.search(r"^%s:\s+(.*)$" % re.escape(key), out, re.M)
        if m:
            info[name] = m.group(1).strip()
    with open("/proc/meminfo") as f:
        info["mem_total_gib"] = round(int(f.readline().split()[1]) / 2**20, 1)
    info["hostname"] = os.uname().nodename
    info["kernel"] = os.uname().release
    git = lambda *a: subprocess.run(["git", "-C", ROOT] + list(a), capture_output=True, text=True).stdout.strip()
    info["git_version"] = git("describe", "--always", "--dirty", "--tags")
    info["git_commit"] = git("rev-parse", "HEAD")
    info["compiler"] = subprocess.run(["g++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    lmp = shutil.which("lmp")
    if lmp:
        h = subprocess.run([lmp, "-h"], capture_output=True, text=True).stdout
        m = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.*)", h)
        pkg = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "lammps"], capture_output=True, text=True).stdout
        info["lammps"] = "%s (Debian lammps %s)" % (m.group(1).strip() if m else "?", pkg or "?")
    return info


def ensure_lammps():
    if shutil.which("lmp") and shutil.which("mpirun"):
        return True
    log("LAMMPS not found: apt-get install -y lammps")
    r = subprocess.run(["apt-get", "install", "-y", "lammps"], capture_output=True, text=True)
    if r.returncode != 0:
        subprocess.run(["apt-get", "update"], capture_output=True)
        r = subprocess.run(["apt-get", "install", "-y", "lammps"], capture_output=True, text=True)
    return shutil.which("lmp") is not None and shutil.which("mpirun") is not None


def summary(values):
    v = sorted(values)
    return {"median": statistics.median(v), "min": v[0], "max": v[-1], "n": len(v), "all": values}


# --- beds ------------------------------------------------------------------------------------

def newer(target, *deps):
    if not os.path.exists(target):
        return False
    t = os.path.getmtime(target)
    return all(not os.path.exists(d) or os.path.getmtime(d) <= t for d in deps)


PAPER_CFG = os.path.join(ROOT, "configs", "paper")


def paper_safety():
    """stable-safety of the paper's config (configs/paper/pack.toml), else lib/dem's default 12."""
    try:
        m = re.search(r"^stable-safety\s*=\s*([0-9.eE+-]+)", open(os.path.join(PAPER_CFG, "pack.toml")).read(), re.M)
        return float(m.group(1)) if m else 12.0
    except OSError:
        return 12.0


def paper_bed(res):
    """build/bench/paper7770.relaxed.state: gs-pack + gs-relax with configs/paper/{pack,relax}.toml
    (the tools' defaults where the configs are missing)."""
    pack = os.path.join(CACHE, "paper7770.pack.state")
    relaxed = os.path.join(CACHE, "paper7770.relaxed.state")
    info = {"path": os.path.relpath(relaxed, ROOT), "cached": True}
    cfg = lambda f: ["--config", os.path.join(PAPER_CFG, f)] if os.path.exists(os.path.join(PAPER_CFG, f)) else []
    info["configs"] = cfg("pack.toml")[1:] + cfg("relax.toml")[1:]
    if not os.path.exists(relaxed):  # delete it to rebuild (~10 min on 2 cores)
        info["cached"] = False
        log("paper bed: gs-pack + gs-relax (7770 disks; once, then cached)")
        sh([os.path.join(BIN, "gs-pack"), "-o", pack, "-q"] + cfg("pack.toml"))
        _, err, wall, _, _ = sh([os.path.join(BIN, "gs-relax"), "-i", pack, "-o", relaxed, "--threads", "2"]
                                + cfg("relax.toml"), env={"OMP_NUM_THREADS": "2"})
        info["build_wall_s"] = wall
        with open(relaxed.replace(".state", ".log"), "w") as f:
            f.write(err)
    logf = relaxed.replace(".state", ".log")
    if os.path.exists(logf):
        lines = open(logf).read().splitlines()
        info["relax_log"] = [l for l in lines if l.startswith("gs-relax:") and ": t = " not in l][-8:]
        info["relax_time_v"] = [l.strip() for l in lines if "Elapsed" in l or "User time" in l]
    res["beds"]["paper"] = info
    return relaxed


def tile_bed(res, grains):
    tile = os.path.join(CACHE, "tile%d.state" % grains)
    info = {"path": os.path.relpath(tile, ROOT), "grains": grains, "cached": True}
    if not os.path.exists(tile):
        info["cached"] = False
        log("sweep tile: %d disks poured and settled (once, then cached)" % grains)
        _, err, wall, _, _ = sh([os.path.join(DRV, "dem_bench"), "tile", "--grains", str(grains), "--out", tile,
                                 "--threads", "2"], env={"OMP_NUM_THREADS": "2"})
        info["build_wall_s"] = wall
        info["log"] = err.strip()
    res["beds"]["tile"] = info
    return tile


# --- engines ---------------------------------------------------------------------------------

def granseis_run(state, steps, threads, mode="state", gamma_r=None, tile=1, warmup=50, keep_history=False,
                 safety=None, order="state", wait_policy=None):
    cmd = [os.path.join(DRV, "dem_bench"), "run", "--state", state, "--steps", str(steps), "--warmup",
           str(warmup), "--threads", str(threads), "--mode", mode, "--tile", str(tile), "--order", order]
    if safety:
        cmd += ["--safety", repr(safety)]
    if gamma_r is not None:
        cmd += ["--gamma-r", repr(gamma_r)]
    if keep_history:
        cmd += ["--keep-history"]
    env = {"OMP_NUM_THREADS": str(threads)}
    if wait_policy:
        env["OMP_WAIT_POLICY"] = wait_policy
    out, _, wall, rss, _ = sh(cmd, env=env)
    r = json.loads(out.strip().splitlines()[-1])
    r["omp_wait_policy"] = wait_policy or "default"
    r["process_wall_s"] = wall
    r["time_v_max_rss_kb"] = rss
    r["load"] = loadavg()
    return r


_lammps_params = {}


def lammps_data(state, tile=1):
    path = os.path.join(CACHE, "lmp", "%s.x%d.data" % (os.path.basename(state), tile))
    key = (state, tile)
    if key in _lammps_params and os.path.exists(path):
        return path, _lammps_params[key]
    os.makedirs(os.path.dirname(path), exist_ok=True)
    out, _, _, _, _ = sh([os.path.join(DRV, "dem_bench"), "lammps-data", "--state", state, "--tile", str(tile),
                          "--out", path])
    params = dict(line.split(None, 1) for line in out.strip().splitlines())
    _lammps_params[key] = params
    return path, params


def lammps_run(state, steps, ranks, gamma_r, tile=1, warmup=50):
    data, p = lammps_data(state, tile)
    logf = os.path.join(CACHE, "lmp", "run.np%d.log" % ranks)
    skin = 0.5 * float(p["rmax"])  # granseis's default skin
    var = {"data": data, "dt": p["dt"], "steps": str(steps), "warmup": str(warmup), "skin": repr(skin),
           "k_n": p["k_n"], "eta_n0": p["eta_n0"], "k_t": p["k_t"], "x_gammat": p["x_gammat"],
           "mu_t": p["mu_t"], "k_r": p["k_r"], "gamma_r": repr(gamma_r), "mu_r": p["mu_r"],
           "gravity": p["gravity"]}
    lmp = ["lmp", "-nocite", "-screen", "none", "-log", logf, "-in", LMP_IN]
    for k, v in var.items():
        lmp += ["-var", k, v]
    if ranks > 1:
        lmp = ["mpirun", "-np", str(ranks), "--allow-run-as-root", "--oversubscribe", "--bind-to", "none"] + lmp
    _, _, wall, rss, rc = sh(lmp, env={"OMP_NUM_THREADS": "1"}, check=False)
    text = open(logf).read() if os.path.exists(logf) else ""
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    builds = re.findall(r"Neighbor list builds = (\d+)", text)
    mem = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = [0-9.]+ \| ([0-9.]+) \| ([0-9.]+) Mbytes", text)
    cpu = re.findall(r"^([0-9.]+)% CPU use with (\d+) MPI tasks", text, re.M)
    thermo = re.findall(r"^\s+(\d+)\s+(\d+)\s+([0-9.eE+-]+)\s+([0-9.eE+-]+)\s*$", text, re.M)
    if rc != 0 or len(loops) < 2:
        err = re.findall(r"^ERROR.*$", text, re.M)
        return {"engine": "lammps", "ranks": ranks, "ok": False, "error": (err[-1] if err else "rc %d" % rc)}
    loop_s, procs, nsteps, natoms = loops[-1]
    n = int(natoms)
    last = thermo[-1]
    cpu_s = float(loop_s) * float(cpu[-1][0]) / 100 * ranks if cpu else None
    return {"engine": "lammps", "ok": True, "ranks": ranks, "n": n, "steps": int(nsteps), "warmup": warmup,
            "dt": float(p["dt"]), "gamma_r": gamma_r, "skin": skin, "wall_s": float(loop_s),
            "particle_steps_per_s": n * int(nsteps) / float(loop_s), "neighbor_builds": int(builds[-1]),
            "ke_per_grain": float(last[2]) / n, "total_mass": float(last[3]), "natoms_end": int(last[1]),
            "lammps_mem_mb_avg": float(mem[-1][0]) if mem else None,
            "loop_cpu_s": cpu_s, "particle_steps_per_cpu_s": n * int(nsteps) / cpu_s if cpu_s else None, "process_wall_s": wall,
            "time_v_max_rss_kb": rss, "load": loadavg()}


def shear_run(state, steps, dt, threads, omp_env=True):
    out = os.path.join(CACHE, "shear", "t%d.series" % threads)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    for f in (out, out + ".final.state"):
        if os.path.exists(f):
            os.remove(f)
    cmd = [os.path.join(BIN, "gs-shear"), "-i", state, "-o", out, "--state-out", out + ".final.state",
           "--threads", str(threads), "--duration", repr(steps * dt), "--checkpoint-every", "0",
           "--progress-every", "0", "-q"]
    env = {"OMP_NUM_THREADS": str(threads)} if omp_env else {}
    e = dict(os.environ)
    if not omp_env:
        e.pop("OMP_NUM_THREADS", None)
    t0 = time.monotonic()
    p = subprocess.run(["/usr/bin/time", "-v"] + cmd, env={**e, **env}, capture_output=True, text=True)
    wall = time.monotonic() - t0
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr)
    if p.returncode != 0:
        return {"engine": "gs-shear", "ok": False, "threads": threads, "error": p.stderr.strip().splitlines()[-1:]}
    return {"engine": "gs-shear", "ok": True, "threads": threads, "omp_num_threads_set": omp_env, "n": PAPER_N,
            "steps": steps, "process_wall_s": wall, "particle_steps_per_s": PAPER_N * steps / wall,
            "time_v_max_rss_kb": int(m.group(1)) if m else None, "load": loadavg()}


def slider_bed(res):
    """build/bench/paper7770.gr1.lined.relaxed.state: the paper bed with gamma_r = 1 kg/s (what
    LAMMPS can integrate explicitly) and the lined-grooves disk slider (~1000 member disks)."""
    pack = os.path.join(CACHE, "paper7770.gr1.pack.state")
    relaxed = os.path.join(CACHE, "paper7770.gr1.lined.relaxed.state")
    info = {"path": os.path.relpath(relaxed, ROOT), "cached": True}
    if not os.path.exists(relaxed):  # delete it to rebuild (~15 min on 2 cores)
        info["cached"] = False
        log("slider bed: gs-pack (gamma_r = 1) + gs-relax --slider-kind lined-grooves (once, then cached)")
        sh([os.path.join(BIN, "gs-pack"), "-o", pack, "-q", "--config", os.path.join(PAPER_CFG, "pack.toml"),
            "--substrate-gamma-r", "1"])
        _, _, wall, _, _ = sh([os.path.join(BIN, "gs-relax"), "-i", pack, "-o", relaxed, "--threads", "2", "-q",
                               "--config", os.path.join(PAPER_CFG, "relax.toml"), "--slider-kind", "lined-grooves"],
                              env={"OMP_NUM_THREADS": "2"})
        info["build_wall_s"] = wall
    res["beds"]["slider"] = info
    return relaxed


def section_slider(res, a, bed):
    """The whole scene, disk slider included, in both engines: gs-shear (exact law, no contact
    history: --drop-history) against LAMMPS on gs-to-lammps's deck of the same state, 1 core
    each. granseis's per-step time is the difference of two runs (W and W + S steps), which
    removes start-up and output; LAMMPS's is the deck's Loop time."""
    cfg = res["config"]
    steps, warm = cfg["paper_steps"], 200
    d = os.path.join(CACHE, "slider")
    os.makedirs(d, exist_ok=True)
    dt = None
    out = {"granseis": [], "lammps": []}
    for rep in range(cfg["reps"]):
        walls = []
        for n in (warm, warm + steps):
            series = os.path.join(d, "s%d.series" % n)
            for f in (series, series + ".state"):
                if os.path.exists(f):
                    os.remove(f)
            if dt is None:
                dt = float(re.search(r"/run @dt = ([0-9.eE+-]+)",
                                     subprocess.run([os.path.join(BIN, "gs-info"), bed], capture_output=True,
                                                    text=True).stdout).group(1))
            _, _, wall, _, _ = sh([os.path.join(BIN, "gs-shear"), "-i", bed, "-o", series, "--state-out",
                                   series + ".state", "--damping", "exact", "--drop-history", "--threads", "1",
                                   "--duration", repr(n * dt), "--checkpoint-every", "0", "--progress-every", "0",
                                   "-q"], env={"OMP_NUM_THREADS": "1"})
            walls.append(wall)
        natoms = None
        deck = os.path.join(d, "deck")
        sh([os.path.join(BIN, "gs-to-lammps"), "-i", bed, "-o", deck, "--duration", repr(steps * dt), "-q"])
        if res["lammps_available"]:
            _, _, _, _, rc = sh(["lmp", "-nocite", "-screen", "none", "-log", "log.lammps", "-in", "in.scene.lmp"],
                                cwd=deck, env={"OMP_NUM_THREADS": "1"}, check=False)
            text = open(os.path.join(deck, "log.lammps")).read()
            loops = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
            if rc == 0 and loops:
                natoms = int(loops[-1][3])
                out["lammps"].append({"ok": True, "wall_s": float(loops[-1][0]), "steps": int(loops[-1][2]),
                                      "n": natoms, "particle_steps_per_s": natoms * int(loops[-1][2]) / float(loops[-1][0])})
            else:
                err = re.findall(r"^ERROR.*$", text, re.M)
                out["lammps"].append({"ok": False, "error": err[-1] if err else "rc %d" % rc})
        n = natoms or int(re.search(r"(\d+) atoms", open(os.path.join(deck, "scene.data")).read()).group(1))
        out["granseis"].append({"ok": True, "steps": steps, "n": n, "wall_s": walls[1] - walls[0],
                                "particle_steps_per_s": n * steps / (walls[1] - walls[0])})
        log("slider scene: repetition %d/%d done (load %s)" % (rep + 1, cfg["reps"], loadavg()))
    for k in ("granseis", "lammps"):
        ok = [r for r in out[k] if r.get("ok")]
        if ok:
            out[k + "_rate"] = summary([r["particle_steps_per_s"] for r in ok])
    out["ratio"] = ratio(out.get("granseis_rate"), out.get("lammps_rate"))
    res["slider"] = out


# --- sections --------------------------------------------------------------------------------

def section_paper(res, a, bed):
    cfg = res["config"]
    steps, reps, gr = cfg["paper_steps"], cfg["reps"], cfg["gamma_r_reduced"]
    runs = {}
    order = [("granseis_exact_reduced", t) for t in (1, 2)] + [("granseis_stable_paper", t) for t in (1, 2)]
    order += [("granseis_stable_paper_passive", 2)]
    if res["lammps_available"]:
        order += [("lammps_reduced", t) for t in (1, 2)]
    for rep in range(reps):
        log("paper bed: repetition %d/%d (load %s)" % (rep + 1, reps, loadavg()))
        for name, t in order:
            if name == "granseis_exact_reduced":
                r = granseis_run(bed, steps, t, mode="exact", gamma_r=gr, order="sorted")
            elif name == "granseis_stable_paper":
                r = granseis_run(bed, steps, t, mode="stable", safety=cfg["stable_safety"], order="sorted")
            elif name == "granseis_stable_paper_passive":
                r = granseis_run(bed, steps, t, mode="stable", safety=cfg["stable_safety"], wait_policy="passive",
                                 order="sorted")
            else:
                r = lammps_run(bed, steps, t, gr)
            runs.setdefault("%s_%d" % (name, t), []).append(r)
    out = {}
    for key, rs in runs.items():
        ok = [r for r in rs if r.get("ok", True)]
        out[key] = {"runs": rs, "ok": len(ok) == len(rs)}
        if ok:
            out[key]["particle_steps_per_s"] = summary([r["particle_steps_per_s"] for r in ok])
            if all(r.get("particle_steps_per_cpu_s") for r in ok):
                out[key]["particle_steps_per_cpu_s"] = summary([r["particle_steps_per_cpu_s"] for r in ok])
            out[key]["peak_rss_kb"] = max(r["time_v_max_rss_kb"] or 0 for r in ok)
    res["paper"] = out


def ratio(num, den):
    if not num or not den:
        return None
    return {"median": num["median"] / den["median"], "min": num["min"] / den["max"], "max": num["max"] / den["min"]}


def section_ratios(res):
    P = res["paper"]
    g = lambda k: P.get(k, {}).get("particle_steps_per_s")
    r = {}
    for t in (1, 2):
        r["exact_vs_lammps_%d" % t] = ratio(g("granseis_exact_reduced_%d" % t), g("lammps_reduced_%d" % t))
        r["stable_vs_lammps_%d" % t] = ratio(g("granseis_stable_paper_%d" % t), g("lammps_reduced_%d" % t))
    c = lambda k: P.get(k, {}).get("particle_steps_per_cpu_s")
    r["exact_vs_lammps_1_per_cpu_s"] = ratio(c("granseis_exact_reduced_1"), c("lammps_reduced_1"))
    r["stable_vs_lammps_1_per_cpu_s"] = ratio(c("granseis_stable_paper_1"), c("lammps_reduced_1"))
    r["exact_2_vs_1_threads"] = ratio(g("granseis_exact_reduced_2"), g("granseis_exact_reduced_1"))
    r["stable_2_vs_1_threads"] = ratio(g("granseis_stable_paper_2"), g("granseis_stable_paper_1"))
    r["stable_passive_2_vs_1_threads"] = ratio(g("granseis_stable_paper_passive_2"), g("granseis_stable_paper_1"))
    r["lammps_2_vs_1_ranks"] = ratio(g("lammps_reduced_2"), g("lammps_reduced_1"))
    res["ratios"] = r


def section_shear(res, a, bed):
    cfg = res["config"]
    # The tool on the bed as the tools now write it: a cached bed from before gs-relax
    # renumbered its output is renumbered once (dem_bench renumber).
    sorted_bed = os.path.splitext(bed)[0] + ".sorted.state"
    if not os.path.exists(sorted_bed):
        subprocess.run([os.path.join(DRV, "dem_bench"), "renumber", "--state", bed, "--out", sorted_bed], check=True)
    bed = sorted_bed
    dt = float(lammps_data(bed)[1]["dt"])  # the state's dt
    runs = {}
    for rep in range(cfg["shear_reps"]):
        for t in (1, 2):
            runs.setdefault("threads_%d" % t, []).append(shear_run(bed, cfg["shear_steps"], dt, t))
    # gs-shear --threads 1 without OMP_NUM_THREADS: lib/dem's non-force loops then use the
    # OpenMP default team (every core), see bench/PROFILE.md.
    runs["threads_1_omp_unset"] = [shear_run(bed, cfg["shear_steps"], dt, 1, omp_env=False)]
    out = {}
    for k, rs in runs.items():
        ok = [r for r in rs if r["ok"]]
        out[k] = {"runs": rs}
        if ok:
            out[k]["particle_steps_per_s"] = summary([r["particle_steps_per_s"] for r in ok])
            out[k]["peak_rss_kb"] = max(r["time_v_max_rss_kb"] or 0 for r in ok)
    res["shear"] = out


def section_sweep(res, a, tile):
    """The settled tile repeated along x. granseis in two particle orders: `sorted`
    (scene::spatial_order, x columns of 2 R_max: the order gs-pack and gs-relax write beds in)
    and `random` (a seeded permutation: the shuffled placement order gs-pack wrote before
    07ff24b, kept to show what locality is worth); LAMMPS sorts its atoms itself
    (atom_modify sort, default every 1000 steps)."""
    cfg = res["config"]
    out = []
    for k in cfg["sweep_tiles"]:
        n = cfg["tile_grains"] * k
        steps = int(max(cfg["sweep_min_steps"], min(cfg["sweep_max_steps"], cfg["sweep_work"] / n)))
        warm = max(5, min(50, steps // 10))
        log("sweep: %d disks, %d steps (load %s)" % (n, steps, loadavg()))
        row = {"n": n, "tiles": k, "steps": steps, "warmup": warm}
        for order, t in cfg["sweep_variants"]:
            rs = [granseis_run(tile, steps, t, mode="stable", tile=k, warmup=warm, keep_history=True,
                               safety=cfg["stable_safety"], order=order) for _ in range(cfg["sweep_reps"])]
            row["granseis_%s_%d" % (order, t)] = {
                "particle_steps_per_s": summary([r["particle_steps_per_s"] for r in rs]),
                "particle_steps_per_cpu_s": summary([r["particle_steps_per_cpu_s"] for r in rs]),
                "ns_per_particle_step": 1e9 / statistics.median([r["particle_steps_per_s"] for r in rs]),
                "cpu_ns_per_particle_step": 1e9 / statistics.median([r["particle_steps_per_cpu_s"] for r in rs]),
                "peak_rss_kb": max(r["time_v_max_rss_kb"] for r in rs),
                "bytes_per_particle": rs[0]["bytes_per_particle"], "contacts_per_particle": rs[0]["contacts"] / n,
                "neighbor_builds": [r["neighbor_builds"] for r in rs], "runs": rs}
        if res["lammps_available"] and n <= cfg["sweep_lammps_max"]:
            rs = [lammps_run(tile, steps, 1, cfg["gamma_r_reduced"], tile=k, warmup=warm)
                  for _ in range(cfg["sweep_reps"])]
            ok = [r for r in rs if r["ok"]]
            row["lammps_1"] = {"runs": rs}
            if ok:
                row["lammps_1"].update({"particle_steps_per_s": summary([r["particle_steps_per_s"] for r in ok]),
                                        "ns_per_particle_step": 1e9 / statistics.median([r["particle_steps_per_s"] for r in ok]),
                                        "peak_rss_kb": max(r["time_v_max_rss_kb"] or 0 for r in ok)})
                if all(r.get("particle_steps_per_cpu_s") for r in ok):
                    row["lammps_1"]["cpu_ns_per_particle_step"] = 1e9 / statistics.median(
                        [r["particle_steps_per_cpu_s"] for r in ok])
        out.append(row)
    keys = ["granseis_%s_%d" % v for v in cfg["sweep_variants"]]
    for vk in keys:
        for key in ("ns_per_particle_step", "cpu_ns_per_particle_step"):
            ref = statistics.median([r[vk][key] for r in out])
            for r in out:
                r[vk][key.replace("ns_per_particle_step", "cost_vs_median")] = r[vk][key] / ref
    res["sweep"] = out
    if len(out) >= 2:
        big, small = out[-1][keys[0]]["runs"][0], out[0][keys[0]]["runs"][0]
        res["memory"] = {
            "bytes_per_particle_largest": big["bytes_per_particle"],
            "marginal_bytes_per_particle": (big["rss_run_kb"] - small["rss_run_kb"]) * 1024.0 / (big["n"] - small["n"]),
            "peak_rss_kb_largest": big["time_v_max_rss_kb"], "n_largest": big["n"],
            "note": "RSS of the System after set-up and warm-up minus RSS with the state loaded, per particle; "
                    "marginal: between the largest and the smallest sweep bed"}


def section_analysis(res, a):
    cfg = res["config"]
    d = os.path.join(CACHE, "analysis")
    os.makedirs(d, exist_ok=True)
    out = {}
    ns = cfg["series_samples"]
    series = os.path.join(d, "series_%d.series" % ns)
    gen = os.path.join(DRV, "series_gen")
    if not os.path.exists(series):  # cached; delete it to regenerate
        log("analysis: generating a %.0e-sample series (once, then cached)" % ns)
        _, _, wall, _, _ = sh([gen, "--out", series, "--samples", str(ns)])
        out["series_generate_wall_s"] = wall
    out["series_bytes"] = os.path.getsize(series)
    log("analysis: gs-events on %.0e samples (load %s)" % (ns, loadavg()))
    cat = os.path.join(d, "events.catalog")
    ev = []
    for _ in range(cfg["analysis_reps"]):
        _, err, wall, rss, _ = sh([os.path.join(BIN, "gs-events"), "-i", series, "-o", cat])
        ev.append({"wall_s": wall, "peak_rss_kb": rss, "samples_per_s": ns / wall, "note": err.strip()})
    out["gs_events"] = {"samples": ns, "runs": ev, "samples_per_s": summary([r["samples_per_s"] for r in ev]),
                        "wall_s": summary([r["wall_s"] for r in ev])}
    ne = cfg["catalog_events"]
    log("analysis: gs-synth + gs-shuffle (100) + gs-stats on %.0e events (load %s)" % (ne, loadavg()))
    syn = os.path.join(d, "synth.catalog")
    shuf = os.path.join(d, "synth.shuffles")
    stats = os.path.join(d, "synth.stats")
    steps = [("gs-synth", [os.path.join(BIN, "gs-synth"), "-o", syn, "--events", str(ne), "--t0", "0.01",
                           "--duration-scatter", "0.3", "--seed", "1", "-q"]),
             ("gs-shuffle", [os.path.join(BIN, "gs-shuffle"), "-i", syn, "-o", shuf, "-k", "100", "-q"]),
             ("gs-stats", [os.path.join(BIN, "gs-stats"), "-i", syn, "--shuffles", shuf, "-o", stats,
                           "--tables", os.path.join(d, "tables"), "-q"])]
    st = {}
    for name, cmd in steps:
        load = loadavg()
        _, err, wall, rss, _ = sh(cmd, env={"OMP_NUM_THREADS": "2"})
        st[name] = {"wall_s": wall, "peak_rss_kb": rss, "cpu_s": cpu_seconds(err), "load_start": load}
    # gs-stats once more on one thread, in the same invocation: its threads' speed-up (issue 14;
    # the report must be the same bits, checked by tests/seismic/stats_stream_test.cpp).
    load = loadavg()
    _, err, wall, rss, _ = sh([os.path.join(BIN, "gs-stats"), "-i", syn, "--shuffles", shuf, "-o", stats + ".1thread",
                               "--tables", os.path.join(d, "tables_1thread"), "-q"], env={"OMP_NUM_THREADS": "1"})
    st["gs-stats-1thread"] = {"wall_s": wall, "peak_rss_kb": rss, "cpu_s": cpu_seconds(err), "load_start": load}
    os.remove(stats + ".1thread")
    t1, t2 = os.path.join(d, "tables_1thread"), os.path.join(d, "tables")
    st["gs_stats_1_and_2_threads_same_tables"] = all(
        open(os.path.join(t1, f), "rb").read() == open(os.path.join(t2, f), "rb").read() for f in sorted(os.listdir(t2)))
    st["shuffles_bytes"] = os.path.getsize(shuf)
    st["total_wall_s"] = sum(st[n]["wall_s"] for n, _ in steps)
    st["events"] = ne
    # Issue 14's goal for gs-stats on 1e6 events x 100 shuffles: <= 60 s on this machine
    # (312 s when it was filed); a ratio, never a gate. Quick runs use fewer events.
    st["gs_stats_vs_goal_60s"] = st["gs-stats"]["wall_s"] / 60.0 * (1e6 / ne)
    # Ratios within this invocation (the rule for speed claims on a shared machine).
    st["gs_stats_vs_gs_shuffle"] = st["gs-stats"]["wall_s"] / st["gs-shuffle"]["wall_s"]
    st["gs_stats_speedup_2_threads"] = st["gs-stats-1thread"]["wall_s"] / st["gs-stats"]["wall_s"]
    out["stats_pipeline"] = st
    for f in (shuf,):
        os.remove(f)  # gigabytes; regenerated on each run
    res["analysis"] = out


def section_estimate(res, bed):
    """Wall time of the paper on this machine from the measured gs-shear speed.

    Two readings of "the paper": (A) issue 6's: a base case with >= 1e4 avalanches at the
    measured avalanche rate, plus ~20 robustness runs (each between 10 % of and as long as the
    base case); (B) `make paper` as pipelines/mk/studies.mk configures it now: PAPER_R = 8
    replicas x 0.05 m at 0.1 mm/s (500 s) for the base and each of the 10 simulated
    variants, plus the fast case (5 s), plus a relax per replica (~20 simulated s each).
    Independent runs (replicas, variants) go two at a time on 1 thread each when that beats
    one 2-thread run."""
    cfg = res["config"]
    # The steady-state stepping speed of the paper bed (dem_bench, stable mode, paper table);
    # gs-shear's whole-process figure over a short run includes ~1 s of start-up and output.
    P = res.get("paper", {})
    src = "dem_bench stepping, paper bed"
    try:
        p1 = P["granseis_stable_paper_1"]["particle_steps_per_s"]["median"]
        p2 = P["granseis_stable_paper_2"]["particle_steps_per_s"]["median"]
    except KeyError:
        sh_ = res.get("shear", {})
        p1 = sh_["threads_1"]["particle_steps_per_s"]["median"]
        p2 = sh_.get("threads_2", {}).get("particle_steps_per_s", {}).get("median")
        src = "gs-shear whole process"
    p2 = p2 or 0
    single = max(p1, p2)
    batch = max(2 * p1, p2)
    bed_dt = float(lammps_data(bed)[1]["dt"])
    dts = [bed_dt, cfg["dt_range"][1]]
    rate = cfg["avalanche_rate_per_s"]
    sim_base = cfg["avalanches_base"] / rate
    sim_make_paper = 12 * 8 * 500.0 + 5.0
    relax_steps = 3.0e5
    for l in res.get("beds", {}).get("paper", {}).get("relax_log", []):
        m = re.search(r"at rest after (\d+) steps", l)
        if m:
            relax_steps = float(m.group(1))
    est = {"source": src, "speed_1_thread": p1, "speed_2_threads": p2, "single_run_speed": single,
           "batch_speed": batch, "assumptions": {
               "avalanches_base": cfg["avalanches_base"], "avalanche_rate_per_simulated_s": rate,
               "simulated_s_base": sim_base, "robustness_runs": cfg["robustness_runs"], "grains": PAPER_N,
               "dts": dts, "dt_note": "the bed's measured 0.05/omega_n (stiffest contact) and the issue's "
                                      "median-contact value", "simulated_s_make_paper": sim_make_paper,
               "make_paper_replicas": 97, "relax_steps_per_replica": relax_steps}}
    rows = []
    for dt in dts:
        per_sim_s = PAPER_N / dt  # particle-steps per simulated second
        base = sim_base * per_sim_s
        rows.append({
            "dt": dt, "steps_base": sim_base / dt, "particle_steps_base": base,
            "A_base_one_run_s": base / single, "A_base_replicas_s": base / batch,
            "A_robustness_lower_s": 0.1 * cfg["robustness_runs"] * base / batch,
            "A_robustness_upper_s": cfg["robustness_runs"] * base / batch,
            "A_total_lower_s": base / batch + 0.1 * cfg["robustness_runs"] * base / batch,
            "A_total_upper_s": base / batch + cfg["robustness_runs"] * base / batch,
            "B_make_paper_s": (sim_make_paper * per_sim_s + 97 * relax_steps * PAPER_N) / batch,
            "one_simulated_second_s": per_sim_s / single})
    Pl = res.get("paper", {}).get("lammps_reduced_2", {}).get("particle_steps_per_s")
    Pl1 = res.get("paper", {}).get("lammps_reduced_1", {}).get("particle_steps_per_s")
    if Pl and Pl1:
        lb = max(2 * Pl1["median"], Pl["median"])
        for r in rows:
            r["lammps_A_total_upper_s"] = r["A_total_upper_s"] * batch / lb
            r["lammps_B_make_paper_s"] = r["B_make_paper_s"] * batch / lb
    est["rows"] = rows
    res["estimate"] = est


# --- report ----------------------------------------------------------------------------------

def fmt_rate(s):
    if not s:
        return "n/a"
    return "%.3g  (%.3g-%.3g, n=%d)" % (s["median"], s["min"], s["max"], s["n"])


def fmt_ratio(r):
    return "n/a" if not r else "%.2f  (%.2f-%.2f)" % (r["median"], r["min"], r["max"])


def human_s(s):
    if s is None:
        return "n/a"
    if s < 120:
        return "%.0f s" % s
    if s < 7200:
        return "%.0f min" % (s / 60)
    if s < 3 * 86400:
        return "%.1f h" % (s / 3600)
    return "%.1f days" % (s / 86400)


def report(res):
    L = []
    m = res["machine"]
    L.append("granseis benchmark (bench/bench.py%s)" % (" --quick" if res["config"]["quick"] else ""))
    L.append("date %s   git %s   took %s" % (res["date_utc"], m.get("git_version"), human_s(res.get("elapsed_s"))))
    L.append("machine: %s, %s CPUs (%s cores/socket, %s threads/core), %s GiB, %s; %s" % (
        m.get("cpu_model"), m.get("cpus"), m.get("cores_per_socket"), m.get("threads_per_core"),
        m.get("mem_total_gib"), m.get("hypervisor", "bare metal"), m.get("compiler")))
    L.append("LAMMPS: %s" % m.get("lammps", "not available"))
    L.append("load average (1/5/15 min) at start %s, at end %s; the machine is shared, so medians "
             "of interleaved repetitions are quoted with their min-max" % (res["load_start"], res.get("load_end")))
    S = res.get("slider")
    if S:
        g, l, r = S.get("granseis_rate"), S.get("lammps_rate"), S.get("ratio")
        L.append("")
        L.append("whole scene with the lined-grooves disk slider (paper bed, gamma_r = 1, exact law, 1 core each):")
        L.append("  granseis gs-shear %s particle-steps/s, LAMMPS (gs-to-lammps deck) %s; granseis/LAMMPS %s" % (
            fmt_rate(g) if g else "-", fmt_rate(l) if l else "-", fmt_ratio(r) if r else "-"))
    B = res.get("beds", {}).get("paper")
    if B:
        L.append("paper bed: %s (%s%s)" % (B["path"], "cached" if B.get("cached") else "built now",
                                          ", configs " + " ".join(B["configs"]) if B.get("configs") else ""))
        for l in B.get("relax_log", [])[:3] + B.get("relax_time_v", []):
            L.append("   " + l)
    L.append("")
    cfg = res["config"]
    P = res.get("paper")
    if P:
        r0 = P["granseis_stable_paper_1"]["runs"][0]
        L.append("== Paper bed: %d disks + floor (slider dropped), from rest, zero contact history, granseis in the "
                 "spatial order gs-pack/gs-relax write (dem_bench --order sorted)" % r0["n"])
        L.append("   dt = %.4g s (the bed's 0.05/omega_n, stiffest contact), %d timed steps after %d warm-up steps" % (
            r0["dt"], cfg["paper_steps"], r0["warmup"]))
        L.append("   'reduced': the paper's substrate table with gamma_r = %g kg/s instead of 1e4 (LAMMPS is unstable "
                 "with 1e4 at this dt)" % cfg["gamma_r_reduced"])
        L.append("   particle-steps/s, median (min-max, n):")
        names = [("granseis_exact_reduced_1", "granseis exact,  reduced, 1 thread "),
                 ("granseis_exact_reduced_2", "granseis exact,  reduced, 2 threads"),
                 ("lammps_reduced_1", "LAMMPS,          reduced, 1 core   "),
                 ("lammps_reduced_2", "LAMMPS,          reduced, 2 ranks  "),
                 ("granseis_stable_paper_1", "granseis stable, paper,   1 thread "),
                 ("granseis_stable_paper_2", "granseis stable, paper,   2 threads"),
                 ("granseis_stable_paper_passive_2", "  the same, OMP_WAIT_POLICY=passive")]
        for k, label in names:
            if k in P:
                e = P[k]
                extra = ""
                if e.get("ok") and e["runs"]:
                    r = e["runs"][0]
                    extra = "   peak RSS %.0f MB, %d nbr builds, KE/grain end %.2g J" % (
                        e["peak_rss_kb"] / 1024, r["neighbor_builds"], r["ke_per_grain"])
                else:
                    extra = "   FAILED: %s" % [r.get("error") for r in e["runs"] if not r.get("ok", True)][:1]
                L.append("   %s  %s%s" % (label, fmt_rate(e.get("particle_steps_per_s")), extra))
                if e.get("particle_steps_per_cpu_s"):
                    L.append("   %s  %s  per CPU-second (all threads)" % (" " * len(label), fmt_rate(e["particle_steps_per_cpu_s"])))
        R = res["ratios"]
        L.append("   ratios (median, and the worst/best pairing of min and max):")
        L.append("     granseis exact / LAMMPS, 1 core       %s   goal >= 3" % fmt_ratio(R["exact_vs_lammps_1"]))
        L.append("     granseis exact / LAMMPS, 1 core, per CPU-second (insensitive to load)  %s" % fmt_ratio(R["exact_vs_lammps_1_per_cpu_s"]))
        L.append("     granseis exact / LAMMPS, 2 cores      %s" % fmt_ratio(R["exact_vs_lammps_2"]))
        L.append("     granseis stable(paper) / LAMMPS(red.), 1 core   %s" % fmt_ratio(R["stable_vs_lammps_1"]))
        L.append("     granseis stable(paper) / LAMMPS(red.), 2 cores  %s" % fmt_ratio(R["stable_vs_lammps_2"]))
        L.append("     granseis 2/1 threads: exact %s, stable %s, stable with OMP_WAIT_POLICY=passive %s   goal >= 1.8" % (
            fmt_ratio(R["exact_2_vs_1_threads"]), fmt_ratio(R["stable_2_vs_1_threads"]),
            fmt_ratio(R.get("stable_passive_2_vs_1_threads"))))
        L.append("     LAMMPS 2/1 ranks %s" % fmt_ratio(R["lammps_2_vs_1_ranks"]))
        L.append("")
    S = res.get("shear")
    if S:
        L.append("== gs-shear (the tool: relaxed state with slider + spring, series every 10 steps), %d steps, "
                 "wall time of the whole process" % cfg["shear_steps"])
        for k, label in (("threads_1", "--threads 1, OMP_NUM_THREADS=1"), ("threads_2", "--threads 2, OMP_NUM_THREADS=2"),
                         ("threads_1_omp_unset", "--threads 1, OMP_NUM_THREADS unset")):
            if k in S:
                e = S[k]
                rss = e.get("peak_rss_kb")
                L.append("   %-36s %s  particle-steps/s%s" % (label, fmt_rate(e.get("particle_steps_per_s")),
                                                             "   peak RSS %.0f MB" % (rss / 1024) if rss else ""))
        L.append("")
    W = res.get("sweep")
    if W:
        L.append("== Size sweep: the settled %d-disk tile (%.3g m wide, bed ~0.1 m deep, floor, no slider) repeated "
                 "along x; stable mode, paper table, 1 thread unless said" % (cfg["tile_grains"], 1.5 * cfg["tile_grains"] / PAPER_N))
        L.append("   granseis particle order: sorted = as gs-pack/gs-relax write beds (x columns of 2 R_max, by y); "
                 "random = shuffled placement order (what gs-pack wrote before 07ff24b); LAMMPS sorts its atoms itself")
        L.append("   %9s %6s  %-34s %7s %6s %7s  %-34s %7s %6s  %-34s  %-34s %7s" % (
            "disks", "steps", "granseis random [p-steps/s]", "ns/p-s", "vs med", "CPU ns", "granseis sorted", "ns/p-s",
            "vs med", "granseis sorted, 2 threads", "LAMMPS 1 core", "ns/p-s"))
        for r in W:
            g = r.get("granseis_random_1")
            so = r.get("granseis_sorted_1")
            g2 = r.get("granseis_sorted_2")
            l1 = r.get("lammps_1", {})
            L.append("   %9d %6d  %-34s %7.0f %6.2f %7.0f  %-34s %7s %6s  %-34s  %-34s %7s" % (
                r["n"], r["steps"], fmt_rate(g["particle_steps_per_s"]), g["ns_per_particle_step"], g["cost_vs_median"],
                g["cpu_ns_per_particle_step"], fmt_rate(so["particle_steps_per_s"]) if so else "",
                "%.0f" % so["ns_per_particle_step"] if so else "", "%.2f" % so["cost_vs_median"] if so else "",
                fmt_rate(g2["particle_steps_per_s"]) if g2 else "",
                fmt_rate(l1.get("particle_steps_per_s")) if l1.get("particle_steps_per_s") else "",
                "%.0f" % l1["ns_per_particle_step"] if l1.get("ns_per_particle_step") else ""))
        L.append("   contacts per disk: %s" % ", ".join("%.2f" % r["granseis_random_1"]["contacts_per_particle"] for r in W))
        L.append("   peak RSS granseis: " + ", ".join("%d disks %.0f MB" % (r["n"], r["granseis_random_1"]["peak_rss_kb"] / 1024) for r in W))
        if any(r.get("lammps_1", {}).get("peak_rss_kb") for r in W):
            L.append("   peak RSS LAMMPS:   " + ", ".join("%d disks %.0f MB" % (r["n"], r["lammps_1"]["peak_rss_kb"] / 1024)
                                                    for r in W if r.get("lammps_1", {}).get("peak_rss_kb")))
        for vk, label in (("granseis_random_1", "random order"), ("granseis_sorted_1", "sorted order")):
            if vk in W[0]:
                sp = [r[vk]["cost_vs_median"] for r in W]
                cs = [r[vk]["cpu_cost_vs_median"] for r in W]
                L.append("   cost per particle-step over the sweep, %s: wall %.2f-%.2f x the median, CPU time %.2f-%.2f x   "
                         "goal: within 0.8-1.2" % (label, min(sp), max(sp), min(cs), max(cs)))
        if "memory" in res:
            M = res["memory"]
            L.append("   memory: %.0f bytes/particle (System after set-up, %d disks); marginal %.0f bytes/particle; "
                     "peak RSS %.0f MB at %d disks" % (M["bytes_per_particle_largest"], M["n_largest"],
                                                      M["marginal_bytes_per_particle"], M["peak_rss_kb_largest"] / 1024,
                                                      M["n_largest"]))
        L.append("")
    A = res.get("analysis")
    if A:
        e = A["gs_events"]
        R = A.get("reused_from", {})
        L.append("== Analysis" + (" (measured by the run of %s%s, load at its start %s)" % (
            R["date_utc"], (" on " + R["cpu_model"]) if R.get("cpu_model") else "", R["load_start"]) if R else ""))
        L.append("   gs-events, %.0e samples (%.1f GB series, 11 columns, deflate 4): %s samples/s, wall %s s, peak RSS %.0f MB" % (
            e["samples"], A["series_bytes"] / 1e9, fmt_rate(e["samples_per_s"]), fmt_rate(e["wall_s"]),
            max(r["peak_rss_kb"] for r in e["runs"]) / 1024))
        s = A["stats_pipeline"]
        L.append("   %.0e-event catalog: gs-synth %.1f s, gs-shuffle (K = 100, %.1f GB) %.1f s, gs-stats %.1f s "
                 "(peak RSS %.0f MB); total %.1f s" % (
                     s["events"], s["gs-synth"]["wall_s"], s["shuffles_bytes"] / 1e9, s["gs-shuffle"]["wall_s"],
                     s["gs-stats"]["wall_s"], s["gs-stats"]["peak_rss_kb"] / 1024, s["total_wall_s"]))
        if "gs_stats_vs_goal_60s" in s:
            L.append("   gs-stats / issue 14's goal (60 s for 1e6 events x 100 shuffles, scaled linearly in events): "
                     "%.2f (1.0 meets it; 312 s = 5.2 when the issue was filed)" % s["gs_stats_vs_goal_60s"])
        if "gs-stats-1thread" in s:
            one, two = s["gs-stats-1thread"], s["gs-stats"]
            L.append("   gs-stats on 2 threads: %.1f s wall, %.1f s CPU (load at start %s); on 1 thread: %.1f s wall, "
                     "%.1f s CPU, peak RSS %.0f MB (load %s); speed-up %.2f; gs-stats / gs-shuffle %.2f; tables of 1 and 2 threads %s" % (
                         two["wall_s"], two["cpu_s"] or float("nan"), two["load_start"], one["wall_s"],
                         one["cpu_s"] or float("nan"), one["peak_rss_kb"] / 1024, one["load_start"],
                         s["gs_stats_speedup_2_threads"], s["gs_stats_vs_gs_shuffle"],
                         "identical" if s.get("gs_stats_1_and_2_threads_same_tables") else "DIFFER"))
        L.append("")
    E = res.get("estimate")
    if E:
        a = E["assumptions"]
        L.append("== Estimate: wall time of the paper on this machine")
        L.append("   speed (%s; stable mode, paper table): %.3g particle-steps/s on 1 thread, %.3g on 2 threads; "
                 "one run at %.3g, independent runs two at a time at %.3g in all" % (
                     E["source"], E["speed_1_thread"], E["speed_2_threads"], E["single_run_speed"], E["batch_speed"]))
        L.append("   (A) issue 6: base case >= %d avalanches at %.2f per simulated s (LAMMPS, small bed, 0.1 mm/s: "
                 "~30 per 100 s) = %.3g simulated s of the %d-disk bed, + %d robustness runs each 10 %%-100 %% as long" % (
                     a["avalanches_base"], a["avalanche_rate_per_simulated_s"], a["simulated_s_base"], a["grains"],
                     a["robustness_runs"]))
        L.append("   (B) `make paper` as configured (pipelines/mk/studies.mk): 12 DEM studies x 8 replicas x 500 s + the "
                 "fast case = %.3g simulated s, + 97 relaxes of %.3g steps each" % (
                     a["simulated_s_make_paper"], a.get("relax_steps_per_replica", 0)))
        for r in E["rows"]:
            L.append("   dt = %.3g s: one simulated second = %s of wall time; (A) base case %s as one run, %s as "
                     "replicas; with robustness %s-%s; (B) %s%s" % (
                         r["dt"], human_s(r["one_simulated_second_s"]), human_s(r["A_base_one_run_s"]),
                         human_s(r["A_base_replicas_s"]), human_s(r["A_total_lower_s"]), human_s(r["A_total_upper_s"]),
                         human_s(r["B_make_paper_s"]),
                         ("; LAMMPS (reduced gamma_r, same dt): (A) upper %s, (B) %s" % (
                             human_s(r["lammps_A_total_upper_s"]), human_s(r["lammps_B_make_paper_s"])))
                         if "lammps_A_total_upper_s" in r else ""))
        L.append("   LAMMPS with the paper's gamma_r = 1e4 needs dt <~ 3e-7 s (tests/lammps/README.md): ~100x the steps.")
        L.append("")
    return "\n".join(L) + "\n"


def write_report(res, out):
    """OUT.json (machine-readable) and OUT.txt (the report), the report also on stdout."""
    text = report(res)
    with open(out + ".json", "w") as f:
        json.dump(res, f, indent=1, sort_keys=True)
    with open(out + ".txt", "w") as f:
        f.write(text)
    sys.stdout.write(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                         epilog="Exit codes: 0 ok; 1 a refusal or a failed tool (one line saying why); 2 bad arguments.")
    ap.add_argument("--quick", action="store_true", help="fewer repetitions, smaller sweep and analysis")
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "results", "latest"), help="OUT.txt, OUT.json")
    ap.add_argument("--reps", type=int, help="repetitions of each paper-bed run (default 3, quick 2)")
    ap.add_argument("--steps", type=int, help="timed steps on the paper bed (default 2000, quick 500)")
    ap.add_argument("--gamma-r", type=float, default=1.0, help="reduced rolling damping for LAMMPS [kg/s]")
    ap.add_argument("--skip", default="", help="comma list of sections to skip: paper,shear,sweep,slider,analysis")
    ap.add_argument("--bed", help="use this granseis.state as the paper bed instead of the cached one")
    ap.add_argument("--sweep-max", type=int, help="largest sweep bed [disks] (default 1e6, quick 1e5)")
    ap.add_argument("--analysis-from", metavar="JSON", help="take the analysis section from an earlier result "
                    "file instead of measuring it (marked with that file's date in the report)")
    ap.add_argument("--rereport", metavar="JSON", help="only recompute the estimate and rewrite OUT.txt/.json "
                    "from the measurements in JSON")
    a = ap.parse_args()
    if a.rereport:
        res = json.load(open(a.rereport))
        bed = os.path.join(ROOT, res["beds"]["paper"]["path"])
        if "paper" in res or "shear" in res:
            section_estimate(res, bed)
        write_report(res, a.out)
        return
    skip = set(s for s in a.skip.split(",") if s)
    q = a.quick
    cfg = {"quick": q, "reps": a.reps or (2 if q else 3), "paper_steps": a.steps or (500 if q else 2000),
           "gamma_r_reduced": a.gamma_r, "shear_steps": 500 if q else 2000, "shear_reps": 1 if q else 2,
           "tile_grains": 1000, "sweep_tiles": [1, 10, 100, 1000], "sweep_variants": [("random", 1), ("sorted", 1)] + ([] if q else [("sorted", 2)]),
           "sweep_reps": 1 if q else 2, "sweep_work": 2.5e6 if q else 1e7, "sweep_min_steps": 10 if q else 20,
           "sweep_max_steps": 5000, "sweep_lammps_max": 100000 if q else 1000000,
           "series_samples": 10**7 if q else 10**8, "catalog_events": 10**5 if q else 10**6, "analysis_reps": 1,
           "avalanches_base": 10000, "avalanche_rate_per_s": 0.30, "dt_range": [3.7e-5, 6.5e-5],
           "robustness_runs": 20, "stable_safety": paper_safety()}
    smax = a.sweep_max or (100000 if q else 1000000)
    cfg["sweep_tiles"] = [k for k in cfg["sweep_tiles"] if cfg["tile_grains"] * k <= smax]
    os.makedirs(CACHE, exist_ok=True)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    t_start = time.monotonic()
    res = {"schema": "granseis.bench", "schema_version": 1, "config": cfg,
           "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
           "machine": machine(), "load_start": loadavg(), "beds": {}}
    res["lammps_available"] = ensure_lammps()
    res["machine"] = machine()
    if a.bed:
        bed = os.path.abspath(a.bed)
        res["beds"]["paper"] = {"path": os.path.relpath(bed, ROOT), "cached": True, "given": True}
    else:
        bed = paper_bed(res) if not {"paper", "shear"} <= skip else None
    if "paper" not in skip:
        section_paper(res, a, bed)
        section_ratios(res)
    if "shear" not in skip:
        log("gs-shear runs (load %s)" % loadavg())
        section_shear(res, a, bed)
    if "sweep" not in skip:
        tile = tile_bed(res, cfg["tile_grains"])
        section_sweep(res, a, tile)
    if "slider" not in skip:
        section_slider(res, a, slider_bed(res))
    if a.analysis_from:
        old = json.load(open(a.analysis_from))
        res["analysis"] = old["analysis"]
        res["analysis"]["reused_from"] = {"file": a.analysis_from, "date_utc": old["date_utc"],
                                          "load_start": old["load_start"],
                                          "cpu_model": old.get("machine", {}).get("cpu_model")}
    elif "analysis" not in skip:
        section_analysis(res, a)
    if "paper" not in skip or "shear" not in skip:
        section_estimate(res, bed)
    res["load_end"] = loadavg()
    res["elapsed_s"] = time.monotonic() - t_start
    write_report(res, a.out)
    log("wrote %s.txt and %s.json" % (a.out, a.out))


if __name__ == "__main__":
    main()
