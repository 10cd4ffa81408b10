#!/usr/bin/env python3
"""Scores demold analysis reports against the independent reference.

  score-reference.py score REF.json MODE.json [MODE.json ...] [--part P --dir D]
      One TSV row per mode (and one for the null answer "all faces
      accessible"): faces scored, share of face area in the reference's
      class, missed undercut faces (the reference finds them at least half
      blocked, accessible_fraction <= 0.5, the mode says fully_accessible),
      the reference's undercut faces, and the mode's verified releases with
      how many the reference finds free (`demold reference --releases`).
  score-reference.py summary ROWS.tsv [ROWS.tsv ...]
      Per mode: runs, mean / median / min area agreement, missed undercuts,
      runs where hybrid misses more than fast, verified releases free.

Faces without reference samples are left out (counted in ref_unknown); a
face the mode leaves unknown counts as a disagreement. Python 3, stdlib only.
"""
import json
import statistics
import sys

COLUMNS = ["part", "dir", "mode", "faces", "ref_unknown", "area_agree_pct",
           "missed", "ref_undercuts", "releases_verified", "releases_free",
           "mode_ms", "ref_ms", "missed_faces", "unfree_releases"]


def load(path):
    with open(path) as f:
        return json.load(f)


def score(ref, report, mode):
    """One row's numbers for `report` (None: the null answer)."""
    solids = {}
    if report is not None:
        solids = {s.get("index"): {f["id"]: f for f in s.get("faces", [])}
                  for s in report.get("solids", [])}
    total = agree = 0.0
    faces = unknown = missed = undercuts = 0
    missed_faces = []
    for s in ref.get("solids", []):
        mode_faces = solids.get(s["index"], {})
        for f in s["faces"]:
            if f.get("access") is None:
                unknown += 1
                continue
            faces += 1
            area = f.get("area", 0.0)
            total += area
            if report is None:
                got = "fully_accessible"
            else:
                got = mode_faces.get(f["id"], {}).get("access")
            if got == f["access"]:
                agree += area
            if f["accessible_fraction"] <= 0.5:
                undercuts += 1
                if got == "fully_accessible":
                    missed += 1
                    missed_faces.append("%d:%d" % (s["index"], f["id"]))
    verified = free = 0
    unfree = []
    if report is not None:
        for r in ref.get("releases", []):
            if r.get("label") != mode:
                continue
            verified += 1
            if r.get("free"):
                free += 1
            else:
                unfree.append("%d:#%d" % (r.get("solid", 0), r.get("feature", 0)))
    pct = 100.0 * agree / total if total > 0 else 100.0
    return faces, unknown, pct, missed, undercuts, verified, free, \
        missed_faces, unfree


def cmd_score(args):
    part, direction, paths = "-", "-", []
    i = 0
    while i < len(args):
        if args[i] in ("--part", "--dir"):
            if args[i] == "--part":
                part = args[i + 1]
            else:
                direction = args[i + 1]
            i += 2
            continue
        paths.append(args[i])
        i += 1
    if len(paths) < 1:
        sys.exit("usage: score-reference.py score REF.json MODE.json ...")
    ref = load(paths[0])
    ref_ms = ref.get("ms", 0)
    rows = [("null", None)]
    for p in paths[1:]:
        rep = load(p)
        rows.append((rep.get("mode", p), rep))
    for mode, rep in rows:
        faces, unknown, pct, missed, undercuts, verified, free, mf, uf = \
            score(ref, rep, mode)
        ms = rep.get("timings_ms", {}).get("total", 0) if rep else 0
        print("\t".join(str(x) for x in [
            part, direction, mode, faces, unknown, "%.4f" % pct, missed,
            undercuts, verified, free, "%.0f" % ms, "%.0f" % ref_ms,
            ",".join(mf) or "-", ",".join(uf) or "-"]))


def cmd_summary(paths):
    rows = []
    for p in paths:
        with open(p) as f:
            for line in f:
                cells = line.rstrip("\n").split("\t")
                if cells[0] == "part" or len(cells) < len(COLUMNS):
                    continue
                rows.append(dict(zip(COLUMNS, cells)))
    modes = []
    for r in rows:
        if r["mode"] not in modes:
            modes.append(r["mode"])
    print("\t".join(["mode", "runs", "mean_area_pct", "median_area_pct",
                     "min_area_pct", "missed_undercuts", "runs_with_misses",
                     "releases_verified", "releases_free", "free_pct",
                     "total_ms"]))
    for m in modes:
        rs = [r for r in rows if r["mode"] == m]
        pct = [float(r["area_agree_pct"]) for r in rs]
        missed = sum(int(r["missed"]) for r in rs)
        with_misses = sum(1 for r in rs if int(r["missed"]) > 0)
        ver = sum(int(r["releases_verified"]) for r in rs)
        fr = sum(int(r["releases_free"]) for r in rs)
        ms = sum(float(r["mode_ms"]) for r in rs)
        print("\t".join(str(x) for x in [
            m, len(rs), "%.4f" % statistics.mean(pct),
            "%.4f" % statistics.median(pct), "%.4f" % min(pct), missed,
            with_misses, ver, fr,
            "%.2f" % (100.0 * fr / ver) if ver else "-", "%.0f" % ms]))
    by_run = {}
    for r in rows:
        by_run.setdefault((r["part"], r["dir"]), {})[r["mode"]] = r
    worse = [k for k, v in by_run.items() if "hybrid" in v and "fast" in v
             and int(v["hybrid"]["missed"]) > int(v["fast"]["missed"])]
    print("# runs where hybrid misses more undercuts than fast: %d%s" % (
        len(worse), "" if not worse else " (" + ", ".join(
            "%s %s" % k for k in sorted(worse)) + ")"))
    ref_ms = {}
    for r in rows:
        ref_ms[(r["part"], r["dir"])] = float(r["ref_ms"])
    print("# reference runs: %d, total %.0f s" % (
        len(ref_ms), sum(ref_ms.values()) / 1000.0))


def main():
    if len(sys.argv) < 3 or sys.argv[1] not in ("score", "summary"):
        sys.exit(__doc__)
    if sys.argv[1] == "score":
        cmd_score(sys.argv[2:])
    else:
        cmd_summary(sys.argv[2:])


if __name__ == "__main__":
    main()
