"""The token pointer advances on executed manoeuvres and perceived junctions."""

from __future__ import annotations

import dataclasses
import math

from kitti_lang.replay.pointer import Perception, PointerSettings, TokenPointer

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


def with_choice(perceive, left_m, right_m):
    """A perception function that also carries the loop's choice distances (the network's turn waypoint vs
    its waypoints for the other tokens)."""
    import dataclasses

    return lambda d: (lambda p: dataclasses.replace(p, left_choice_m=left_m, right_choice_m=right_m)
                      if p.junction >= 0.5 else p)(perceive(d))


def test_bend_read_as_junction_does_not_consume_a_turn():
    # the scene head says "junction" at a bend, but the network's waypoints all follow the one road
    ptr = TokenPointer(["L", "R"], require_choice=True)
    drive(ptr, approach_and_pass(10.0, with_choice(crossroad, 1.5, 2.0)))
    assert ptr.current == "L" and ptr.events[-1].manoeuvre == "left" and not ptr.events[-1].consumed
    # a junction: turning left and going on lead to different roads
    drive(ptr, approach_and_pass(10.0, with_choice(crossroad, 20.0, 20.0)))
    assert ptr.current == "R" and ptr.events[-1].consumed


def test_pass_token_needs_a_choice_on_its_side():
    ptr = TokenPointer(["NR", "R"], require_choice=True)
    drive(ptr, approach_and_pass(0.0, with_choice(crossroad, 2.0, 2.0)))  # no right branch to skip
    assert ptr.current == "NR"
    drive(ptr, approach_and_pass(0.0, with_choice(crossroad, 2.0, 18.0)))
    assert ptr.current == "R"


def test_turn_not_complete_while_the_junction_is_just_ahead():
    # a diagonal through a wide junction: 50 degrees, settled for a step, junction still 6 m ahead
    ptr = TokenPointer(["L", "NL"], require_choice=True)
    seen = with_choice(crossroad, 20.0, 20.0)
    approach = [(6, 0.0, lambda i: seen(20 - 2 * i) if 20 - 2 * i < 14 else NOTHING),
                (5, 10.0, lambda i: seen(8 - 0.2 * i)),
                (2, 0.0, lambda i: seen(6.0))]
    drive(ptr, approach)
    assert ptr.current == "L" and ptr.events == []
    ptr = TokenPointer(["L", "NL"], require_choice=True)
    drive(ptr, approach + [(4, 10.0, lambda i: NOTHING), (10, 0.0, lambda i: NOTHING)])
    assert ptr.current == "NL" and ptr.events[-1].manoeuvre == "left"


def with_branches(perceive, wps, left_m=18.0, right_m=18.0):
    """A junction with a choice on both sides and the network's ego-frame waypoints for L, NL, R, NR."""
    return lambda d: dataclasses.replace(perceive(d), left_choice_m=left_m, right_choice_m=right_m, branch_wps=wps)


SHALLOW_LEFT = ((18.0, 12.0), (24.0, 0.0), (18.0, -12.0), (24.0, 0.0))  # L 34 deg left of straight on


def test_shallow_turn_counts_when_the_car_took_the_branch():
    # a junction whose left branch leaves at about 30 degrees: below turn_deg, but the car drove toward the
    # network's L waypoint, not toward its straight-on ones
    def run(settings):
        ptr = TokenPointer(["L", "R"], settings, require_choice=True)
        seen = with_branches(crossroad, SHALLOW_LEFT)
        drive(ptr, [(6, 0.0, lambda i: seen(14 - 2 * i)), (3, 10.0, lambda i: seen(2 - 2 * i)),
                    (10, 0.0, lambda i: NOTHING)])
        return ptr

    ptr = run(PointerSettings())
    assert ptr.current == "R" and ptr.events[-1].manoeuvre == "left", ptr.events
    ptr = run(PointerSettings(branch_band_deg=None))  # by heading change alone: straight
    assert ptr.current == "L" and ptr.events[-1].manoeuvre == "straight"


def test_bend_straight_on_through_a_junction_is_not_a_turn():
    # the road straight on bends 50 degrees right inside a junction that also has a right branch (farther
    # right); the car follows the network's straight-on (NR) waypoints: it passed the right, it did not take it
    wps = ((18.0, 12.0), (22.0, -6.0), (8.0, -20.0), (22.0, -6.0))
    ptr = TokenPointer(["NR", "R"], require_choice=True)
    seen = with_branches(crossroad, wps)
    drive(ptr, [(6, 0.0, lambda i: seen(14 - 2 * i)), (5, -10.0, lambda i: seen(2 - 2 * i)),
                (10, 0.0, lambda i: NOTHING)])
    assert ptr.events[-1].manoeuvre == "straight" and ptr.current == "R", ptr.events
    ptr = TokenPointer(["NR", "R"], PointerSettings(branch_band_deg=None), require_choice=True)
    drive(ptr, [(6, 0.0, lambda i: seen(14 - 2 * i)), (5, -10.0, lambda i: seen(2 - 2 * i)),
                (10, 0.0, lambda i: NOTHING)])
    assert ptr.events[-1].manoeuvre == "right" and ptr.current == "NR"  # by heading change alone: a right turn


def test_branch_against_the_token_does_not_override_the_heading():
    # the car drifts 30 degrees left toward the network's L waypoint while the token is NR: the vote would say
    # left, but only the token's own manoeuvre may settle an ambiguous heading change (here: straight)
    ptr = TokenPointer(["NR", "R"], require_choice=True)
    seen = with_branches(crossroad, SHALLOW_LEFT)
    drive(ptr, [(6, 0.0, lambda i: seen(14 - 2 * i)), (3, 10.0, lambda i: seen(2 - 2 * i)),
                (10, 0.0, lambda i: NOTHING)])
    assert ptr.events[-1].manoeuvre == "straight" and ptr.current == "R", ptr.events


def test_a_single_flicker_of_a_branch_is_not_offered():
    # 02-r01: a T with a right only; under the car the scene head showed a left once (0.62, 3 m ahead)
    def flicker(dist):
        seen = t_right_only(dist)
        return dataclasses.replace(seen, left=0.62) if dist == 4 else seen

    ptr = TokenPointer(["NL", "L"])
    drive(ptr, approach_and_pass(0.0, flicker))
    assert ptr.current == "NL" and not ptr.events[-1].consumed and "left" not in ptr.events[-1].offered
    drive(ptr, approach_and_pass(0.0, crossroad))  # a left seen at every sighting still counts
    assert ptr.current == "L"
