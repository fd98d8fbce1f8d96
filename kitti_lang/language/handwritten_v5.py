"""Hand-written validation set v5: 428 route instructions with gold Table I encodings, and 22 that name no
junction decision (must be refused).

A **validation split**, like v3-val and v4 (:mod:`kitti_lang.language.handwritten_val`,
:mod:`kitti_lang.language.handwritten_v4`): the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a third helper engineer in session 9, after every session-8 reading had been made, without
seeing v3-val, v4 or any project file but the conventions of :mod:`kitti_lang.language.tokens` and the paper,
and measured once, with the gold as written, before anything was changed for it (reports/nle.md, notes of
session 9): the encoder of 6460cbb read 416 of 450 (92.44 %; 397 of the 428 instructions), the model alone
409 (90.89 %), the rule parser 420 (93.33 %). :data:`IN_TRAINING_SPLIT` lists its texts that the generated
training split also holds.

The writer's own notes follow.

Hand-written validation set v5 for kitti-lang.

Written by hand by a helper session of kitti-lang, 2026-12-22, working alone in one sitting.

Rules written under
-------------------
* The only sources read were the module docstring of ``kitti_lang/language/tokens.py``
  (the eight tokens and conventions 1-10) and the paper text ``talk-to-the-vehicle.txt``
  (Tables I and II, Section III.A). No other project file was opened (no corpus generator,
  rule parser, model, tests, reports or other hand-written set), and no encoder, model or
  parser was run on these sentences. Python was used only to check token spelling, the
  1-15 token range and duplicate texts (after lower-casing and stripping punctuation).
* Every gold was worked out by hand, decision by decision, under conventions 1-10.
* Texts imitate many speakers: friends on the phone, a courier dispatcher, police, a hotel
  receptionist, lost/unsure people, children, non-native speakers (German, Spanish, Indian
  English, French), voice-assistant transcripts, texting shorthand, British and American
  usage, people who repeat or correct themselves, terse and long-winded speakers, typos.

Contents
--------
428 (text, gold) pairs in HANDWRITTEN_V5 (56 with 7-15 tokens, two with 15), and 22 texts in
HANDWRITTEN_V5_NO_BEHAVIOUR (arrival remarks, filler, travel only, chit-chat, gibberish, and
"right"/"left" in a non-turn sense) that the encoder must refuse (convention 7). No two texts are
identical after lower-casing and stripping punctuation.

Convention choices made where the docstring left room
------------------------------------------------------
1. Ordinal nouns: "the Nth junction / crossroads / intersection / street / road / turning /
   one on the left" all count junctions offering the named side (convention 1).
   "Left number two", "turn number two on the right", "your second right" = the 2nd.
2. "The left after next" = the second left (NL L). "Not this right, the next one" = NR R.
   "Don't turn off until the third left" = NL NL L.
3. Signals: lights, traffic lights, set of lights, signal, stoplight, the light, robot(s)
   (South African), red light all mean a traffic signal (T-tokens). A stop sign, four-way
   stop, give way, T-junction, end of the road, crossroads are plain junctions (L/R/NL/NR).
4. Sequential ordinals count from the previous *turn*: "first left, second right" = L NR R.
5. "Turn left after the lights" / "after the traffic light you go left" / "go past the lights
   and turn right" = TN? then the plain turn (convention 2). A plain "then turn left" after
   passing signals is a plain L (e.g. "drive through two sets of lights then turn left" =
   TNL TNL L); only "at the third (lights)" gives TL.
6. "Go down to the light and make a left", "you'll come to some traffic lights and you turn
   right there", "follow the road to the lights and turn left" = a turn AT the signal (TL/TR),
   as in convention 2's "keep going till you see the signal and turn left".
7. Travel before a turn (distances, times, "carry on", "follow the road", "go straight",
   "stay on this road") emits nothing; the turn is then the first of its kind (convention 5).
8. A landmark or street name attached to a turn ("turn left onto Maple Avenue", "third right,
   just by the pub", "left at the lights by the Shell garage") is decoration only.
9. Self-corrections replace the corrected decision: "take the first right - wait, no, the first
   left" = L; "take the third, no, the second left" = NL L. A confirmation that repeats the
   same decision ("third left, yeah, third left"; "the second, yes the second") adds nothing
   (it is not repetition in the sense of convention 9, which needs "twice", "again", a count,
   or a list of separate steps).
10. Tag questions and discourse words are filler: "..., right?", "Right, so ...", "all right?",
    "that's right", "over" (radio), "hey google", "navigate", "sir", "ma'am". So are arrival
    remarks naming a side ("it's the second house on the left", "the loading bay is on the
    right", "the station is straight ahead") (convention 6).
11. "Don't turn left here, take the next one" = NL L ("here" = the first left).
12. Lists of steps like "right, left, right" or "go left and left again" are one decision per
    item (convention 9's "turn left, then left again").
13. "Go straight through the lights twice" is not used; counts of straight-through use
    "two sets of lights" / "the next two junctions" (rule 4, one N?/TN? per junction).
14. "Immediately right" / "then immediately left" = the first right/left (R/L).

Left out on purpose (ambiguous under the conventions)
-----------------------------------------------------
Roundabouts and exits, U-turns, forks and "bear/keep left", counting in blocks ("two blocks
and turn left"), conditionals ("if the road is closed..."), counts made from a landmark
("the first left after the church", "the second right after the lights", "drive past the
school and take the next left"), turning out of a driveway/car park/hotel ("right out of
the yard"), an ordinal above one right after going straight through a junction or signal
that is not in the same count ("go through the lights and take the second left"), an
ordinal on one side right after a skip of the other side ("skip the first left and take the
second right"), a bare "go straight" after a turn ("turn left then go straight"), and
"go straight for 300 metres" (is it only "go straight" or travel?).
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    "after about <num> meters turn left", "continue until the end of the road",
    "go through the first set of lights without turning right", "in <num> meters turn left", "keep straight",
    "left at the second crossroads", "left at the signal", "right at the third light", "take the first left",
    "take the left", "take the next two lefts", "turn left at the second junction",
    "turn right at the second intersection",
})

HANDWRITTEN_V5: list[tuple[str, str]] = [
    # ---------------------------------------------------------------- simple single turns
    ("Take the first left.", "L"),
    ("turn right at the next junction", "R"),
    ("Make a left up here.", "L"),
    ("hang a right at the next street", "R"),
    ("Go left at the crossroads.", "L"),
    ("At the intersection, turn right.", "R"),
    ("Hook a right at the next intersection, man.", "R"),
    ("uh take the next right", "R"),
    ("Left at the T-junction.", "L"),
    ("At the end of the road, turn right.", "R"),
    ("Turn left onto Maple Avenue.", "L"),
    ("Take a right onto Station Road, there's a bakery on the corner.", "R"),
    ("turn rihgt at the next junction please", "R"),
    ("tkae the frist left", "L"),
    ("LEFT AT THE NEXT JUNCTION", "L"),
    ("next left", "L"),
    ("first right pls", "R"),
    ("Ok so basically you just wanna take the first right.", "R"),
    ("Carry on and take the next left.", "L"),
    ("Keep going till the end of the road, then turn left.", "L"),
    ("Follow the road until the junction and take a right.", "R"),
    ("After about 200 metres, turn left.", "L"),
    ("In 500 feet, turn right.", "R"),
    ("in a quarter mile turn left", "L"),
    ("Drive for about five minutes and then go right.", "R"),
    ("Continue straight, then make a left.", "L"),
    ("go straight and then turn right", "R"),
    ("Take the left.", "L"),
    ("Your next turn is a right.", "R"),
    ("Head left at the next crossroads.", "L"),
    ("Swing right at the junction with the big oak tree.", "R"),
    ("Turn off to the left at the next junction.", "L"),
    ("Take the 1st left.", "L"),
    ("Just take a right when you get to the end of the road.", "R"),
    ("Turn left at the give-way sign.", "L"),
    ("At the give way, turn right.", "R"),
    ("Make a right at the stop sign.", "R"),
    ("Take a left at the four-way stop.", "L"),
    ("Drive till you hit the T and go left.", "L"),
    ("tAkE tHe NeXt RiGhT!!!", "R"),
    # ---------------------------------------------------------------- ordinals
    ("Take the second left.", "NL L"),
    ("second right", "NR R"),
    ("Take the 3rd right.", "NR NR R"),
    ("Turn left at the third junction.", "NL NL L"),
    ("2nd l", "NL L"),
    ("Take the fourth left.", "NL NL NL L"),
    ("It's the second turning on the right.", "NR R"),
    ("Take the third turning on the left.", "NL NL L"),
    ("Left number two.", "NL L"),
    ("Junction number three, right.", "NR NR R"),
    ("Turn right at the second intersection.", "NR R"),
    ("Make a right at the second crossroad.", "NR R"),
    ("Take the fifth left.", "NL NL NL NL L"),
    ("The turn you want is the second left.", "NL L"),
    ("You'll want the third right.", "NR NR R"),
    ("Go down and take the second left, the one with the post office on the corner.", "NL L"),
    ("Take the second road on your right.", "NR R"),
    ("second street on the left", "NL L"),
    ("3rd r", "NR NR R"),
    ("Turn left at the 2nd junction.", "NL L"),
    ("Drive to the second crossroads and go right.", "NR R"),
    ("take the secnod right", "NR R"),
    ("Take the thrid left.", "NL NL L"),
    ("Take the left after next.", "NL L"),
    ("It's your third left.", "NL NL L"),
    ("Hang your second right.", "NR R"),
    ("Your turn is the second one on the right.", "NR R"),
    ("Don't turn off until the third left.", "NL NL L"),
    ("Not this right, the next one.", "NR R"),
    ("Take turn number two on the left.", "NL L"),
    ("The first left is a dead end, so take the second.", "NL L"),
    ("Take the fourth turning on your right, opposite the garage.", "NR NR NR R"),
    ("Turn right at the fourth intersection.", "NR NR NR R"),
    ("Take the sixth left.", "NL NL NL NL NL L"),
    ("TAKE THE SECOND RIGHT", "NR R"),
    ("second left, yes, the second one", "NL L"),
    ("you want the 4th street on the left", "NL NL NL L"),
    ("Left at the second crossroads.", "NL L"),
    ("At the third crossroads you turn right.", "NR NR R"),
    # ---------------------------------------------------------------- traffic signals
    ("Turn left at the traffic lights.", "TL"),
    ("at the lights go right", "TR"),
    ("r @ lights", "TR"),
    ("Take a left at the signal.", "TL"),
    ("Make a right at the stoplight.", "TR"),
    ("Turn left at the robot.", "TL"),
    ("turn right at the red light", "TR"),
    ("At the set of lights, turn left.", "TL"),
    ("Go left at the second set of lights.", "TNL TL"),
    ("Take the second right at the traffic lights.", "TNR TR"),
    ("Right at the third light.", "TNR TNR TR"),
    ("Make a left at the second stoplight.", "TNL TL"),
    ("Keep going till you see the signal and turn right.", "TR"),
    ("Follow the road to the traffic lights and take a left.", "TL"),
    ("Turn right after the lights.", "TNR R"),
    ("turn left just after the traffic lights", "TNL L"),
    ("At the second robot turn right.", "TNR TR"),
    ("Take the first left at the lights.", "TL"),
    ("Go right at the third set of traffic lights.", "TNR TNR TR"),
    ("Continue until you reach the traffic signal, then turn left.", "TL"),
    ("When you get to the lights, hang a right.", "TR"),
    ("Turn left at the lights by the Shell garage.", "TL"),
    ("Left at the signal", "TL"),
    ("at the 2nd signal take a right", "TNR TR"),
    ("Take a right at the lights, the ones by the school.", "TR"),
    ("Hang a right at the light.", "TR"),
    ("Go down to the light and make a left.", "TL"),
    ("Bang a left at the lights.", "TL"),
    ("Swing a right at the second set of lights.", "TNR TR"),
    ("You want to be turning right at the lights.", "TR"),
    ("At the robots, go left.", "TL"),
    ("Turn right at the fourth set of lights.", "TNR TNR TNR TR"),
    ("Take a left after the signal.", "TNL L"),
    ("trun left at teh lights", "TL"),
    ("Turn rigth at the traffic lihgts.", "TR"),
    ("Go past the lights and turn right.", "TNR R"),
    ("Turn left at the third traffic light.", "TNL TNL TL"),
    ("at the signal turn left", "TL"),
    ("Right at the lights by the cinema.", "TR"),
    ("make a left at the red light", "TL"),
    # ---------------------------------------------------------------- skips and passes
    ("Skip that first right and take the one after it.", "NR R"),
    ("Ignore the first left, take the second.", "NL L"),
    ("Don't take the first right, take the second one.", "NR R"),
    ("Miss the first two lefts and take the third.", "NL NL L"),
    ("Don't take the first left.", "NL"),
    ("Go past the first right and take the next right.", "NR R"),
    ("Pass the first left and turn left at the next one.", "NL L"),
    ("Drive by the first two rights, then take the next one.", "NR NR R"),
    ("You'll want the second right, not the first one.", "NR R"),
    ("Take the second left, not the first.", "NL L"),
    ("Not the first left, the second left.", "NL L"),
    ("ignore the first turning on the right, take the second", "NR R"),
    ("Skip the first set of lights and turn left at the second.", "TNL TL"),
    ("Don't turn at the first lights, turn right at the next ones.", "TNR TR"),
    ("Don't turn left at the lights.", "TNL"),
    ("Don't turn right at the signal, just go straight.", "TNR"),
    ("Go past the first three lefts and then take the fourth.", "NL NL NL L"),
    ("skip 2 rights then take the next", "NR NR R"),
    ("Skip the first left and the second left and turn at the third left.", "NL NL L"),
    ("Go past the first and second junctions and turn left at the third.", "NL NL L"),
    ("Miss the first right, then turn left.", "NR L"),
    ("ignore the first right and then go left at the lights", "NR TL"),
    ("Don't take any of the first three rights; take the fourth.", "NR NR NR R"),
    ("Don't turn at the first two junctions, turn right at the third.", "NR NR R"),
    ("Keep on past the first two turnings on the left and take the third.", "NL NL L"),
    ("Drive past two lefts and turn into the third.", "NL NL L"),
    ("Miss the next left and take the one after.", "NL L"),
    ("Don't take the first right at the lights, take the second.", "TNR TR"),
    ("Ignore the first two sets of lights and turn right at the third.", "TNR TNR TR"),
    ("skip 1st r take 2nd", "NR R"),
    ("Don't turn left here, take the next one.", "NL L"),
    ("Go past the first set of lights and turn left at the second.", "TNL TL"),
    ("Don't turn right at the first two lights.", "TNR TNR"),
    ("Pass the first right.", "NR"),
    ("Skip the next two lefts.", "NL NL"),
    ("You don't want the first left or the second left, you want the third.", "NL NL L"),
    ("Ignore the first right, it's a private road, take the next right.", "NR R"),
    # ---------------------------------------------------------------- straight through
    ("Go straight at the next junction.", "NL"),
    ("Keep straight.", "NL"),
    ("Straight on at the crossroads.", "NL"),
    ("Go straight through the lights.", "TNL"),
    ("Go straight at the crossroads and then take a right.", "NR R"),
    ("Keep moving straight on the crossroads and then turn left.", "NL L"),
    ("cross two intersections and then turn right", "NR NR R"),
    ("Go through the first junction and turn left at the second one.", "NL L"),
    ("Pass two sets of lights and turn right at the third.", "TNR TNR TR"),
    ("go straight at the signal then turn right", "TNR R"),
    ("Straight through the lights, then left.", "TNL L"),
    ("Carry straight on at the lights and take the next right.", "TNR R"),
    ("Go through the first set of lights without turning right.", "TNR"),
    ("Cross the next two junctions without turning.", "NL NL"),
    ("Go through two junctions without turning, then turn right.", "NR NR R"),
    ("Go straight across the junction, and at the lights don't turn left.", "NL TNL"),
    ("Go straight across the junction and then left at the lights.", "NL TL"),
    ("Go straight at the first two sets of lights.", "TNL TNL"),
    ("straight over the crossroads, then right at the lights", "NR TR"),
    ("Drive through three sets of lights and turn left at the fourth.", "TNL TNL TNL TL"),
    ("Keep going straight through the lights, then take the first right.", "TNR R"),
    ("Go straight at the intersection, then straight again at the next one, then turn right.", "NR NR R"),
    ("Continue straight through the crossroads without turning left.", "NL"),
    ("Just keep straight on.", "NL"),
    ("Go straight ahead.", "NL"),
    ("Stay on this road through two crossroads, then it's a right.", "NR NR R"),
    ("Go over the crossroads and take the next right.", "NR R"),
    ("Go straight at the lights and at the next junction, then turn right.", "TNR NR R"),
    ("Turn right, then go straight at the next crossroads.", "R NR"),
    ("Left at the lights, then straight through the next lights.", "TL TNL"),
    ("Drive straight through the next two junctions.", "NL NL"),
    ("Stay straight through the next two lights and make a left at the third.", "TNL TNL TL"),
    ("At the lights go straight on, then take the first left.", "TNL L"),
    ("Go straight on at the first two sets of lights, then right at the third.", "TNR TNR TR"),
    ("Drive through two sets of lights, then turn left.", "TNL TNL L"),
    ("Go through the signal and make a left at the next junction.", "TNL L"),
    ("Go straight across three junctions and take the next right.", "NR NR NR R"),
    ("Don't turn at the crossroads, go straight over, then left at the lights.", "NL TL"),
    ("go strait thru the lights then left", "TNL L"),
    ("straight thru lights then L", "TNL L"),
    ("Cross the first intersection and turn right at the second.", "NR R"),
    ("Go straight through the lights without turning left.", "TNL"),
    ("Go through the first crossroads, and at the second crossroads turn left.", "NL L"),
    ("Straight on at the lights, straight on at the next lights, then right at the lights after that.", "TNR TNR TR"),
    ("Continue straight at the next crossroads, then make a right at the lights.", "NR TR"),
    # ---------------------------------------------------------------- repetition
    ("Turn left twice.", "L L"),
    ("Take two rights.", "R R"),
    ("left three times", "L L L"),
    ("turn right, then right again", "R R"),
    ("Turn right at the next two traffic lights.", "TR TR"),
    ("Take the next two lefts.", "L L"),
    ("two lefts then a right", "L L R"),
    ("Go left at the next two junctions.", "L L"),
    ("right twice then left at the signal", "R R TL"),
    ("Left, then left again, then right.", "L L R"),
    ("Go left, left again, and left once more.", "L L L"),
    ("Two rights and you're there.", "R R"),
    ("Turn right at the lights twice.", "TR TR"),
    ("Take a left at the next three signals.", "TL TL TL"),
    ("right three times then left", "R R R L"),
    ("Turn left twice and then right twice.", "L L R R"),
    ("2 lefts n a right", "L L R"),
    ("Take two rights and then a left at the lights.", "R R TL"),
    ("Make a left, then another left.", "L L"),
    ("Right, right and right again.", "R R R"),
    # ---------------------------------------------------------------- short multi-step (2-6)
    ("Take the first left and then the second right.", "L NR R"),
    ("Take the second left at the crossroads, then right at the next junction, then left.", "NL L R L"),
    ("Left, then right.", "L R"),
    ("Turn right, then left at the lights.", "R TL"),
    ("Miss the first right, take the one after, then right at the lights.", "NR R TR"),
    ("First left, second right, then left at the lights.", "L NR R TL"),
    ("Take the third left and then the first right.", "NL NL L R"),
    ("Go left at the lights, then take the second right.", "TL NR R"),
    ("Turn right at the end of the road and then left at the traffic lights.", "R TL"),
    ("Make a left, then a right, then another right.", "L R R"),
    ("Take a left at the next junction and then a right at the second set of lights.", "L TNR TR"),
    ("second left then first right then straight through the lights", "NL L R TNR"),
    ("Turn left at the signal, go straight through the next signal and turn right at the one after.", "TL TNR TR"),
    ("Left at the lights, then right at the lights after that.", "TL TR"),
    ("Take the first right, and at the T-junction turn left.", "R L"),
    ("Right, right, left.", "R R L"),
    ("go right then left then right again", "R L R"),
    ("Turn left at the second junction, then right at the third junction after that.", "NL L NR NR R"),
    ("Take the 2nd right followed by the 3rd left.", "NR R NL NL L"),
    ("turn right, then take the second left, then go right at the lights", "R NL L TR"),
    ("First left at the crossroads followed by the second right.", "L NR R"),
    ("Take a left, and then your first right, then the second left.", "L R NL L"),
    ("Right at the lights and then immediately left.", "TR L"),
    ("Go left at the lights, right at the lights, left at the lights.", "TL TR TL"),
    ("At the crossroads turn right, then at the next crossroads go straight, then at the lights left.", "R NL TL"),
    ("Go straight at the crossroads, then right at the lights.", "NR TR"),
    ("Turn right after the lights, then take the second left.", "TNR R NL L"),
    ("Take the second left and the first right.", "NL L R"),
    ("Left at the junction, then left at the next junction.", "L L"),
    ("Turn left, then right at the second set of lights.", "L TNR TR"),
    ("Second right, then third left.", "NR R NL NL L"),
    ("Right at the lights, left at the next lights.", "TR TL"),
    ("Go through the lights, then the next left, then the second right.", "TNL L NR R"),
    ("Skip the first left, take the second, then right at the lights.", "NL L TR"),
    ("Take the third right, then left, then left again.", "NR NR R L L"),
    ("Follow this road to the lights, turn right, then take the third left.", "TR NL NL L"),
    ("Turn left at the stop sign, then right at the second light.", "L TNR TR"),
    ("Turn right at the second stoplight, then make the next left.", "TNR TR L"),
    ("Go through two lights and hang a left at the third.", "TNL TNL TL"),
    ("At the robots, go right, then first left.", "TR L"),
    ("Go straight at the first robot and turn right at the second.", "TNR TR"),
    ("Carry on to the end and turn left, then second right.", "L NR R"),
    ("Straight on at the crossroads, then first left.", "NL L"),
    ("At the T-junction, turn left, then second right.", "L NR R"),
    ("Turn right at the lights, then carry on till the end of the road and turn left.", "TR L"),
    ("Take the third turning on your right, just by the pub, then left at the lights.", "NR NR R TL"),
    ("Make a right at the stop sign, then a left at the second light.", "R TNL TL"),
    ("Take the left after next, then the right after next.", "NL L NR R"),
    ("Right, then the second left, then left at the robot.", "R NL L TL"),
    ("left at the end of the road then right at the next junction then right at the lights", "L R TR"),
    # ---------------------------------------------------------------- friend on the phone
    ("Yeah so just take the first left and you're basically there.", "L"),
    ("OK so you take the second right, and then we're the blue house on the left.", "NR R"),
    ("Come off the main road at the lights, turn left there, then it's the next right.", "TL R"),
    ("Right at the lights, then left, then you'll see my car outside.", "TR L"),
    ("It's dead easy, left at the lights and then second right.", "TL NR R"),
    ("Uh, go past the first left, take the second, and then right at the end of the road.", "NL L R"),
    ("Turn left at the end of my street and then right at the lights.", "L TR"),
    ("so you wanna take a right at the next junction, then a left at the one after", "R L"),
    ("Hang on... ok, take the third left. Third left, yeah.", "NL NL L"),
    ("Take the next right, then the left after next, and I'll come out and meet you.", "R NL L"),
    ("You've got two minutes left, so take the next right.", "R"),
    ("I left the gate open, just turn right at the lights and pull in.", "TR"),
    ("Right, so, take the first left.", "L"),
    ("Take the second left, right?", "NL L"),
    ("Turn left at the lights, all right?", "TL"),
    ("That's right, the third left.", "NL NL L"),
    # ---------------------------------------------------------------- courier dispatcher
    ("Van 3: first right, second left, drop at unit 7.", "R NL L"),
    ("Driver, take the third right off the estate road, then left at the lights.", "NR NR R TL"),
    ("Route for the next drop: left, left, right at the signal.", "L L TR"),
    ("Tell him second left then straight through the lights, loading bay is on the right.", "NL L TNL"),
    ("From the depot, right at the lights, right at the next lights, then third left.", "TR TR NL NL L"),
    ("copy that, so take the 2nd right then the 1st left, over", "NR R L"),
    ("Unit 9, your next stop: go past two sets of lights, left at the third, customer is on the right.", "TNL TNL TL"),
    ("Reroute: skip the first right, it's closed, take the second right and then left.", "NR R L"),
    # ---------------------------------------------------------------- police officer
    ("Sir, you need to turn right at the next intersection.", "R"),
    ("Proceed through the signal and make a left at the next intersection.", "TNL L"),
    ("Take the second left, ma'am, the first one is closed.", "NL L"),
    ("Detour: turn right at the lights, then left at the second junction.", "TR NL L"),
    ("Go through the next two signals and make a right at the third.", "TNR TNR TR"),
    ("The road ahead is closed, please turn left at the next junction.", "L"),
    ("Officer here, follow the diversion: right at the lights, then first left.", "TR L"),
    # ---------------------------------------------------------------- hotel receptionist
    ("From the front entrance, take the first left, then the second right, and the museum will be on your left.", "L NR R"),
    ("The restaurant? Go straight through two sets of lights, and turn left at the third.", "TNL TNL TL"),
    ("Certainly. Take the third right, then at the traffic lights turn left, and the station is straight ahead.", "NR NR R TL"),
    ("For the airport, turn right at the lights and follow the signs.", "TR"),
    ("Of course, madam. It's the second turning on the left, then right at the lights, and the theatre is just there.", "NL L TR"),
    # ---------------------------------------------------------------- lost / unsure
    ("I think it's the second left? Or... no, yeah, second left.", "NL L"),
    ("um i'm not totally sure but i think you turn right at the lights", "TR"),
    ("It might be the third right, actually. Yes, the third right.", "NR NR R"),
    ("Take the first right - wait, no, the first left, sorry.", "L"),
    ("Left at the lights. Or is it right? No, left, definitely left.", "TL"),
    ("Take the third, no, the second left.", "NL L"),
    ("Turn left at the lights, sorry, I mean right at the lights.", "TR"),
    ("I'm pretty sure you just turn left twice, I think.", "L L"),
    # ---------------------------------------------------------------- child
    ("go left and then left again and then right", "L L R"),
    ("mummy says turn right at the traffic lights", "TR"),
    ("you go right and right and left", "R R L"),
    ("turn left at the lights where the ice cream shop is", "TL"),
    ("daddy go left!! at the next one!!", "L"),
    # ---------------------------------------------------------------- non-native speakers
    ("At the second crossing you must go right.", "NR R"),
    ("You drive straight over the first crossing and at the second crossing you turn left.", "NL L"),
    ("Please turn at the traffic light to the left.", "TL"),
    ("After the traffic light you go left.", "TNL L"),
    ("You take the second street to the right.", "NR R"),
    ("In the first traffic light you turn to the right, and after, the third street to the left.", "TR NL NL L"),
    ("go to the left in the next street please", "L"),
    ("Take left at the signal and then second right only.", "TL NR R"),
    ("Sir, go straight, at the third signal take right.", "TNR TNR TR"),
    ("After signal take left, then immediately right.", "TNL L R"),
    ("Take right, then take left, then go straight only, at the next signal take left.", "R L TL"),
    ("You turn at left on the second street.", "NL L"),
    ("At the next crossing you go left, and then at the traffic light right.", "L TR"),
    ("Please to take the right at the third crossing.", "NR NR R"),
    ("first left you take, then second right you take", "L NR R"),
    ("At signal take right, then after two signals take left at third signal.", "TR TNL TNL TL"),
    ("You don't take the first street left, you take the second.", "NL L"),
    # ---------------------------------------------------------------- voice assistant
    ("in 400 meters turn left", "L"),
    ("turn right then turn left at the traffic light", "R TL"),
    ("take the second right then in 200 feet turn left", "NR R L"),
    ("at the next intersection turn right then take the first left", "R L"),
    ("hey google take the third left then right at the lights", "NL NL L TR"),
    ("navigate turn left at the second traffic light then turn right", "TNL TL R"),
    ("ok so go through the lights and take the next right", "TNR R"),
    ("in one mile turn right at the traffic signal", "TR"),
    ("turn left then in half a mile turn left again", "L L"),
    ("siri go straight at the next two intersections then turn left", "NL NL L"),
    # ---------------------------------------------------------------- texting shorthand
    ("2nd l then r @ lights", "NL L TR"),
    ("1st r", "R"),
    ("l @ lights then 2nd r", "TL NR R"),
    ("r, r, l", "R R L"),
    ("3rd L", "NL NL L"),
    ("then L", "L"),
    ("nxt r then 2nd l", "R NL L"),
    ("r @ 2nd lights", "TNR TR"),
    ("L, L, R", "L L R"),
    ("4th r", "NR NR NR R"),
    ("l @ robot", "TL"),
    ("straight @ lights then r", "TNR R"),
    ("2nd r then l @ lights then 1st l", "NR R TL L"),
    ("skip 2 lights, L @ 3rd", "TNL TNL TL"),
    ("r then l then l", "R L L"),
    # ---------------------------------------------------------------- odd casing, punctuation, typos
    ("RIGHT AT THE LIGHTS", "TR"),
    ("Left...then right...then left at the lights?", "L R TL"),
    ("tak the secnd rigt", "NR R"),
    ("turn lfet at the secnod junction", "NL L"),
    ("Go strsight at the crossroads then tunr right", "NR R"),
    ("SKIP THE FIRST LEFT TAKE THE NEXT", "NL L"),
    ("second left; first right; left at lights.", "NL L R TL"),
    ("tunr right twcie", "R R"),
    ("take teh thrid rihgt", "NR NR R"),
    ("right @ the robot!!", "TR"),
    # ---------------------------------------------------------------- long routes (7-15 tokens)
    ("Take the second left, then the third right, then left at the lights, then the second right.",
     "NL L NR NR R TL NR R"),
    ("Okay so first you take the third left, then the second right, then at the traffic lights go left, "
     "and then take the next right and after that the second left.",
     "NL NL L NR R TL R NL L"),
    ("Right at the lights, left at the next lights, then the second right, then the third left.",
     "TR TL NR R NL NL L"),
    ("Unit 4, from the depot take the first right, second left, go straight through two sets of lights "
     "and turn right at the third, then first left.",
     "R NL L TNR TNR TR L"),
    ("Left, left, right, left, right, right, left.", "L L R L R R L"),
    ("take the 4th right then the 3rd left", "NR NR NR R NL NL L"),
    ("Take the fifth left and then the second right.", "NL NL NL NL L NR R"),
    ("Go through three sets of lights and turn right at the fourth, then take the third left.",
     "TNR TNR TNR TR NL NL L"),
    ("From the hotel, take the first right, then the second left, continue to the traffic lights and turn "
     "right there, then take the second right, then at the next set of lights go left, and the restaurant "
     "is on your left.",
     "R NL L TR NR R TL"),
    ("Turn left at the third junction, right at the second set of lights, and then left at the fourth junction.",
     "NL NL L TNR TR NL NL NL L"),
    ("turn right then turn left then take the second right then turn left at the signal then go straight "
     "through the next signal then turn right",
     "R L NR R TL TNR R"),
    ("Take three lefts and then four rights.", "L L L R R R R"),
    ("Skip the first two rights, take the third, then left at the lights, then the second left, then right twice.",
     "NR NR R TL NL L R R"),
    ("Go straight at the first crossroads, turn right at the second, then left at the third junction, then "
     "straight through the lights and right at the next lights.",
     "NR R NL NL L TNR TR"),
    ("Right at the robot, then the second left, then the second right, then left at the next robot, then the third right.",
     "TR NL L NR R TL NR NR R"),
    ("Right, so, once you're on the main road take the first left, and then you go down for a bit and there's "
     "a set of lights, go straight through those, and then take the next left, and at the next lights take a "
     "right, then it's the second right, and then left at the end of the road, and we're the third house on the right.",
     "L TNL L TR NR R L"),
    ("1st r, 2nd l, r @ lights, 3rd l, l @ lights", "R NL L TR NL NL L TL"),
    ("Take the second right, then the second left, then the second right again, then the second left again.",
     "NR R NL L NR R NL L"),
    ("Turn left at the next two sets of lights, then right at the next two junctions, then left three times.",
     "TL TL R R L L L"),
    ("Proceed to the traffic signal and make a left, continue through the next two signals, then make a right "
     "at the third, then take the second left, then the first right, and the station is straight ahead.",
     "TL TNR TNR TR NL L R"),
    ("ok so 3rd left then 2nd right then 4th left", "NL NL L NR R NL NL NL L"),
    ("Go through the first, second and third junctions and turn left at the fourth, then right at the lights, "
     "then left at the lights after, then take the second right.",
     "NL NL NL L TR TL NR R"),
    ("You must drive to the second traffic light and there turn right, then you take the third street left, "
     "and then at the next traffic light you go straight, and then the next street right.",
     "TNR TR NL NL L TNR R"),
    ("You go to the first traffic light and turn to the left, after you take the second street to the right, "
     "then you continue straight in the next cross, and then you turn to the right at the lights, and after "
     "that two times left.",
     "TL NR R NR TR L L"),
    ("Sir, from main road take the first left only, then go straight straight, at the second signal take "
     "right, then third left, then immediately right.",
     "L TNR TR NL NL L R"),
    ("Right, left, left, right, straight through the lights, left at the next lights, right, right.",
     "R L L R TNL TL R R"),
    ("Take the second left and then the second left again and then the second left once more and then the third right.",
     "NL L NL L NL L NR NR R"),
    ("Turn right at the fourth set of lights, then left at the third set of lights.",
     "TNR TNR TNR TR TNL TNL TL"),
    ("Skip the first three lefts, take the fourth, then skip the first right and take the next one, then left at the signal.",
     "NL NL NL L NR R TL"),
    ("Go straight at the next two crossroads, turn left at the third, go straight at the first set of lights "
     "and turn right at the second, then two lefts.",
     "NL NL L TNR TR L L"),
    ("Take the fifth right, then the fifth left.", "NR NR NR NR R NL NL NL NL L"),
    ("Second right, second right, second right, second left.", "NR R NR R NR R NL L"),
    ("Turn left, turn right at the lights, turn left at the second junction, skip the next right, then turn "
     "right at the one after that, then left at the robot.",
     "L TR NL L NR R TL"),
    ("Left at the third set of lights, then right at the third set of lights, then left.",
     "TNL TNL TL TNR TNR TR L"),
    ("from the station take the third right, then the second left, then the fourth right, and you'll see us on the left",
     "NR NR R NL L NR NR NR R"),
    ("First right, first left, first right, first left, first right, first left, first right, first left.",
     "R L R L R L R L"),
    ("Um, I think you take the second left, yeah the second, then, um, right at the lights, then go straight "
     "through the next lights and turn left at the lights after that, then the second left, then right at the end.",
     "NL L TR TNL TL NL L R"),
    ("Take the third left at the crossroads, then the second right at the lights, then the third left at the lights.",
     "NL NL L TNR TR TNL TNL TL"),
    ("Go right three times and then left three times, then right at the lights.", "R R R L L L TR"),
    ("Turn right at the next four sets of lights, then left at the next three junctions.",
     "TR TR TR TR L L L"),
    ("Take the third left, the third right, the third left, the third right and then the third left.",
     "NL NL L NR NR R NL NL L NR NR R NL NL L"),
    ("Second left, second right, second left, second right, second left, second right.",
     "NL L NR R NL L NR R NL L NR R"),
    ("Turn left at the fourth junction, go straight through two sets of lights, then take the next right.",
     "NL NL NL L TNR TNR R"),
    ("Driver 12, route is: first right, second left, straight over at the lights, left at the next lights, "
     "third right, and you'll see the warehouse on the left.",
     "R NL L TNL TL NR NR R"),
    ("take the 2nd left then the 2nd right then the 2nd left then r at the lights then the 3rd left then the 2nd right",
     "NL L NR R NL L TR NL NL L NR R"),
    ("Go through the first four sets of lights and turn right at the fifth, then turn left at the third junction.",
     "TNR TNR TNR TNR TR NL NL L"),
    ("Now dear, you go along the high street and you take the second turning on your left, by the old cinema, "
     "then you'll come to some traffic lights, and you turn right there, then it's the first on the left, and "
     "then the third on the right, and then at the next set of lights you turn left, and we're the bungalow on the corner.",
     "NL L TR L NR NR R TL"),
    ("Turn left, right, right, left at the lights, right at the lights, left, left.", "L R R TL TR L L"),
    ("ignore the first two sets of lights, turn left at the third, then go past the first right and take the "
     "second, then left twice",
     "TNL TNL TL NR R L L"),
    ("Take the next right, then go straight at the next three junctions, then turn left, then right at the "
     "lights, then the fourth left.",
     "R NL NL NL L TR NL NL NL L"),
    ("Left, then the fourth right, then the fourth left, then the fourth right, then left, then right.",
     "L NR NR NR R NL NL NL L NR NR NR R L R"),
    ("Take the sixth left and then the fifth right.", "NL NL NL NL NL L NR NR NR NR R"),
    ("Go straight through the first set of lights, right at the second, left at the third junction, straight "
     "on at the next crossroads, then right, then right at the lights.",
     "TNR TR NL NL L NR R TR"),
    ("right at the lights left at the lights right at the lights left at the lights then the second right "
     "then the second left",
     "TR TL TR TL NR R NL L"),
    ("Okay, listen carefully: skip the first left, take the second, skip the first right, take the second, "
     "then left at the lights, then right at the lights, then three lefts.",
     "NL L NR R TL TR L L L"),
    ("Turn right at the second set of lights, left at the third set of lights, right at the second set of lights.",
     "TNR TR TNL TNL TL TNR TR"),
]

HANDWRITTEN_V5_NO_BEHAVIOUR: list[str] = [
    "Your destination is on the left.",
    "ok so um like yeah",
    "Follow the road for about two miles.",
    "Continue until the end of the road.",
    "Keep driving until you see the traffic lights.",
    "How was your flight?",
    "asdfgh jkl qwerty",
    "Right, so, where was I?",
    "Is that right?",
    "I left my keys in the car.",
    "Park on the right, outside the bakery.",
    "You'll see the hotel on your left, you can't miss it.",
    "Thanks so much, see you in a bit!",
    "Just follow the signs for the city centre.",
    "drive for another ten minutes",
    "It's the third house on the right, the one with the red door.",
    "That's all right, take your time.",
    "there's only five minutes left",
    "Stop here, please.",
    "blorp zing wibble",
    "The left lane is closed, so stay in the right lane.",
    "Right you are, mate, on my way.",
]
