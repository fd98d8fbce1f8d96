"""Hand-written validation set v14: 324 route instructions with gold Table I encodings, and 22 that name no
junction decision (must be refused).

A **validation split**, like v3-val and the other hand-written validation sets: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 10 from the conventions of :mod:`kitti_lang.language.tokens` and the paper alone, without seeing any other hand-written set or project file, as careful experimenters testing a language-driven car would write instructions like the paper's own, with many verbs, nouns, ordinals, counts, skips and straight-throughs. It was measured once, with the gold as written, before anything was changed for it (notes of session 10).

The writer's own notes follow.

Hand-written validation set v14 (draft).

Author: a helper session of kitti-lang, 2026-12-22.

Driving instructions written by hand in the style of a careful experimenter testing a
language-driven car, as in the examples of "Talk to the Vehicle" (IROS 2019, Section III.A and
Tables I-II), but as if written by many different people: varied verbs, junction nouns,
ordinals in words and digits, counts, skips, straight-throughs, "without turning",
repetitions, travel, landmarks, arrival remarks and filler, in plans of 1-15 decisions.

Rules written under
-------------------
* Sources read: only the module docstring of ``kitti_lang/language/tokens.py`` (tokens
  L R NL NR TL TR TNL TNR and conventions 1-10) and the paper. No other hand-written set,
  encoder, parser, corpus, test or report was opened, and no encoder, model or parser of the
  project was run on these sentences. Python was used only to check token spelling, the 1-15
  length range and duplicate texts.
* Every gold was worked out by hand, decision by decision, under conventions 1-10.
* Gold = tokens separated by single spaces; every encoding has 1 to 15 tokens.
* Only unambiguous items: a sentence whose encoding a careful reader could dispute under the
  conventions was left out (e.g. whether a count restarts after a straight-through of another
  side or kind, or whether "then right" after "left at the lights" is also at the lights).
* No roundabouts, U-turns, forks or lanes.
* Landmarks (church, petrol station, bridge, bus stops, ...) never count as junctions;
  distances and times are travel and emit nothing (numbers in them are not counts);
  arrival remarks emit nothing even when they name a side.
* ``HANDWRITTEN_V14_NO_BEHAVIOUR`` holds instructions naming no junction decision at all
  (travel, arrival, filler, gibberish only): the encoder must refuse them (convention 7).
  None of them is a bare "go straight" / "keep straight" (that is NL by convention 5).

Convention choices (where the docstring leaves room)
----------------------------------------------------
C1. Ordinals restart after every executed turn (L, R, TL, TR): "take the second right and
    then the third left" = NR R NL NL L, as in the paper.
C2. Plain junctions and signals are counted apart: "the Nth junction / crossroads /
    intersection / corner / street / turning / side street / exit off this road / left /
    right" counts plain junctions offering that side; "the Nth light(s) / set of lights /
    signal / traffic light" counts signals. No item needs a count across the two kinds.
C3. "Take the Nth left after the lights" = TNL, then (N-1) x NL, then L (convention 2's "turn
    left after the lights" = TNL L, with the ordinal counted from the signal; the passed
    signal's side is the side named, by convention 4). Likewise "turn right after the Nth set
    of lights" = (N) x TNR, then R.
C4. After a skip or a straight-through, an ordinal (second, third, ...) is used only when it is of
    the same side and kind as what was passed, and then counts from the start (convention 3).
    After a skip/straight-through of another side or kind the set uses only "next", "the one
    after" or a bare turn, which all mean the next junction offering that side.
C5. A bare turn ("turn left", "take a right", "then a left", "left at the corner", "turn right
    at the end of the road") is one plain L / R: the first junction offering that side.
    A bare direction never inherits "at the lights" from a previous clause (such items are
    left out); turns at signals always name the signal.
C6. A side named only in an arrival or filler remark ("park on the right", "the hotel is on
    your left") never supplies convention 4's side for a straight-through.
C7. A skip or pass whose side is unnamed ("skip two lights", "don't turn at the first lights")
    takes its side by convention 4, like a straight-through.
C8. "Pass the first three lefts and turn at the fourth": a turn verb with no side of its own
    takes the side of the ordinal noun it refers to ("the fourth" = the fourth left).
C9. "The one after (that)", "the following one / set", "the next one" after a turn or a
    straight-through mean the next junction of the same kind (plain or signal) as the one just
    named.
C10. "A couple of" = exactly two; "twice", "again", "three times", "N lefts in a row" repeat the
    whole decision (convention 9). Repetition of an ordinal is written out with "again"
    ("the second left and then the second left again" = NL L NL L).
C11. "Go straight through / over / across the crossroads" with a definite article and no
    ordinal is one straight-through at the next junction.
C12. "Go straight through the first crossroads without turning left and the second without
    turning right": an explicit "without turning <side>" fixes the side of that straight-through
    regardless of convention 4.
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    'drive carefully please', 'in <num> meters turn left', 'take a right twice', 'take the first left',
    'take the first right', 'take the first right take the second', 'take the third turning left', 'turn left',
    'turn left at the second junction', 'your destination is on the right',
})

HANDWRITTEN_V14: list[tuple[str, str]] = [
    # ------------------------------------------------------------------
    # Single turns: first / next / bare turns (C5)
    # ------------------------------------------------------------------
    ("Take the first left.", "L"),
    ("Turn right at the next junction.", "R"),
    ("Make a left at the next intersection.", "L"),
    ("Hang a right at the next corner.", "R"),
    ("Pull into the first side street on the left.", "L"),
    ("Bear into the next side street on the right.", "R"),
    ("Take the next turning on the left, please.", "L"),
    ("Head right at the crossroads.", "R"),
    ("Swing left into the first street you come to.", "L"),
    ("Go left at the 1st intersection.", "L"),
    ("Could you take the first exit off this road on the right?", "R"),
    ("Go straight on and then turn right.", "R"),
    ("Keep going until the end of the road and take a left.", "L"),
    ("Follow the road to the junction and turn right there.", "R"),
    ("Turn left.", "L"),
    ("take a right", "R"),
    ("At the next crossroads, make a right turn.", "R"),
    ("Just take the left at the junction.", "L"),
    ("Continue along this road and turn left at the first corner.", "L"),
    ("Keep driving till the road ends, then swing right.", "R"),
    ("Head down this street and take the first turning on the right.", "R"),
    ("Go straight.", "NL"),
    ("Just keep straight, please.", "NL"),

    # ------------------------------------------------------------------
    # Ordinals at plain junctions (convention 1)
    # ------------------------------------------------------------------
    ("Take the second left.", "NL L"),
    ("Take the third right.", "NR NR R"),
    ("Turn left at the second junction.", "NL L"),
    ("Turn right at the third intersection.", "NR NR R"),
    ("Make the 2nd right.", "NR R"),
    ("Take the 4th left.", "NL NL NL L"),
    ("Go left at the fifth crossroads.", "NL NL NL NL L"),
    ("Turn right at the 3rd corner.", "NR NR R"),
    ("Pull into the second side street on the left.", "NL L"),
    ("Bear into the third side street on your right.", "NR NR R"),
    ("Take the second turning on the right.", "NR R"),
    ("Take the third exit off this road on the left.", "NL NL L"),
    ("Head left at junction number two.", "NL L"),
    ("Take right number four.", "NR NR NR R"),
    ("At the second crossroads, turn left.", "NL L"),
    ("The turn you want is the third left.", "NL NL L"),
    ("It's the sixth right you come to.", "NR NR NR NR NR R"),
    ("Please take the 2nd left at the crossroads.", "NL L"),
    ("Swing right at the fourth intersection.", "NR NR NR R"),
    ("Go down the second street on the left.", "NL L"),
    ("Turn left at the seventh junction.", "NL NL NL NL NL NL L"),
    ("Make a right at the 5th junction.", "NR NR NR NR R"),
    ("Take the third turning left.", "NL NL L"),
    ("Turn into the fourth side street on the right.", "NR NR NR R"),
    ("You need the second exit off this road on the right.", "NR R"),
    ("Left at the third crossroads.", "NL NL L"),
    ("Make your way to the second intersection and go right there.", "NR R"),
    ("Take the 3rd right-hand turning.", "NR NR R"),
    ("Junction number four, left.", "NL NL NL L"),
    ("Take the eighth left.", "NL NL NL NL NL NL NL L"),
    ("Head into the fifth street on the left.", "NL NL NL NL L"),

    # ------------------------------------------------------------------
    # Traffic signals (convention 2, C3)
    # ------------------------------------------------------------------
    ("Turn left at the traffic light.", "TL"),
    ("Take a right at the lights.", "TR"),
    ("At the signal, turn left.", "TL"),
    ("Go right at the second traffic light.", "TNR TR"),
    ("Turn left at the third set of lights.", "TNL TNL TL"),
    ("Take the second left at the traffic lights.", "TNL TL"),
    ("Make a right at the 2nd signal.", "TNR TR"),
    ("Keep going till you reach the lights and turn right.", "TR"),
    ("Follow this road until you see a traffic signal, then swing left.", "TL"),
    ("Turn right after the lights.", "TNR R"),
    ("Take a left just after the traffic light.", "TNL L"),
    ("Once you are through the lights, take the next left.", "TNL L"),
    ("Turn left after the second set of lights.", "TNL TNL L"),
    ("Take the second right after the signal.", "TNR NR R"),
    ("Head left at signal number three.", "TNL TNL TL"),
    ("At the fourth set of traffic lights, go right.", "TNR TNR TNR TR"),
    ("Pass two sets of lights and turn right at the third.", "TNR TNR TR"),
    ("Go through the first set of lights and turn left at the second.", "TNL TL"),
    ("Skip the first traffic light and turn right at the next one.", "TNR TR"),
    ("Don't turn at the first lights; turn left at the second.", "TNL TL"),
    ("Ignore the first two signals and take a left at the third.", "TNL TNL TL"),
    ("Go straight through the lights.", "TNL"),
    ("Go straight at the signal, then turn right.", "TNR R"),
    ("Don't turn left at the lights.", "TNL"),
    ("At the next lights, don't turn right.", "TNR"),
    ("Cross the junction and don't turn right at the lights.", "NR TNR"),
    ("Turn left at the lights and then right at the next set.", "TL TR"),
    ("Go left at the next two traffic lights.", "TL TL"),
    ("Make a right at the lights, then another right at the following lights.", "TR TR"),
    ("Take the third right at the lights.", "TNR TNR TR"),
    ("Drive on until the signal and make a left there.", "TL"),
    ("Swing right at the fifth set of lights.", "TNR TNR TNR TNR TR"),
    ("Turn left at traffic light number two.", "TNL TL"),
    ("Take the third left after the lights.", "TNL NL NL L"),

    # ------------------------------------------------------------------
    # Skips: skip / ignore / miss / pass / don't take / not the first (convention 3, 10)
    # ------------------------------------------------------------------
    ("Skip the first left and take the second.", "NL L"),
    ("Ignore the first right and take the next one.", "NR R"),
    ("Miss the first two lefts and take the third.", "NL NL L"),
    ("Don't take the first right; take the second.", "NR R"),
    ("Pass the first three lefts and turn at the fourth.", "NL NL NL L"),
    ("Skip two rights and take the next one.", "NR NR R"),
    ("Take a left, but not the first one: the second.", "NL L"),
    ("You want the second right, not the first.", "NR R"),
    ("Skip the first right, then take the third.", "NR NR R"),
    ("Ignore the first left and turn left at the third junction.", "NL NL L"),
    ("Skip the next left.", "NL"),
    ("Don't take the first right.", "NR"),
    ("Miss the next two rights.", "NR NR"),
    ("Pass the first left and the second left and take the third.", "NL NL L"),
    ("Go past the first and second rights, then turn at the third right.", "NR NR R"),
    ("Skip three lefts, then take the next.", "NL NL NL L"),
    ("Don't take the first two turnings on the right; take the next one.", "NR NR R"),
    ("Ignore the first side street on the left and pull into the next.", "NL L"),
    ("Skip the first exit off this road on the right and take the second.", "NR R"),
    ("Don't take the first left, don't take the second either, take the third.", "NL NL L"),
    ("Pass one right, then turn right.", "NR R"),
    ("Ignore the next three rights.", "NR NR NR"),
    ("Not the first left and not the second; turn at the third.", "NL NL L"),
    ("Pass the first junction on the right and turn right at the second.", "NR R"),
    ("Skip the first four lefts and take the fifth.", "NL NL NL NL L"),
    ("Don't take the next left; take the one after it.", "NL L"),
    ("Ignore the first right, then turn right at the next junction.", "NR R"),
    ("Go past the first two side streets on the left and pull into the third.", "NL NL L"),
    ("Leave the first two lefts and take the third one.", "NL NL L"),
    ("The first right is not ours; take the second one.", "NR R"),

    # ------------------------------------------------------------------
    # Straight-throughs, side from later / earlier / default (convention 4, C6, C11)
    # ------------------------------------------------------------------
    ("Drive straight through the next two crossroads and turn right at the lights.", "NR NR TR"),
    ("Keep straight at the next junction and then take a left.", "NL L"),
    ("Go straight on at the first intersection, then turn right at the second.", "NR R"),
    ("Cross two junctions, then turn left.", "NL NL L"),
    ("Go through three intersections and take a right.", "NR NR NR R"),
    ("Carry straight on through the first crossroads and turn left at the next one.", "NL L"),
    ("Go straight at the next junction.", "NL"),
    ("Turn right, then go straight through the next junction.", "R NR"),
    ("Take a left at the lights and go straight over the next two crossroads.", "TL NL NL"),
    ("Go straight over the crossroads, then turn left at the lights.", "NL TL"),
    ("Go straight through the lights, then take the next right.", "TNR R"),
    ("Go straight through the first two sets of lights and turn left at the third.", "TNL TNL TL"),
    ("Drive through the next junction, then skip the left after it, and then take a right.", "NL NL R"),
    ("Straight on at the first corner, right at the second.", "NR R"),
    ("Turn left, go straight through two intersections and then turn right.", "L NR NR R"),
    ("Carry on straight through the next crossroads; the hotel is on the right.", "NL"),
    ("Turn left at the second junction, then go straight through the next one and stop on the right.", "NL L NL"),
    ("Turn right at the lights, then cross the next junction and park on the left.", "TR NR"),
    ("Cross the next three intersections and turn right at the lights.", "NR NR NR TR"),
    ("Go straight at the crossroads, then straight again at the lights, then turn right.", "NR TNR R"),
    ("Go straight through the junction and turn left at the lights after it.", "NL TL"),
    ("Head straight through the first two junctions, then bear into the third one on the left.", "NL NL L"),
    ("Go straight through the signal and then straight through the next junction too.", "TNL NL"),
    ("Go straight ahead at the next three crossroads.", "NL NL NL"),
    ("Keep straight on at the next junction, then at the following junction turn right.", "NR R"),
    ("Go over the next crossroads and take the right after that.", "NR R"),
    ("Go straight through four intersections before turning left.", "NL NL NL NL L"),
    ("Take the next right, then go straight through the lights and turn left at the junction after them.", "R TNL L"),
    ("Drive straight across the next intersection, then straight across the one after, and then turn right.", "NR NR R"),
    ("Cross the first two crossroads and turn left at the third.", "NL NL L"),
    ("Go straight through the lights and then through the next two junctions.", "TNL NL NL"),
    ("Turn left at the lights, then go straight at the next two sets of lights.", "TL TNL TNL"),
    ("Make a right, go straight through the lights, and take the second left after them.", "R TNL NL L"),
    ("Continue straight through the next intersection and then make a left at the signal.", "NL TL"),
    ("Go straight through the next junction and park on the right.", "NL"),
    ("Stay straight at the crossroads and the lights, then hang a right.", "NR TNR R"),

    # ------------------------------------------------------------------
    # Without turning (convention 10, C12)
    # ------------------------------------------------------------------
    ("Drive through the first signal without turning left.", "TNL"),
    ("Go through two junctions without turning, then take a right.", "NR NR R"),
    ("Pass the next intersection without turning right.", "NR"),
    ("Go through three crossroads without turning.", "NL NL NL"),
    ("Drive through the next two sets of lights without turning and turn left at the third.", "TNL TNL TL"),
    ("Turn right at the lights, then go through two junctions without turning.", "TR NR NR"),
    ("Without turning, cross the next junction, then take the next left.", "NL L"),
    ("Go past the first two corners without turning and turn right at the third.", "NR NR R"),
    ("Don't turn at the next two intersections; turn left at the one after.", "NL NL L"),
    ("Go through the lights without turning right, then turn left at the next junction.", "TNR L"),
    ("Cross the first junction without turning left, then take a right.", "NL R"),
    ("Carry on through four junctions without turning and then make a right.", "NR NR NR NR R"),
    ("Go through the first crossroads without turning left and the second without turning right.", "NL NR"),
    ("Go through the next three sets of lights without turning, then turn right.", "TNR TNR TNR R"),
    ("Take the first left and then drive through the next signal without turning.", "L TNL"),

    # ------------------------------------------------------------------
    # Repetition: twice / again / three times / counts (convention 9, C10)
    # ------------------------------------------------------------------
    ("Take a right twice.", "R R"),
    ("Make two lefts.", "L L"),
    ("Take three rights in a row.", "R R R"),
    ("Go right, then right again.", "R R"),
    ("Turn left at the next three junctions.", "L L L"),
    ("Turn right at the lights twice.", "TR TR"),
    ("Take the second left and then the second left again.", "NL L NL L"),
    ("Take a couple of rights.", "R R"),
    ("Left, left and then right.", "L L R"),
    ("Take the next left, and then the next left again.", "L L"),
    ("Turn left at the lights, then left at the lights again.", "TL TL"),
    ("Take the third right, then take the third right again.", "NR NR R NR NR R"),
    ("Make two lefts and then two rights.", "L L R R"),
    ("Turn right at the next two intersections, then left at the signal.", "R R TL"),
    ("Go through the lights, then through the lights again, then turn right.", "TNR TNR R"),
    ("Turn left four times.", "L L L L"),
    ("Swing left twice, then take a right at the lights.", "L L TR"),
    ("Take two rights at the next two signals.", "TR TR"),
    ("Turn left, then left again, then left a third time.", "L L L"),
    ("Take the 2nd right, then the 2nd right again, then turn left.", "NR R NR R L"),
    ("Make three lefts at the next three sets of lights.", "TL TL TL"),
    ("Skip a left, take the next left, then skip a left again and take the next one.", "NL L NL L"),
    ("Turn right at the lights three times.", "TR TR TR"),
    ("Hang a left at the next two corners.", "L L"),

    # ------------------------------------------------------------------
    # Travel, distances, times, landmarks, arrival and filler around decisions
    # (conventions 5 and 6)
    # ------------------------------------------------------------------
    ("In 300 metres, turn left.", "L"),
    ("After about 2 km, take the third right.", "NR NR R"),
    ("Drive for five minutes and then turn right at the lights.", "TR"),
    ("Follow the road for half a mile, then take the second left.", "NL L"),
    ("Go past the church and take the next right.", "R"),
    ("Turn left just after the petrol station.", "L"),
    ("Pass the school and the hospital and turn right at the second junction.", "NR R"),
    ("Take the second left after the supermarket.", "NL L"),
    ("Turn right at the lights by the bank.", "TR"),
    ("Take the first left, and your destination is on the right.", "L"),
    ("Turn left at the third crossroads and park on the right.", "NL NL L"),
    ("Take the next right, then stop outside the bakery on the left.", "R"),
    ("Please take the second right, thanks.", "NR R"),
    ("Continue until the end of the road, turn right, and the office is on your left.", "R"),
    ("Follow the road past the park for 10 minutes, then turn left at the 2nd intersection.", "NL L"),
    ("Drive 500 metres past the bridge and take a right at the signal.", "TR"),
    ("At the corner with the post office, turn right.", "R"),
    ("Go past two petrol stations and then take the first left.", "L"),
    ("After three hundred metres, take the third left.", "NL NL L"),
    ("Keep driving for two minutes, then turn right twice.", "R R"),
    ("Go on past the museum until you reach the lights, then turn left.", "TL"),
    ("Turn right after the petrol station and then left after the lights.", "R TNL L"),
    ("Your destination is on the left once you have taken the second right.", "NR R"),
    ("Take the 3rd left, then pull over on the right next to the pharmacy.", "NL NL L"),
    ("Drive about 1.5 km and turn left at the fourth junction.", "NL NL NL L"),
    ("Pass three bus stops and take the second right.", "NR R"),
    ("Turn left at the junction by the red house, then park on the right.", "L"),
    ("Follow the river road for 20 minutes and then head left at the lights.", "TL"),
    ("After the bridge, go through two junctions and turn left at the third.", "NL NL L"),
    ("Just past the stadium, turn right at the second set of lights; the hotel will be on your left.", "TNR TR"),
    ("Take the second right, drive 200 metres and stop on the left.", "NR R"),
    ("Please go left at the next junction and then stop, thank you.", "L"),
    ("Keep going for a while, past the gym, and then make a right at the second crossroads.", "NR R"),
    ("Take the left after the school.", "L"),
    ("Drive on for 3 minutes, skip the first left and take the second.", "NL L"),
    ("Turn left at the lights in front of the cinema and then right at the second junction; you'll see the car park on your left.", "TL NR R"),
    ("Cross the railway bridge, then turn right at the first intersection.", "R"),
    ("Go past the two schools and the library, then take the fourth right.", "NR NR NR R"),
    ("Two hundred metres after the hospital, turn left at the signal, then park on the right.", "TL"),
    ("Drive for 4 minutes, then go through 2 junctions and take a left.", "NL NL L"),

    # ------------------------------------------------------------------
    # Short combinations (2-6 decisions, C1, C9)
    # ------------------------------------------------------------------
    ("Take the 2nd right followed by the 3rd left.", "NR R NL NL L"),
    ("Turn left at the first crossroads, then take the third right.", "L NR NR R"),
    ("Turn right at the next junction and then left at the following one.", "R L"),
    ("Take a left, then a right, then a left.", "L R L"),
    ("Take the third left and then the next right.", "NL NL L R"),
    ("Turn left at the second junction and right at the lights.", "NL L TR"),
    ("Turn right at the lights, then take the second left.", "TR NL L"),
    ("Skip the first right, take the next one, then turn left at the signal.", "NR R TL"),
    ("Make a right, then the second left, then right at the traffic light.", "R NL L TR"),
    ("Go left at the lights, right at the next junction and left at the one after.", "TL R L"),
    ("Take the second exit off this road on the left and then the first right.", "NL L R"),
    ("Head right at the third intersection, then swing left at the second set of lights.", "NR NR R TNL TL"),
    ("Bear into the second side street on the right and turn left at the end of it.", "NR R L"),
    ("Take the fourth right and then the second left.", "NR NR NR R NL L"),
    ("Turn left, skip the next right, and take the one after.", "L NR R"),
    ("Take the first right, then ignore two lefts and take the third.", "R NL NL L"),
    ("Go straight through the first junction, turn left at the second, and then right at the lights.", "NL L TR"),
    ("Turn right after the lights and then take the second left.", "TNR R NL L"),
    ("Take the next left, go through two sets of lights, and turn right at the third set.", "L TNR TNR TR"),
    ("At the first crossroads go left, at the next one go right.", "L R"),
    ("Take a right at the signal, then a left at the next signal, then a right at the one after that.", "TR TL TR"),
    ("Take the second left, then skip two rights and take the third.", "NL L NR NR R"),
    ("Pass the first left, turn left at the second, then turn right at the third junction.", "NL L NR NR R"),
    ("Turn left at the lights and then take the first right.", "TL R"),
    ("Take the third right, then the first left, then the second right.", "NR NR R L NR R"),
    ("Make a left, and then at the lights make a right.", "L TR"),
    ("Turn right at the second corner, left at the next corner.", "NR R L"),
    ("First left, then second right.", "L NR R"),
    ("Take the right at the third junction, then the left at the second.", "NR NR R NL L"),
    ("Go right at the next lights, then left at the third junction.", "TR NL NL L"),
    ("Turn left after the second set of lights and then take the next right.", "TNL TNL L R"),
    ("Head left at the 2nd crossroads, then go straight through the lights and turn right.", "NL L TNR R"),
    ("Turn right, then turn left at the second traffic light.", "R TNL TL"),
    ("Take the second turning on the left, then pull into the first side street on the right.", "NL L R"),
    ("Skip the next right, turn right at the one after, and then turn left at the third junction.", "NR R NL NL L"),
    ("Swing right into the third street, then head left at the lights.", "NR NR R TL"),
    ("Turn left at the lights, go through the next junction without turning, and take the following right.", "TL NR R"),
    ("Go right at the first intersection and left at the third.", "R NL NL L"),
    ("Take the 4th left and the 2nd right.", "NL NL NL L NR R"),
    ("Turn right at the next signal and then make the second left.", "TR NL L"),
    ("Don't take the first left; take the second, and then turn right at the lights.", "NL L TR"),
    ("Take the right after the lights, then the left after the next lights.", "TNR R TNL L"),
    ("Turn left at the crossroads and then go right at the second set of lights.", "L TNR TR"),
    ("Make a left at the third corner, then make a right at the lights.", "NL NL L TR"),
    ("Take the second right and then go left at the traffic signal.", "NR R TL"),
    ("Left at the lights, then right at the next corner, then right again.", "TL R R"),
    ("Take the fifth right, then the first left.", "NR NR NR NR R L"),
    ("Pull into the second side street on the left, then take the third exit off it on the right.", "NL L NR NR R"),
    ("Go left at the junction, then right at the lights, then left at the next lights.", "L TR TL"),
    ("Once you've taken the third left, turn right at the first corner.", "NL NL L R"),
    ("Turn left at the end of the road and then take the second right.", "L NR R"),
    ("Make a right at the lights and then bear into the second side street on the left.", "TR NL L"),
    ("Take a left at the next crossroads, and after that skip two lefts and take the third.", "L NL NL L"),
    ("Go straight at the first junction, turn right at the second, then go straight through the lights.", "NR R TNR"),

    # ------------------------------------------------------------------
    # Long plans (7-15 decisions)
    # ------------------------------------------------------------------
    ("Take the third left, then the third right, then the second left, and finally the fourth right.",
     "NL NL L NR NR R NL L NR NR NR R"),
    ("Go straight through the next three crossroads, turn left at the lights, then take the second right and the third left.",
     "NL NL NL TL NR R NL NL L"),
    ("Skip the first two rights and take the third, then turn left at the second set of lights, then go straight through two junctions and turn right.",
     "NR NR R TNL TL NR NR R"),
    ("Turn right at the fifth junction and then left at the fifth junction.",
     "NR NR NR NR R NL NL NL NL L"),
    ("Take the second left, the second right, the second left and the second right.",
     "NL L NR R NL L NR R"),
    ("Turn left at the lights, then right at the second junction, then left at the third junction, then right at the next lights.",
     "TL NR R NL NL L TR"),
    ("Go through two sets of lights, turn right at the third, take the second left, skip the next right and take the one after, then turn left at the signal.",
     "TNR TNR TR NL L NR R TL"),
    ("Take a right, a left, a right and a left, and finally turn right when you reach the lights.",
     "R L R L TR"),
    ("Cross four intersections, turn left at the fifth, then go straight through three sets of lights and turn right at the fourth set.",
     "NL NL NL NL L TNR TNR TNR TR"),
    ("Take the fourth left, then the fourth right, then the fourth left again.",
     "NL NL NL L NR NR NR R NL NL NL L"),
    ("Please take the second left at the crossroads, then right at the next intersection, followed by a left, then skip two lights and turn right at the third, and finally take the third left.",
     "NL L R L TNR TNR TR NL NL L"),
    ("Turn right at the third set of lights, go straight through the next two junctions, turn left at the one after, and then take the second right after the next signal.",
     "TNR TNR TR NL NL L TNR NR R"),
    ("Make three lefts, then three rights, then go straight through the lights.",
     "L L L R R R TNR"),
    ("Turn left at the seventh junction, then right at the seventh junction.",
     "NL NL NL NL NL NL L NR NR NR NR NR NR R"),
    ("Skip the first three lefts, take the fourth, then skip the first three rights and take the fourth, and finally turn left at the lights.",
     "NL NL NL L NR NR NR R TL"),
    ("Go straight through the first two crossroads, turn right at the third, then go left at the 2nd signal, turn right once you're past the next lights, and left at the following junction.",
     "NR NR R TNL TL TNR R L"),
    ("Take the first right, the second left, the third right, the fourth left and the fifth right.",
     "R NL L NR NR R NL NL NL L NR NR NR NR R"),
    ("Turn right at the lights, then left at the lights, then right at the lights, then left at the lights again.",
     "TR TL TR TL"),
    ("Follow the road to the end and turn right, then go through three junctions without turning, take the next left, and turn right at the second set of lights.",
     "R NL NL NL L TNR TR"),
    ("Ignore the first two lefts, take the third, go straight over the next crossroads, take a right at the lights, and then take the 2nd left.",
     "NL NL L NR TR NL L"),
    ("Take two lefts, then two rights, then skip the next two lefts and take the third.",
     "L L R R NL NL L"),
    ("Turn left at the 3rd intersection, right at the 3rd crossroads, left at the 3rd corner, and right at the 3rd traffic light.",
     "NL NL L NR NR R NL NL L TNR TNR TR"),
    ("Head left at the next crossroads, then straight through the lights, then bear into the second side street on the right, then straight through two more junctions and finally left at the lights.",
     "L TNR NR R NL NL TL"),
    ("Go straight at the first five junctions and take a right at the sixth.",
     "NR NR NR NR NR R"),
    ("Drive through three sets of lights, turn right at the next junction, then take the second left and then a right at the next signal.",
     "TNR TNR TNR R NL L TR"),
    ("Turn right, turn left, skip the next right, take the one after, then take the third left and turn right at the lights.",
     "R L NR R NL NL L TR"),
    ("Skip the first right and take the second, then skip the first left and take the second, then go right at the third set of lights.",
     "NR R NL L TNR TNR TR"),
    ("Take the third right, then cross the next two intersections, turn left at the lights, and then take the 4th right.",
     "NR NR R NL NL TL NR NR NR R"),
    ("Please take the next left, go straight through the next four junctions, turn right at the fifth, and then turn left twice.",
     "L NR NR NR NR R L L"),
    ("Turn left at the lights, right at the lights, then go through the next three junctions without turning and swing left at the fourth.",
     "TL TR NL NL NL L"),
    ("Take the sixth left and then the sixth right, and finally a left at the lights.",
     "NL NL NL NL NL L NR NR NR NR NR R TL"),
    ("Go through the first two sets of lights, turn left at the third, go through the next set of lights, turn right at the one after that, then take the second left and the second right.",
     "TNL TNL TL TNR TR NL L NR R"),
    ("After about a kilometre take the second right, drive past the station, take the third left, then go straight through the lights and park on the right.",
     "NR R NL NL L TNL"),
    ("Turn right at the lights, then left at the second junction, then right at the second junction, then left at the second set of lights, then right at the second junction.",
     "TR NL L NR R TNL TL NR R"),
    ("Make a left at the 2nd corner, a right at the 4th corner, a left at the 3rd corner and a right at the next set of lights.",
     "NL L NR NR NR R NL NL L TR"),
    ("Cross three junctions, then turn right, cross two more junctions, then turn left, and cross one more junction before turning right at the lights.",
     "NR NR NR R NL NL L NR TR"),
    ("Don't take the first two rights, take the third; don't take the first two lefts, take the third; then skip two sets of lights and turn left at the third.",
     "NR NR R NL NL L TNL TNL TL"),
]

HANDWRITTEN_V14_NO_BEHAVIOUR: list[str] = [
    "Follow the road.",
    "Continue to the end of this road.",
    "Drive on for about two kilometres.",
    "Your destination is on the right.",
    "Park on the left, please.",
    "Thanks, that's all.",
    "Keep going along this road for five minutes and then stop.",
    "Stay on the main road past the hospital.",
    "Drive carefully, please.",
    "The hotel is just ahead on your left.",
    "Carry on past the church and the school.",
    "Pull over on the right next to the bakery.",
    "Just keep following this road until you reach the bridge.",
    "Stop here.",
    "Hello, can you take me home?",
    "Drive 300 metres and park on the right.",
    "Keep driving until you see the petrol station, then stop on the left.",
    "Please, thank you.",
    "Continue for another ten minutes.",
    "Slow down and look for parking on the left.",
    "asdf qwerty zxcv",
    "Follow this street for 2 km; the museum will be on your right.",
]
