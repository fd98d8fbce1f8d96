"""How far a twin is from real KITTI: sensor, scene and BEV statistics of real scans and of the twin's
simulated scans at the same poses (issue 13, the realism measurement).

    from kitti_lang.eval.realism import realism_summary
    r = realism_summary(real_seq, twin_seq, frames=range(101))      # KittiSequence objects
    r["distances"]["single_scan_road_iou"], r["targets"]             # one number per measure, 0 = identical
    realism_summary(real_seq, twin_seq, fast=True)                    # a few seconds: a calibration loop

Every measure compares the two sides at the same frames and poses (both use ground-truth poses; the twin's
``poses/00.txt`` is a byte copy of KITTI's) and gives one **distance** (>= 0, 0 when the two sides agree;
``realism_summary(real, real)`` gives 0 everywhere) between the two distributions, not only their means:

per scan (every frame of ``frames`` present on both sides)
    ``points_per_scan``    returns per scan: W1 between the per-frame counts, relative to the real median
    ``range``              range of every return: W1 (m) between the pooled distributions (KS and the L1
                           of 1 m histograms as well)
    ``rings``              returns per laser ring: from the point order where a scan is stored ring by ring
                           as KITTI's are (exact), else from the 64 clusters of elevation of a scan cast from
                           one origin (a simulator; exact), else the nearest of the 64 HDL-64E laser
                           elevations measured on real KITTI 00: L1 between the two mean ring profiles (shares)
    ``near_3m``            share of returns closer than 3 m per scan: W1 between the per-frame shares
    ``reflectance``        reflectance of every return: W1 (KS, L1 of 0.02 histograms)
    ``class_points``       per-class point shares (SemanticKITTI ids) on the labelled frames: L1
per BEV (the 9-channel BEV of :mod:`kitti_lang.bev`, default grid)
    ``map_bev_*``          one database per side from the labelled frames; the BEV at each labelled frame's
                           pose and at perturbed headings: per-channel IoU (distance 1 - IoU) and the L1
                           between class-share vectors (share of all cells per channel, unlabelled included)
    ``single_scan_*``      the same on a database built from that one scan on each side, at its pose: the
                           issue's targets are road IoU >= 0.6 and class-share L1 <= 0.15 (averaged)
    ``occupancy_*``        geometry-only databases (no labels) from all ``frames``: the occupancy BEV
                           [free, occupied] at every frame: IoU per channel, L1 of (free, occupied,
                           unobserved) shares

Pure numpy/scipy on top of :mod:`kitti_lang.mapdb` and :mod:`kitti_lang.bev`; nothing here reads the road
graph or a network. The twin of a test sequence is compared on its sensor and scene statistics only: this
module selects nothing.
"""

from __future__ import annotations

import math
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from collections.abc import Callable, Sequence

import numpy as np

from kitti_lang.bev.spec import BevSpec
from kitti_lang.data.labels import BEV_CHANNELS, CHANNEL_INDEX
from kitti_lang.errors import ConfigError, KittiLangError

Progress = Callable[[int, int, str], None]

#: elevation (deg) of each of the 64 lasers of KITTI's HDL-64E, top first, measured on the real scans of 00
#: (drive00 frames 0, 5, .., 100): a KITTI scan stores its points ring by ring, each ring counter-clockwise
#: from azimuth 0, so the scan order gives every point's ring (:func:`rings_from_order`); the value is the
#: median over the 21 scans of each ring's median elevation (spread between scans <= 0.11 deg).
#: The spec sheet's nominal +2.0 .. -24.8 deg differs by up to 0.9 deg.
HDL64_ELEVATIONS = np.array([
    2.71, 2.36, 2.11, 1.68, 1.39, 1.00, 0.73, 0.34, 0.01, -0.40, -0.70, -1.02, -1.40, -1.75, -2.08, -2.44,
    -2.75, -3.12, -3.38, -3.76, -4.06, -4.41, -4.75, -5.07, -5.50, -5.81, -6.13, -6.41, -6.77, -7.15, -7.37,
    -7.75, -8.35, -8.87, -9.32, -9.70, -10.17, -10.78, -11.27, -11.69, -12.14, -12.56, -13.09, -13.61, -14.17,
    -14.61, -15.11, -15.47, -16.10, -16.62, -17.18, -17.63, -18.14, -18.57, -18.99, -19.55, -20.06, -20.70,
    -21.17, -21.60, -22.04, -22.68, -23.15, -23.68])
NEAR_M = 3.0
HEADINGS_DEG = (0.0, -30.0, 30.0, -60.0, 60.0)
#: the issue's targets (single-scan BEV, averaged over the labelled frames)
TARGETS = {"single_scan_road_iou": ("iou", ">=", 0.6), "single_scan_class_l1": ("l1", "<=", 0.15)}

# fine histograms (W1 and KS are computed from their CDFs) and the report's coarser ones (L1)
_RANGE_FINE = 0.05
_RANGE_MAX = 130.0
_REFL_FINE = 0.002
_RANGE_COARSE = 20  # fine bins per coarse bin: 1 m
_REFL_COARSE = 10  # 0.02


# ---------------------------------------------------------------------------------------------------------
# distances
def w1_samples(a: np.ndarray, b: np.ndarray) -> float:
    """Wasserstein-1 distance between two 1-D samples (scipy's, NaN when a side is empty)."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    if len(a) == 0 or len(b) == 0:
        return float("nan")
    from scipy.stats import wasserstein_distance

    return float(wasserstein_distance(a, b))


def ks_samples(a: np.ndarray, b: np.ndarray) -> float:
    """Kolmogorov-Smirnov statistic (largest CDF gap) between two 1-D samples."""
    a, b = np.sort(np.asarray(a, np.float64)), np.sort(np.asarray(b, np.float64))
    if len(a) == 0 or len(b) == 0:
        return float("nan")
    x = np.r_[a, b]
    return float(np.max(np.abs(np.searchsorted(a, x, "right") / len(a) - np.searchsorted(b, x, "right") / len(b))))


def hist_distances(h_real: np.ndarray, h_twin: np.ndarray, bin_width: float, coarse: int) -> dict:
    """W1 (in the histogram's unit), KS and the L1 between coarse (``coarse`` fine bins each) shares of two
    fine count histograms on the same bins."""
    p, q = _shares(h_real), _shares(h_twin)
    if p is None or q is None:
        return {"w1": float("nan"), "ks": float("nan"), "l1": float("nan")}
    F, G = np.cumsum(p), np.cumsum(q)
    n = len(p) // coarse * coarse
    pc = np.add.reduceat(p[:n], np.arange(0, n, coarse)) if n else p
    qc = np.add.reduceat(q[:n], np.arange(0, n, coarse)) if n else q
    tail = float(abs(p[n:].sum() - q[n:].sum()))
    return {"w1": float(np.abs(F - G).sum() * bin_width), "ks": float(np.abs(F - G).max()),
            "l1": float(np.abs(pc - qc).sum() + tail)}


def _shares(counts) -> np.ndarray | None:
    c = np.asarray(counts, np.float64)
    s = c.sum()
    return c / s if s > 0 else None


def share_l1(a: np.ndarray, b: np.ndarray) -> float:
    """L1 distance between two count (or share) vectors after normalising each to sum 1 (0..2)."""
    p, q = _shares(a), _shares(b)
    if p is None or q is None:
        return float("nan")
    return float(np.abs(p - q).sum())


def iou(a: np.ndarray, b: np.ndarray) -> float:
    """Intersection over union of two boolean masks (NaN when both are empty)."""
    a, b = np.asarray(a, bool), np.asarray(b, bool)
    u = np.count_nonzero(a | b)
    return float(np.count_nonzero(a & b) / u) if u else float("nan")


def channel_ious(real_img: np.ndarray, twin_img: np.ndarray, n: int = len(BEV_CHANNELS)) -> np.ndarray:
    """(n,) IoU of every channel of two (H, W) channel images (NaN where the channel is in neither)."""
    return np.array([iou(real_img == c, twin_img == c) for c in range(n)])


def class_shares(img: np.ndarray, n: int = len(BEV_CHANNELS)) -> np.ndarray:
    """(n,) share of all cells of an (H, W) channel image per channel (sums to 1)."""
    return np.bincount(np.asarray(img).ravel(), minlength=n)[:n] / np.asarray(img).size


# ---------------------------------------------------------------------------------------------------------
# per scan
def ring_of(points: np.ndarray, elevations: np.ndarray = HDL64_ELEVATIONS) -> np.ndarray:
    """Laser ring (0 = top) of each point, from its elevation angle seen from the sensor origin: the nearest
    of the laser elevations (points above the top or below the bottom laser go to that laser)."""
    P = np.asarray(points)
    el = np.degrees(np.arctan2(P[:, 2], np.hypot(P[:, 0], P[:, 1])))
    e = np.asarray(elevations, np.float64)
    order = np.argsort(e)  # ascending
    es = e[order]
    cut = (es[1:] + es[:-1]) / 2
    return order[np.searchsorted(cut, el)]


def rings_from_order(points: np.ndarray, min_ring: int | None = None) -> np.ndarray | None:
    """Ring of each point of a scan stored as KITTI stores them (ring by ring, each counter-clockwise from
    azimuth 0): a new ring starts where the azimuth crosses 0 upwards, at least ``min_ring`` points (default:
    a fifth of an average ring) after the last start. None when that does not give 64 rings.

    A crossing counts first only from just below 0 (the last return of a ring lies within 0.5 rad of it: stray
    returns of a real ring cross 0 elsewhere); where that does not give 64 rings (a simulated ring with no
    return just right of azimuth 0, a top laser looking down an open street), from anywhere below 0."""
    P = np.asarray(points)
    if min_ring is None:
        min_ring = max(50, len(P) // (5 * len(HDL64_ELEVATIONS)))
    az = np.arctan2(P[:, 1], P[:, 0])
    up = (az[:-1] < 0) & (az[1:] >= 0)
    for cross in (up & (az[:-1] > -0.5), up):
        starts, last = [], 0
        for c in (np.flatnonzero(cross) + 1).tolist():
            if c - last >= min_ring:  # no sliver of a ring at the start
                starts.append(c)
                last = c
        if len(starts) > len(HDL64_ELEVATIONS) - 1 and len(P) - starts[-1] < min_ring:
            starts.pop()  # a sliver at the end (a ring the scan only began)
        if len(starts) == len(HDL64_ELEVATIONS) - 1:
            ring = np.zeros(len(P), np.int64)
            ring[starts] = 1
            return np.cumsum(ring)
    return None


def rings_from_elevation_clusters(points: np.ndarray, gap_deg: float = 0.08) -> np.ndarray | None:
    """Ring of each point of a scan cast from one origin (a simulated LiDAR): every laser's returns share one
    elevation, so the sorted elevations fall into clusters separated by more than ``gap_deg``; with 64 of them,
    the ring is the cluster's rank from the top. None otherwise (a real scan: its lasers sit off the origin)."""
    P = np.asarray(points)
    el = np.degrees(np.arctan2(P[:, 2], np.hypot(P[:, 0], P[:, 1])))
    order = np.argsort(-el, kind="stable")
    cut = np.flatnonzero(-np.diff(el[order]) > gap_deg)
    if len(cut) != len(HDL64_ELEVATIONS) - 1:
        return None
    ring = np.empty(len(P), np.int64)
    ring[order] = np.repeat(np.arange(len(cut) + 1), np.diff(np.r_[0, cut + 1, len(P)]))
    return ring


@dataclass
class ScanSide:
    """Accumulated per-scan statistics of one side (real or twin)."""

    frames: list[int] = field(default_factory=list)
    n_points: list[int] = field(default_factory=list)
    near_share: list[float] = field(default_factory=list)
    rings: list[np.ndarray] = field(default_factory=list)
    range_hist: np.ndarray = field(default_factory=lambda: np.zeros(int(_RANGE_MAX / _RANGE_FINE) + 1, np.int64))
    refl_hist: np.ndarray = field(default_factory=lambda: np.zeros(int(1.0 / _REFL_FINE) + 1, np.int64))
    class_counts: dict[int, int] = field(default_factory=dict)
    labelled_frames: list[int] = field(default_factory=list)
    ring_methods: dict[str, int] = field(default_factory=dict)  # scans per ring method (order, clusters, table)

    def add(self, frame: int, scan: np.ndarray, sem: np.ndarray | None = None) -> None:
        P = np.asarray(scan)
        r = np.sqrt((P[:, :3].astype(np.float64) ** 2).sum(1))
        self.frames.append(int(frame))
        self.n_points.append(len(P))
        self.near_share.append(float(np.mean(r < NEAR_M)) if len(P) else float("nan"))
        ring, how = rings_from_order(P), "order"
        if ring is None:
            ring, how = rings_from_elevation_clusters(P), "clusters"
        if ring is None:
            ring, how = ring_of(P), "table"
        self.ring_methods[how] = self.ring_methods.get(how, 0) + 1
        self.rings.append(np.bincount(ring, minlength=len(HDL64_ELEVATIONS)))
        self.range_hist += np.bincount(np.minimum((r / _RANGE_FINE).astype(np.int64), len(self.range_hist) - 1),
                                       minlength=len(self.range_hist))
        refl = np.clip(P[:, 3].astype(np.float64), 0.0, 1.0)
        self.refl_hist += np.bincount((refl / _REFL_FINE).astype(np.int64), minlength=len(self.refl_hist))
        if sem is not None:
            self.labelled_frames.append(int(frame))
            u, c = np.unique(np.asarray(sem), return_counts=True)
            for k, v in zip(u.tolist(), c.tolist()):
                self.class_counts[k] = self.class_counts.get(k, 0) + v


@dataclass
class Measure:
    """One row of the report: a statistic on each side and the distance between their distributions."""

    name: str
    group: str  # scan, map_bev, single_scan, occupancy
    statistic: str  # what real / twin hold
    real: float
    twin: float
    distance: float
    distance_kind: str
    summary: str
    extra: dict = field(default_factory=dict)

    def as_dict(self) -> dict:
        return {"measure": self.name, "group": self.group, "statistic": self.statistic, "real": _r(self.real),
                "twin": _r(self.twin), "distance": _r(self.distance), "distance_kind": self.distance_kind,
                "summary": self.summary, **{k: _r(v) for k, v in self.extra.items()}}


def _r(v, nd: int = 4):
    if isinstance(v, (float, np.floating)):
        return None if not np.isfinite(v) else round(float(v), nd)
    return v


def scan_measures(real: ScanSide, twin: ScanSide) -> list[Measure]:
    """The per-scan measures of two accumulated sides (same frames)."""
    out = []
    nr, nt = np.array(real.n_points, float), np.array(twin.n_points, float)
    med = float(np.median(nr)) if len(nr) else float("nan")
    d = w1_samples(nr, nt) / med if med else float("nan")
    out.append(Measure("points_per_scan", "scan", "median returns per scan", med, float(np.median(nt)) if len(nt) else
                       float("nan"), d, "W1 of per-scan counts / real median",
                       f"returns per scan: real median {med:,.0f}, twin {np.median(nt):,.0f} "
                       f"({len(nr)} frames); W1 {d:.1%} of the real median", {"ks": ks_samples(nr, nt)}))
    rh = hist_distances(real.range_hist, twin.range_hist, _RANGE_FINE, _RANGE_COARSE)
    mr, mt = _hist_median(real.range_hist, _RANGE_FINE), _hist_median(twin.range_hist, _RANGE_FINE)
    out.append(Measure("range", "scan", "median range (m)", mr, mt, rh["w1"], "W1 (m) of pooled ranges",
                       f"range of returns: median real {mr:.1f} m, twin {mt:.1f} m; W1 {rh['w1']:.2f} m, "
                       f"KS {rh['ks']:.3f}, 1 m histogram L1 {rh['l1']:.3f}", {"ks": rh["ks"], "hist_l1": rh["l1"]}))
    pr, pt = np.mean(real.rings, 0), np.mean(twin.rings, 0)
    d = share_l1(pr, pt)
    worst = int(np.argmax(np.abs(pr / max(pr.sum(), 1) - pt / max(pt.sum(), 1))))
    names = {"order": "point order", "clusters": "elevation clusters", "table": "elevation table"}
    how = "; ".join(f"{side}: " + ", ".join(f"{k} by {names[m]}" for m, k in sorted(sd.ring_methods.items()))
                    for side, sd in (("real", real), ("twin", twin)))
    out.append(Measure("rings", "scan", "rings with >= 1 % of the returns", float(np.sum(pr > 0.01 * pr.sum())),
                       float(np.sum(pt > 0.01 * pt.sum())), d, "L1 of mean returns-per-ring shares",
                       f"returns per ring ({how}): L1 {d:.3f} between the ring profiles; largest gap at "
                       f"ring {worst} ({HDL64_ELEVATIONS[worst]:+.1f} deg): real {pr[worst]:,.0f}, twin {pt[worst]:,.0f} "
                       "returns a scan", {"ks": ks_samples(np.repeat(np.arange(64), np.round(pr).astype(int)),
                                                           np.repeat(np.arange(64), np.round(pt).astype(int)))}))
    sr, st = np.array(real.near_share), np.array(twin.near_share)
    d = w1_samples(sr, st)
    out.append(Measure("near_3m", "scan", f"mean share of returns < {NEAR_M:g} m", float(np.mean(sr)), float(np.mean(st)),
                       d, "W1 of per-scan shares", f"returns closer than {NEAR_M:g} m: real {np.mean(sr):.2%}, twin "
                       f"{np.mean(st):.2%} of a scan; W1 {d:.4f}", {"ks": ks_samples(sr, st)}))
    fh = hist_distances(real.refl_hist, twin.refl_hist, _REFL_FINE, _REFL_COARSE)
    mr, mt = _hist_mean(real.refl_hist, _REFL_FINE), _hist_mean(twin.refl_hist, _REFL_FINE)
    out.append(Measure("reflectance", "scan", "mean reflectance", mr, mt, fh["w1"], "W1 of pooled reflectance",
                       f"reflectance: mean real {mr:.3f}, twin {mt:.3f}; W1 {fh['w1']:.3f}, KS {fh['ks']:.3f}, "
                       f"histogram L1 {fh['l1']:.3f}", {"ks": fh["ks"], "hist_l1": fh["l1"]}))
    if real.labelled_frames and twin.labelled_frames:
        ids = sorted(set(real.class_counts) | set(twin.class_counts))
        cr = np.array([real.class_counts.get(i, 0) for i in ids], float)
        ct = np.array([twin.class_counts.get(i, 0) for i in ids], float)
        d = share_l1(cr, ct)
        from kitti_lang.data.labels import class_name

        diff = cr / cr.sum() - ct / ct.sum()
        top = [ids[i] for i in np.argsort(-np.abs(diff))[:3]]
        out.append(Measure("class_points", "scan", "classes with >= 1 % of the points", float(np.sum(cr > 0.01 * cr.sum())),
                           float(np.sum(ct > 0.01 * ct.sum())), d, "L1 of per-class point shares",
                           f"per-class point shares (frames {_frames_txt(real.labelled_frames)}): L1 {d:.3f}; largest gaps "
                           + ", ".join(f"{class_name(i)} {cr[ids.index(i)] / cr.sum():.1%} vs {ct[ids.index(i)] / ct.sum():.1%}"
                                       for i in top),
                           {"shares_real": {class_name(i): round(float(v), 4) for i, v in zip(ids, cr / cr.sum()) if v},
                            "shares_twin": {class_name(i): round(float(v), 4) for i, v in zip(ids, ct / ct.sum()) if v}}))
    return out


def _hist_median(h: np.ndarray, w: float) -> float:
    c = np.cumsum(h)
    return float((np.searchsorted(c, c[-1] / 2) + 0.5) * w) if c[-1] else float("nan")


def _hist_mean(h: np.ndarray, w: float) -> float:
    return float(((np.arange(len(h)) + 0.5) * w * h).sum() / h.sum()) if h.sum() else float("nan")


def _frames_txt(frames: Sequence[int]) -> str:
    f = sorted(int(v) for v in frames)
    if len(f) > 2 and f == list(range(f[0], f[-1] + 1)):
        return f"{f[0]}-{f[-1]}"
    if len(f) > 2 and len(set(np.diff(f))) == 1:
        return f"{f[0]}-{f[-1]} every {f[1] - f[0]}"
    return ", ".join(map(str, f))


# ---------------------------------------------------------------------------------------------------------
# per BEV
@dataclass
class BevPair:
    """The real and twin BEV (channel images, or occupancy stacks) of one view."""

    frame: int
    heading_deg: float
    real: np.ndarray
    twin: np.ndarray


def semantic_measures(pairs: list[BevPair], group: str, what: str) -> list[Measure]:
    """Per-channel IoU and class-share L1 over the views of ``pairs`` (means; per-view values in ``extra``)."""
    if not pairs:
        return []
    ious = np.array([channel_ious(p.real, p.twin) for p in pairs])  # (V, 9)
    l1 = np.array([float(np.abs(class_shares(p.real) - class_shares(p.twin)).sum()) for p in pairs])
    sr = np.mean([class_shares(p.real) for p in pairs], 0)
    stw = np.mean([class_shares(p.twin) for p in pairs], 0)
    views = f"{len(pairs)} views ({what})"
    out = []
    road = ious[:, CHANNEL_INDEX["road"]]
    out.append(Measure(f"{group}_road_iou", group, "road share of cells", float(sr[CHANNEL_INDEX["road"]]),
                       float(stw[CHANNEL_INDEX["road"]]), 1 - float(np.nanmean(road)), "1 - mean road IoU",
                       f"road IoU twin vs real {np.nanmean(road):.3f} (min {np.nanmin(road):.3f}, max "
                       f"{np.nanmax(road):.3f}) over {views}",
                       {"iou": float(np.nanmean(road)), "per_view": [_r(v, 3) for v in road]}))
    u = CHANNEL_INDEX["unlabelled"]
    out.append(Measure(f"{group}_class_l1", group, "labelled share of cells", 1 - float(sr[u]), 1 - float(stw[u]),
                       float(np.mean(l1)), "mean L1 of class-share vectors",
                       f"class-share L1 {np.mean(l1):.3f} (max {np.max(l1):.3f}) over {views}; shares real / twin: "
                       + ", ".join(f"{BEV_CHANNELS[c]} {sr[c]:.0%}/{stw[c]:.0%}" for c in np.argsort(-np.abs(sr - stw))[:4]),
                       {"l1": float(np.mean(l1)), "per_view": [_r(v, 3) for v in l1],
                        "shares_real": {BEV_CHANNELS[c]: _r(float(sr[c])) for c in range(len(sr))},
                        "shares_twin": {BEV_CHANNELS[c]: _r(float(stw[c])) for c in range(len(stw))}}))
    for c, name in enumerate(BEV_CHANNELS):
        if name in ("road",):
            continue
        col = ious[:, c]
        if np.all(np.isnan(col)):
            continue
        m = float(np.nanmean(col))
        out.append(Measure(f"{group}_iou_{name}", group, f"{name} share of cells", float(sr[c]), float(stw[c]), 1 - m,
                           "1 - mean IoU", f"{name} IoU {m:.3f} over {views}; cells real {sr[c]:.1%}, twin {stw[c]:.1%}",
                           {"iou": m}))
    return out


def occupancy_measures(pairs: list[BevPair]) -> list[Measure]:
    """IoU of free and of occupied cells, and the L1 of (free, occupied, unobserved) shares, over the views."""
    if not pairs:
        return []

    def shares(o):
        f, oc = o[0].mean(), o[1].mean()
        return np.array([f, oc, 1 - f - oc])

    out = []
    l1 = np.array([float(np.abs(shares(p.real) - shares(p.twin)).sum()) for p in pairs])
    sr, stw = np.mean([shares(p.real) for p in pairs], 0), np.mean([shares(p.twin) for p in pairs], 0)
    frames = [p.frame for p in pairs]
    for c, name in enumerate(("free", "occupied")):
        v = np.array([iou(p.real[c], p.twin[c]) for p in pairs])
        m = float(np.nanmean(v))
        out.append(Measure(f"occupancy_iou_{name}", "occupancy", f"{name} share of cells", float(sr[c]), float(stw[c]),
                           1 - m, "1 - mean IoU", f"occupancy BEV, {name} cells: IoU {m:.3f} (min {np.nanmin(v):.3f}) at "
                           f"{len(pairs)} frames ({_frames_txt(frames)}); cells real {sr[c]:.1%}, twin {stw[c]:.1%}",
                           {"iou": m, "per_view": [_r(x, 3) for x in v]}))
    out.append(Measure("occupancy_share_l1", "occupancy", "unobserved share of cells", float(sr[2]), float(stw[2]),
                       float(np.mean(l1)), "mean L1 of (free, occupied, unobserved) shares",
                       f"occupancy shares free/occupied/unobserved real {sr[0]:.0%}/{sr[1]:.0%}/{sr[2]:.0%}, twin "
                       f"{stw[0]:.0%}/{stw[1]:.0%}/{stw[2]:.0%}; L1 {np.mean(l1):.3f}", {"per_view": [_r(x, 3) for x in l1]}))
    return out


# ---------------------------------------------------------------------------------------------------------
# the whole comparison
def _common_frames(real_seq, twin_seq, frames) -> np.ndarray:
    have = np.intersect1d(real_seq.frames, twin_seq.frames)
    if frames is None:
        return have
    sel = np.unique(np.asarray(list(frames), np.int64))
    missing = np.setdiff1d(sel, have)
    if len(missing):
        side = "real" if not np.isin(missing[0], real_seq.frames) else "twin"
        root = real_seq.root if side == "real" else twin_seq.root
        raise KittiLangError(f"frame {int(missing[0])} has no {side} scan under {root} (realism compares frames that "
                             "both sides have)")
    return sel


def _labelled(seq, frames) -> list[int]:
    return [int(f) for f in frames if seq.has_labels(int(f))]


def realism_summary(real_seq, twin_seq, frames: Sequence[int] | None = None, *, fast: bool = False,
                    labelled: Sequence[int] | None = None, headings_deg: Sequence[float] = HEADINGS_DEG,
                    spec: BevSpec | None = None, occupancy: bool | None = None, db_root: str | Path | None = None,
                    keep_bevs: bool = False, progress: Progress | None = None) -> dict:
    """Every realism measure of ``twin_seq`` against ``real_seq`` (two :class:`~kitti_lang.data.kitti.KittiSequence`).

    ``frames``: the frames of the per-scan statistics and of the occupancy BEVs (default: every frame both
    sides have); ``labelled``: the frames of the semantic measures (default: those of ``frames`` labelled on
    both sides). ``fast``: per-scan statistics on every 10th of ``frames``, no occupancy databases (a few
    seconds). ``db_root``: where the map databases go (default: a temporary folder, removed afterwards).

    Returns ``{"frames", "measures" (list of row dicts), "distances" {name: distance}, "targets", "seconds"}``
    and, with ``keep_bevs``, ``"bevs"`` (the :class:`BevPair` lists, for figures)."""
    t0 = time.perf_counter()
    spec = spec or BevSpec()
    sel = _common_frames(real_seq, twin_seq, frames)
    if len(sel) == 0:
        raise KittiLangError(f"no frame has a scan both under {real_seq.root} and {twin_seq.root}")
    scan_frames = sel[::10] if fast else sel
    lab = ([int(f) for f in labelled] if labelled is not None else
           [f for f in _labelled(real_seq, sel) if twin_seq.has_labels(f)])
    for f in lab:
        for s, side in ((real_seq, "real"), (twin_seq, "twin")):
            if not s.has_labels(f):
                raise KittiLangError(f"frame {f} has no {side} labels ({s.label_path(f)}); the semantic measures need them")
    do_occ = (not fast) if occupancy is None else occupancy

    # ---- per scan
    real_side, twin_side = ScanSide(), ScanSide()
    what = f"realism: per-scan statistics of {len(scan_frames)} frames"
    for k, f in enumerate(scan_frames.tolist()):
        for seq, side in ((real_seq, real_side), (twin_seq, twin_side)):
            pts = seq.scan(f)
            sem = seq.labels(f, len(pts))[0] if f in lab else None
            side.add(f, pts, sem)
        if progress:
            progress(k + 1, len(scan_frames), what)
    for f in lab:  # labelled frames outside the per-scan subset still give their class shares
        if f not in scan_frames:
            for seq, side in ((real_seq, real_side), (twin_seq, twin_side)):
                side.labelled_frames.append(f)
                u, c = np.unique(seq.labels(f)[0], return_counts=True)
                for a, b in zip(u.tolist(), c.tolist()):
                    side.class_counts[a] = side.class_counts.get(a, 0) + b
    measures = scan_measures(real_side, twin_side)
    t_scan = time.perf_counter() - t0

    # ---- per BEV
    tmp = None
    if db_root is None:
        tmp = tempfile.TemporaryDirectory(prefix="kitti-lang-realism-")
        db_root = tmp.name
    try:
        bevs = _bev_pairs(real_seq, twin_seq, sel, lab, headings_deg, spec, do_occ, Path(db_root), progress)
        diagnostics = road_iou_diagnostics(real_seq, lab, bevs["single_scan"], spec, Path(db_root), twin_seq)
    finally:
        if tmp is not None:
            tmp.cleanup()
    hd = ", ".join(f"{h:+g}" for h in headings_deg)
    measures += semantic_measures(bevs["single_scan"], "single_scan", f"a database of one scan on each side, at the "
                                  f"pose of frames {_frames_txt(lab)}" if lab else "")
    measures += semantic_measures(bevs["map_bev"], "map_bev", f"one database of frames {_frames_txt(lab)} on each side, "
                                  f"at their poses, headings {hd} deg" if lab else "")
    measures += occupancy_measures(bevs["occupancy"])
    dist = {m.name: m.distance for m in measures}
    targets = {}
    for name, (kind, op, bound) in TARGETS.items():
        m = next((x for x in measures if x.name == name), None)
        if m is None:
            continue
        v = m.extra[kind]
        targets[name] = {"value": _r(v), "target": f"{op} {bound}", "met": bool(v >= bound if op == ">=" else v <= bound)}
    out = {"frames": {"scan": [int(f) for f in scan_frames], "labelled": lab,
                      "occupancy": [p.frame for p in bevs["occupancy"]], "headings_deg": list(headings_deg)},
           "measures": [m.as_dict() for m in measures], "distances": {k: _r(v) for k, v in dist.items()},
           "targets": targets, "diagnostics": diagnostics, "fast": fast,
           "seconds": {"scan": round(t_scan, 2), "total": round(time.perf_counter() - t0, 2)}}
    if keep_bevs:
        out["bevs"] = bevs
    return out


#: the semantic measures whose spread over scenery draws :func:`scenery_draws` reports
DRAW_MEASURES = ("single_scan_road_iou", "single_scan_class_l1", "single_scan_iou_vegetation", "single_scan_iou_building",
                 "single_scan_iou_vehicle", "map_bev_road_iou", "map_bev_class_l1", "map_bev_iou_vegetation")


def scenery_draws(real_seq, seq: str, lab: Sequence[int], profile: str, seeds: Sequence[int],
                  headings_deg: Sequence[float] = HEADINGS_DEG, spec: BevSpec | None = None,
                  progress: Progress | None = None, known: dict[int, dict] | None = None) -> dict:
    """The semantic measures (single-scan and map BEVs at the labelled frames ``lab``) of twins of ``seq`` built
    with other world ``seeds``: how much of each distance is the random draw of one street's scenery rather
    than the profile. Each seed's twin is built at the labelled frames only (``cache_dir()/twins``).

    ``known``: seed -> a :func:`realism_summary` already made with that seed's twin at these labelled frames (the
    twin itself), whose values are taken instead of measuring them again.

    Returns ``{"seeds": [...], "distances": {measure: [one distance per seed]}, "targets": {target: [values]}}``
    for the measures of :data:`DRAW_MEASURES` and the targets of :data:`TARGETS`."""
    from kitti_lang.data.kitti import KittiSequence

    spec = spec or BevSpec()
    lab = sorted(int(f) for f in lab)
    if not lab:
        raise KittiLangError("scenery draws need labelled frames (the semantic measures)")
    frames = list(range(lab[0], lab[-1] + 1))
    dist: dict[str, list[float]] = {m: [] for m in DRAW_MEASURES}
    tgt: dict[str, list[float]] = {t: [] for t in TARGETS}
    for k, sd in enumerate(seeds):
        if known and int(sd) in known:
            done = known[int(sd)]
            for name in DRAW_MEASURES:
                dist[name].append(done["distances"].get(name, float("nan")))
            for name in TARGETS:
                tgt[name].append(done["targets"][name]["value"] if name in done["targets"] else float("nan"))
        else:
            twin = KittiSequence(twin_for_frames(seq, frames, profile, int(sd)), seq)
            with tempfile.TemporaryDirectory(prefix="kitti-lang-draws-") as d:
                b = _bev_pairs(real_seq, twin, np.asarray(frames), lab, headings_deg, spec, False, Path(d), None)
            ms = {m.name: m for m in semantic_measures(b["single_scan"], "single_scan", "")
                  + semantic_measures(b["map_bev"], "map_bev", "")}
            for name in DRAW_MEASURES:
                dist[name].append(_r(ms[name].distance) if name in ms else float("nan"))
            for name, (kind, _, _) in TARGETS.items():
                tgt[name].append(_r(ms[name].extra[kind]) if name in ms else float("nan"))
        if progress:
            progress(k + 1, len(seeds), f"realism: scenery draws of profile {profile}")
    return {"seeds": [int(s) for s in seeds], "frames": lab, "distances": dist, "targets": tgt}


def _ground_rays_moved(points: np.ndarray, height_gain: float = 0.0, pitch_deg: float = 0.0,
                       h: float = 1.73, ground_z: float = -1.3) -> np.ndarray:
    """``points`` with every ground return (z < ``ground_z``) moved to where its ray meets a flat road seen by a
    sensor ``height_gain`` m higher and pitched ``pitch_deg`` nose down (the ray's depression grows by
    ``pitch_deg * cos(azimuth)``): what a small error of the twin's sensor height or attitude does to the rings."""
    P = np.array(points, np.float64, copy=True)
    r = np.hypot(P[:, 0], P[:, 1])
    g = (P[:, 2] < ground_z) & (r > 0.1)
    dep = np.arctan2(h, r[g]) + math.radians(pitch_deg) * np.cos(np.arctan2(P[g, 1], P[g, 0]))
    r2 = (h + height_gain) / np.tan(np.clip(dep, 1e-3, None))
    P[g, :2] *= (r2 / r[g])[:, None]
    return P


#: SemanticKITTI ids of ground returns (road, parking, sidewalk, other-ground, lane marking, terrain)
GROUND_IDS = (40, 44, 48, 49, 60, 72)


def road_plane(points: np.ndarray, sem: np.ndarray) -> np.ndarray | None:
    """(a, b, c) of the plane z = a + b x + c y fitted (least squares) to a scan's road returns 3-25 m ahead within
    6 m of the sensor's axis, in the sensor frame: its height below the sensor, forward and sideways slope."""
    P = np.asarray(points)
    m = ((np.asarray(sem) & 0xFFFF) == 40) & (np.abs(P[:, 1]) < 6) & (P[:, 0] > 3) & (P[:, 0] < 25)
    if m.sum() < 50:
        return None
    return np.linalg.lstsq(np.c_[np.ones(m.sum()), P[m, 0], P[m, 1]], P[m, 2], rcond=None)[0]


def _onto_plane(points: np.ndarray, sem: np.ndarray, plane: np.ndarray) -> np.ndarray:
    """``points`` with every ground return moved along its ray onto ``plane`` (what the same sensor would see of a
    road shaped like the plane)."""
    P = np.array(points, np.float64, copy=True)
    g = np.nonzero(np.isin(np.asarray(sem) & 0xFFFF, GROUND_IDS))[0]
    d = P[g, :3]
    a, b, c = plane
    den = d[:, 2] - b * d[:, 0] - c * d[:, 1]
    ok = den < -1e-6
    P[g[ok], :3] = d[ok] * (a / den[ok])[:, None]
    return P


def road_iou_diagnostics(real_seq, lab: list[int], pairs: list[BevPair], spec: BevSpec,
                         db_root: Path | None = None, twin_seq=None) -> dict:
    """Why the single-scan road IoU is what it is: the IoU of road within the cells both sides observed (where
    each side put its road, regardless of which cells its rings hit), and three references on the real scans
    alone (no twin): a real scan against the next labelled real scan at the same pose (one frame, ~0.85 m, on),
    and a real scan against itself with its ground returns moved as a sensor 2 cm higher or pitched 0.1 deg
    would see them (direct projection of the labelled points, 2-40 m, as the database keeps them)."""
    road = CHANNEL_INDEX["road"]
    u = CHANNEL_INDEX["unlabelled"]
    obs = [iou((p.real == road) & (p.twin != u), (p.twin == road) & (p.real != u)) for p in pairs]
    out: dict = {"road_iou_observed_both": _r(float(np.nanmean(obs))) if obs else None, "references": {}}
    if not lab:
        return out
    from kitti_lang.bev.project import project_labels
    from kitti_lang.data.labels import default_taxonomy

    lut = default_taxonomy().class_to_channel_lut

    def road_img(P, sem):
        r = np.linalg.norm(P[:, :3], axis=1)
        m = (r > 2.0) & (r < 40.0)
        return project_labels(P[m, :3], lut[np.asarray(sem)[m] & 0xFFFF], spec) == road

    refs: dict[str, list[float]] = {"sensor 2 cm higher": [], "sensor pitched 0.1 deg": []}
    planes: dict[str, list] = {"real": [], "twin": [], "direct": [], "moved": []}
    for f in lab:
        P = np.asarray(real_seq.scan(f))[:, :3]
        sem = real_seq.labels(f, len(P))[0]
        base = road_img(P, sem)
        refs["sensor 2 cm higher"].append(iou(base, road_img(_ground_rays_moved(P, height_gain=0.02), sem)))
        refs["sensor pitched 0.1 deg"].append(iou(base, road_img(_ground_rays_moved(P, pitch_deg=0.1), sem)))
        if twin_seq is not None and twin_seq.has_labels(f):
            T = np.asarray(twin_seq.scan(f))[:, :3]
            tsem = twin_seq.labels(f, len(T))[0]
            pr, pt = road_plane(P, sem), road_plane(T, tsem)
            if pr is not None and pt is not None:
                planes["real"].append(pr)
                planes["twin"].append(pt)
                planes["direct"].append(iou(base, road_img(T, tsem)))
                planes["moved"].append(iou(base, road_img(_onto_plane(T, tsem, pr), tsem)))
    if planes["real"]:
        # the twin's ground returns moved along their rays onto the real scan's road plane: what matching the road's
        # height and tilt under the sensor (the generator's ground) could gain, the rest of the twin unchanged
        pr, pt = np.mean(planes["real"], axis=0), np.mean(planes["twin"], axis=0)
        out["road_plane"] = {"real": [_r(float(v)) for v in pr], "twin": [_r(float(v)) for v in pt],
                             "road_iou_direct": _r(float(np.mean(planes["direct"]))),
                             "road_iou_twin_ground_on_real_plane": _r(float(np.mean(planes["moved"])))}
    if len(lab) > 1 and db_root is not None:
        from kitti_lang.mapdb import MapDB, build_db

        nxt = []
        for a, b in zip(lab[:-1], lab[1:]):
            da = MapDB.open(build_db(real_seq, "gt", [a], None, db_root=db_root, workers=2))
            db = MapDB.open(build_db(real_seq, "gt", [b], None, db_root=db_root, workers=2))
            pose = da.frame_pose2d(a)
            nxt.append(iou(da.bev(*pose, spec) == road, db.bev(*pose, spec) == road))
        refs["next labelled real scan, same pose"] = nxt
    out["references"] = {k: _r(float(np.nanmean(v))) for k, v in refs.items() if v}
    return out


def _bev_pairs(real_seq, twin_seq, frames: np.ndarray, lab: list[int], headings_deg, spec: BevSpec, do_occ: bool,
               db_root: Path, progress: Progress | None) -> dict[str, list[BevPair]]:
    from kitti_lang.mapdb import MapDB, MapDBSettings, build_db, perturb

    out: dict[str, list[BevPair]] = {"single_scan": [], "map_bev": [], "occupancy": []}

    def open_db(seq, fr, settings=None, what=""):
        return MapDB.open(build_db(seq, "gt", [int(f) for f in fr], settings, db_root=db_root, workers=2,
                                   progress=progress if what else None))

    n = len(lab)
    for k, f in enumerate(lab):
        dr, dt = open_db(real_seq, [f]), open_db(twin_seq, [f])
        pose = dr.frame_pose2d(f)
        out["single_scan"].append(BevPair(f, 0.0, dr.bev(*pose, spec), dt.bev(*dt.frame_pose2d(f), spec)))
        if progress:
            progress(k + 1, n, "realism: single-scan BEVs")
    if lab:
        dr, dt = open_db(real_seq, lab), open_db(twin_seq, lab)
        for f in lab:
            for h in headings_deg:
                pr = perturb(dr.frame_pose2d(f), 0.0, 0.0, math.radians(h))
                pt = perturb(dt.frame_pose2d(f), 0.0, 0.0, math.radians(h))
                out["map_bev"].append(BevPair(f, float(h), dr.bev(*pr, spec), dt.bev(*pt, spec)))
    if do_occ:
        geo = MapDBSettings(unlabelled_frames="geometry")
        dr = open_db(real_seq, frames, geo, "real")
        dt = open_db(twin_seq, frames, geo, "twin")
        for f in frames.tolist():
            out["occupancy"].append(BevPair(int(f), 0.0, dr.occupancy(*dr.frame_pose2d(f), spec),
                                            dt.occupancy(*dt.frame_pose2d(f), spec)))
    return out


# ---------------------------------------------------------------------------------------------------------
# the twin at the real frames
PROFILES_KNOWN = ("clean",)


def twin_profiles() -> tuple[str, ...]:
    """Realism profiles the synthetic worlds offer (``clean`` = today's generator), from :mod:`kitti_lang.synth`
    when it names them (``synth.profiles.PROFILES``), else ``("clean",)``."""
    try:
        from kitti_lang.synth.profiles import PROFILES  # the KITTI-like profiles, once the generator has them
    except ImportError:
        return PROFILES_KNOWN
    return tuple(PROFILES)


def twin_profile_of(root: str | Path, seq: str) -> str:
    """The realism profile a synthetic world under ``root`` was built with (``synth.json``; older worlds: clean)."""
    import json

    meta = Path(root) / "sequences" / seq / "synth.json"
    try:
        p = json.loads(meta.read_text()).get("profile", "clean")
    except (OSError, ValueError):
        raise KittiLangError(f"{meta}: not a synthetic world written by kitti-lang (no readable synth.json)") from None
    return str(p.get("name", "clean") if isinstance(p, dict) else p)


def twin_for_frames(seq: str, frames: Sequence[int], profile: str = "clean", seed: int = 0,
                    progress: Progress | None = None) -> Path:
    """The data root of ``seq``'s digital twin with scans at exactly ``frames`` (every one of them, unlike the
    default twin's every 10th), built on first use into ``cache_dir()/twins/<seq>-frames-<hash>``.

    The world is the default twin's (same seed and settings, so its scans at common frames are the same
    bytes): a scan depends only on the world and the frame."""
    import inspect

    from kitti_lang.config import cache_dir, stable_hash
    from kitti_lang.synth import build as sb

    known = twin_profiles()
    if profile not in known:
        raise ConfigError(f"--profile {profile!r}: the synthetic worlds offer {', '.join(known)}")
    fr = sorted({int(f) for f in frames})
    if not fr:
        raise ConfigError("no frames to simulate the twin at")
    step = fr[1] - fr[0] if len(fr) > 1 else 1
    if fr != list(range(fr[0], fr[-1] + 1, step)):
        raise ConfigError(f"twin frames must be evenly spaced (A:B:STEP), got {_frames_txt(fr)}")
    takes_profile = "profile" in inspect.signature(sb.build_twin).parameters
    if profile != "clean" and not takes_profile:
        raise ConfigError(f"--profile {profile!r}: build_twin of this version takes no profile")
    # the profile is always named when the generator takes one: an unnamed one would follow $KITTI_LANG_PROFILE
    kw = {"profile": profile} if takes_profile else {}
    key = {"twin": sb.twin_key(seq, 1, seed, **kw), "frames": fr}
    if profile != "clean":
        key["profile"] = profile
    final = cache_dir() / "twins" / f"{seq}-frames-{stable_hash(key)}"

    def build(tmp: Path):
        sb.build_twin(seq, tmp, slice(fr[0], fr[-1] + 1, step), seed, progress, **kw)

    return sb._cached_build(final, build)
