"""Hand-written validation set v9: 269 route instructions with gold Table I encodings, and 16 that name no
junction decision (must be refused).

A **validation split**, like v3-val and v4-v8: the encoder's settings may be chosen on it and its errors may guide the
reading; the hand-written test set v2 stays a test split.

It was written by a seventh helper engineer in session 9, after the v8 readings had been made, without seeing any
other hand-written set or project file but the conventions of :mod:`kitti_lang.language.tokens` and the paper,
as text messages and things said to a driver. It was measured once, with the gold as written, before anything was
changed for it (reports/nle.md, notes of session 9): the encoder of 2ad986b read 282 of 286 (98.60 %; 266 of the
270 instructions), the model alone 275, the rule parser 283. One instruction was then removed on review as
ambiguous under the conventions, as the writers of v4 and v8 had judged it ("right at the first set of lights and
left at the second set": does the count start again after the turn?). :data:`IN_TRAINING_SPLIT` lists its texts
that the generated training split also holds.

The writer's own notes follow.

Hand-written validation set v9 (draft): driving directions with gold token encodings.

Author: a helper session of kitti-lang, 2026-12-22, working alone in one sitting.

Rules written under
-------------------
Every gold was worked out by hand, decision by decision, from only two sources:
the module docstring of ``kitti_lang/language/tokens.py`` (the eight tokens and
conventions 1-10) and the paper "Talk to the Vehicle" (Tables I and II, Section
III.A). No other project file, no other hand-written set, and no encoder, model or
parser was looked at or run on these sentences. Python was used only to check token
spelling, the 1-15 length range and duplicate texts.

Convention choices where the docstring left room
------------------------------------------------
* "lights", "traffic light(s)", "set of lights", "signal", "traffic signal",
  "stoplight" and "red light" all name a traffic signal (T* tokens). "junction",
  "intersection", "crossroad(s)", "corner", "side street", "turning" all name a
  plain junction.
* A turn with no ordinal ("turn left", "hang a right", "left at the corner",
  "take the turning on the right", "turn left at the crossroads") is the first
  one: L / R. A turn "at the lights" with no ordinal is TL / TR.
* Verbs take / turn / make / hang / go / head / swing / hook all mean a turn.
  "bear" and "veer" are used only where a side street or turning is named
  ("bear left into the side street"), and then mean a plain turn (L / R).
* "the one after" after a skip or a "not the next/first" counts from the skipped
  one, like "next" in convention 3: "skip the next right, take the one after" =
  NR R; "right at the next lights, then right at the one after" = TR TR.
* "go past / carry on past / drive past the first left" is a skip (NL), and "go
  past / straight through / over the lights or crossroads" is going straight
  (convention 4 picks the side).
* Landmarks and street names ("onto Baker Street", "there's a Tesco on the
  corner") are decoration only; no count is ever made from a landmark.
  Distances and times ("in 300 yards", "after about five minutes") are travel.
* Arrival remarks that contain a side or even an ordinal ("it's the third house
  on the left") emit nothing (convention 6).
* A spoken self-correction ("left - sorry, right - at the lights") keeps only the
  corrected word; a trailing "not the first one" adds nothing (convention 3).
  Only a handful of these are included, each with one unmistakable fix.
* A bare "go straight" / "keep straight" / "straight on please" is NL
  (convention 5 exception); a bare "go through the lights" is TNL and a bare
  "go straight at the crossroads" is NL (convention 4, default left).
* "keep going till you see the signal" and "go straight until the junction" with
  no turn after them are travel only, hence in the no-behaviour list.

Left out as ambiguous
---------------------
Roundabouts and their exits, U-turns, forks, "bear/keep left" as a lane choice,
"blocks", conditionals ("if you hit the bridge you've gone too far"), counts from
a landmark ("the second left after the church"), car-park exits, T-junction
"left or right" phrasing, and any ordinal above one right after going straight
through a junction or signal that is not part of the same count ("go through the
lights and take the second left"). Skips of one side followed by an ordinal of the
other side were also avoided.
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    "continue until the end of the road", "go past the first left and take the second", "keep straight",
    "left at the third set of lights", "make two right turns", "miss the first right", "ok",
    "skip the first set of lights and turn left at the next one", "take the first left", "take the first right",
    "take the first right take the second", "take the next left", "thanks", "turn left at the second junction",
    "your destination is on the right",
})

HANDWRITTEN_V9: list[tuple[str, str]] = [
    # --- single decisions, plain junctions -------------------------------------------
    ("Take the first left.", "L"),
    ("turn right at the next junction", "R"),
    ("Hang a left at the corner.", "L"),
    ("make a right", "R"),
    ("next left please", "L"),
    ("Take the 1st right", "R"),
    ("hook a left at the next intersection", "L"),
    ("Swing right into the side street", "R"),
    ("take the turning on the left", "L"),
    ("Head left at the crossroads", "L"),
    ("go right at the corner by the pharmacy", "R"),
    ("turn left onto Baker Street", "L"),
    ("Take the next right, there's a Tesco on the corner", "R"),
    ("bear left into the side street", "L"),
    ("veer right at the next turning", "R"),
    ("Hang a right up ahead, thanks", "R"),
    ("just turn left", "L"),
    ("Right at the junction.", "R"),
    ("tkae the frist left", "L"),
    ("trun rihgt at the next corner", "R"),
    ("TAKE THE NEXT LEFT", "L"),
    ("mAke a LeFt", "L"),
    ("could you take the left up here please", "L"),
    ("In 300 yards turn right", "R"),
    ("go about 500 m and take the first right", "R"),
    ("After five minutes or so you'll want to turn left", "L"),
    ("Follow the road to the end and turn left", "L"),
    ("continue until the end of the road then make a right", "R"),
    ("follow this road until the junction and go left", "L"),
    ("Go straight, then turn right.", "R"),
    ("keep going straight and hang a left", "L"),
    ("Take the first right onto Mill Lane, your destination is on the left", "R"),
    ("turn left and park on the right", "L"),
    ("Left at the next crossroads and then stop", "L"),
    ("right at the intersection and it's the third house on the left", "R"),
    # --- single decisions at signals ------------------------------------------------
    ("Turn left at the lights", "TL"),
    ("right at the traffic lights please", "TR"),
    ("TURN RIGHT AT THE STOPLIGHT", "TR"),
    ("hang a left at the red light", "TL"),
    ("Take a right at the signal.", "TR"),
    ("left at the traffic signal", "TL"),
    ("make a left at the next set of lights", "TL"),
    ("Keep going till you see the signal and turn left", "TL"),
    ("drive on until the lights then turn right", "TR"),
    ("When you get to the traffic light go left", "TL"),
    ("follow the road for about 2 miles and turn right at the lights", "TR"),
    ("um left at the lights I think", "TL"),
    ("turn rite at the lihgts", "TR"),
    ("Go right at the lights and you're there", "TR"),
    ("swing left at the stoplight, the office is on the right", "TL"),
    # --- ordinals, plain junctions --------------------------------------------------
    ("make a right at the 2nd intersection", "NR R"),
    ("Take the third left", "NL NL L"),
    ("second right", "NR R"),
    ("take the 2nd left", "NL L"),
    ("Turn left at the second junction.", "NL L"),
    ("turn right at the third crossroads", "NR NR R"),
    ("It's the fourth left", "NL NL NL L"),
    ("take the 3rd right onto Queen St", "NR NR R"),
    ("Hang a right at the second corner", "NR R"),
    ("second turning on the left", "NL L"),
    ("Take the third turning on the right, thank you", "NR NR R"),
    ("it's left number three", "NL NL L"),
    ("right at junction number two", "NR R"),
    ("Junction number four, turn left", "NL NL NL L"),
    ("go left at the fifth intersection", "NL NL NL NL L"),
    ("please take the second left at the crossroads", "NL L"),
    ("the second side street on the right", "NR R"),
    ("take the secnd rigth", "NR R"),
    ("THIRD LEFT", "NL NL L"),
    ("in about a mile take the second right", "NR R"),
    ("You want the second left, not the first one.", "NL L"),
    ("take the third right, not the second", "NR NR R"),
    ("Second right - not the first, the second", "NR R"),
    # --- ordinals at signals --------------------------------------------------------
    ("Go left at the second set of lights", "TNL TL"),
    ("Turn right at the 3rd traffic light", "TNR TNR TR"),
    ("take the second right at the lights", "TNR TR"),
    ("left at the third set of lights", "TNL TNL TL"),
    ("right at light number two", "TNR TR"),
    ("make a left at the second signal", "TNL TL"),
    ("Turn right at the second stoplight.", "TNR TR"),
    ("hang a left at the 4th lights", "TNL TNL TNL TL"),
    ("the second left at the traffic lights", "TNL TL"),
    ("Right at the second red light", "TNR TR"),
    # --- skips ----------------------------------------------------------------------
    ("Skip the first left and take the next one", "NL L"),
    ("ignore the first two rights, take the third", "NR NR R"),
    ("Don't take the first right, take the second", "NR R"),
    ("miss the first left then take the next", "NL L"),
    ("skip the next right, take the one after", "NR R"),
    ("Not the first right, the one after", "NR R"),
    ("pass the first left and take the second", "NL L"),
    ("skip two lefts then take the next one", "NL NL L"),
    ("Ignore the first right and take the third", "NR NR R"),
    ("don't take the first two lefts, take the next", "NL NL L"),
    ("skip the first 3 rights and turn at the fourth", "NR NR NR R"),
    ("Miss the first right.", "NR"),
    ("don't take the first left", "NL"),
    ("go past the first left and take the second", "NL L"),
    ("carry on past the first right then take the next right", "NR R"),
    ("drive past the first two lefts and turn at the third left", "NL NL L"),
    ("go past the 1st and 2nd lefts and turn at the third", "NL NL L"),
    ("pass the first right and the second right, then turn at the third", "NR NR R"),
    ("skip one right and then take the next one", "NR R"),
    ("Don't turn at the first left, take the next one", "NL L"),
    ("ignore the next left, go left at the one after", "NL L"),
    ("don't turn right at the first lights, turn right at the second", "TNR TR"),
    ("skip the first set of lights and turn left at the next one", "TNL TL"),
    ("ignore the first two signals and go right at the third", "TNR TNR TR"),
    ("miss the first left at the lights and take the next", "TNL TL"),
    # --- going straight ---------------------------------------------------------------
    ("Go straight", "NL"),
    ("keep straight", "NL"),
    ("straight on please", "NL"),
    ("go straight at the crossroads", "NL"),
    ("go through the lights", "TNL"),
    ("Straight through the next junction.", "NL"),
    ("go straight at the crossroads and then turn right", "NR R"),
    ("Go straight through the lights, then left", "TNL L"),
    ("straight on at the junction then hang a right", "NR R"),
    ("Cross two intersections and turn left", "NL NL L"),
    ("cross the junction then take the next right", "NR R"),
    ("go straight over the crossroads and take the first left", "NL L"),
    ("Go through two junctions without turning", "NL NL"),
    ("drive through the first signal without turning left", "TNL"),
    ("go through the lights without turning right", "TNR"),
    ("go straight past the first right", "NR"),
    ("Go through the first junction and turn left at the second one", "NL L"),
    ("drive through the first two junctions and turn right at the third one", "NR NR R"),
    ("pass two sets of lights and turn right at the third", "TNR TNR TR"),
    ("go through the first set of lights and turn left at the second", "TNL TL"),
    ("straight through three intersections then right", "NR NR NR R"),
    ("keep moving straight on at the crossroads and then take a left", "NL L"),
    ("straight over at the lights and then turn right", "TNR R"),
    ("Turn right after the lights", "TNR R"),
    ("left after the traffic lights", "TNL L"),
    ("go past the lights, then hang a left", "TNL L"),
    ("go straight at the signal, then turn left", "TNL L"),
    ("go straight at the lights then turn left at the next lights", "TNL TL"),
    ("Go straight at the junction, then at the lights turn right", "NR TR"),
    ("cross the junction, then don't turn right at the lights", "NR TNR"),
    ("straight through the lights then left at the next junction", "TNL L"),
    ("go straight across two sets of lights, then right", "TNR TNR R"),
    ("straight at the next 2 crossroads then left at the lights", "NL NL TL"),
    ("go through the lights and take the next right", "TNR R"),
    ("through the crossroads, through the lights, then left", "NL TNL L"),
    ("go straight on at the next junction and the next lights, then take a right", "NR TNR R"),
    ("Go straight through the next set of lights, then skip the first left and take the next", "TNL NL L"),
    ("take a left then go straight at the lights", "L TNL"),
    ("turn right then go straight through the next junction", "R NR"),
    ("Right at the lights, then straight on at the crossroads", "TR NR"),
    ("left at the junction then straight over the next two crossroads", "L NL NL"),
    ("hang a right and go straight through the next lights without turning", "R TNR"),
    # --- repetitions ------------------------------------------------------------------
    ("Turn left twice", "L L"),
    ("take two rights", "R R"),
    ("left, then left again", "L L"),
    ("right three times", "R R R"),
    ("Two lefts then a right", "L L R"),
    ("Turn left at the next two sets of lights", "TL TL"),
    ("right at the lights, and right again at the next lights", "TR TR"),
    ("take a right and an immediate right after that", "R R"),
    ("hang two lefts", "L L"),
    ("turn right twice and then left", "R R L"),
    ("go left, left again, then right", "L L R"),
    ("left at the next 3 sets of lights", "TL TL TL"),
    ("take the next right and then the next right again", "R R"),
    ("right right left", "R R L"),
    ("turn left at the lights and again at the next lights", "TL TL"),
    ("Make two right turns", "R R"),
    # --- two to five decisions, mixed --------------------------------------------------
    ("Take the next left and then the second right", "L NR R"),
    ("swing right at the lights then take the 2nd left", "TR NL L"),
    ("left at the red light then right at the next junction", "TL R"),
    ("Turn left at the crossroads then right at the traffic lights", "L TR"),
    ("first right then first left", "R L"),
    ("Take the second left and then the first right", "NL L R"),
    ("right, then left at the lights", "R TL"),
    ("make a left, then a right, then another left", "L R L"),
    ("take the third right and then left at the lights", "NR NR R TL"),
    ("Second left, then right at the second set of lights", "NL L TNR TR"),
    ("go left at the junction, right at the next one, then left at the signal", "L R TL"),
    ("hang a right at the stoplight then the second left", "TR NL L"),
    ("Turn left, then take the third right, your destination is on the right", "L NR NR R"),
    ("first left, second right", "L NR R"),
    ("right at the corner then left at the next corner", "R L"),
    ("take a left onto High Street and then a right onto Church Road", "L R"),
    ("Go right at the intersection, then left after the lights", "R TNL L"),
    ("take the second right then skip the next left and take the one after", "NR R NL L"),
    ("left at the lights, then the third right", "TL NR NR R"),
    ("turn right at the lights then left at the next lights then right", "TR TL R"),
    ("right at the 2nd junction then left at the 2nd junction", "NR R NL L"),
    ("Please take the second left at the crossroads and then right at the next intersection followed by a left", "NL L R L"),
    ("follow the road to the junction and take a right, then a left at the next crossroads", "R L"),
    ("skip the first right and take the next one, then take a right at the traffic signal", "NR R TR"),
    ("take the first left at the crossroad followed by the third right", "L NR NR R"),
    ("Take the first right and then left at the next crossroad", "R L"),
    ("go about 200 metres, turn left, then after another 5 minutes turn right", "L R"),
    ("head left at the lights, go straight at the next junction and take the next right", "TL NR R"),
    ("right then straight at the lights then right again", "R TNR R"),
    ("turn left, go straight through two junctions, then turn left again", "L NL NL L"),
    ("ok so left at the lights then second right and it's on the left", "TL NR R"),
    ("third left then two rights", "NL NL L R R"),
    ("hook a right, then hang a left at the second lights", "R TNL TL"),
    ("left at the crossroads, cross the next intersection and turn right", "L NR R"),
    ("don't take the first left, take the second, then right at the lights", "NL L TR"),
    ("take the 1st right then the 3rd left", "R NL NL L"),
    ("Right at the signal then left at the next signal", "TR TL"),
    ("left at the traffic lights, skip two rights and take the third", "TL NR NR R"),
    ("right after the lights and then left after the next lights", "TNR R TNL L"),
    ("take the second right at the lights and then the next left", "TNR TR L"),
    ("go right and then at the junction after that go left", "R L"),
    ("Go straight, then left at the lights, then right", "TL R"),
    ("second left, then go through two sets of lights and turn right", "NL L TNR TNR R"),
    ("first left, straight at the crossroads, then right", "L NR R"),
    ("Take a left and then the right after that", "L R"),
    ("right at the lights then immediately left", "TR L"),
    ("left then left at the lights then left", "L TL L"),
    ("take a right, miss the next left and go left at the one after", "R NL L"),
    ("turn left at the 2nd intersection then right at the lights then left again", "NL L TR L"),
    ("Make a right at the lights, then a left, then the second right", "TR L NR R"),
    ("go straight past 2 lefts and take the third", "NL NL L"),
    ("second right then left at the third set of lights", "NR R TNL TNL TL"),
    ("turn left and then take the second turning on the right", "L NR R"),
    ("take the next left, the next right, and then the next left", "L R L"),
    ("swing left at the corner, then right at the red light", "L TR"),
    ("right at the lights, left at the junction after that, then right at the next lights", "TR L TR"),
    ("take the left - sorry, the right - at the next junction", "R"),
    ("turn left at the lights, no wait, right at the lights", "TR"),
    ("take the second left, sorry I mean the third left", "NL NL L"),
    ("hang a left then a right then park on the left", "L R"),
    ("ok take the next right and then the first left after that thanks", "R L"),
    ("go left at the lights then go straight at the crossroads", "TL NL"),
    ("left at the crossroads then right at the crossroads then left", "L R L"),
    ("take the next right then left at light number three", "R TNL TNL TL"),
    ("turn right and then turn right again at the next lights", "R TR"),
    ("make a left and then a left at the lights", "L TL"),
    ("cross 2 junctions then take the next left then right", "NL NL L R"),
    ("go right at the 2nd crossroads, then straight across the lights, then right", "NR R TNR R"),
    ("take the third left at the crossroads then first right", "NL NL L R"),
    ("turn left then hang a right at the lights and then the second left", "L TR NL L"),
    ("next right, next right, next left", "R R L"),
    ("turn left, turn right, go straight at the lights and turn left", "L R TNL L"),
    ("left at the junction then go straight and turn right", "L R"),
    ("skip the first junction, take the right at the second", "NR R"),
    ("go through the first junction and turn left at the second", "NL L"),
    ("left at the intersection then the 2nd set of lights turn right", "L TNR TR"),
    # --- long instructions (7-15 decisions) ------------------------------------------
    ("Take the second left, then the third right, then left at the lights, turn right twice and you're there",
     "NL L NR NR R TL R R"),
    ("Right at the first set of lights, then the second left, go straight at the next crossroads, right at the next junction, then left at the third set of lights",
     "TR NL L NR R TNL TNL TL"),
    ("ok so first left, first right, second left, right at the lights, then skip two lefts and take the next one, it's on your right",
     "L R NL L TR NL NL L"),
    ("Go straight through three sets of lights, then turn left at the next lights, then take the third right and the second left",
     "TNL TNL TNL TL NR NR R NL L"),
    ("turn right, then left, then right, then left again, then right at the signal, then left at the next signal, then straight on at the crossroads and take the next right",
     "R L R L TR TL NR R"),
    ("Take the first right after about a mile, then the second right, go past the lights, then left, left again, then the 3rd right, and park on the left",
     "R NR R TNL L L NR NR R"),
    ("Left at the crossroads, right at the lights, left at the next lights, straight through the next set of lights, right at the one after, then two lefts and a right",
     "L TR TL TNR TR L L R"),
    ("skip the first two lefts and take the third, then the second right, then turn left at the 2nd traffic light, then go straight at the junction and turn right, then left at the lights",
     "NL NL L NR R TNL TL NR R TL"),
    ("Turn left at the 4th intersection, then right at the third, then left at the second set of lights and right at the next lights",
     "NL NL NL L NR NR R TNL TL TR"),
    ("Right, right again, left, then the second left, the second right, left at the lights, right at the next lights, then go straight through two junctions and take the first left, then a right and you've arrived",
     "R R L NL L NR R TL TR NL NL L R"),
    ("first left, third right, second left, fourth right, left at the lights",
     "L NR NR R NL L NR NR NR R TL"),
    ("Go through the first three sets of lights without turning, turn right at the fourth, then take the next left, then skip one right and take the next, and finally left at the traffic light",
     "TNR TNR TNR TR L NR R TL"),
    ("keep going till you see the signal and turn left, follow the road till the junction and take a right, then the next left, then right at the second lights, then left twice",
     "TL R L TNR TR L L"),
    ("at the lights turn right, at the next lights turn right again, then third left, then go past two junctions and turn right at the third, then left at the stoplight",
     "TR TR NL NL L NR NR R TL"),
    ("Take the 2nd right, go straight over the crossroads, then the first left, then straight through the lights, then right, then skip the next left and take the one after, then right at the red light",
     "NR R NL L TNR R NL L TR"),
    ("left left right then second right then left at the lights then right at the lights then left left",
     "L L R NR R TL TR L L"),
    ("Turn left at the fifth junction, then right at the fourth, then left at the third set of lights, then right at the next lights, then two lefts",
     "NL NL NL NL L NR NR NR R TNL TNL TL TR L L"),
    ("ignore the first three rights, take the fourth, then take the third left, and at the lights make a right, then skip the next left, take the next one",
     "NR NR NR R NL NL L TR NL L"),
    ("So from here take the next right, go about 2 km, turn left at the lights, then straight through the next two sets of lights, right at the third, second left, and it's the big white building on the right",
     "R TL TNR TNR TR NL L"),
    ("Hook a right, then left at the 3rd lights, then right twice, then left at the next set of lights, then go through the junction and take the next right, then left",
     "R TNL TNL TL R R TL NR R L"),
    ("second left, second right, second left, second right, then left at the lights",
     "NL L NR R NL L NR R TL"),
    ("Go straight at the next two crossroads, then left, then right at the lights, then left at the lights after that, then right, then right again, then left, and stop outside the bakery",
     "NL NL L TR TL R R L"),
    ("Take a left at the signal, go straight at the next signal, left at the one after that, then miss the first two rights and take the third, then straight on at the crossroads and left",
     "TL TNL TL NR NR R NL L"),
    ("make the first right, then the second left, then the third right, then the first left at the lights, then go past the lights and turn right",
     "R NL L NR NR R TL TNR R"),
    ("Take the first left, go straight through two sets of lights, turn right at the third set, take the second left, right, left at the next signal, right at the one after, and then its on ur left",
     "L TNR TNR TR NL L R TL TR"),
    ("turn right three times, then left three times, then right at the lights",
     "R R R L L L TR"),
    ("take the 2nd left then the 2nd right then left at the lights then skip the next right and take the one after then left then left again then right at the second set of lights",
     "NL L NR R TL NR R L L TNR TR"),
]

HANDWRITTEN_V9_NO_BEHAVIOUR: list[str] = [
    "follow the road",
    "Just keep following this road for a couple of miles",
    "continue until the end of the road",
    "Your destination is on the right.",
    "park on the left please, thanks",
    "thanks!",
    "hmm hang on let me check the map",
    "asdf jkl qwerty",
    "go straight until the junction",
    "keep going straight till you see the signal",
    "drive for about ten minutes",
    "ok",
    "Stop here please",
    "it's the blue house on the left",
    "Head towards the city centre",
    "follow the road until the lights",
]
