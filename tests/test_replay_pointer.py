"""The token pointer advances on executed manoeuvres and perceived junctions."""

from __future__ import annotations

import math

from kitti_lang.replay.pointer import Perception, TokenPointer

NOTHING = Perception(0.0, 99.0, 0.0, 1.0, 0.0, 0.0)


def crossroad(dist, light=False):
    return Perception(0.95, dist, 0.9, 0.9, 0.9, 0.9 if light else 0.05)


def t_right_only(dist):
    return Perception(0.95, dist, 0.05, 0.9, 0.9, 0.05)


def drive(ptr, segments, step_m=2.0):
    """segments: list of (n_steps, yaw_rate_deg_per_step, perception_fn(i) )."""
    x = y = yaw = 0.0
    k = 0
    for n, rate, seen in segments:
        for i in range(n):
            yaw += math.radians(rate)
            x += step_m * math.cos(yaw)
            y += step_m * math.sin(yaw)
            ptr.update(k, x, y, yaw, seen(i))
            k += 1
    return ptr


def approach_and_pass(turn_rate, perceive, n_turn=9):
    """Approach a junction 20 m ahead, pass it turning `turn_rate` deg/step, then drive on."""
    return [(6, 0.0, lambda i: perceive(20 - 2 * i) if 20 - 2 * i < 14 else NOTHING),
            (n_turn, turn_rate, lambda i: perceive(8 - 2 * i)),
            (10, 0.0, lambda i: NOTHING)]


def test_left_turn_consumes_L_then_straight_consumes_NR():
    ptr = TokenPointer(["L", "NR", "R"])
    drive(ptr, approach_and_pass(10.0, crossroad))
    assert ptr.current == "NR" and ptr.events[-1].manoeuvre == "left"
    drive(ptr, approach_and_pass(0.0, crossroad))
    assert ptr.current == "R" and ptr.events[-1].manoeuvre == "straight"
    drive(ptr, approach_and_pass(-10.0, crossroad))
    assert ptr.done


def test_straight_through_junction_without_that_side_does_not_consume():
    ptr = TokenPointer(["NL", "L"])
    drive(ptr, approach_and_pass(0.0, t_right_only))  # no left offered
    assert ptr.current == "NL" and not ptr.events[-1].consumed
    drive(ptr, approach_and_pass(0.0, crossroad))
    assert ptr.current == "L"


def test_signal_tokens_need_a_perceived_light_for_skips():
    ptr = TokenPointer(["TNR", "TR"])
    drive(ptr, approach_and_pass(0.0, crossroad))  # no light: not a TNR
    assert ptr.current == "TNR"
    drive(ptr, approach_and_pass(0.0, lambda d: crossroad(d, light=True)))
    assert ptr.current == "TR"
    drive(ptr, approach_and_pass(-10.0, lambda d: crossroad(d, light=True)))
    assert ptr.done


def test_curve_without_junction_is_not_a_turn():
    ptr = TokenPointer(["L"])
    drive(ptr, [(20, 4.5, lambda i: NOTHING)])
    assert ptr.current == "L" and ptr.events == []
