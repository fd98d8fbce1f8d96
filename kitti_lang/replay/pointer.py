"""The token pointer: which Table I token the waypoint network is conditioned on, advanced by what the car
does and sees, never by the road graph.

"The pointer will be at L until a left turn is executed and will move to NR once the turn is complete."

The pointer watches two signals each step:

- **perception** of the scene from the BEV (through the waypoint network's scene head): is a junction
  ahead and how far, which branches (left / straight / right) it offers, is there a traffic light;
- **motion**: the ego heading, integrated over the passage through a junction.

A *junction passage* opens when a junction is perceived within ``enter_m`` ahead, collects the strongest
evidence of each branch and of a signal while it is open (a branch is offered only if perceived at
``branch_min_steps`` steps or more: close to the junction centre the scene head can flicker a branch that is not
there for a step or two), and closes as soon as a turn is complete
(heading changed by more than ``turn_deg`` and settled), or once the car has driven
``exit_m`` past the point where the junction was last seen close (or no junction is perceived for
``exit_steps`` steps and the heading has settled). The manoeuvre of the passage is the heading change
from opening to closing: ``left`` above ``+turn_deg``, ``right`` below ``-turn_deg``, else ``straight``.
Inside ``branch_band_deg`` the heading change alone is ambiguous: a junction whose branch leaves at 30-40
degrees, or a road straight on that bends 40-50 degrees inside a junction. There the manoeuvre is the branch the
car drove toward: at each approach sighting the loop gives the network's waypoints for L, NL, R and NR
(:attr:`Perception.branch_wps`); the direction from that sighting to the car at closing is nearest to the
direction of one of them (NL / NR: straight on), and a strict majority of sightings decides; it counts only for
the branch the current token asks for (straight or the side the heading turned to), never against it.

Consumption of the current token at a closed passage:

======  =====================================================================
L / R   a left / right turn was executed (TL / TR likewise: the network turns only at a signal it sees)
NL      went straight through a junction that offered a left (TNL: with a signal)
NR      went straight through a junction that offered a right (TNR: with a signal)
======  =====================================================================

**A turn needs a choice.** A bend in the road turns the car as much as a junction does, and the scene head
sometimes reads a bend as a junction. So an executed turn consumes L / R (TL / TR) only if the waypoint
network itself showed a choice on that side at most sightings of the approach: the sightings are the steps
while the junction was perceived within ``choice_dist_m`` ahead and the heading was still within
``choice_turned_deg`` of the opening one or the junction still ``choice_ahead_m`` or more ahead (an approach
road that bends into the junction turns the car before it gets there); at a sighting there is a choice on the left when the network's
waypoint for L lies at least ``choice_m`` from one of its waypoints for the other tokens (NL, R, NR): at a
junction they go to different roads (about 15-25 m apart), at a bend they all follow the only road (a few
metres). A waypoint within ``choice_min_wp_m`` of the car shows no road: for a branch that is not there (the
right at a corner that turns left) the network's waypoint collapses onto the car, a few metres from
everything, and must not make a corner look like a junction. A strict majority is needed (more than ``choice_share`` of the sightings, and at least
``choice_min_sightings`` of them: a corner the scene head half-reads as a junction gives one or two, a
junction six to twelve). NL / NR likewise need a choice on the side passed. The loop computes these
distances (:attr:`Perception.left_choice_m`, :attr:`Perception.right_choice_m`) from the same BEV and builds
the pointer with ``require_choice=True``; a pointer without it consumes on any executed turn.

A passage that does not match the current token consumes nothing (for instance going straight through a
junction with no left while the token is NL). A turn that contradicts the token is recorded as an event;
whether it left the route is judged by the episode against the ground truth, not here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from pydantic import BaseModel, ConfigDict, Field

from kitti_lang.language.tokens import branch_asked, side_of, strip_signal


class PointerSettings(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    junction_prob: float = Field(0.5, description="perceived junction probability that counts as a junction")
    branch_prob: float = Field(0.5, description="branch / signal probability that counts as available")
    branch_min_steps: int = Field(3, ge=1, description="a branch counts as offered only if perceived at this many "
                                  "steps of the passage: a single flicker of a branch under the car (the scene head "
                                  "close to the junction centre) is not a branch")
    enter_m: float = Field(20.0, description="open a passage when a junction is perceived this close ahead")
    behind_m: float = Field(4.0, ge=0, description="... or at most this far behind the ego (the scene head still "
                            "sees the junction centre just after the car has passed it)")
    exit_m: float = Field(12.0, description="close it this far past the last close sighting")
    exit_steps: int = Field(4, description="... or after this many steps without a junction in view")
    turn_deg: float = Field(45.0, description="heading change that makes a passage a turn")
    settled_deg: float = Field(4.0, description="heading change per step below which a turn is complete")
    straight_deg: float = Field(10.0, ge=0, description="a passage that has turned less than this in all is not "
                                "halfway into a bend, and may close once the junction is out of view")
    turn_exit_m: float = Field(8.0, description="a turn is not complete while the junction is perceived this close ahead")
    choice_m: float = Field(10.0, description="a turn waypoint this far from another token's waypoint shows a choice")
    choice_min_wp_m: float = Field(8.0, ge=0, description="... where both waypoints lie at least this far from the ego: "
                                   "for a branch the scene does not offer (the right at a corner turning left) the "
                                   "network's waypoint collapses onto the car, and such a waypoint shows no road")
    choice_share: float = Field(0.5, ge=0, lt=1, description="a turn consumes when more than this share of the "
                                "approach sightings showed a choice on its side")
    choice_min_sightings: int = Field(3, ge=1, description="fewer approach sightings than this show no junction")
    choice_dist_m: float = Field(20.0, description="sightings: the junction perceived this close ahead ...")
    choice_turned_deg: float = Field(20.0, description="... while the heading is within this of the opening one")
    choice_ahead_m: float = Field(8.0, description="... or the junction is still this far ahead (an approach road that "
                                  "bends into the junction turns the car before it gets there)")
    bearing_min_m: float = Field(4.0, ge=0, description="a sighting votes for the branch followed only once the car "
                                 "is this far from where it was made (nearer, the direction to the car is noise)")
    branch_band_deg: tuple[float, float] | None = Field(
        (20.0, 70.0), description="a heading change inside this band is ambiguous (a shallow junction, a bend in "
        "the road straight on): the manoeuvre is the branch whose approach waypoint the car drove toward "
        "(None: heading change only)")


@dataclass(frozen=True)
class Perception:
    """What the scene head says about the BEV at one step (probabilities in [0, 1])."""

    junction: float
    junction_dist_m: float  # along ego x; may be negative once the junction is behind the ego
    left: float
    straight: float
    right: float
    light: float
    left_choice_m: float | None = None  # max |WGN(L) - WGN(t)|, t in NL, R, NR, at this pose (None: not computed)
    right_choice_m: float | None = None  # max |WGN(R) - WGN(t)|, t in L, NL, NR
    branch_wps: tuple | None = None  # ego-frame WGN waypoints for L, NL, R, NR at this pose (None: not computed)


@dataclass
class Passage:
    start_xy: tuple[float, float]
    start_yaw: float
    last_close_xy: tuple[float, float]
    left: float = 0.0
    straight: float = 0.0
    right: float = 0.0
    light: float = 0.0
    branch_steps: dict = field(default_factory=lambda: {"left": 0, "straight": 0, "right": 0})
    unseen_steps: int = 0
    last_yaw: float | None = None
    sightings: int = 0
    left_choices: int = 0
    right_choices: int = 0
    choice_known: bool = False
    branch_bearings: list = field(default_factory=list)  # per sighting: (x, y, world bearing of W(L), W(NL), W(R), W(NR))


@dataclass(frozen=True)
class PointerEvent:
    step: int
    manoeuvre: str  # left | straight | right
    offered: tuple[str, ...]  # branches the car perceived during the passage
    signal: bool
    token: str | None  # the token current during the passage
    consumed: bool
    heading_change_deg: float
    choices: tuple[int, int, int] | None = None  # approach sightings, those with a left / right choice (None: not computed)


UNKNOWN_RATE_DEG = 180.0  # the heading change per step on a passage's first step (no previous heading): not settled


def _angle_diff(a: float, b: float) -> float:
    return (a - b + math.pi) % (2 * math.pi) - math.pi


@dataclass
class TokenPointer:
    tokens: list[str]
    settings: PointerSettings = field(default_factory=PointerSettings)
    index: int = 0
    passage: Passage | None = None
    events: list[PointerEvent] = field(default_factory=list)
    require_choice: bool = False  # turns consume only after choice sightings (the loop feeds them)

    @property
    def current(self) -> str | None:
        return self.tokens[self.index] if self.index < len(self.tokens) else None

    @property
    def done(self) -> bool:
        return self.index >= len(self.tokens)

    def wants_choice(self, seen: Perception) -> bool:
        """Whether this sighting could count as a choice (the loop then computes the choice distances)."""
        s = self.settings
        return seen.junction >= s.junction_prob and 0.0 <= seen.junction_dist_m <= s.choice_dist_m

    def update(self, step: int, x: float, y: float, yaw: float, seen: Perception) -> PointerEvent | None:
        """Feed one step (pose after the step, perception at that pose); returns the closed passage, if any."""
        s = self.settings
        close = seen.junction >= s.junction_prob and -s.behind_m <= seen.junction_dist_m <= s.enter_m
        if self.passage is None:
            if close:
                self.passage = Passage((x, y), yaw, (x, y))
                self._collect(seen, yaw, x, y)
            return None
        p = self.passage
        if close:
            p.last_close_xy = (x, y)
            p.unseen_steps = 0
            self._collect(seen, yaw, x, y)
        else:
            p.unseen_steps += 1
        past = math.hypot(x - p.last_close_xy[0], y - p.last_close_xy[1])
        turned = abs(math.degrees(_angle_diff(yaw, p.start_yaw)))
        rate = abs(math.degrees(_angle_diff(yaw, p.last_yaw))) if p.last_yaw is not None else UNKNOWN_RATE_DEG
        p.last_yaw = yaw
        settled = (turned < s.straight_deg or turned > s.turn_deg) and rate < s.settled_deg  # not halfway into a bend
        # a completed turn closes at once (the next junction may already be in view), but not while the
        # junction is still perceived just ahead: a diagonal line through a wide junction settles briefly
        # at about 45 degrees halfway through the turn
        ahead = seen.junction >= s.junction_prob and 0.0 < seen.junction_dist_m <= s.turn_exit_m
        if turned > s.turn_deg and rate < s.settled_deg and not ahead:
            return self._close(step, yaw, x, y)
        if past >= s.exit_m or (p.unseen_steps >= s.exit_steps and settled):
            return self._close(step, yaw, x, y)
        return None

    def _collect(self, seen: Perception, yaw: float, x: float = 0.0, y: float = 0.0) -> None:
        s, p = self.settings, self.passage
        p.left, p.straight, p.right = max(p.left, seen.left), max(p.straight, seen.straight), max(p.right, seen.right)
        p.light = max(p.light, seen.light)
        for b in ("left", "straight", "right"):
            p.branch_steps[b] += int(getattr(seen, b) >= s.branch_prob)
        if seen.left_choice_m is not None or seen.right_choice_m is not None:
            p.choice_known = True
            approaching = (abs(math.degrees(_angle_diff(yaw, p.start_yaw))) < s.choice_turned_deg
                           or seen.junction_dist_m >= s.choice_ahead_m)
            if approaching and self.wants_choice(seen):
                p.sightings += 1
                p.left_choices += int((seen.left_choice_m or 0.0) >= s.choice_m)
                p.right_choices += int((seen.right_choice_m or 0.0) >= s.choice_m)
                if seen.branch_wps is not None:
                    p.branch_bearings.append((x, y) + tuple(yaw + math.atan2(w[1], w[0]) for w in seen.branch_wps))

    def _branch_followed(self, x: float, y: float) -> str | None:
        """The branch (left / straight / right) whose approach waypoints the car drove toward: per sighting, the
        direction from the sighting pose to the car now against the directions to the network's waypoints for
        L, R and the straight tokens (NL / NR); a strict majority of sightings decides (None: no majority)."""
        votes = {"left": 0, "straight": 0, "right": 0}
        n = 0
        for sx, sy, bl, bnl, br, bnr in self.passage.branch_bearings:
            if math.hypot(x - sx, y - sy) < self.settings.bearing_min_m:
                continue
            d = math.atan2(y - sy, x - sx)
            off = {"left": abs(_angle_diff(d, bl)), "right": abs(_angle_diff(d, br)),
                   "straight": min(abs(_angle_diff(d, bnl)), abs(_angle_diff(d, bnr)))}
            votes[min(off, key=lambda b: (off[b], b))] += 1
            n += 1
        best = max(votes, key=lambda b: (votes[b], b))
        return best if n and votes[best] * 2 > n else None

    def _close(self, step: int, yaw: float, x: float | None = None, y: float | None = None) -> PointerEvent:
        s, p = self.settings, self.passage
        dyaw = math.degrees(_angle_diff(yaw, p.start_yaw))
        manoeuvre = "left" if dyaw > s.turn_deg else "right" if dyaw < -s.turn_deg else "straight"
        band = s.branch_band_deg
        if band is not None and x is not None and band[0] <= abs(dyaw) <= band[1]:
            # ambiguous heading change: did the car take the branch the token asks for (the side turned to, or
            # straight on)? A branch against the token does not override the heading change
            followed = self._branch_followed(x, y)
            side = "left" if dyaw > 0 else "right"
            wanted = branch_asked(self.current) if self.current else None
            if followed == wanted and followed in ("straight", side):
                manoeuvre = followed
        offered = tuple(b for b in ("left", "straight", "right") if getattr(p, b) >= s.branch_prob
                        and p.branch_steps[b] >= s.branch_min_steps)
        signal = p.light >= s.branch_prob
        token = self.current
        choices = (p.sightings, p.left_choices, p.right_choices) if (p.choice_known or self.require_choice) else None
        chose = True
        if self.require_choice and token is not None:
            # the side the token is about: the turn executed (L / R), or the side passed (NL / NR)
            side = side_of(token)
            chose = p.sightings >= s.choice_min_sightings and \
                choices[1 if side == "left" else 2] > s.choice_share * p.sightings
        consumed = token is not None and chose and self._matches(token, manoeuvre, offered, signal)
        if consumed:
            self.index += 1
        ev = PointerEvent(step, manoeuvre, offered, signal, token, consumed, round(dyaw, 1), choices)
        self.events.append(ev)
        self.passage = None
        return ev

    @staticmethod
    def _matches(token: str, manoeuvre: str, offered: tuple[str, ...], signal: bool) -> bool:
        at_signal = token.startswith("T")
        core = strip_signal(token)
        side = side_of(token)
        if core in ("L", "R"):
            # An executed turn consumes TL/TR too: the network only turns under TL at a signal it sees,
            # and a missed signal sighting must not leave the pointer behind the car.
            return manoeuvre == side
        return manoeuvre == "straight" and side in offered and (signal or not at_signal)
