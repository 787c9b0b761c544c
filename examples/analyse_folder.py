"""Analyses a folder of takes of one dance with the kosei module and draws the paper's figures.

    PYTHONPATH=build/python python3 examples/analyse_folder.py \\
        ../shared/data/bandai-styles/wave-both-hands -o wave-figures
    ... --reference ../shared/data/bandai-styles/wave-both-hands/dataset-2_wave-both-hands_normal_020.bvh

A starting point for a study: every pair of takes (or every take against --reference) is analysed
with ``kosei.analyse`` (the same analysis as ``kosei-cli analyse``), and OUTDIR receives

  figure7.png  one pair (--pair, default the first): each dancer's effector speed over its own
               time, and both along the common DTW timeline (the paper's figure 7)
  figure8.png  that pair's summed speed along the timeline, every fitted Gaussian, their sum with
               the floor, and the segment boundaries (the paper's figure 8)
  corpus.png   the corpus: DTW cost and number of segments of every pair (matrices), or of every
               take against the reference (bars)
  corpus.csv   one row per analysis: take_a, take_b, dtw_cost, segments, boundaries_s (the
               boundaries in take_a's seconds, ';' between them)

Every file is written to a temporary file in OUTDIR and renamed. Takes are the folder's .bvh,
.glb and .gltf files, in name order; at least two are needed. Exit code 0, or 1 with a message
(a take that does not load, an analysis that fails: kosei's own ``FILE:LINE: message``).
Draws with matplotlib's Agg backend (no display needed) unless MPLBACKEND names another.
"""
import argparse
import csv
import io
import itertools
import os
import sys
import tempfile

import matplotlib

matplotlib.use(os.environ.get("MPLBACKEND") or "Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import kosei  # noqa: E402

TAKE_EXTENSIONS = (".bvh", ".glb", ".gltf")
COLOURS = ("#e07b1f", "#1f8fc0", "#8a5cc7", "#4c9a2a")


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("folder", help="the takes: its .bvh, .glb and .gltf files")
    p.add_argument("-o", "--outdir", required=True, help="where the PNGs and corpus.csv go")
    p.add_argument("--reference", help="analyse every take against this one instead of pairs")
    p.add_argument("--pair", nargs=2, metavar=("A", "B"),
                   help="the two take file names for figures 7 and 8 (default: the first pair)")
    p.add_argument("--effector", default="left_hand",
                   help="whose speed is segmented, as kosei-cli --effector (default left_hand)")
    p.add_argument("--segments", type=int, default=0, help="segments, 0 automatic (default)")
    p.add_argument("--mirror", action="store_true",
                   help="mirror the second take of every analysis (partner dances)")
    return p.parse_args(argv)


def find_takes(folder):
    """The take files of `folder`, sorted by name; raises ValueError when fewer than two."""
    names = sorted(n for n in os.listdir(folder) if n.lower().endswith(TAKE_EXTENSIONS))
    if len(names) < 2:
        raise ValueError("%s: needs at least two takes (.bvh, .glb, .gltf), found %d"
                         % (folder, len(names)))
    return [os.path.join(folder, n) for n in names]


def short_labels(paths):
    """File stems without the prefix they all share (cut after a '_', '-' or ' ', so that
    'walk_normal_001' and 'walk_feminine_001' become 'normal_001' and 'feminine_001')."""
    stems = [os.path.splitext(os.path.basename(p))[0] for p in paths]
    prefix = os.path.commonprefix(stems)
    cut = max(prefix.rfind(c) for c in "_- ") + 1
    labels = [s[cut:] for s in stems]
    return labels if all(labels) and len(set(labels)) == len(labels) else stems


def design(takes, reference):
    """The analyses to run, as (i, j) index pairs into `takes`: i is the reference (performer 0)."""
    if reference is None:
        return list(itertools.combinations(range(len(takes)), 2))
    r = takes.index(reference)
    return [(r, j) for j in range(len(takes)) if j != r]


def summary_row(analysis, take_a, take_b):
    """One corpus.csv row of a pair's analysis."""
    times = np.asarray(analysis.stop_frames[0]) / analysis.fps
    return {"take_a": os.path.basename(take_a), "take_b": os.path.basename(take_b),
            "dtw_cost": analysis.dtw_costs[1], "segments": analysis.segment_count,
            "boundaries_s": ";".join("%.3f" % t for t in times)}


def save_atomically(outdir, name, write):
    """Calls write(file object) on a temporary file in `outdir`, then renames it to `name`."""
    fd, tmp = tempfile.mkstemp(prefix="." + name + ".", dir=outdir)
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 -> what open() would have given
        with os.fdopen(fd, "wb") as f:
            write(f)
        os.replace(tmp, os.path.join(outdir, name))
    except BaseException:
        os.unlink(tmp)
        raise


def save_figure(fig, outdir, name):
    save_atomically(outdir, name, lambda f: fig.savefig(f, format="png", dpi=110))
    plt.close(fig)


def save_csv(rows, outdir, name):
    text = io.StringIO()
    w = csv.DictWriter(text, fieldnames=list(rows[0]), lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    save_atomically(outdir, name, lambda f: f.write(text.getvalue().encode("utf-8")))


def draw_boundaries(ax, positions, label="segment boundary"):
    for n, x in enumerate(positions):
        ax.axvline(x, color="0.35", lw=0.8, ls="--", label=label if n == 0 else None)


def figure7(analysis, labels, effector):
    """Each dancer's speed over its own seconds (with its stop frames), then both along the
    common timeline."""
    k_count = len(labels)
    fig, axes = plt.subplots(k_count + 1, 1, figsize=(9, 2.2 * (k_count + 1)),
                             constrained_layout=True)
    speeds, timeline = analysis.performer_speeds, analysis.timeline
    for k, ax in enumerate(axes[:k_count]):
        t = np.arange(len(speeds[k])) / analysis.fps
        ax.plot(t, speeds[k], color=COLOURS[k % len(COLOURS)], lw=1.2)
        draw_boundaries(ax, np.asarray(analysis.stop_frames[k]) / analysis.fps, "stop frame")
        ax.set_title("(%s) %s: %s speed" % ("abcd"[k % 4], labels[k], effector.replace("_", " ")),
                     loc="left", fontsize=10)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("normalised speed")
        ax.set_xlim(0, t[-1])
        ax.legend(loc="upper right", fontsize=8)
    ax = axes[k_count]
    steps = np.arange(len(timeline))
    for k in range(k_count):
        ax.plot(steps, speeds[k][timeline[:, k]], color=COLOURS[k % len(COLOURS)], lw=1.2,
                label=labels[k])
    draw_boundaries(ax, analysis.boundaries)
    ax.set_title("(%s) aligned by DTW" % "abcde"[k_count % 5], loc="left", fontsize=10)
    ax.set_xlabel("timeline step (DTW path)")
    ax.set_ylabel("normalised speed")
    ax.set_xlim(0, steps[-1])
    ax.legend(loc="upper right", fontsize=8)
    fig.suptitle("Figure 7: speeds before and after alignment")
    return fig


def figure8(analysis, labels):
    """The summed speed along the timeline, every Gaussian, their sum with the floor b and the
    boundaries."""
    curve = np.asarray(analysis.speed_curve)
    t = np.arange(len(curve), dtype=float)
    g = analysis.gaussians
    bumps = [a * np.exp(-(t - c) ** 2 / (2.0 * s * s))
             for c, s, a in zip(g["centre"], g["sigma"], g["amplitude"])]
    fig, ax = plt.subplots(figsize=(9, 4), constrained_layout=True)
    ax.plot(t, curve, color="0.55", lw=2.0, label="summed speed")
    for n, bump in enumerate(bumps):
        ax.plot(t, bump, color="#1f8fc0", lw=0.8,
                label="each Gaussian (%d)" % len(bumps) if n == 0 else None)
    fitted = analysis.background_level + np.sum(bumps, axis=0) if bumps else np.full_like(t, 0)
    ax.plot(t, fitted, color="#c0392b", lw=1.6, label="sum of Gaussians + floor")
    ax.axhline(analysis.background_level, color="#c0392b", lw=0.8, ls=":", label="floor b")
    draw_boundaries(ax, analysis.boundaries)
    ax.set_xlim(0, t[-1])
    ax.set_ylim(bottom=0)
    ax.set_xlabel("timeline step (DTW path)")
    ax.set_ylabel("summed normalised speed")
    ax.set_title("Figure 8: %s and %s, %d segments" % (labels[0], labels[1],
                                                       analysis.segment_count))
    ax.legend(loc="upper right", fontsize=8)
    return fig


def corpus_figure(rows, labels, pairs, against_reference):
    """DTW cost and segment count of every analysis: matrices for every pair, bars for every take
    against the reference."""
    cost = [r["dtw_cost"] for r in rows]
    segments = [r["segments"] for r in rows]
    if against_reference:
        others = [labels[j] for _, j in pairs]
        fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
        a.bar(others, cost, color="#1f8fc0")
        a.set_ylabel("DTW cost")
        b.bar(others, segments, color="#e07b1f")
        b.set_ylabel("segments")
        for ax in (a, b):
            ax.tick_params(axis="x", labelrotation=60, labelsize=8)
        fig.suptitle("Every take against %s" % labels[pairs[0][0]])
        return fig
    n = len(labels)
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.4), constrained_layout=True)
    for ax, values, title, fmt in ((axes[0], cost, "DTW cost", "%.2g"),
                                   (axes[1], segments, "segments", "%d")):
        m = np.full((n, n), np.nan)
        for (i, j), v in zip(pairs, values):
            m[i, j] = m[j, i] = v
        im = ax.imshow(m, cmap="viridis")
        fig.colorbar(im, ax=ax, shrink=0.8)
        if n <= 16:  # the values too, dark on the colour map's bright end
            for (i, j), v in zip(pairs, values):
                colour = "k" if im.norm(v) > 0.6 else "w"
                for y, x in ((i, j), (j, i)):
                    ax.text(x, y, fmt % v, ha="center", va="center", fontsize=6, color=colour)
        ax.set_xticks(range(n), labels, rotation=60, fontsize=7)
        ax.set_yticks(range(n), labels, fontsize=7)
        ax.set_title(title + " of every pair")
    fig.suptitle("Corpus: %d takes, %d analyses" % (n, len(pairs)))
    return fig


def main(argv):
    args = parse_args(argv)
    try:
        takes = find_takes(args.folder)
        if args.reference is not None:
            ref = os.path.join(args.folder, os.path.basename(args.reference))
            if os.path.realpath(ref) != os.path.realpath(args.reference) or ref not in takes:
                raise ValueError("%s: the reference must be one of the takes in %s"
                                 % (args.reference, args.folder))
            args.reference = ref
        pairs = design(takes, args.reference)
        labels = short_labels(takes)
        shown = pairs[0]
        if args.pair:
            wanted = [os.path.join(args.folder, os.path.basename(p)) for p in args.pair]
            if not all(w in takes for w in wanted):
                raise ValueError("--pair: both takes must be in %s" % args.folder)
            shown = (takes.index(wanted[0]), takes.index(wanted[1]))
        motions = [kosei.load(p) for p in takes]
        os.makedirs(args.outdir, exist_ok=True)
        rows, drawn = [], None
        options = dict(effector=args.effector, segments=args.segments,
                       mirror=[1] if args.mirror else [])
        for i, j in pairs:
            a = kosei.analyse([motions[i], motions[j]], names=[takes[i], takes[j]], **options)
            rows.append(summary_row(a, takes[i], takes[j]))
            if (i, j) == shown:
                drawn = a
        if drawn is None:  # --pair named a pair outside the design
            drawn = kosei.analyse([motions[shown[0]], motions[shown[1]]],
                                  names=[takes[shown[0]], takes[shown[1]]], **options)
    except (OSError, ValueError) as e:  # kosei.Error is a ValueError
        print("analyse_folder: %s" % e, file=sys.stderr)
        return 1
    pair_labels = [labels[shown[0]], labels[shown[1]]]
    save_figure(figure7(drawn, pair_labels, args.effector), args.outdir, "figure7.png")
    save_figure(figure8(drawn, pair_labels), args.outdir, "figure8.png")
    save_figure(corpus_figure(rows, labels, pairs, args.reference is not None), args.outdir, "corpus.png")
    save_csv(rows, args.outdir, "corpus.csv")
    print("analyse_folder: %d takes, %d analyses; figures of %s and %s in %s"
          % (len(takes), len(rows), pair_labels[0], pair_labels[1], args.outdir))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
