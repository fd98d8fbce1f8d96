"""Hand-written validation set (v3-val): 239 route instructions with gold Table I encodings, and 19 that name
no junction decision (must be refused).

This is a **validation split**: the encoder's settings may be chosen on it (with ``val`` and
``val_long_plans``), and its errors may guide the clause reading and the rule parser. It complements the
generated validation splits with phrasings the generator does not write; the hand-written test set v2
(:mod:`kitti_lang.language.handwritten`) stays a test split, read for nothing.

It was written after the shipped checkpoint was trained, so the generator does not avoid its texts
(:func:`~kitti_lang.language.corpus.handwritten_keys` leaves it out: adding it would change the corpus the
checkpoint was trained and validated on). Seven of its short instructions are also texts of the generated
training split (:data:`IN_TRAINING_SPLIT`; a test checks the list); a checkpoint trained later may read more.

How it was written (session 8, 2026-12-22, by a helper engineer given only the conventions):
Written by hand on 2026-12-22 by a helper session started for the kitti-lang project, under
these rules:

* The gold encodings follow the conventions 1-10 in the module docstring of
  ``kitti_lang/language/tokens.py`` (the only project file read, apart from the paper's Table I).
* Written independently of the corpus generator: the generator, rule parser, clause/construction
  modules, the existing hand-written sets, the reports and the tests were NOT opened.
* Not checked against any encoder, rule parser or model; the sentences were not adapted to
  what any software gets right. Only ``tokens.check_encoding`` was run, to validate token
  spelling, plus a duplicate check.
* Sentences imitate different people: drivers, passengers, navigation apps, terse texts,
  rambling speech, British and American usage, typos and odd casing. Landmarks, distances
  and arrival phrases are filler (convention 6).

Choices made where the conventions are silent (kept consistent throughout):

* After going straight through a junction of a *different* kind (e.g. through the lights),
  a following ordinal > 1 ("then the second left") was avoided as ambiguous; only "next" /
  "first" follows such a straight. "Take the Nth X after the lights" was likewise avoided.
* After a *turn*, ordinals count afresh on the new road ("turn right, then the second left"
  = R NL L).
* "Turn X after the Nth set of lights" passes N signals, then turns at the next junction
  (extension of convention 2's "turn left after the lights" = TNL L).
* Side corrections ("left, no wait, right") take the corrected clause only; three such
  entries are marked ``# correction``.
* "Blocks", roundabouts/exits, forks ("bear left"), U-turns and conditionals were left out.
"""

from __future__ import annotations

#: the texts of this set (normalised, :func:`~kitti_lang.language.corpus._key`) that the generated training split
#: of the shipped checkpoint's corpus also holds
IN_TRAINING_SPLIT = frozenset({
    "at the traffic lights turn left", "continue until the end of the road", "turn left",
    "turn left at the end of the road", "turn right at the lights", "turn right at the second intersection",
    "turn right twice",
})

HANDWRITTEN_VAL: list[tuple[str, str]] = [
    # --- single decisions ------------------------------------------------------------------
    ("Turn left.", "L"),
    ("take a right", "R"),
    ("Hang a left at the next corner.", "L"),
    ("Make a right at the stoplight.", "TR"),
    ("At the traffic lights, turn left.", "TL"),
    ("When you hit the lights, go right.", "TR"),
    ("Turn right at the red light.", "TR"),
    ("left at the signal pls", "TL"),
    ("Go straight.", "NL"),
    ("Keep straight on.", "NL"),
    ("Turn left at the end of the road.", "L"),
    ("Carry on to the end of the road and turn right.", "R"),
    ("Follow the road until it ends, then go left.", "L"),
    ("In 200 m, turn right.", "R"),
    ("After about half a mile, take the left.", "L"),
    ("Take the first left after the bakery.", "L"),
    ("Next right.", "R"),
    ("Turn left at the next intersection.", "L"),
    ("Take the next right at the traffic signal.", "TR"),
    ("Keep driving until you see the traffic lights, then hang a right.", "TR"),
    ("Go straight through the lights.", "TNL"),  # side never named -> left (conv. 4)
    ("Drive through the next set of lights without turning left.", "TNL"),
    ("Don't turn right at the lights.", "TNR"),
    ("Go straight on at the crossroads.", "NL"),  # default side
    ("Straight over the next junction.", "NL"),
    ("Turn left at the lights by the supermarket.", "TL"),
    ("Turn left just after the McDonald's.", "L"),
    ("At the junction, turn right.", "R"),
    ("TURN RIGHT AT THE LIGHTS", "TR"),
    ("Take a left at the traffic light, the house is on the corner.", "TL"),
    ("Don't turn at the lights, keep going.", "TNL"),  # unnamed side -> left
    ("Go past the lights and turn right.", "TNR R"),
    ("Take the left after the lights.", "TNL L"),
    ("just keep straight", "NL"),
    # --- ordinals ----------------------------------------------------------------------------
    ("Take the second left.", "NL L"),
    ("Take the 2nd right.", "NR R"),
    ("take the third left", "NL NL L"),
    ("Turn right at the third junction.", "NR NR R"),
    ("It's the fourth right.", "NR NR NR R"),
    ("Take the fifth left, it's just past the church.", "NL NL NL NL L"),
    ("Left number two.", "NL L"),
    ("Right number three, then stop.", "NR NR R"),
    ("Turn left at the second crossroads.", "NL L"),
    ("Turn right at the second intersection.", "NR R"),
    ("It's the second turning on the right.", "NR R"),
    ("The turn you want is the third on the left.", "NL NL L"),
    ("Take the second street on the right.", "NR R"),
    ("3rd right pls", "NR NR R"),
    ("tkae the secnd left", "NL L"),
    ("Just keep going straight and take the third right.", "NR NR R"),  # travel + ordinal
    ("Continue straight for 2 km, then take the third left.", "NL NL L"),
    ("Follow the road for a mile, then take the second left and park on the left.", "NL L"),
    ("After the bridge, take the second left.", "NL L"),
    ("Turn left at the 2nd light.", "TNL TL"),
    ("Take a right at the third set of traffic lights.", "TNR TNR TR"),
    ("Turn left at the second signal.", "TNL TL"),
    ("Take the second left at the lights.", "TNL TL"),
    ("At the third stoplight, make a left.", "TNL TNL TL"),
    ("Turn right at the fourth traffic light.", "TNR TNR TNR TR"),
    ("Go right at the second set of lights.", "TNR TR"),
    ("Keep following the road until the second set of lights and turn right there.", "TNR TR"),
    ("Turn right after the second set of lights.", "TNR TNR R"),  # passes 2 signals, then turns
    # --- skips ---------------------------------------------------------------------------------
    ("Skip the first left and take the second.", "NL L"),
    ("Ignore the first two rights and take the third.", "NR NR R"),
    ("Miss the first right, take the next one.", "NR R"),
    ("Don't take the first left, take the next.", "NL L"),
    ("Pass the first two lefts and turn at the next one.", "NL NL L"),
    ("Skip the first right and take the third.", "NR NR R"),  # ordinal counts from start
    ("Ignore the first left and take the third left.", "NL NL L"),
    ("Don't take the first two rights; take the next right.", "NR NR R"),
    ("Skip three lefts then take the next one.", "NL NL NL L"),
    ("Skip the first set of lights and turn right at the second.", "TNR TR"),
    ("Don't turn at the first traffic light, turn left at the next one.", "TNL TL"),
    ("Go past two sets of lights and turn right at the third.", "TNR TNR TR"),
    ("Pass the first light, then turn left at the following light.", "TNL TL"),
    ("Ignore the first two signals and take a left at the next one.", "TNL TNL TL"),
    ("Continue past the first set of lights and turn left at the next.", "TNL TL"),
    ("Go past the first two turnings on the left, then take the third.", "NL NL L"),
    ("Don't turn left at the first two junctions, turn left at the third.", "NL NL L"),
    ("Don't take any of the first three rights - take the fourth.", "NR NR NR R"),
    ("skip the 1st left, take the 2nd", "NL L"),
    ("Miss the first three rights and take the next one.", "NR NR NR R"),
    # --- passing lists -------------------------------------------------------------------------
    ("Go past the first right and the second right and turn at the third right.", "NR NR R"),
    ("Drive past the first and second lefts, then take the third.", "NL NL L"),
    ("Go through the first and second junctions and turn left at the third.", "NL NL L"),
    ("Go past the first, second and third rights and take the fourth.", "NR NR NR R"),
    ("Pass the first and second sets of lights and turn right at the third.", "TNR TNR TR"),
    ("You'll pass the first left and the second left, then turn at the third left.", "NL NL L"),
    # --- negations and corrections ----------------------------------------------------------
    ("Not the first left but the second.", "NL L"),
    ("You want the second right, not the first.", "NR R"),
    ("Turn at the third left, not the second.", "NL NL L"),
    ("Don't turn at the first junction, turn right at the second one.", "NR R"),
    ("Don't turn left at the lights, take the next left after them.", "TNL L"),
    ("Don't turn right at the first lights, turn right at the second lights.", "TNR TR"),
    ("Turn left at the lights. Sorry, I mean right at the lights.", "TR"),  # correction
    ("Take the first left, no wait, the first right.", "R"),  # correction
    ("Turn right at the second light - sorry, the third light.", "TNR TNR TR"),  # correction
    ("Take the fourth left. Not the third, the fourth!", "NL NL NL L"),
    ("Drive straight through the first junction without turning left, then turn right.", "NL R"),
    ("Pass the junction without turning right and take the next left.", "NR L"),
    ("Go straight at the signal without turning left, then turn right at the next signal.", "TNL TR"),
    # --- repetition ----------------------------------------------------------------------------
    ("Turn right twice.", "R R"),
    ("Take two lefts.", "L L"),
    ("Go left three times.", "L L L"),
    ("Turn right, then right again.", "R R"),
    ("Turn left at the next two sets of lights.", "TL TL"),
    ("Right at the next three traffic lights.", "TR TR TR"),
    ("Take two rights and then a left.", "R R L"),
    ("Left, left, right, left.", "L L R L"),
    ("Turn left twice and then right twice.", "L L R R"),
    ("Three lefts and a right.", "L L L R"),
    ("Two rights, then the second left.", "R R NL L"),
    ("Take a left, then a right, then another right.", "L R R"),
    ("Right at the first signal, right at the next signal, right again at the next one.", "TR TR TR"),
    ("Make a left at the light, then another left at the next light.", "TL TL"),
    ("R, R, L", "R R L"),
    # --- going straight, side by convention 4 ----------------------------------------------
    ("Go straight at the next junction, then turn left.", "NL L"),
    ("Cross two intersections then turn left.", "NL NL L"),
    ("Keep straight across the crossroads and take a right after that.", "NR R"),
    ("Go straight through the lights, then take the next right.", "TNR R"),
    ("Go through the lights and turn left.", "TNL L"),
    ("Cross the junction, then don't turn right at the lights.", "NR TNR"),
    ("Turn right, then go straight over the next crossroads.", "R NR"),  # side from before
    ("Turn left at the signal and go straight through the next two intersections.", "TL NL NL"),
    ("Go straight through three sets of lights.", "TNL TNL TNL"),
    ("Straight over two junctions, then turn right at the lights.", "NR NR TR"),
    ("Right at the lights, left at the next lights, then straight on at the lights after that.", "TR TL TNL"),
    ("When you get to the traffic lights, go straight on, and then take the first left.", "TNL L"),
    ("At the next set of lights carry straight on, then turn right at the lights after.", "TNR TR"),
    ("Go through the lights then hang a right.", "TNR R"),
    ("Go through two lights then make a left.", "TNL TNL L"),
    ("Straight on at the lights, then first right.", "TNR R"),
    ("Go straight at the next two crossroads and then turn left at the lights.", "NL NL TL"),
    ("Turn right at the lights, then straight through the next junction.", "TR NR"),
    ("Turn left, then straight on at the next two junctions.", "L NL NL"),
    ("Right at the lights then straight on at the next lights.", "TR TNR"),
    ("Turn left at the second junction and then go straight through the next two.", "NL L NL NL"),
    ("Go through two junctions without turning and then turn right.", "NR NR R"),
    ("Cross three intersections, then turn right.", "NR NR NR R"),
    ("Cross the first junction and turn right at the next one.", "NR R"),
    ("Keep going past two junctions and turn left at the third.", "NL NL L"),
    ("Go straight at the lights and then don't turn left at the next junction either.", "TNL NL"),
    ("Go straight, then at the lights turn left.", "TL"),  # "go straight" is travel here (conv. 5)
    # --- mixed routes, 2-5 decisions ------------------------------------------------------
    ("Second right, then left at the traffic lights.", "NR R TL"),
    ("Turn left at the lights, then take the second right.", "TL NR R"),
    ("Take the first right, then the first left, then the first right again.", "R L R"),
    ("Turn right at the end of the road, then left at the lights.", "R TL"),
    ("Left at the T-junction, then right at the second set of lights.", "L TNR TR"),
    ("After the lights take the next left, then the third right.", "TNL L NR NR R"),
    ("Go straight at the first signal, turn left at the next signal, then take the first right.", "TNL TL R"),
    ("Take the third left and then turn right at the lights.", "NL NL L TR"),
    ("Right, then second left, then straight through the lights.", "R NL L TNL"),  # side from before
    ("In 300 metres turn left. Then at the traffic lights turn right. Your destination is on the left.", "L TR"),
    ("Turn right onto the main road, skip the first left and take the second.", "R NL L"),
    ("OK so you're gonna want to go down here and take, um, the second right, and then at the lights you go left.", "NR R TL"),
    ("Right so head up the hill, past the pub, and take the first left after that, then it's the third house on the right.", "L"),
    ("Just follow this road till the lights, turn right there, and then it's the second left.", "TR NL L"),
    ("so basically keep going till you see a stoplight, make a left, and then your place is on the right", "TL"),
    ("2nd L then R at lights", "NL L TR"),
    ("L at lights, 1st R", "TL R"),
    ("left @ the lights then 2nd right", "TL NR R"),
    ("turn lft at the 3rd junction then rigth", "NL NL L R"),
    ("Take teh first right then left at the trafic lights", "R TL"),
    ("In 150 m, turn right. Then, in 400 m, turn left.", "R L"),
    ("At the traffic light, turn left. Continue for 1 km. Turn right.", "TL R"),
    ("Turn left onto High Street. At the second traffic light, turn right. Destination will be on your left.", "L TNR TR"),
    ("Proceed to the end of the road and turn left. Then take the second right.", "L NR R"),
    ("First on the left, second on the right.", "L NR R"),
    ("Take the second turning on the left, then the first on the right.", "NL L R"),
    ("Turn right at the T-junction, then left at the lights, then second right.", "R TL NR R"),
    ("At the end of the road turn left, then right at the traffic lights.", "L TR"),
    ("Second left, then first right.", "NL L R"),
    ("Take the third right, then the second left.", "NR NR R NL L"),
    ("Take the second left and then right at the fourth junction.", "NL L NR NR NR R"),
    ("Hang a right at the stop light, then a left at the next one.", "TR TL"),
    ("Go right, then left at the second light, then right.", "R TNL TL R"),
    ("Second right, then second left, then second right.", "NR R NL L NR R"),
    ("Take the first right and the first left.", "R L"),
    ("left then right", "L R"),
    ("right then left at the traffic signal", "R TL"),
    ("At the third crossroads turn right, then immediately left.", "NR NR R L"),
    ("Take the right at the second set of lights, and then the second left.", "TNR TR NL L"),
    ("Take the next left at the lights then the next right at the lights.", "TL TR"),
    ("Carry on past the petrol station and turn right at the next lights.", "TR"),
    ("L, then R @ 2nd lights", "L TNR TR"),
    ("Turn left at the junction after the lights.", "TNL L"),
    ("Excuse me - you go down there, turn left at the lights, then it's the first right, and the museum's on your left.", "TL R"),
    ("yeah just go straight thru two junctions without turning and then turn right at the signal", "NR NR TR"),
    ("Keep on this road, ignore the first turning on the right, take the next right and then left at the lights.", "NR R TL"),
    ("Turn left out of the driveway then left again, then right at the stoplight.", "L L TR"),
    ("Drive for about 2 kilometres, turn right at the second intersection, then take the first left.", "NR R L"),
    ("Go straight over the crossroads, then turn left at the lights and take the second right.", "NL TL NR R"),
    ("turn left at the light then go straight thru the next two lights", "TL TNL TNL"),  # side from before
    ("Take the first right after the school, then go straight through the lights and take the next left.", "R TNL L"),
    # --- long routes, 6+ decisions -----------------------------------------------------------
    ("Take the first right, then the second left, go straight through the lights, turn right at the next lights, then left, and left again.",
     "R NL L TNR TR L L"),
    # "straight over two junctions" takes the left named after it; "third set of lights" = 2x TNR, TR
    ("Turn left at the lights, take the second right, go straight over two junctions, then turn left, then right at the third set of lights.",
     "TL NR R NL NL L TNR TNR TR"),
    ("Right, left, left, right, then left at the lights and right at the next lights.", "R L L R TL TR"),
    ("Skip the first two lefts and take the third, then turn right at the lights, then take the second left and finally the first right.",
     "NL NL L TR NL L R"),
    ("Go through the first signal, turn left at the second, take the next right, then the fourth left, and your destination is on the right.",
     "TNL TL R NL NL NL L"),
    ("From the hotel, turn right, then right again, left at the second traffic light, straight through the next junction, then turn right.",
     "R R TNL TL NR R"),
    ("Take the 2nd left, the 3rd right, the 1st left, then the 2nd right.", "NL L NR NR R L NR R"),
    ("Head out of the car park and turn left, then take the first right, go left at the lights, second right after that, then turn left twice, and park on the right.",
     "L R TL NR R L L"),
    # "straight over the crossroads": nearest side named after it is "right at the lights" -> NR;
    # "straight on at the next lights": nearest named after is "the third left" -> TNL
    ("Left at the end of the road, straight over the crossroads, right at the lights, straight on at the next lights, then the third left and the second right.",
     "L NR TR TNL NL NL L NR R"),
    ("Take the first left, then ignore the next two rights and take the third, then at the lights go left, and after that take two lefts in a row.",
     "L NR NR R TL L L"),
    ("Turn right at the lights, turn right at the next lights, turn left at the lights after that, then go straight through the next two sets of lights and turn right.",
     "TR TR TL TNR TNR R"),
    ("Go 500 m and turn left, then take the third right, turn left at the second set of lights, then the next left, then the next right, and you're there.",
     "L NR NR R TNL TL L R"),
    ("Cross three intersections, turn right, cross two more, turn left, then turn right at the lights.",
     "NR NR NR R NL NL L TR"),
    ("Left, right, left, right, left, right.", "L R L R L R"),
    ("turn left then second right then left at lights then straight thru next lights then first right then 3rd left",
     "L NR R TL TNR R NL NL L"),
    ("Take the fourth left, then turn right twice, then left at the third signal, then straight at the next junction.",
     "NL NL NL L R R TNL TNL TL NL"),  # last straight: no side after, nearest before = left
    ("So you'll turn right out of the drive, then first left, then at the traffic lights you go right, and then at the next lights right again, then take the 2nd left, then the first right, then park anywhere on the left.",
     "R L TR TR NL L R"),
    ("At the lights turn left, then skip the first right and take the second, then left at the end of the road, then right at the lights, then left at the next lights, and then first right.",
     "TL NR R L TR TL R"),
    ("Go through two sets of lights, turn left at the third, take the second right, then the second left, then the second right again.",
     "TNL TNL TL NR R NL L NR R"),
    ("First right, first left, first right, second left, second right, third left.", "R L R NL L NR R NL NL L"),
    ("Leaving the station turn right, take the third left, turn right at the stoplight, go straight through the next stoplight, turn left at the one after that, then take the next two rights.",
     "R NL NL L TR TNL TL R R"),
    ("Turn right at the second lights, left at the third junction, right at the second junction, then left at the lights.",
     "TNR TR NL NL L NR R TL"),
    ("ignore the first three lefts, take the 4th, then right at the lights, then right, then left, then right",
     "NL NL NL L TR R L R"),
    ("Right at the end of the road, then left at the second set of traffic lights, then the third right, then straight on at the crossroads, then left.",
     "R TNL TL NR NR R NL L"),
    ("Turn left twice, then right three times, then left at the signal.", "L L R R R TL"),
    ("Take the 2nd right, go straight through 2 sets of lights, turn left at the 3rd, then take the first right and the second left.",
     "NR R TNL TNL TL R NL L"),
    ("Turn right, skip the next left, take the one after, turn right at the lights, take the second right, then left at the next signal, then go straight over the next junction and turn right.",
     "R NL L TR NR R TL NR R"),
    ("Turn right. Turn right. Turn left at the lights. Turn left. Turn right at the lights. Turn right.",
     "R R TL L TR R"),
    ("Make a left at the stoplight, a right at the next stoplight, go through the stoplight after that, then a left, another left, and then a right at the next stop light.",
     "TL TR TNL L L TR"),
    ("Take the third right, the third left, the third right again, and then the first left.",
     "NR NR R NL NL L NR NR R L"),
    ("Right, then 2nd left, then right at the lights, then straight on through two more sets of lights, then left, then 3rd right, then left at the signal, then right.",
     "R NL L TR TNL TNL L NR NR R TL R"),
    ("Go straight over the first three junctions, then take the next right, then the next left at the lights, then the second left, then the second right, then first left.",
     "NR NR NR R TL NL L NR R L"),
    ("Skip the first two rights, take the third, skip the next left, take the one after, then at the second stoplight turn right, then first left.",
     "NR NR R NL L TNR TR L"),
    ("cross 2 junctions, then left, cross 1 more junction, then right, cross the lights, then left at the next lights",
     "NL NL L NR R TNL TL"),
    ("Left, right, left, right, second left, second right, left at the lights, right at the lights, then straight through two more lights and left.",
     "L R L R NL L NR R TL TR TNL TNL L"),
    ("Turn right three times, then left three times, then right at the next lights, skip the first left after that and take the second, then right at the third junction.",
     "R R R L L L TR NL L NR NR R"),
    ("Take the first right, the second left, the third right, and the fourth left.", "R NL L NR NR R NL NL NL L"),
    ("OK listen: left out of here, then right at the lights, then go past two turnings on the left and take the third, then right, then right again at the lights, and it's on your left.",
     "L TR NL NL L R TR"),
    ("In 400 m turn right. In 1 km, at the traffic lights, turn left. Take the second left. Take the first right. At the end of the road turn left. Turn right at the second traffic light.",
     "R TL NL L R L TNR TR"),
    ("Take two lefts, then two rights, then at the next two sets of lights turn left.", "L L R R TL TL"),
    ("Don't take the first left, take the second, don't take the next right either, take the one after, then turn left at the lights and right at the end of the road.",
     "NL L NR R TL R"),
    ("Go through three sets of lights without turning, then take the first right, then the second right, then the first left, and the second left.",
     "TNR TNR TNR R NR R L NL L"),
    ("Turn left at the 3rd junction, right at the 3rd junction, left at the 2nd junction, right at the 2nd junction.",
     "NL NL L NR NR R NL L NR R"),
    ("umm go right, then left at the lights, then the next left, then right at the 2nd lights, then the 3rd left, then you're basically there",
     "R TL L TNR TR NL NL L"),
    ("Miss the first right, take the second, miss the first left, take the second, then right at the lights, then left at the lights.",
     "NR R NL L TR TL"),
]

HANDWRITTEN_VAL_NO_BEHAVIOUR: list[str] = [  # name no junction decision: must be refused
    "Your destination is on the left.",
    "Park on the right, thanks.",
    "Stop here, please.",
    "Thanks, that's all.",
    "Follow the road.",
    "Continue until the end of the road.",
    "asdfgh jkl",
    "Hmm, let me think for a second.",
    "The cafe is on your right.",
    "Pull over by the blue door.",
    "You have arrived.",
    "Drive carefully, it's raining.",
    "Is this the right way?",
    "I left my phone in the car, sorry.",
    "Slow down a bit please.",
    "Follow this road for about 2 km.",
    "The hotel is just past the bakery on the left.",
    "Nice weather today.",
    "We'll be there in five minutes.",
]
