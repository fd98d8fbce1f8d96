"""Hand-written validation set v6: 433 route instructions with gold Table I encodings, and 24 that name no
junction decision (must be refused).

A **validation split**, like v3-val, v4 and v5: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a fourth helper engineer in session 9, after the v5 readings had been made, without seeing any
other hand-written set or project file but the conventions of :mod:`kitti_lang.language.tokens` and the paper; it
stresses sentence structure (place first, nested skips, explicit counting, numbered lists, plans split across
sentences with pronouns). It was measured once, with the gold as written, before anything was changed for it
(reports/nle.md, notes of session 9): the encoder of 7250410 read 412 of 457 (90.15 %; 391 of the 433
instructions), the model alone 388, the rule parser 405. :data:`IN_TRAINING_SPLIT` lists its texts that the
generated training split also holds.

The writer's own notes follow.

Hand-written validation set v6: spoken/typed driving directions with gold encodings.

Author: a helper session of kitti-lang, 2026-12-22. Written by hand in one sitting.

Rules written under
-------------------
* Sources read, and nothing else of the project: the module docstring of
  kitti_lang/language/tokens.py (the eight tokens and conventions 1-10) and the paper text
  (Tables I and II, Section III.A). No corpus generator, rule parser, model, test, report or other
  hand-written set was opened; no encoder, model or parser was run on these sentences. Python was
  used only to check token spelling, the 1-15 length range and duplicate texts (after lower-casing
  and stripping punctuation).
* Every gold was worked out by hand, decision by decision, under conventions 1-10.
* Tokens: L R NL NR TL TR TNL TNR, space-separated, 1 to 15 per gold.
* Size: 433 (text, gold) pairs, 59 of them with 7-15 tokens; 24 no-behaviour texts.

Convention choices made where the docstring left room
-----------------------------------------------------
1. N = 1 for "next", "first", "1st", "the", "a", "an immediate", "a quick", "the one after that"
   (after a turn). N = 2 for "the left after next", "the next left but one", "not the next left but
   the one after", "left number two".
2. Plain junctions: junction, crossroads, intersection, T-junction / T-intersection, turning,
   side road, "road/street on the left", "the cross(ing)" (non-native), "the end of the road/drive".
   Signals: lights, set(s)/lot(s) of lights, traffic light(s), (traffic) signal, light, stoplight,
   robot(s) (South African).
3. "Turn X at the end of the road" / "at the T-junction" / "when you reach the crossroads, turn X"
   = the first X (X), as in convention 5 and Table II.
4. After a turn, ordinals count afresh from that turn (the paper's "second right and then third
   left" = NR R NL NL L); so "right at the lights, then the second left" = TR NL L and
   "the fourth right, then left at the second set of lights" = NR NR NR R TNL TL.
   "At the lights after that" / "the one after that" after a turn = the next one = N 1.
5. Convention 2's "after the lights" is extended to a count: "after the second set of lights, turn
   left" = TNL TNL L; "once you're past the lights, take the next right" = TNR R;
   "go through two sets of lights, then turn left" (no "at the third") = TNL TNL L, i.e. the turn is
   a plain one after the passed signals, exactly as "turn left after the lights".
6. "Go through / pass / skip / count N junctions (or lights), then turn X" with no ordinal on the
   turn = N x N? (side by convention 4) then X; with "at the (N+1)th" it is the same count
   (convention 3), e.g. "count four junctions and turn left at the fifth" = NL NL NL NL L.
7. Skipping one side and then taking "the next" of the other side: "skip the first two lefts, then
   take the next right" = NL NL R (convention 3, "next" counted from the skipped ones).
8. "Don't turn at the first lights, go left at the second" and "don't turn there" take the side from
   convention 4 (the nearest side named after), e.g. TNL TL.
9. Step labels are not ordinals: "step one:", "1)", "1.", "(a)", "Turn 1:", "number one,",
   "firstly / secondly / thirdly", "First, ... Second, ... Third, ..." (each followed by a complete
   decision of its own), "First thing: ... Second thing: ...", "Two things: ...", "Three turns: ...".
10. Discourse-marker "Right," / "Alright," / "That's right," at the start emits nothing; "right in
   front of you", "right there", "left to go", "I left my ..." are not turns.
11. Arrival remarks emit nothing even when they carry an ordinal and a side ("it's the third house on
   the right", "the second building on the left", "it's on your right").
12. "Go straight" / "just go straight" used as travel inside a plan with a turn emits nothing
   ("turn left at the lights and then just go straight" = TL); as the whole instruction it is NL
   (convention 5's exception). "Go straight and take the third left only" = NL NL L.
13. Distances and times ("in 200 yards", "after about a mile", "drive for ten minutes") are travel.
14. Street names, shops and pubs appear only as decoration of a junction already fixed by an ordinal,
   "next", or a signal ("the second right onto Elm Street", "left at the lights by the McDonald's").
15. Repetition: "left twice at the lights" / "go right at the lights twice" = TL TL / TR TR;
   "take the third right twice" = NR NR R NR NR R; "three lefts and three rights, alternating,
   starting with a left" = L R L R L R; "left, left and left again" = L L L.
16. "There are four sets of lights; at the last one, turn left" = the fourth = TNL TNL TNL TL.
17. A passenger's question is kept only when it names no side ("Which way now?", "How do I get to
   the station?"); the answer carries the plan.
18. "Take left from the signal", "take right in the third street", "left in traffic light"
   (non-native) = turn left at the signal / the third right / left at the signal.

Left out as ambiguous under the conventions
-------------------------------------------
* Roundabouts, exits, U-turns, forks, "bear / keep left", lanes, "blocks", stop signs and pedestrian
  crossings (not clearly a junction or a signal).
* Conditionals ("if you reach the bridge you've gone too far", "if I were you ...").
* Counts made from a landmark ("the first left after the church", "turn at the pub",
  "turn left onto Main Street" used as the anchor, "go past the school and turn left"), and
  "the first/second left after the lights" as an ordinal count (only the plain "after the lights",
  "past the lights ... next" forms are used).
* An ordinal above one right after going straight through a junction or signal not in the same count
  ("go through the lights and take the second left"), and mixed-kind counts ("pass two junctions and
  turn left at the third lights", "skip the lights and take the second right").
* "Right at the first set of lights and left at the second set" (does "second" count from the start
  or from the turn?), and junction-number plans that span a turn ("first junction straight, second
  left, third right").
* Self-repairs ("the third right, no sorry, the second"), "Right then, first left" (turn or
  discourse marker?), either/or questions answered with a side ("Left or right at the lights?"
  "Right."), "left then right at the lights" (which turn is at the lights?).
* Deictic references ("turn here", "this left", "that one"), "turn left before the lights",
  "the last left before ...", "the third left before the lights".
* "Take a left, a left and a third left" ("third" as count or ordinal?).
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    "at the next intersection make a left", "just go straight", "keep straight", "ok", "take the first left",
    "take the first right", "take the next two lefts", "turn left at the end of the road",
    "your destination is on the right",
})

HANDWRITTEN_V6: list[tuple[str, str]] = [
    # ------------------------------------------------------------------
    # 1. Place first, then the action
    # ------------------------------------------------------------------
    ("at the second set of lights, hang a left", "TNL TL"),
    ("when you get to the crossroads, go right", "R"),
    ("once you're past the lights, take the next right", "TNR R"),
    ("At the lights, go left.", "TL"),
    ("At the third junction, turn right.", "NR NR R"),
    ("When you reach the end of the road, turn left.", "L"),
    ("At the next intersection, make a left.", "L"),
    ("When you come to the second crossroads, turn right.", "NR R"),
    ("At the fourth set of lights, go right.", "TNR TNR TNR TR"),
    ("Once you hit the traffic lights, take a right, and then at the next junction go left.", "TR L"),
    ("When you get to the T-junction go left, and at the lights after that go right.", "L TR"),
    ("At the first crossroads go straight over, and at the second one turn left.", "NL L"),
    ("At the lights go straight on, then at the next lights turn right.", "TNR TR"),
    ("At the crossroads, straight across; at the lights, left.", "NL TL"),
    ("At the end of this road, right; at the end of that one, left.", "R L"),
    ("Once you're through the lights, first left.", "TNL L"),
    ("Once you've gone through two sets of lights, take the next right.", "TNR TNR R"),
    ("At the second intersection hang a right, and at the third light after that hang a left.", "NR R TNL TNL TL"),
    ("At the next set of lights, right, and then at the one after that, right again.", "TR TR"),
    ("When you see the lights, turn left.", "TL"),
    ("When you reach the crossroads, go straight over, then turn right.", "NR R"),
    ("At the third set of lights turn left, and then at the second junction turn right.", "TNL TNL TL NR R"),
    ("At the first lights, go straight. At the second lights, turn left.", "TNL TL"),
    ("Coming up to the crossroads, you're going left.", "L"),
    ("At the next junction you'll turn right, then at the lights you'll turn left.", "R TL"),
    ("Where the road ends, go left, and at the next lights go right.", "L TR"),
    ("at the 2nd intersection turn rt", "NR R"),
    ("once ur past the lights take the 1st left", "TNL L"),
    ("After the lights, turn right.", "TNR R"),
    ("After the second set of lights, turn left.", "TNL TNL L"),
    ("At the third crossroads turn left, and then at the next crossroads go straight across.", "NL NL L NL"),
    ("When you get to the lights you go left, and when you get to the next lights you go left again.", "TL TL"),
    ("At the fifth junction, left.", "NL NL NL NL L"),
    ("Soon as you get to the signal, turn right.", "TR"),
    ("On reaching the second traffic signal, turn left.", "TNL TL"),
    # ------------------------------------------------------------------
    # 2. Skips, nested or reordered
    # ------------------------------------------------------------------
    ("don't take the first two rights; the third one is yours", "NR NR R"),
    ("you want the third left – ignore the first two", "NL NL L"),
    ("Skip the first right and take the third.", "NR NR R"),
    ("Skip the first left, then take the next one.", "NL L"),
    ("Ignore the first two lefts and take the next.", "NL NL L"),
    ("Pass the first left and take the second.", "NL L"),
    ("Miss the first right, take the second, then turn left at the lights.", "NR R TL"),
    ("Don't take the first left, and don't take the second either – take the third.", "NL NL L"),
    ("Go past the first and second rights and take the third.", "NR NR R"),
    ("Go by the first left and the second left and turn at the third one.", "NL NL L"),
    ("Skip three rights, then take the next one.", "NR NR NR R"),
    ("Ignore the first set of lights and turn right at the second.", "TNR TR"),
    ("Skip the first two sets of lights, then go left at the third.", "TNL TNL TL"),
    ("Don't turn left at the first lights; turn left at the second.", "TNL TL"),
    ("Don't turn right at the first set of lights, or the second, but at the third.", "TNR TNR TR"),
    ("skip the 1st left n take the 2nd", "NL L"),
    ("Pass two lefts and take the third.", "NL NL L"),
    ("Skip the next right.", "NR"),
    ("Don't take the first right.", "NR"),
    ("Don't turn left at the lights.", "TNL"),
    ("Don't go left at the lights, go left at the next junction.", "TNL L"),
    ("Ignore the first two rights, take the third, and then ignore the first left and take the second.", "NR NR R NL L"),
    ("Skip the first left, take the second, skip the first right, take the second.", "NL L NR R"),
    ("Miss out the first two turnings on the left and take the third.", "NL NL L"),
    ("Don't take the first turning on the right, take the next one.", "NR R"),
    ("Leave the first left and take the second.", "NL L"),
    ("Forget the first right, it's the second right you want.", "NR R"),
    ("It's not the first left, it's the second.", "NL L"),
    ("Not the first right, not the second, the third.", "NR NR R"),
    ("The first right is a dead end, so skip it and take the next right.", "NR R"),
    ("Skip the first lights and turn left at the next lights.", "TNL TL"),
    ("Pass the first two junctions and turn right at the third.", "NR NR R"),
    ("Go straight past the first two junctions and turn left at the third.", "NL NL L"),
    ("Skip the first two lefts, then take the next right.", "NL NL R"),
    ("Don't take the first right at the lights, take the next right at the lights.", "TNR TR"),
    ("Skip the lights and take the next left.", "TNL L"),
    ("Take the left after next.", "NL L"),
    ("It's the right after next.", "NR R"),
    ("Take the next left but one.", "NL L"),
    ("Not the next right but the one after.", "NR R"),
    ("You should take the third right, not the second one.", "NR NR R"),
    ("Don't take the first left.", "NL"),
    # ------------------------------------------------------------------
    # 3. Explicit counting
    # ------------------------------------------------------------------
    ("count the junctions: one, two, and at the third turn left", "NL NL L"),
    ("It's the fourth turning on your right.", "NR NR NR R"),
    ("Count the lights: the first one straight through, the second one straight through, the third one turn right.", "TNR TNR TR"),
    ("It's the third road on the left.", "NL NL L"),
    ("You'll pass two turnings on the right; take the third.", "NR NR R"),
    ("Count the lefts – one, two, three – and take the third.", "NL NL L"),
    ("Take the fifth left.", "NL NL NL NL L"),
    ("It's the sixth right.", "NR NR NR NR NR R"),
    ("Left number two, then right number three.", "NL L NR NR R"),
    ("Junction number three, right.", "NR NR R"),
    ("the 3rd set of lights, turn left there", "TNL TNL TL"),
    ("There are four sets of lights; at the last one, turn left.", "TNL TNL TNL TL"),
    ("You go through three junctions, and at the fourth you turn right.", "NR NR NR R"),
    ("It's the second turn on your left, then the first on your right.", "NL L R"),
    ("Count two sets of lights, then at the third set turn right.", "TNR TNR TR"),
    ("Count four side roads on the left and turn into the fifth.", "NL NL NL NL L"),
    ("One junction, two junctions, then left at the third.", "NL NL L"),
    ("Right number one, then left number four.", "R NL NL NL L"),
    ("It's the third set of lights you want, and you go left there.", "TNL TNL TL"),
    ("The turning you want is the fourth on the left.", "NL NL NL L"),
    ("Go past the first, second and third lefts, and turn at the fourth.", "NL NL NL L"),
    ("Drive past the first right and the second right, then turn into the third.", "NR NR R"),
    ("Go through the first and second sets of lights and turn left at the third.", "TNL TNL TL"),
    ("Go through the first, second and third junctions and turn right at the fourth.", "NR NR NR R"),
    # ------------------------------------------------------------------
    # 4. Mixes of signals and plain junctions
    # ------------------------------------------------------------------
    ("left at the lights, then the second right, then straight through the next lights and left at the one after", "TL NR R TNL TL"),
    ("Right at the lights, second left, then first right.", "TR NL L R"),
    ("Take the second left, then right at the second set of lights.", "NL L TNR TR"),
    ("First right, then left at the lights, then the third left.", "R TL NL NL L"),
    ("Straight through the first lights, left at the second, then first right.", "TNL TL R"),
    ("Go left at the crossroads, right at the lights, and then left again at the next lights.", "L TR TL"),
    ("Turn right at the signal, then second left, then left at the next signal.", "TR NL L TL"),
    ("Take the third right, then at the lights turn left.", "NR NR R TL"),
    ("Second left, second right, second left.", "NL L NR R NL L"),
    ("At the lights go right, then first left, then straight over the crossroads and right at the lights after that.", "TR L NR TR"),
    ("Take the first left, then the first right, then left at the lights.", "L R TL"),
    ("Go right at the second intersection, go left at the third set of lights, and then go right.", "NR R TNL TNL TL R"),
    ("Turn left at the traffic light, then turn right at the second junction.", "TL NR R"),
    ("Go through the lights, turn left at the next junction, then right at the next lights.", "TNL L TR"),
    ("Left at the lights and then straight on at the crossroads.", "TL NL"),
    ("Right at the lights, then straight across the next junction.", "TR NR"),
    ("Turn right, go straight through the next set of lights, and turn left at the following set.", "R TNL TL"),
    ("Take the 2nd right, then go straight through 2 sets of lights, then turn left.", "NR R TNL TNL L"),
    ("Left at the lights, right at the lights, left at the lights.", "TL TR TL"),
    ("First left, then right at the second set of lights, then left at the crossroads.", "L TNR TR L"),
    ("Take a right at the stoplight, a left at the next stoplight, and then your second right.", "TR TL NR R"),
    ("Straight over the first crossroads, right at the second, then left at the lights.", "NR R TL"),
    ("Go left at the lights and then take the third right.", "TL NR NR R"),
    ("Second right, then through two sets of lights, then left at the third set.", "NR R TNL TNL TL"),
    ("Right at the end of the road, left at the lights, then the fourth right.", "R TL NR NR NR R"),
    ("Left at the lights, then the next right, and then the next right again.", "TL R R"),
    ("Go straight at the lights, turn right at the next junction, go straight at the next lights, and turn left at the junction after.", "TNR R TNL L"),
    ("Go straight over two crossroads and then turn right at the lights.", "NR NR TR"),
    ("Turn left, go straight over the next crossroads, and then go straight through the lights.", "L NL TNL"),
    ("Go straight at the first junction, then turn right at the lights.", "NR TR"),
    ("Turn right at the lights, go straight over the crossroads, then take the next left.", "TR NL L"),
    ("Straight over the crossroads, straight through the lights, then right.", "NR TNR R"),
    ("Go straight through the lights and don't turn right at the next junction either, then take the next left.", "TNR NR L"),
    ("Cross two intersections and hang a right.", "NR NR R"),
    ("Cross the lights and turn left at the next junction.", "TNL L"),
    ("Straight through the lights and then straight over the crossroads.", "TNL NL"),
    ("Go straight through the next two junctions.", "NL NL"),
    # ------------------------------------------------------------------
    # 5. Repetitions
    # ------------------------------------------------------------------
    ("left, left and left again", "L L L"),
    ("It's two rights in a row.", "R R"),
    ("Turn right three times.", "R R R"),
    ("Take the next two lefts.", "L L"),
    ("Turn left at the next two sets of lights.", "TL TL"),
    ("Go right, then right again.", "R R"),
    ("Left twice, then right twice.", "L L R R"),
    ("Turn left, then left again, then right.", "L L R"),
    ("Three rights at the lights, one after the other.", "TR TR TR"),
    ("Take the second left, and then the second left again.", "NL L NL L"),
    ("Go right at the lights twice.", "TR TR"),
    ("Take a left, then another left, then another.", "L L L"),
    ("Left four times.", "L L L L"),
    ("Two lefts and two rights.", "L L R R"),
    ("Turn right at the next three sets of lights.", "TR TR TR"),
    ("right right left", "R R L"),
    ("Take the third right twice.", "NR NR R NR NR R"),
    ("Go right, right, left, right.", "R R L R"),
    ("Two lefts, then right at the lights, then two more lefts.", "L L TR L L"),
    ("Left at the lights, and again at the next lights.", "TL TL"),
    ("Take two rights and then the second left.", "R R NL L"),
    ("Right twice, then left at the lights twice.", "R R TL TL"),
    ("Turn left at the next three junctions.", "L L L"),
    ("Take two lefts and a right.", "L L R"),
    ("It's three lefts and three rights, alternating, starting with a left.", "L R L R L R"),
    # ------------------------------------------------------------------
    # 6. Numbered lists and bullet-like speech
    # ------------------------------------------------------------------
    ("Step one: left at the lights. Step two: second right. Step three: first left.", "TL NR R L"),
    ("1) right at the crossroads 2) left at the lights 3) third right", "R TL NR NR R"),
    ("First, take the second left. Second, turn right at the lights. Third, take the next left.", "NL L TR L"),
    ("- 2nd left - right at lights - next right", "NL L TR R"),
    ("Right, here's the plan: one, left at the crossroads; two, right at the lights; three, third left.", "L TR NL NL L"),
    ("First thing: turn left. Second thing: turn right at the lights. Last thing: take the second left.", "L TR NL L"),
    ("Directions: (a) left at the junction, (b) through two sets of lights, (c) right at the third set.", "L TNR TNR TR"),
    ("Turn 1: right. Turn 2: left at the signal. Turn 3: the fourth right.", "R TL NR NR NR R"),
    ("So, number one, take the first right. Number two, at the lights, left. Number three, second right.", "R TL NR R"),
    ("1. L at lights 2. 2nd R 3. 1st L", "TL NR R L"),
    ("Step 1 - straight over the crossroads. Step 2 - right at the lights.", "NR TR"),
    ("firstly go right, secondly go left at the lights, thirdly take the second right", "R TL NR R"),
    ("To start with, take the third left. After that, left at the lights. Finally, the next right.", "NL NL L TL R"),
    ("Okay so: left. Then right. Then left at the lights. Then straight through the next lights. Then right.", "L R TL TNR R"),
    ("Two things: second left, then right at the lights.", "NL L TR"),
    ("Three turns: left, right, left.", "L R L"),
    ("Just two turns: right at the lights and then the fourth left.", "TR NL NL NL L"),
    # ------------------------------------------------------------------
    # 7. Directions split across sentences, with pronouns
    # ------------------------------------------------------------------
    ("You'll see some lights. Go straight through them. Then take the next right.", "TNR R"),
    ("There's a crossroads just ahead. Turn left there.", "L"),
    ("You'll come to some traffic lights. Turn right at them. Then take the second left.", "TR NL L"),
    ("There are two sets of lights. Go through both of them. Then turn left.", "TNL TNL L"),
    ("You'll pass a turning on the right. Don't take it. Take the next one.", "NR R"),
    ("There's a left turn coming up. Ignore it. The one after that is ours.", "NL L"),
    ("Look for the lights. When you get there, go left.", "TL"),
    ("You'll reach a T-junction. Go right. Then there are some lights; go left at those.", "R TL"),
    ("The first right is a private road. Skip it. Take the second one.", "NR R"),
    ("There's a set of lights, then another set. Turn right at the second one.", "TNR TR"),
    ("See the crossroads up ahead? Go straight over it. Then left at the lights.", "NL TL"),
    ("You'll see a left. Don't take that one. Take the next left, and then right at the lights.", "NL L TR"),
    ("You pass two junctions. At the third, go left.", "NL NL L"),
    ("Go up to the lights. Turn left. Then it's the third right.", "TL NR NR R"),
    ("The lights are about a mile on. Go straight through them and take the next left.", "TNL L"),
    ("There'll be a road on your left. Take it. Then there'll be one on your right. Take that too.", "L R"),
    ("You come to a crossroads. You go straight over it. You come to another crossroads. You turn right.", "NR R"),
    ("At the lights you'll want to go left. After that, you want the third right. It's just past a garage.", "TL NR NR R"),
    ("There's a junction. Go left. There's another junction. Go left again. Then there are lights. Go right.", "L L TR"),
    ("Head for the lights. Turn right at them. Then keep going and take the first left.", "TR L"),
    ("You'll see a set of lights. Don't turn there. Go on to the next set and turn left.", "TNL TL"),
    ("The road ends at a T-junction. Turn left. About a mile later you hit the lights. Turn right.", "L TR"),
    ("Take the next right. It's a narrow road. Follow it to the end. Then turn left.", "R L"),
    # ------------------------------------------------------------------
    # 8. Conversational framing
    # ------------------------------------------------------------------
    ("So what you do is, you take the second left and then it's right at the lights.", "NL L TR"),
    ("The way I'd go is left at the lights, then the third right.", "TL NR NR R"),
    ("'How do I get to the station?' 'Take the first right, then left at the lights.'", "R TL"),
    ("Which way now? Next left.", "L"),
    ("Where do I turn? Second right, mate.", "NR R"),
    ("What I'd do is go straight through the lights and take the next left.", "TNL L"),
    ("Honestly, the easiest way is right at the lights, then left, then left again.", "TR L L"),
    ("Do you know the way? Yeah, it's second left then first right.", "NL L R"),
    ("Okay so basically you want to take the second right.", "NR R"),
    ("What you're gonna do is hang a left at the light, then a right at the next light.", "TL TR"),
    ("Are we close? Yeah, just the next right and then left at the lights.", "R TL"),
    ("Me? I'd go left at the crossroads and then straight through the next two lots of lights.", "L TNL TNL"),
    ("I usually go second right, then right at the lights – it's quicker.", "NR R TR"),
    ("Mum said to take the third left and then the first right.", "NL NL L R"),
    ("So you turn left, yeah, and then you take the second right, yeah, and then left at the lights.", "L NR R TL"),
    ("Trust me, it's left at the lights, then left again at the next lights.", "TL TL"),
    ("Let me think... right at the end, then second left. Yeah, that's it.", "R NL L"),
    ("Basically it's just the fourth left.", "NL NL NL L"),
    ("OK, listen carefully: first right, second left, third right.", "R NL L NR NR R"),
    ("You're going to want to take a left at the intersection, and then your second right.", "L NR R"),
    ("Easiest is to go through the lights, then hang a right.", "TNR R"),
    ("Yeah so from here you just go straight over the crossroads then take the next left.", "NL L"),
    ("How do we get back to the motorway? Right at the lights, then the second left, and follow the signs.", "TR NL L"),
    ("Can you tell me the way to the hospital? Sure – third left, then right at the lights.", "NL NL L TR"),
    ("Right, so the way you go is second left, then left at the lights.", "NL L TL"),
    ("Alright, take the next right, then it's the second left.", "R NL L"),
    ("That's right, you take the third left and then the next right.", "NL NL L R"),
    ("Good question. I'd take the fourth right, then left at the second set of lights.", "NR NR NR R TNL TL"),
    ("Where's the petrol station? Go left at the lights and it's right in front of you.", "TL"),
    ("No worries, it's easy: second right, first left, and you're there.", "NR R L"),
    # ------------------------------------------------------------------
    # 9. British, American, Australian, Indian, South African, Irish usage
    # ------------------------------------------------------------------
    ("Take the second turning on the left, then right at the lights.", "NL L TR"),
    ("Straight on at the crossroads, then first left.", "NL L"),
    ("Turn right at the junction, then left at the next set of lights.", "R TL"),
    ("Carry on over the crossroads and take the next right.", "NR R"),
    ("Straight over at the lights, then the next left.", "TNL L"),
    ("Cut through by taking the third left.", "NL NL L"),
    ("Take the next right, then straight over two sets of lights, then left.", "R TNL TNL L"),
    ("Turn left at the T-junction, then it's the second on your right.", "L NR R"),
    ("Make a left at the light, then a right at the second intersection.", "TL NR R"),
    ("Hang a right at the stoplight and then make your third left.", "TR NL NL L"),
    ("Take a right at the next intersection.", "R"),
    ("Make a right, then a quick left.", "R L"),
    ("Go through two lights and make a left at the third.", "TNL TNL TL"),
    ("Swing a left at the next intersection, then hang a right at the light.", "L TR"),
    ("Chuck a left at the lights, then chuck a right.", "TL R"),
    ("Take the second left, mate, then right at the lights, no worries.", "NL L TR"),
    ("Chuck a right at the T-intersection, then the second left.", "R NL L"),
    ("Turn left at the lights then it's the second on your right.", "TL NR R"),
    ("Take left from the signal, then second right.", "TL NR R"),
    ("Go straight and take the third left only.", "NL NL L"),
    ("At the signal take right, then after that take left.", "TR L"),
    ("Take the second right, then straight only at the next signal, then left at the signal after that.", "NR R TNL TL"),
    ("Turn left at the robots, then right at the next robot.", "TL TR"),
    ("Take the second left there, and then it's right at the lights, so it is.", "NL L TR"),
    # ------------------------------------------------------------------
    # 10. Non-native speakers
    # ------------------------------------------------------------------
    ("You must take second street on right side, after go left in traffic light.", "NR R TL"),
    ("Please go to right in first crossing, then left in the second crossing.", "R NL L"),
    ("Turn to left at signal and after take the third street to right.", "TL NR NR R"),
    ("Is need to pass two traffic light and in third one turn right.", "TNR TNR TR"),
    ("first you turn left, after in the lights you turn the right", "L TR"),
    ("You go right direction on next junction, then go straight in the signal, then left.", "R TNL L"),
    ("Take please the second left and after the first right.", "NL L R"),
    ("turn right on the cross, then left on the second cross", "R NL L"),
    ("Go left in the lights and then you take right in the third street.", "TL NR NR R"),
    ("You not take first right, you take second right.", "NR R"),
    # ------------------------------------------------------------------
    # 11. Texting shorthand and typos
    # ------------------------------------------------------------------
    ("2nd L then R at lights", "NL L TR"),
    ("take 1st r, then l @ the lights", "R TL"),
    ("left at lights, 3rd right, then 1st left thx", "TL NR NR R L"),
    ("R at the lights then 2nd L", "TR NL L"),
    ("go thru the lights n take next left", "TNL L"),
    ("skip 1st 2 rights, take 3rd", "NR NR R"),
    ("L, L, then R", "L L R"),
    ("rt at lights, lft at next lights", "TR TL"),
    ("3rd L, 2nd R, u cant miss it", "NL NL L NR R"),
    ("lft @ lights thn 4th rt", "TL NR NR NR R"),
    ("tak the secnd rihgt", "NR R"),
    ("trun left at the trafic lights", "TL"),
    ("Go stright thru the lihgts and then tkae the next rigth", "TNR R"),
    ("tunr rigth at the thrid junction", "NR NR R"),
    ("seocnd left then frist right", "NL L R"),
    ("Tkae the frist left then rihgt at the lgihts", "L TR"),
    # ------------------------------------------------------------------
    # 12. Voice transcripts (no punctuation), capitals, fillers
    # ------------------------------------------------------------------
    ("um so take the uh second left and then um right at the lights", "NL L TR"),
    ("okay go left at the lights then right then left again", "TL R L"),
    ("so go straight through the first lights and then at the second lights turn right and then its the next left", "TNR TR L"),
    ("right at the lights left at the next lights and then the second right", "TR TL NR R"),
    ("yeah just keep going and take the fourth left", "NL NL NL L"),
    ("turn left at the lights then take the second right then go straight at the crossroads then its the first left", "TL NR R NL L"),
    ("so its left left and then right at the lights", "L L TR"),
    ("TURN LEFT AT THE LIGHTS THEN SECOND RIGHT", "TL NR R"),
    ("Take The Third Left", "NL NL L"),
    ("Right At The Crossroads, Then Left.", "R L"),
    ("SKIP THE FIRST LEFT AND TAKE THE NEXT ONE", "NL L"),
    ("go LEFT at the LIGHTS, then the SECOND right", "TL NR R"),
    ("Um, so, like, take the first right, yeah?", "R"),
    ("Please take the second left, thank you.", "NL L"),
    ("Er, left at the lights, I think, then, er, the next right.", "TL R"),
    ("Just, you know, hang a left at the second set of lights, basically.", "TNL TL"),
    # ------------------------------------------------------------------
    # 13. Arrival remarks at the end
    # ------------------------------------------------------------------
    ("Take the second left and it's the third house on the right.", "NL L"),
    ("Right at the lights, then first left, and we're on the left after the shop.", "TR L"),
    ("Third right, then you'll see the hotel on your left.", "NR NR R"),
    ("Left at the lights and park on the right.", "TL"),
    ("Go right at the crossroads and then stop.", "R"),
    ("Take the next left, and your destination is the second building on the left.", "L"),
    ("Left at the second set of lights and the school is right there on your right.", "TNL TL"),
    ("Second right, then first left, and the car park is the first entrance on your right.", "NR R L"),
    ("Take the fourth left; we're the big white house at the end, on the left.", "NL NL NL L"),
    # ------------------------------------------------------------------
    # 14. Distances, times and travel phrases
    # ------------------------------------------------------------------
    ("In 200 yards, turn left, then after half a mile take the second right.", "L NR R"),
    ("Drive for about ten minutes, then turn right at the lights.", "TR"),
    ("Follow the road for 2 km and take the third left.", "NL NL L"),
    ("After about a mile, take the next right, then in 400 metres turn left.", "R L"),
    ("In five minutes you'll hit some lights; turn right there.", "TR"),
    ("Take the second left, about 200 metres down.", "NL L"),
    ("Go straight for a bit and then turn left.", "L"),
    ("Go straight until the junction and turn right.", "R"),
    ("Keep going straight till you see the signal and then turn right.", "TR"),
    ("Follow the road round and take the second left.", "NL L"),
    ("Continue to the end of the road, then left, then right at the lights.", "L TR"),
    ("Carry on till the lights, then go straight through and take the first right.", "TNR R"),
    ("Just go straight.", "NL"),
    ("Keep straight.", "NL"),
    ("Turn left at the lights and then just go straight.", "TL"),
    ("Drive through the first set of lights without turning right.", "TNR"),
    ("Go over the next two crossroads without turning, then take the left.", "NL NL L"),
    ("Go through three junctions without turning.", "NL NL NL"),
    ("Go through the lights without turning, then right at the next junction.", "TNR R"),
    ("Keep going till you see the lights and go right.", "TR"),
    ("Follow this road all the way to the end and then go left.", "L"),
    ("At the T-junction, turn right.", "R"),
    ("In about 300 metres, turn left.", "L"),
    # ------------------------------------------------------------------
    # 15. Street names and landmarks as decoration
    # ------------------------------------------------------------------
    ("Take the second right onto Elm Street, then left at the lights onto Park Avenue.", "NR R TL"),
    ("Turn left at the next lights, that's Station Road, then take the third right, Mill Lane.", "TL NR NR R"),
    ("Take the first left, which is Queen Street.", "L"),
    ("Right at the lights onto the High Street, then second left into Church Lane.", "TR NL L"),
    ("Turn left at the lights by the McDonald's.", "TL"),
    ("Take the second right – there's a pub on the corner.", "NR R"),
    ("Go right at the lights, you'll see a Tesco, then take the first left.", "TR L"),
    ("Take the next right, and then there's only half a mile left to go.", "R"),
    # ------------------------------------------------------------------
    # 16. Paper-style and single decisions at signals
    # ------------------------------------------------------------------
    ("Follow the road until you reach the junction, turn right, then take a left at the next crossroads, then keep going straight until the signal and turn left there.", "R L TL"),
    ("Please take the second left at the crossroads, then go right at the next intersection followed by a left.", "NL L R L"),
    ("Skip the first right and take the next one after that, then a right at the signal.", "NR R TR"),
    ("Take a right at the intersection and an immediate right after that, then a left.", "R R L"),
    ("Turn left, then immediately right.", "L R"),
    ("Quick left then a quick right.", "L R"),
    ("Left at the third lights.", "TNL TNL TL"),
    ("Take the second right at the traffic lights.", "TNR TR"),
    ("Turn right at the second traffic signal.", "TNR TR"),
    ("Take a left just after the lights.", "TNL L"),
    ("Go right after the second set of lights.", "TNR TNR R"),
    ("Hang a left at the second light.", "TNL TL"),
    ("Take the right at the lights.", "TR"),
    ("Turn left at the signal.", "TL"),
    ("Right at the lights.", "TR"),
    ("Make a right at the light.", "TR"),
    ("Chuck a left at the next intersection.", "L"),
    ("Turn right in a quarter of a mile.", "R"),
    ("Go straight on at the crossroads.", "NL"),
    ("Straight through the lights.", "TNL"),
    ("Third left.", "NL NL L"),
    ("You want the fifth right.", "NR NR NR NR R"),
    ("Turn left at the third intersection.", "NL NL L"),
    ("Right at the robot.", "TR"),
    ("take the 2nd rd on ur left", "NL L"),
    ("Left number three.", "NL NL L"),
    ("Junction number four, right.", "NR NR NR R"),
    ("Hook a right at the next stoplight.", "TR"),
    ("Go through the first set of lights and turn right at the second.", "TNR TR"),
    ("Pass three sets of lights and turn left at the fourth.", "TNL TNL TNL TL"),
    ("Don't turn at the first lights, go left at the second.", "TNL TL"),
    ("Drive through the first set of lights without turning right, then turn right at the next lights.", "TNR TR"),
    ("Go through two junctions without turning.", "NL NL"),
    ("Go through two junctions without turning, then turn right.", "NR NR R"),
    ("Turn left at the end of the road.", "L"),
    # ------------------------------------------------------------------
    # 17. Long plans (7-15 decisions)
    # ------------------------------------------------------------------
    ("Take the third left, then the second right, then the fourth left.", "NL NL L NR R NL NL NL L"),
    ("Left at the lights, second right, third left, then right at the second set of lights.", "TL NR R NL NL L TNR TR"),
    ("Skip the first two rights and take the third, then go straight through two sets of lights and turn left at the third set, then take the next right.", "NR NR R TNL TNL TL R"),
    ("Step one: second left. Step two: third right. Step three: left at the lights. Step four: second left.", "NL L NR NR R TL NL L"),
    ("Go left, left again, then right, right again, left, left again, and finally right.", "L L R R L L R"),
    ("Turn right at the fifth junction and then left at the fourth lights.", "NR NR NR NR R TNL TNL TNL TL"),
    ("First right, second left, third right, fourth left.", "R NL L NR NR R NL NL NL L"),
    ("Go through three sets of lights and turn right at the fourth, then take the second left, then the third right.", "TNR TNR TNR TR NL L NR NR R"),
    ("Take the second left, then the second right, then the second left again, then the second right again.", "NL L NR R NL L NR R"),
    ("right at the lights then left at the next lights then right at the lights after that then left then left again then the second right", "TR TL TR L L NR R"),
    ("Take the sixth right and then the second left.", "NR NR NR NR NR R NL L"),
    ("Okay so you'll go left at the crossroads, right at the lights, straight through the next two sets of lights, left at the one after, and then the third right.", "L TR TNL TNL TL NR NR R"),
    ("1. right at the lights 2. third left 3. left at the lights 4. second right 5. right at the end", "TR NL NL L TL NR R R"),
    ("Skip the first left, take the second, skip the first right, take the second, skip the first left, take the second, then left at the lights.", "NL L NR R NL L TL"),
    ("Go straight over the first three crossroads and turn left at the fourth, then right at the third set of lights.", "NL NL NL L TNR TNR TR"),
    ("Left at the lights, left at the next lights, then third right, then straight over the crossroads and right at the next crossroads.", "TL TL NR NR R NR R"),
    ("Take the 3rd right, the 2nd left, the 3rd right, and the 2nd left.", "NR NR R NL L NR NR R NL L"),
    ("so what you do is take the fourth left then the fourth right then left at the lights", "NL NL NL L NR NR NR R TL"),
    ("Ignore the first three lefts and take the fourth, then ignore the first two rights and take the third.", "NL NL NL L NR NR R"),
    ("Go right, left, right, left, right, left, right, left – it zigzags through the estate.", "R L R L R L R L"),
    ("Turn left at the third set of lights, then right at the third set of lights, then left at the third set of lights.", "TNL TNL TL TNR TNR TR TNL TNL TL"),
    ("Take the second right, go through the lights, turn left at the next junction, take the third right, then left at the lights and right at the next lights.", "NR R TNL L NR NR R TL TR"),
    ("Left at the lights. Right at the second crossroads. Left at the third lights. Right at the fourth junction.", "TL NR R TNL TNL TL NR NR NR R"),
    ("Pass the first two sets of lights, turn right at the third, pass the next two sets, turn left at the one after that, then take the second right.", "TNR TNR TR TNL TNL TL NR R"),
    ("First left, first right, first left, first right, then second left, second right.", "L R L R NL L NR R"),
    ("Take the second right, then right at the lights, then left, left and left again, then right twice.", "NR R TR L L L R R"),
    ("You want the fifth left, then the fifth right.", "NL NL NL NL L NR NR NR NR R"),
    ("Okay listen, it's complicated: third right, then left at the lights, then second left, then straight through two sets of lights, then right, then first left, and it's on your right.", "NR NR R TL NL L TNR TNR R L"),
    ("Go left at the end of the road, left at the lights, right at the next lights, straight on at the crossroads, left at the next junction, then the third right.", "L TL TR NL L NR NR R"),
    ("Take the third left, then the third right, then the third left, then the third right.", "NL NL L NR NR R NL NL L NR NR R"),
    ("It's a long way: skip four rights and take the fifth, then skip four lefts and take the fifth, then the fifth right again.", "NR NR NR NR R NL NL NL NL L NR NR NR NR R"),
    ("Right at the lights, then straight through the next three sets of lights, then left at the fourth set, then the third right, then the second left.", "TR TNL TNL TNL TL NR NR R NL L"),
    ("Start with the third left. Then right at the second set of lights. Then the fourth left. Then left at the lights. Then the third right.", "NL NL L TNR TR NL NL NL L TL NR NR R"),
    ("Take the second left, second right, second left, second right, second left, second right, and then the second left.", "NL L NR R NL L NR R NL L NR R NL L"),
    ("ok so left at the lights then right at the lights then second left then first right then left at the lights again then the third right and then your destination is on the left", "TL TR NL L R TL NR NR R"),
    ("Directions to the airport: left at the end of the drive, right at the lights, straight through the next two sets of lights, right at the third set, then the second left, and follow the signs from there.", "L TR TNR TNR TR NL L"),
    ("Go past three lefts and take the fourth, go past two rights and take the third, then hang a left at the lights.", "NL NL NL L NR NR R TL"),
    ("You'll go through four sets of lights, turn right at the fifth, then go through two more and turn left at the next one.", "TNR TNR TNR TNR TR TNL TNL TL"),
    ("left at the crossroads then right at the crossroads then left at the crossroads then right at the crossroads then left at the lights then right at the lights then left", "L R L R TL TR L"),
    ("Take a right, then a left, then the second right, then left at the lights, then right at the lights, then the third left.", "R L NR R TL TR NL NL L"),
    ("Skip the first right and take the next, skip the first left and take the next, skip the first right and take the next, skip the first left and take the next.", "NR R NL L NR R NL L"),
    ("turn right at the 3rd junction, left at the 2nd lights, right at the 4th junction", "NR NR R TNL TL NR NR NR R"),
    ("From the hotel: right, then left at the lights, then second right, then left at the third set of lights, then first right, then first left.", "R TL NR R TNL TNL TL R L"),
    ("The route is: second left, right at lights, straight over the crossroads, straight over the next crossroads, left at the next junction, right at the lights, second left, and you're there.", "NL L TR NL NL L TR NL L"),
    ("Go straight through the first three sets of lights without turning, then turn right at the fourth set, then take the fourth left.", "TNR TNR TNR TR NL NL NL L"),
    ("Left twice, right twice, left at the lights twice, right at the lights twice.", "L L R R TL TL TR TR"),
    ("Take the fourth right, the fourth left, then the fourth right.", "NR NR NR R NL NL NL L NR NR NR R"),
    ("It's quite a way down this road – the seventh left, I think.", "NL NL NL NL NL NL L"),
    ("Go through five sets of lights and at the sixth turn left, then first right.", "TNL TNL TNL TNL TNL TL R"),
    ("Right at the lights, right at the next lights, right at the lights after that, then the third left, then the second right.", "TR TR TR NL NL L NR R"),
    ("so you take the second right then the third right then the second left then the third left then the right at the lights", "NR R NR NR R NL L NL NL L TR"),
    ("Count four junctions and turn left at the fifth; then count three sets of lights and turn right at the fourth.", "NL NL NL NL L TNR TNR TNR TR"),
    ("Turn left at the lights, then take the second right, then go through the next lights and turn left at the one after, then take the third right, and then turn left at the next two sets of lights.", "TL NR R TNL TL NR NR R TL TL"),
    ("Skip the next two lights, turn right at the third, skip the next two junctions, turn left at the third, then right at the end.", "TNR TNR TR NL NL L R"),
    ("Alright so: second left, then left at lights, then third right, then right at the lights, then fourth left, and you're done.", "NL L TL NR NR R TR NL NL NL L"),
    ("You will go first right, after second left, after in the signal left, after third right, after in second signal right.", "R NL L TL NR NR R TNR TR"),
    ("2nd R, 3rd L, R at lights, L at next lights, 2nd R", "NR R NL NL L TR TL NR R"),
    ("ok from the station its right then left then right at the lights then straight through the next lights then left then the second right then left at the end", "R L TR TNL L NR R L"),
    ("You'll see some lights. Turn right there. Then take the third left. After that there's another set of lights; go straight through them and take the next right. Then it's the second left.", "TR NL NL L TNR R NL L"),
]

HANDWRITTEN_V6_NO_BEHAVIOUR: list[str] = [
    "We're here.",
    "Your destination is on the right.",
    "Park on the left, just behind the blue van.",
    "We've arrived, it's the second house on the left.",
    "Um, hang on, let me check the map.",
    "Thanks, that's brilliant.",
    "Follow the road for about two miles.",
    "Just follow the signs for the city centre.",
    "Is this the right road?",
    "You're right, it's much quicker this way.",
    "asdf jkl qwerty",
    "Hmm.",
    "Can you turn the radio down, please?",
    "Turn the heating up a bit, it's freezing.",
    "I left my sunglasses in the glovebox.",
    "Right then, off we go.",
    "It's about twenty minutes from here.",
    "Drive carefully, the roads are icy.",
    "The car park is on your left.",
    "OK.",
    "Stop here, please. Thanks!",
    "Sorry, what did you say?",
    "How much fuel have we got left?",
    "lol ok see u soon",
]
