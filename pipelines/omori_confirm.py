#!/usr/bin/env python3
"""The Omori excess's confirmation, fixed in advance (issue 15; docs/results-runs.md, "The Omori
hint: one more look, fixed in advance").

The Omori rates over all classes have been read at every size of the base catalog up to part-2
(the 4 200 s of 2026-12-24), so their 5 % level no longer holds there. This test reads only
what was run after: the parts after part-AFTER and the live part, joined (gs-join), against
1 000 whole-event shuffles, the results page's analysis (configs/analysis/{shuffle,stats}.toml,
shuffle seed 2, gs-stats seed 1). It runs once, when that sample first spans MIN_SPAN seconds:
before, it refuses and says how far it is; after, it refuses again, because its table exists.

  pipelines/omori_confirm.py [--after 2] [--min-span 2800] [--bin bin]
                             [--out results/base/omori-confirmation.md]

The table: which runs, span, events, the rank p over all classes (the one number tested, at
5 %) and per class; beside it, not tested, the same rank p against whole-event shuffles
within 100 s blocks (gs-shuffle --block 100, seed 2), which keep a drifting rate (docs/null-
models.md, "A rate that drifts"; this secondary reading was added on 2026-12-24 with 14 of the
sample's 28 segments run and none of them looked at; the test itself is unchanged). Standard
library only; the tools do the work.
"""

import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_replicas as cr  # noqa: E402
from results_page import read_summary  # noqa: E402

PARTS = "results/base/parts"
ALPHA = 0.05
BLOCK = 100.0  # [s] the secondary reading's shuffle block
# Each look fixed in advance: (the last part looked at before it, its table). The second is the
# replication on the data run after the first look's sample (docs/results-runs.md, "A second
# look: the replication").
LOOKS = ((2, "results/base/omori-confirmation.md"), (3, "results/base/omori-replication.md"))


def held_back(runs, after, out):
    """True while the look waits (part-`after` frozen, its table not written) and one of
    `runs`, (bed, first, last) segment ranges, reaches past what parts 1..`after` cover: data
    of the sample, whose tested statistic other studies (threshold_study.py) must not print yet."""
    if not os.path.exists(f"{PARTS}/part-{after}.catalog.h5") or os.path.exists(out):
        return False
    covered = {}
    for k in range(1, after + 1):
        if not os.path.exists(f"{PARTS}/part-{k}.segments"):
            continue
        for line in open(f"{PARTS}/part-{k}.segments"):
            if line.strip():
                name, _, last = line.split()
                covered[name] = max(covered.get(name, 0), int(last))
    return any(last > covered.get(name, 0) for name, first, last in runs)


def held_back_by_any_look(runs):
    """held_back for each look fixed in advance (LOOKS)."""
    return any(held_back(runs, after, out) for after, out in LOOKS)


def sample(after, who="omori_confirm"):
    """The catalogs run after part-`after`: later frozen parts, then the live part."""
    if not os.path.exists(f"{PARTS}/part-{after}.catalog.h5"):
        raise SystemExit(f"{who}: {PARTS}/part-{after}.catalog.h5 is missing: the looked-at data end there "
                         "(scripts/results-collect.sh --freeze makes it)")
    cats = []
    k = after + 1
    while os.path.exists(f"{PARTS}/part-{k}.catalog.h5"):
        cats.append(f"{PARTS}/part-{k}")
        k += 1
    if os.path.exists(f"{PARTS}/live.catalog.h5"):
        cats.append(f"{PARTS}/live")
    return cats


def joined_sample(after, min_span, out, tmp, who):
    """The one look's sample, joined into tmp/catalog.h5: (parts, runs, its attributes, span);
    refuses (SystemExit, one line) once `out` exists, and while the sample spans less than
    `min_span` seconds."""
    if os.path.exists(out):
        raise SystemExit(f"{who}: {out} exists: the one look has been taken")
    parts = sample(after, who)
    if not parts:
        raise SystemExit(f"{who}: nothing run after part-{after} yet: 0 of {min_span:.0f} s")
    runs = [ln for p in parts for ln in open(p + ".segments").read().splitlines() if ln.strip()]
    cat = os.path.join(tmp, "catalog.h5")
    cr.run(f"{cr.BIN}/gs-join", "-i", *(p + ".catalog.h5" for p in parts), "-o", cat, "-q")
    got = cr.attrs(cat)
    span = float(got["span"])
    # To the second: a segment's span falls short of its nominal 100 s by round-off
    # (part-2's 28 segments span 2 799.9997 s), and the size fixed in advance is whole segments.
    if round(span) < min_span:
        raise SystemExit(f"{who}: {span:.0f} of {min_span:.0f} s run after part-{after} "
                         f"({'; '.join(runs)}): the look waits")
    return parts, runs, got, span


def summary_against(tmp, model, block=0.0):
    """gs-stats' summary of tmp/catalog.h5 against 1 000 shuffles of `model` (seed 2; within
    `block`-second blocks if block > 0), the results page's analysis configs, gs-stats seed 1."""
    tag = f"{model}-{block:g}"
    cat, sh, st, tables = (os.path.join(tmp, n) for n in ("catalog.h5", tag + ".h5", tag + ".stats.h5", tag))
    blocks = ["--block", f"{block:g}"] if block > 0 else []
    cr.run(f"{cr.BIN}/gs-shuffle", "--config", "configs/analysis/shuffle.toml", "--count", "1000",
           "--model", model, "--seed", "2", *blocks, "-i", cat, "-o", sh, "-q")
    cr.run(f"{cr.BIN}/gs-stats", "--config", "configs/analysis/stats.toml", "--seed", "1", "-i", cat,
           "--shuffles", sh, "-o", st, "--tables", tables, "-q")
    return read_summary(os.path.join(tables, "summary.txt"))[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                         epilog="Exit codes: 0 ok; 1 a refusal or a failed tool (one line saying why); 2 bad arguments.")
    ap.add_argument("--after", type=int, default=2, help="the last part already looked at")
    ap.add_argument("--min-span", type=float, default=2800.0, help="the sample's size at the one look [s]")
    ap.add_argument("--bin", default="bin")
    ap.add_argument("--out", default="results/base/omori-confirmation.md")
    a = ap.parse_args()
    cr.BIN = a.bin
    with tempfile.TemporaryDirectory() as tmp:
        parts, runs, got, span = joined_sample(a.after, a.min_span, a.out, tmp, "omori_confirm")
        s = summary_against(tmp, "whole-event")
        b = summary_against(tmp, "whole-event", BLOCK)  # the secondary reading: the rate above 100 s kept
    p_all = s["omori_vs_shuffled_rank_p_all_classes"][0]
    verdict = "confirmed" if p_all <= ALPHA else "not confirmed"
    classes = sorted(k for k in s if k.startswith("omori_vs_shuffled_rank_p_class"))
    lines = [f"The Omori excess's one confirmatory look (`pipelines/omori_confirm.py`): the catalogs run after "
             f"part-{a.after} ({', '.join(os.path.basename(p) for p in parts)}), against 1 000 whole-event "
             f"shuffles (seed 2), gs-stats seed 1, at the catalog's Udot_c = {float(got['threshold']):.4g} W.", "",
             "| | |", "|---|---|",
             f"| runs | {'; '.join(runs)} |",
             f"| span | {span:.0f} s |",
             f"| events | {got['count']} |",
             f"| **Omori rates, all classes: rank p** (tested at {ALPHA:g}) | **{p_all:.3g}: {verdict}** |"]
    lines += [f"| {k.replace('omori_vs_shuffled_rank_p_', 'rank p, ')} | {s[k][0]:.3g} |" for k in classes]
    lines.append(f"| not tested: all classes against shuffles within {BLOCK:g} s blocks (a drifting rate kept) | "
                 f"{b['omori_vs_shuffled_rank_p_all_classes'][0]:.3g} |")
    cr.write_table(a.out, lines)


if __name__ == "__main__":
    sys.exit(main())
