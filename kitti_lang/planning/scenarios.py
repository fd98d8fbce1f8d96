"""Synthetic but realistic BEVs for planner tests and benchmarks (no map database needed).

Right-hand traffic with 3.5 m lanes: the ego drives on the centre of its lane (ego y = 0), the road spans
y in [-1.75, 5.25] with a dashed centre line, then 2.5 m of sidewalk (``unlabelled``), then buildings, with
poles and trees on the sidewalks. Junction corners have 4 m kerb fillets. Each scenario comes with a goal in
the ego frame where a waypoint network would put it (about 15-25 m ahead, in the target lane).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from kitti_lang.data.labels import CHANNEL_INDEX
from kitti_lang.bev.spec import BevSpec

LANE_M = 3.5
ROAD_Y = (-0.5 * LANE_M, 1.5 * LANE_M)  # road edges in ego y
CROSS_X = (12.0, 12.0 + 2 * LANE_M)  # crossing road edges in ego x
FILLET_M = 4.0
SIDEWALK_M = 2.5


@dataclass(frozen=True)
class Scenario:
    name: str
    bev: np.ndarray  # (H, W) uint8
    goal_xy: tuple[float, float]


def cell_centres(spec: BevSpec | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Ego x, y of every cell centre, each (H, W)."""
    xy = (spec or BevSpec()).cell_centres_ego()
    return xy[..., 0], xy[..., 1]


def _fillets(x, y, corners):
    """Kerb fillets: for corner (xc, yc, sx, sy) (sx, sy: +-1 pointing into the block), the cells within the
    FILLET_M square of the block's corner that lie outside the quarter circle centred FILLET_M inside it."""
    out = np.zeros(x.shape, bool)
    r = FILLET_M
    for xc, yc, sx, sy in corners:
        dx, dy = (x - xc) * sx, (y - yc) * sy  # >= 0 inside the block
        in_square = (dx >= 0) & (dx <= r) & (dy >= 0) & (dy <= r)
        out |= in_square & (np.hypot(dx - r, dy - r) > r)
    return out


def _dashes(coord_along, near_line, period=6.0, dash=3.0):
    return near_line & ((coord_along % period) < dash)


def _compose(x, y, road, marking, res):
    """Road/marking masks -> full BEV: sidewalk ring, buildings or trees beyond, a few poles."""
    bev = np.full(x.shape, CHANNEL_INDEX["building"], np.uint8)
    dist = ndimage.distance_transform_edt(~road) * res
    sidewalk = (~road) & (dist <= SIDEWALK_M)
    bev[sidewalk] = CHANNEL_INDEX["unlabelled"]
    # tree blocks: some 8 m x 8 m tiles of the building area are vegetation
    tiles = ((np.floor(x / 8) * 31 + np.floor(y / 8) * 17) % 5 == 0) & (~road) & (dist > SIDEWALK_M)
    bev[tiles] = CHANNEL_INDEX["vegetation"]
    # poles: every ~12 m along the sidewalk, 1.5 m off the kerb
    poles = sidewalk & (np.abs(dist - 1.5) < 0.2) & (((x + y) % 12.0) < 0.3)
    bev[ndimage.binary_dilation(poles, iterations=1) & ~road] = CHANNEL_INDEX["pole"]
    bev[road] = CHANNEL_INDEX["road"]
    bev[road & marking] = CHANNEL_INDEX["lane_marking"]
    return bev


def straight(spec: BevSpec | None = None) -> np.ndarray:
    g = spec or BevSpec()
    x, y = cell_centres(g)
    road = (y >= ROAD_Y[0]) & (y <= ROAD_Y[1])
    marking = _dashes(x, np.abs(y - LANE_M / 2) < 0.13)
    return _compose(x, y, road, marking, g.resolution)


def parked_car(spec: BevSpec | None = None) -> np.ndarray:
    """The straight road with a car parked half in the ego lane 9-13.5 m ahead."""
    g = spec or BevSpec()
    bev = straight(g)
    x, y = cell_centres(g)
    bev[(x >= 9.0) & (x <= 13.5) & (y >= -1.75) & (y <= 0.2)] = CHANNEL_INDEX["vehicle"]
    return bev


def curve(spec: BevSpec | None = None, radius_m: float = 30.0) -> np.ndarray:
    """A left-hand curve: the ego lane centre is a circle of ``radius_m`` about (0, radius_m)."""
    g = spec or BevSpec()
    x, y = cell_centres(g)
    rho = np.hypot(x, y - radius_m)
    road = (rho >= radius_m - ROAD_Y[1]) & (rho <= radius_m - ROAD_Y[0])
    along = np.arctan2(x, radius_m - y) * radius_m
    marking = _dashes(along, np.abs(rho - (radius_m - LANE_M / 2)) < 0.13)
    return _compose(x, y, road, marking, g.resolution)


def junction(spec: BevSpec | None = None, tee: bool = False) -> np.ndarray:
    """A 4-way junction (crossing road at x in CROSS_X), or a T junction (``tee``: the ego's road ends there)."""
    g = spec or BevSpec()
    x, y = cell_centres(g)
    main = (y >= ROAD_Y[0]) & (y <= ROAD_Y[1])
    if tee:
        main &= x <= CROSS_X[1]
    cross = (x >= CROSS_X[0]) & (x <= CROSS_X[1])
    (x0, x1), (y0, y1) = CROSS_X, ROAD_Y
    corners = [(x0, y0, -1, -1), (x0, y1, -1, +1)]
    if not tee:
        corners += [(x1, y0, +1, -1), (x1, y1, +1, +1)]
    road = main | cross | _fillets(x, y, corners)
    marking = (_dashes(x, np.abs(y - LANE_M / 2) < 0.13) & ~cross) | \
        (_dashes(y, np.abs(x - (x0 + LANE_M)) < 0.13) & ~main)
    return _compose(x, y, road, marking, g.resolution)


CURVE_GOAL = (30.0 * np.sin(20.0 / 30.0), 30.0 - 30.0 * np.cos(20.0 / 30.0))
LEFT_GOAL = (CROSS_X[0] + 1.5 * LANE_M, 14.0)  # right lane of the branch heading +y
RIGHT_GOAL = (CROSS_X[0] + 0.5 * LANE_M, -12.0)  # right lane of the branch heading -y


def scenarios(spec: BevSpec | None = None) -> list[Scenario]:
    """The benchmark set: straight, parked car, curve, 4-way left/right/straight, T left/right."""
    s4 = junction(spec)
    st = junction(spec, tee=True)
    return [
        Scenario("straight", straight(spec), (20.0, 0.0)),
        Scenario("parked-car", parked_car(spec), (24.0, 0.0)),
        Scenario("curve", curve(spec), (float(CURVE_GOAL[0]), float(CURVE_GOAL[1]))),
        Scenario("4way-left", s4, LEFT_GOAL),
        Scenario("4way-right", s4, RIGHT_GOAL),
        Scenario("4way-straight", s4, (24.0, 0.0)),
        Scenario("T-left", st, LEFT_GOAL),
        Scenario("T-right", st, RIGHT_GOAL),
    ]
