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
    of the sample, whose Omori rank p other studies (threshold_study.py) must not print yet."""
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


def sample(after):
    """The catalogs run after part-`after`: later frozen parts, then the live part."""
    if not os.path.exists(f"{PARTS}/part-{after}.catalog.h5"):
        raise SystemExit(f"omori_confirm: {PARTS}/part-{after}.catalog.h5 is missing: the looked-at data end there "
                         "(scripts/results-collect.sh --freeze makes it)")
    cats = []
    k = after + 1
    while os.path.exists(f"{PARTS}/part-{k}.catalog.h5"):
        cats.append(f"{PARTS}/part-{k}")
        k += 1
    if os.path.exists(f"{PARTS}/live.catalog.h5"):
        cats.append(f"{PARTS}/live")
    return cats


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                         epilog="Exit codes: 0 ok; 1 a refusal or a failed tool (one line saying why); 2 bad arguments.")
    ap.add_argument("--after", type=int, default=2, help="the last part already looked at")
    ap.add_argument("--min-span", type=float, default=2800.0, help="the sample's size at the one look [s]")
    ap.add_argument("--bin", default="bin")
    ap.add_argument("--out", default="results/base/omori-confirmation.md")
    a = ap.parse_args()
    cr.BIN = a.bin
    if os.path.exists(a.out):
        raise SystemExit(f"omori_confirm: {a.out} exists: the one look has been taken")
    parts = sample(a.after)
    if not parts:
        raise SystemExit(f"omori_confirm: nothing run after part-{a.after} yet: 0 of {a.min_span:.0f} s")
    runs = [ln for p in parts for ln in open(p + ".segments").read().splitlines() if ln.strip()]
    with tempfile.TemporaryDirectory() as tmp:
        cat, sh, st, tables = (os.path.join(tmp, n) for n in ("catalog.h5", "shuffles.h5", "stats.h5", "tables"))
        cr.run(f"{a.bin}/gs-join", "-i", *(p + ".catalog.h5" for p in parts), "-o", cat, "-q")
        got = cr.attrs(cat)
        span = float(got["span"])
        # To the second: a segment's span falls short of its nominal 100 s by round-off
        # (part-2's 28 segments span 2 799.9997 s), and the size fixed in advance is 28 segments.
        if round(span) < a.min_span:
            raise SystemExit(f"omori_confirm: {span:.0f} of {a.min_span:.0f} s run after part-{a.after} "
                             f"({'; '.join(runs)}): the look waits")
        cr.run(f"{a.bin}/gs-shuffle", "--config", "configs/analysis/shuffle.toml", "--count", "1000",
               "--model", "whole-event", "--seed", "2", "-i", cat, "-o", sh, "-q")
        cr.run(f"{a.bin}/gs-stats", "--config", "configs/analysis/stats.toml", "--seed", "1", "-i", cat,
               "--shuffles", sh, "-o", st, "--tables", tables, "-q")
        s, _ = read_summary(os.path.join(tables, "summary.txt"))
        # The secondary reading: shuffles that keep the rate above 100 s.
        bsh, bst, btables = (os.path.join(tmp, n) for n in ("block-shuffles.h5", "block-stats.h5", "block-tables"))
        cr.run(f"{a.bin}/gs-shuffle", "--config", "configs/analysis/shuffle.toml", "--count", "1000",
               "--model", "whole-event", "--seed", "2", "--block", f"{BLOCK:g}", "-i", cat, "-o", bsh, "-q")
        cr.run(f"{a.bin}/gs-stats", "--config", "configs/analysis/stats.toml", "--seed", "1", "-i", cat,
               "--shuffles", bsh, "-o", bst, "--tables", btables, "-q")
        b, _ = read_summary(os.path.join(btables, "summary.txt"))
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
