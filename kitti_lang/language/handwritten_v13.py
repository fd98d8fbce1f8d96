"""Hand-written validation set v13: 321 route instructions with gold Table I encodings, and 22 that name no
junction decision (must be refused).

A **validation split**, like v3-val and v4-v12: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 10 from the conventions of :mod:`kitti_lang.language.tokens` and the
paper alone, without seeing any other hand-written set or project file, as people talk to a self-driving taxi or a
voice assistant in the car, in American, British, Irish, Australian, Indian and South African English. It was
measured once, with the gold as written, before anything was changed for it (notes of session 10).

The writer's own notes follow.

Hand-written validation set v13 (draft).

Author: a helper session of kitti-lang, 2026-12-22.

What people say to a self-driving taxi or an in-car voice assistant, in American,
British, Irish, Australian, Indian and South African English: short and long
commands, polite and impatient ones, questions back to the car and a few changes
of mind. Plain junctions and traffic signals are mixed.

Rules written under
-------------------
* Sources read: only the module docstring of ``kitti_lang/language/tokens.py``
  (tokens L R NL NR TL TR TNL TNR, conventions 1-10) and the paper "Talk to the
  Vehicle" (Tables I and II, Section III.A). No other hand-written set, encoder,
  parser, corpus, test or report was opened, and no encoder, model or parser of
  the project was run on these sentences. Python was used only to check token
  spelling, the 1-15 length range and duplicate texts.
* Every gold was worked out by hand, decision by decision, under the conventions.
* Only unambiguous items: a sentence whose encoding a careful reader could dispute
  under the conventions was left out or reworded. No roundabouts, U-turns, forks,
  lanes, "blocks", named target streets, or "second turning" without a side.
* Landmarks never count as junctions; distances and times are travel and emit
  nothing; arrival remarks emit nothing even when they name a side.
* Encodings have 1 to 15 tokens.
* ``HANDWRITTEN_V13_NO_BEHAVIOUR`` holds sentences that name no junction decision
  (travel, arrival, filler only); the encoder must refuse them (convention 7).
  None of them is a bare "go straight" / "keep straight" (convention 5's exception).

Convention choices (where the docstring leaves room)
----------------------------------------------------
1. Counts restart after a turn. An ordinal that follows an executed turn counts
   afresh from that turn, as in the paper ("Take the first left at the crossroad
   followed by the third right" = L NR NR R; "take second right and then third left"
   = NR R NL NL L; Table II "NL L R L"). Wherever a later ordinal of the same side,
   or a later signal ordinal, could be read as continuing an earlier count, the
   sentence says so explicitly ("... the third right after that", "the second robot
   after that", "the one after") or was left out.
2. Ordinals after a pass are used only in convention 3's own patterns: "go through
   K junctions / lights and turn at the (K+1)th" and "... the next one / the one
   after". No ordinal above one follows a pass of the other kind (a plain-junction
   ordinal after passing lights, or a signal ordinal after passing plain
   junctions), and no skip of one side is followed by an ordinal of the other side.
3. Signal words: "traffic light(s)", "lights", "the light" (US singular),
   "stoplight", "signal", "traffic signal", "set of lights", "robot(s)" (South
   Africa) all name a traffic signal (T-tokens). Plain junction words: junction,
   intersection, crossroads, crossing, corner, cross street, T-junction /
   T-intersection, turning, road, four-way stop, stop sign, end of the road
   (a four-way stop or stop sign is a plain junction, not a signal).
4. "Go / head / follow the road down to the lights and turn left", "keep going till
   you get to the lights and turn right there", "take left from the signal"
   (Indian English) turn AT the signal: TL / TR (convention 2's "keep going till you
   see the signal"). "Turn left after / past / just after the lights" = TNL L.
   "Turn right just before the lights" = R (the signal is never reached).
5. "Go straight" / "go straight only" / "drive straight ahead for 2 minutes"
   followed by a decision is travel (convention 5). "Go straight at / across / over
   / on at / through the <junction or signal>" names a junction and emits N? / TN?
   with the side of convention 4 ("straight over at the crossroads, then hang a
   right" = NR R; "take the first right and then straight over at the next
   crossroads" = R NR). "Don't turn at the next junction" = N? likewise.
6. Arrival sides never choose convention 4's side (convention 6): "go through two
   junctions and pull in on the right" = NL NL (default side left).
7. A change of mind ("actually, no", "no wait", "sorry, I mean", "scratch that",
   "on second thought", "I've changed my mind") drops the retracted decision(s)
   and encodes the replacement in their place; everything else keeps its order.
   Used only where the retracted part is unmistakable.
8. A landmark only places the start of a count ("the second left after the
   school" = NL L) or decorates a turn ("turn left at the pub", "the junction by
   the pharmacy" = one decision); passing landmarks emits nothing.
9. "The turning after next on the right" and "the next left but one" = the second
   (NR R, NL L). "Left number three" = the third left (convention 10).
10. Bare directions in a list each mean the first one: "Left, right, left" = L R L;
    "turn right when you can" = R; "another left" / "left again" = L.
11. Questions and polite requests to the car encode the route requested
    ("can you take the next left?" = L); courtesy, urgency and discourse words
    ("please", "mate", "yaar", "boss", "bhaiya", "ag", "come on", "quickly") emit
    nothing.
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    'hang a right', 'in <num> meters turn left', 'take the first left', 'take the first left take the second',
    'turn right at the end of the road',
})

HANDWRITTEN_V13: list[tuple[str, str]] = [
    # --- single decisions at plain junctions ---
    ("Take the first left.", "L"),
    ("Hang a right.", "R"),
    ("Turn left at the next junction.", "L"),
    ("Next right, please.", "R"),
    ("Make a right at the intersection.", "R"),
    ("Left at the T-junction, thanks.", "L"),
    ("Turn right at the end of the road.", "R"),
    ("Take the left up here.", "L"),
    ("Hook a right at the corner.", "R"),
    ("Chuck a left, mate.", "L"),
    ("At the four-way stop, turn left.", "L"),
    ("Turn right at the stop sign.", "R"),
    ("Take the turning on the right.", "R"),
    ("Take the first right, yaar.", "R"),
    ("Kindly take left from the next crossing.", "L"),
    ("Turn right when you can.", "R"),
    ("Hang a left at the next cross street.", "L"),
    ("Ag, just take the next left, man.", "L"),
    ("Just now, at the next four-way stop, turn right.", "R"),

    # --- going straight, no turn ---
    ("Go straight.", "NL"),
    ("Keep straight on at the crossroads.", "NL"),
    ("Straight across at the intersection, please.", "NL"),
    ("Don't turn left at the next junction.", "NL"),
    ("Don't take the next right.", "NR"),
    ("Go straight over the next junction without turning right.", "NR"),
    ("Skip the next left.", "NL"),
    ("Go straight through the next three junctions.", "NL NL NL"),
    ("Ignore the first two rights.", "NR NR"),
    ("Cross the next two intersections.", "NL NL"),
    ("Don't turn at the next junction.", "NL"),
    ("Pass the first right and the second right.", "NR NR"),

    # --- ordinals at plain junctions ---
    ("Take the second left.", "NL L"),
    ("Second right.", "NR R"),
    ("It's the 2nd left after the school.", "NL L"),
    ("Turn right at the third intersection.", "NR NR R"),
    ("Take the second turning on the left.", "NL L"),
    ("Make a left at the second intersection.", "NL L"),
    ("Go right at the third crossroads.", "NR NR R"),
    ("Take the fifth right.", "NR NR NR NR R"),
    ("It's the second right, not the first one.", "NR R"),
    ("You want the third left, not the second.", "NL NL L"),
    ("Left number three.", "NL NL L"),
    ("Junction number two, turn right.", "NR R"),
    ("Take the 3rd right, boss.", "NR NR R"),
    ("Keep going and take the fourth turning on the right.", "NR NR NR R"),
    ("Go straight and take the second left.", "NL L"),
    ("Drive on and turn right at the second crossing.", "NR R"),
    ("The sixth left, please, it's a long way down.", "NL NL NL NL NL L"),
    ("Take the turning after next on the right.", "NR R"),
    ("It's the next left but one.", "NL L"),
    ("Turn left at the third cross street.", "NL NL L"),
    ("Take the fourth road on the left.", "NL NL NL L"),
    ("Second left, then you're there.", "NL L"),
    ("Go straight only, then take the second right.", "NR R"),

    # --- skipping and passing, then turning ---
    ("Ignore the first left, take the next one.", "NL L"),
    ("Miss the first two rights and take the third.", "NR NR R"),
    ("Don't take the first left, take the second.", "NL L"),
    ("Skip two lefts, then take the next.", "NL NL L"),
    ("Ignore the next three rights and turn at the fourth.", "NR NR NR R"),
    ("Go past the first and second lefts and take the third.", "NL NL L"),
    ("Keep going past two intersections, then go right.", "NR NR R"),
    ("Cross three intersections and then turn left.", "NL NL NL L"),
    ("Straight over at the crossroads, then hang a right.", "NR R"),
    ("Don't take the first right, or the second; take the third.", "NR NR R"),
    ("Go through two junctions without turning and then take the left.", "NL NL L"),
    ("Once you're past the first intersection, take a left.", "NL L"),
    ("Go straight at the next junction, then turn right at the one after.", "NR R"),
    ("Skip this right and the next one, then take the one after that.", "NR NR R"),
    ("Drive straight through four junctions and go left at the fifth.", "NL NL NL NL L"),
    ("Go straight across the crossroads and take the next left.", "NL L"),
    ("Skip the first right and turn left at the next junction.", "NR L"),
    ("Don't turn right at the first two junctions; turn right at the third.", "NR NR R"),
    ("Carry straight on at the first junction and go left at the second.", "NL L"),

    # --- traffic signals ---
    ("At the robot, turn left.", "TL"),
    ("Turn right at the traffic lights.", "TR"),
    ("Make a left at the light.", "TL"),
    ("Take a left at the signal.", "TL"),
    ("Take the second left at the traffic lights.", "TNL TL"),
    ("At the third robot, turn right.", "TNR TNR TR"),
    ("Hang a right at the next stoplight.", "TR"),
    ("Go straight through the lights.", "TNL"),
    ("Don't turn right at the signal.", "TNR"),
    ("Keep driving until you reach the traffic signal and take a right there.", "TR"),
    ("Chuck a left at the lights.", "TL"),
    ("At the next robot, go straight.", "TNL"),
    ("Take left from the signal.", "TL"),
    ("From the second signal, take right.", "TNR TR"),
    ("Turn left at the fourth traffic light.", "TNL TNL TNL TL"),
    ("Go through two sets of lights and hang a right at the third set.", "TNR TNR TR"),
    ("Go through the next three signals and turn left at the one after that.", "TNL TNL TNL TL"),
    ("Go right at the next two robots.", "TR TR"),
    ("Turn left at the robots.", "TL"),
    ("Hang a right at the second light.", "TNR TR"),
    ("Take a right at the fifth signal.", "TNR TNR TNR TNR TR"),
    ("Don't turn left at the next two sets of lights.", "TNL TNL"),
    ("Drive through three robots without turning.", "TNL TNL TNL"),
    ("Turn right just before the lights.", "R"),
    ("Go through the first light without turning left, then take the next right.", "TNL R"),
    ("At the lights, go right; it's the first set you come to.", "TR"),
    ("Head down to the signal and go left.", "TL"),
    ("Kindly go straight at the next two signals and take left at the third signal.", "TNL TNL TL"),
    ("Go through three robots and turn right at the fourth one.", "TNR TNR TNR TR"),

    # --- through the lights, then a turn at a plain junction ---
    ("Take the left just after the lights.", "TNL L"),
    ("Go straight through the lights and turn right.", "TNR R"),
    ("Straight on at the lights, then first right.", "TNR R"),
    ("Go straight through the robot and take the first left.", "TNL L"),
    ("Take right after the signal.", "TNR R"),
    ("Hey car, can you take the first left after the lights?", "TNL L"),
    ("Cross two signals and take the first right after them.", "TNR TNR R"),
    ("Once you've gone through the lights, hang a left at the next junction.", "TNL L"),
    ("Go through the next two sets of lights, then turn right at the next junction.", "TNR TNR R"),
    ("Straight across at the robot and then right at the next intersection.", "TNR R"),

    # --- short sequences ---
    ("Turn left, then right.", "L R"),
    ("Left at the lights, then right at the next junction.", "TL R"),
    ("Turn right, then take the second left.", "R NL L"),
    ("Take the third left and then the second right.", "NL NL L NR R"),
    ("Hang a left, then hang a right at the light.", "L TR"),
    ("Make a right, then a left, then another right.", "R L R"),
    ("At the robot turn left, and then take the first right.", "TL R"),
    ("Turn right twice, then left.", "R R L"),
    ("Take three rights in a row.", "R R R"),
    ("Turn left, then left again at the lights.", "L TL"),
    ("First left, second right, first left.", "L NR R L"),
    ("Right at the signal and then straight on at the next signal.", "TR TNR"),
    ("Go straight across the intersection and then turn left at the lights.", "NL TL"),
    ("Take a left at the second signal and then the first right.", "TNL TL R"),
    ("Turn right, and after that go left at the next crossroads.", "R L"),
    ("Left here, then right at the end of the road.", "L R"),
    ("Take the right after the bank, then the left after the school.", "R L"),
    ("After the lights, take the first left, and then the second right.", "TNL L NR R"),
    ("Turn left at the lights, then left again at the next lights.", "TL TL"),
    ("Take the second left there, and then right at the lights.", "NL L TR"),
    ("Go on down to the crossroads and take a right.", "R"),
    ("Turn left at the pub and then second right.", "L NR R"),
    ("Take a left at the stop sign, then a right at the light.", "L TR"),
    ("Take the next right, after that one left, then at the signal take right.", "R L TR"),
    ("Hang a right at the next intersection, then chuck a left at the servo.", "R L"),
    ("Take the second left, mate, then go right at the lights.", "NL L TR"),
    ("Turn right at the lights and then take the third turning on the left.", "TR NL NL L"),
    ("Take the first right and then straight over at the next crossroads.", "R NR"),
    ("Turn left, then go straight through the next robot.", "L TNL"),
    ("Right at the lights, then straight on at the next junction, then left.", "TR NL L"),
    ("At the signal go straight, and at the next signal turn right.", "TNR TR"),
    ("Take a left, then the next left, then the next left again.", "L L L"),
    ("Turn right at the second robot and then left at the next one.", "TNR TR TL"),
    ("Go straight at the lights and turn left at the next lights.", "TNL TL"),
    ("Take the second right, then turn left at the lights.", "NR R TL"),
    ("Bhaiya, take right after the flyover, then first left.", "R L"),
    ("At the signal take right, then go straight for 1 km and take the third left.", "TR NL NL L"),
    ("Take the first left, then go through two sets of lights and turn right at the third.", "L TNR TNR TR"),
    ("Hang a left at the next light, then a right at the following light, then a left at the one after that.", "TL TR TL"),

    # --- questions and polite requests ---
    ("Can you take the next left?", "L"),
    ("Could you turn right at the lights, please?", "TR"),
    ("Would you mind taking the second left?", "NL L"),
    ("Can we go straight through this junction and take the next right?", "NR R"),
    ("Can you hang a left at the next intersection and then a right at the signal?", "L TR"),
    ("Is it possible to turn left at the third robot?", "TNL TNL TL"),
    ("Could you please make a left at the second light?", "TNL TL"),
    ("Do you mind taking the first right and then the first left?", "R L"),
    ("Can you skip this right and take the next one?", "NR R"),
    ("When you get to the signal, could you go right?", "TR"),
    ("Would you take the third right for me, please?", "NR NR R"),
    ("Would it be okay to go through the lights and then turn left?", "TNL L"),
    ("Can you not turn at the next junction and take the right after it?", "NR R"),
    ("Sorry to be a pain, but could you take the second right and then the next left?", "NR R L"),
    ("Excuse me, can you turn left at the next robot and then right at the one after?", "TL TR"),
    ("If you don't mind, go straight at the next two crossroads and then turn right.", "NR NR R"),
    ("Shall we take the third left?", "NL NL L"),
    ("Please be so kind as to take the second left, then the first right.", "NL L R"),

    # --- impatient and clipped ---
    ("Left. Now.", "L"),
    ("Come on, just take the next right.", "R"),
    ("Turn left at the lights already!", "TL"),
    ("Just go straight, will you?", "NL"),
    ("Right at the lights. Quickly.", "TR"),
    ("For heaven's sake, take the second left.", "NL L"),
    ("Hurry up and hang a right at the intersection.", "R"),
    ("Stop dawdling and take the next left.", "L"),
    ("Second right. Go, go, go!", "NR R"),
    ("Oi, left at the robot!", "TL"),
    ("Through the lights and first right, quick as you can.", "TNR R"),

    # --- changes of mind ---
    ("Take the next left, actually, no, make it the next right.", "R"),
    ("Turn right at the lights, sorry, I mean left at the lights.", "TL"),
    ("Take the second left... no wait, the third left.", "NL NL L"),
    ("Go straight at the next junction, or actually, turn left there.", "L"),
    ("Turn left, then right; no, scratch that, turn left and then left again.", "L L"),
    ("Take the first right at the signal. Hang on, go straight at the first signal and turn right at the second one.", "TNR TR"),
    ("Turn left at the lights, or, on second thought, turn right at the lights.", "TR"),
    ("Take the third right, no, sorry, the second right, and then the first left.", "NR R L"),
    ("Right at the next robot, hmm, no, go left at the robot instead.", "TL"),
    ("Take the fourth right. Actually, I've changed my mind: take the second left.", "NL L"),
    ("Turn left, then right at the lights; sorry, make that left at the lights too.", "L TL"),

    # --- travel, distances, landmarks and arrival around the turns ---
    ("In 200 metres, turn left.", "L"),
    ("Drive for about two kilometres and then take the first right.", "R"),
    ("Go past the church and take the second left.", "NL L"),
    ("Follow the road for five minutes, then turn right at the lights.", "TR"),
    ("Carry on past the petrol station and turn left at the next junction.", "L"),
    ("Turn right at the junction by the pharmacy.", "R"),
    ("Go down the hill, past the school, and take the third right.", "NR NR R"),
    ("After the bridge, turn left at the second set of lights.", "TNL TL"),
    ("Continue to the end of the road, turn right, and our hotel is on the left.", "R"),
    ("Take the first left and drop me at the cafe on the right.", "L"),
    ("Turn right at the lights; my house is the third on the left.", "TR"),
    ("Drive half a mile, hang a left, and park on the right.", "L"),
    ("Go past the mall and the hospital, then make a right at the signal.", "TR"),
    ("Take the second left after the Shell garage and stop outside number twelve.", "NL L"),
    ("Keep going straight for a kilometre, then take the left at the robot.", "TL"),
    ("Drive until you hit the T-junction, then go right.", "R"),
    ("Continue along this road for 3 km and take the fourth right.", "NR NR NR R"),
    ("Go through the lights, turn right, and we're the second house on the left.", "TNR R"),
    ("Go through two junctions and pull in on the right.", "NL NL"),
    ("After about ten minutes you'll see a big Spar; take the next right after it.", "R"),
    ("Follow this road until the end and go left, then it's the second gate on your right.", "L"),
    ("In a mile or so, make a left at the light, and the office is on the right.", "TL"),
    ("Go over the railway bridge and turn left just after the robot.", "TNL L"),
    ("Pass the hospital, pass the fire station, then take the second right.", "NR R"),
    ("Three hundred yards on, hang a right at the stop sign.", "R"),
    ("Keep going for a bit and you'll come to a set of lights; turn left there.", "TL"),
    ("Head towards the stadium and take the third left.", "NL NL L"),
    ("Drive straight ahead for two minutes and turn right at the junction.", "R"),
    ("Take the first right after the mosque and then the first left after the park.", "R L"),
    ("Stay on this road for about 5 km, then take the second right.", "NR R"),

    # --- medium routes (5-9 decisions) ---
    ("Take the third left, then the second right, and then turn left at the lights.", "NL NL L NR R TL"),
    ("Go through three sets of lights, turn left at the fourth, and then take the second right.", "TNL TNL TNL TL NR R"),
    ("Skip the first two rights and take the third, then make a left at the second robot.", "NR NR R TNL TL"),
    ("Take the fourth right, and after that the third left.", "NR NR NR R NL NL L"),
    ("Turn left at the second intersection, then right at the next one, then left at the third set of lights.", "NL L R TNL TNL TL"),
    ("Hang a right at the light, take the second left, go straight across the next two intersections and then make a right.", "TR NL L NR NR R"),
    ("Could you take the second left, then the second right, and then the second left again?", "NL L NR R NL L"),
    ("Go straight at the lights, take the next right, then the third left.", "TNR R NL NL L"),
    ("First right, then first left, then right at the lights, then left at the next lights, and then the next right.", "R L TR TL R"),
    ("Go past two junctions, turn left at the third, then turn right twice.", "NL NL L R R"),
    ("Take a left after the lights, then another left, and then the third right.", "TNL L L NR NR R"),
    ("At the robot turn right, then take the fourth left.", "TR NL NL NL L"),
    ("Take the second turning on the left, then the third on the right, and then left at the traffic lights.", "NL L NR NR R TL"),
    ("Make a right, then a left, then skip the next two rights and take the third.", "R L NR NR R"),
    ("Turn right at the third set of lights and then left at the second set after that.", "TNR TNR TR TNL TL"),
    ("Keep going straight through the next three junctions and then take the next left, and after that the second right.", "NL NL NL L NR R"),
    ("Take the fifth left and then right at the lights.", "NL NL NL NL L TR"),
    ("Please take the second left at the crossroads, then right at the next intersection, then left at the signal, then right at the next signal.", "NL L R TL TR"),
    ("Go straight over three crossroads, turn right at the fourth, then left at the robot.", "NR NR NR R TL"),
    ("Take the next right, the next left, the next right, the next left and the next right.", "R L R L R"),
    ("At the second robot turn left, then at the third robot after that turn right.", "TNL TL TNR TNR TR"),
    ("Miss the next three lefts, take the fourth, and then hang a right at the lights.", "NL NL NL L TR"),
    ("Turn right, then right again, then take the third left.", "R R NL NL L"),
    ("Go through the robot, take the first right, then the second left, then the next right.", "TNR R NL L R"),
    ("Skip the first left, take the next one, then turn right at the second light and left at the next light.", "NL L TNR TR TL"),
    ("Cross two intersections, make a left at the third, then a right at the second light, then a left.", "NL NL L TNR TR L"),
    ("Okay, take the third right, then turn left at the lights, and then the fourth right after that.", "NR NR R TL NR NR NR R"),
    ("Right at the next four-way stop, then the second left, then through the lights and the first right after them.", "R NL L TNR R"),
    ("Take the second left, go straight at the next three junctions, and then turn right at the fourth.", "NL L NR NR NR R"),
    ("Turn left at the sixth junction and then right at the lights.", "NL NL NL NL NL L TR"),
    ("Take the second right, then the third right after that, then the second left.", "NR R NR NR R NL L"),
    ("Can you go straight at the next two robots, then turn left at the third, then take the second right and the next left?", "TNL TNL TL NR R L"),
    ("Go past the first three rights, take the fourth, then turn left twice.", "NR NR NR R L L"),
    ("Follow the road to the lights and go left, then take the third right and the next left.", "TL NR NR R L"),
    ("Take the next left, then the third right, then left at the robot, then straight on at the next robot, then the next right.", "L NR NR R TL TNR R"),
    ("Please skip the next two rights, take the third, then go straight at the next junction and turn left at the one after.", "NR NR R NL L"),
    ("Take the fourth left and then the fourth right.", "NL NL NL L NR NR NR R"),
    ("Turn right at the end of the road, then left at the lights, then the third right after that.", "R TL NR NR R"),
    ("Go straight across two sets of lights, hang a right at the third, and then make the second left.", "TNR TNR TR NL L"),
    ("Go left at the next junction, then right at the lights, then straight through the next two junctions and left at the one after.", "L TR NL NL L"),
    ("Take the second right at the lights and then the third left after that.", "TNR TR NL NL L"),
    ("Make a left, make a right, make another left, and then make a right at the signal, and a left at the next signal.", "L R L TR TL"),
    ("Take the third left, go right at the next robot, and then left at the fourth junction after that.", "NL NL L TR NL NL NL L"),
    ("When you're ready, please skip the next two lefts, take the third, go right at the lights, then straight on at the next two junctions, and then left at the one after.", "NL NL L TR NL NL L"),
    ("I need you to take the third left, the second right, the third left again, and then left at the lights.", "NL NL L NR R NL NL L TL"),
    ("Take the second left at the crossroads, then the next right, then left at the signal, then straight on at the next two signals and right at the one after, and then the next left.", "NL L R TL TNR TNR TR L"),
    ("Right at the robot, left at the next robot, straight through the robot after that, then right at the next junction, and left at the third junction after that, then right at the second robot after that.", "TR TL TNR R NL NL L TNR TR"),
    ("Take the first left, then skip three rights and take the fourth, then take the first left after the next set of lights, and then right at the second stoplight after that.", "L NR NR NR R TNL L TNR TR"),
    ("Hang a left at the second stoplight, make a right at the third intersection, and then make a left at the fourth intersection after that.", "TNL TL NR NR R NL NL NL L"),
    ("Boss, from the second signal take right, then take the third left, then at the next signal take right, then go straight on the next two crossings, then take left at the third crossing.", "TNR TR NL NL L TR NL NL L"),
    ("Make a left at the light, go straight through the next two lights, make a right at the one after, then make a left at the fifth intersection.", "TL TNR TNR TR NL NL NL NL L"),

    ("Hang a right, go past two intersections, make a left at the third, and then a right at the light.", "R NL NL L TR"),
    ("Could you take the first left after the lights, then the third right, and then go left at the next robot?", "TNL L NR NR R TL"),
    ("At the robot go straight, then turn right at the next robot, and then take the third left.", "TNR TR NL NL L"),
    ("Turn left at the end of the road, then right, then left, then the second right after that.", "L R L NR R"),
    ("Keep going till the lights and turn left, then skip two rights and take the third, then left at the next junction.", "TL NR NR R L"),
    ("Can you take the fourth right and then turn left at the second set of lights?", "NR NR NR R TNL TL"),
    ("Right at the stop sign, left at the four-way stop, then the third right after that, please.", "R L NR NR R"),
    ("Go straight across the next junction, turn left at the lights, then take the fifth right.", "NL TL NR NR NR NR R"),
    ("Take the second right, then go through three robots and hang a left at the one after.", "NR R TNL TNL TNL TL"),
    ("Please go left at the third junction, then right at the second robot, then left again at the next robot.", "NL NL L TNR TR TL"),
    ("Make a right at the light, a left at the next light, and then go straight through the next three intersections and make a right at the one after.", "TR TL NR NR NR R"),
    ("Skip the next right, take the one after, then go straight through the lights and take the first left after them, and then the second right after that.", "NR R TNL L NR R"),
    ("Sir, first take left, then second right, then at the signal take left, then straight only, and take right at the third crossing.", "L NR R TL NR NR R"),
    ("Go on up the road, take the second left, then the first right, and then straight through the lights and left after them.", "NL L R TNL L"),
    ("Chuck a left at the lights, hook a right at the next corner, then go past three intersections and turn left at the fourth.", "TL R NL NL NL L"),
    ("Go through two lights, make a left at the third light, and then make a right at the second intersection.", "TNL TNL TL NR R"),
    ("At the second robot turn right, then go straight at the four-way stop, turn left at the next robot, and after that take the third right.", "TNR TR NL TL NR NR R"),
    ("Take the second turning on the right, then the first on the left, then straight over at the crossroads, then the next left.", "NR R L NL L"),

    # --- long routes (10-15 decisions) ---
    ("Take the second left, then the third right, then go through two sets of lights and turn left at the third, and after that take the fourth right.", "NL L NR NR R TNL TNL TL NR NR NR R"),
    ("At the robot turn right, take the third left, then at the second robot from there turn right again, and then take the fourth left.", "TR NL NL L TNR TR NL NL NL L"),
    ("Hang a left at the light, make a right at the next light, take the fifth left, and then make a right at the third light after that.", "TL TR NL NL NL NL L TNR TNR TR"),
    ("Take the first right, then the second left, then the third right after that, then the fourth left after that, and finally right at the lights.", "R NL L NR NR R NL NL NL L TR"),
    ("Skip the first three lefts and take the fourth, then turn right at the second set of lights, take the third right after that, and then left at the next junction.", "NL NL NL L TNR TR NR NR R L"),
    ("Go straight through the next two intersections, turn right at the third, then left at the lights, then the second right after that, then the third left after that, and then right at the next robot.", "NR NR R TL NR R NL NL L TR"),
    ("Left, right, left, right, left, right, left, right, left, right; the old town is a maze.", "L R L R L R L R L R"),
    ("Take the third right, then the third left, then the third right again, and then the third left again.", "NR NR R NL NL L NR NR R NL NL L"),
    ("Please go through three sets of traffic lights, turn right at the fourth, then take the second left, then the next right, then, after that, pass two sets of lights and turn left at the third set.", "TNR TNR TNR TR NL L R TNL TNL TL"),
    ("Okay, so: first left, then the fourth right, then through three robots and left at the fourth, and then the second right after that and we're there.", "L NR NR NR R TNL TNL TNL TL NR R"),
    ("Turn right at the lights, then left at the next lights, then right at the lights after that, then take the third left, then the third right after that, and then left at the second robot after that.", "TR TL TR NL NL L NR NR R TNL TL"),
    ("Skip the first four rights, take the fifth, then go straight through the next junction and turn left at the one after, and then take the third right after that.", "NR NR NR NR R NL L NR NR R"),
    ("Go past three intersections and turn right at the fourth, then hang a left at the third light, then make a right, then a left, and then a right at the second light after that.", "NR NR NR R TNL TNL TL R L TNR TR"),
    ("Take the fifth left, then the fifth right, and then the fifth left again.", "NL NL NL NL L NR NR NR NR R NL NL NL NL L"),
    ("Go through four sets of lights and turn right at the fifth, then take the fourth left, then the third right, and then the second left.", "TNR TNR TNR TNR TR NL NL NL L NR NR R NL L"),
    ("Take the third right, go straight through the next two robots, turn left at the third robot, take the fourth right after that, and then the next left.", "NR NR R TNL TNL TL NR NR NR R L"),
    ("Could you take the second right, then turn left at the fourth junction after that, then right at the second set of lights, then left at the third junction after that, and then right at the next signal?", "NR R NL NL NL L TNR TR NL NL L TR"),
    ("Turn left at the sixth junction, then right at the fifth junction after that, then left at the fourth one after that.", "NL NL NL NL NL L NR NR NR NR R NL NL NL L"),
    ("Go straight over the next three crossroads, turn left at the fourth, then right at the lights, then take the second left after that, then go through two robots and turn right at the third, and then left.", "NL NL NL L TR NL L TNR TNR TR L"),
    ("Take the second right, then the second left, then through three sets of lights and right at the fourth, then the third left after that, then the next right, and then left at the next light.", "NR R NL L TNR TNR TNR TR NL NL L R TL"),
    ("Go through five sets of lights and turn left at the sixth, then take the fifth right, and that's us.", "TNL TNL TNL TNL TNL TL NR NR NR NR R"),
    ("Ignore the first two lefts, take the third, then turn right at the third robot, and then take the fourth left after that.", "NL NL L TNR TNR TR NL NL NL L"),
    ("After the lights take the first right, then at the next robot turn left, then take the third right after that, then the fourth left after that, and then the second right after that.", "TNR R TL NR NR R NL NL NL L NR R"),
    ("Listen carefully: third left, then at the second robot turn right, then the fourth left after that, then straight through the next junction and right at the one after, and then left at the lights.", "NL NL L TNR TR NL NL NL L NR R TL"),
    ("Okay, here's the route: go straight at the next two sets of lights, turn left at the third set, take the fourth right, go through the next robot, and then take the third left.", "TNL TNL TL NR NR NR R TNL NL NL L"),
    ("Mate, go past the first two rights, take the third, then hang a left at the lights, then a right at the next lights, then skip three lefts and take the fourth, and then a right.", "NR NR R TL TR NL NL NL L R"),
    ("Turn left at the fourth robot, then right at the fourth robot after that, then left at the next junction, and then right at the third junction after that.", "TNL TNL TNL TL TNR TNR TNR TR L NR NR R"),
    ("Take the third turning on the right, then the second on the left, then straight on at the lights, then the fourth on the right after that, then left at the next set of lights, and then the second right after that.", "NR NR R NL L TNR NR NR NR R TL NR R"),
    ("At the robot turn left, then go through four robots and turn right at the one after, and then take the fourth left.", "TL TNR TNR TNR TNR TR NL NL NL L"),
    ("Go down to the lights and turn left, then take the third right, then the second left, then straight through the next three junctions and right at the one after, and you're there.", "TL NR NR R NL L NR NR NR R"),
    ("Chuck a right at the lights, then a left at the third lights after that, then take the fifth right, then the fourth left.", "TR TNL TNL TL NR NR NR NR R NL NL NL L"),
]

HANDWRITTEN_V13_NO_BEHAVIOUR: list[str] = [
    "Take me to the airport, please.",
    "How far is it to the hotel?",
    "Drop me off at the station.",
    "Your destination is on the left.",
    "Park on the right, just here.",
    "Follow the road for another two kilometres.",
    "Drive for about ten minutes.",
    "Thanks, that's perfect.",
    "Could you turn the music down?",
    "Please slow down a bit.",
    "Stop outside the bakery on the right.",
    "We're nearly there, just pull over when you can.",
    "Follow the road until the end.",
    "Is this the right way?",
    "I left my phone in the office, but never mind.",
    "How long until we arrive?",
    "Wake me up when we get there.",
    "Wait here for five minutes, please.",
    "The entrance is on the right after the gate.",
    "Cheers, driver, this is fine.",
    "Head towards the city centre.",
    "Let me out on the left side, please.",
]
