"""Hand-written validation set v26: 365 route instructions with gold Table I encodings, and 21 that name no
junction decision (must be refused).

A **validation split**, like v3-val and the other hand-written validation sets: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 11 from the conventions of :mod:`kitti_lang.language.tokens` and the
paper alone, without seeing any other hand-written set or project file, as taxi, delivery and emergency dispatchers
and drivers talk on the radio. It was measured once, with the gold as written, before anything was changed for it:
357/365 (97.81 %) at 5101db8 (notes of session 11; that commit already held the readings made for v17-v24).

The writer's own notes follow.

Hand-written validation set v26 (draft).

Author: a helper session of kitti-lang, 2026-12-22

Style
-----
Radio traffic between taxi, courier/delivery and emergency (ambulance, fire, rescue)
dispatchers and their drivers: call signs ("unit four-one", "medic two", "car niner",
"base", "control"), procedure words ("copy", "roger", "affirm", "over", "out", "ten-four",
"I say again", "readback correct"), clipped brevity ("left at lights, second right, over"),
numbers read digit by digit in call signs, house numbers and ETAs, street names spelled
in the phonetic alphabet as filler, drivers reading a route back and dispatchers
confirming it.  Casing, punctuation and a few typos ("rite", "secnd", "thru", "ovr")
are left as such writers leave them.

Sources used (and nothing else)
-------------------------------
- the module docstring of kitti_lang/language/tokens.py (tokens L R NL NR TL TR TNL TNR
  and conventions 1-10);
- the paper "Talk to the Vehicle" (IROS 2019), Tables I and II and Section III.A.
No other file of the project was opened and no encoder, parser or model of the project
was run on these sentences; Python was used only to check token spelling, the 1-15
length range and duplicate texts.

Rules written under
-------------------
- Only items whose encoding a careful reader could not dispute under conventions 1-10.
  No roundabouts, U-turns, forks, lanes, "bear left/right", exits or hypotheticals.
- Landmarks never count as junctions; distances, times, "follow the road", bends,
  "head north", "stay on the motorway" and sign-following are travel and emit nothing.
- Arrival remarks ("drop-off on the left", "fourth house on the right", "park on the
  left") emit nothing even though they name a side.
- Counting restarts after every turn ("second right, then third left" = NR R NL NL L).
  After a pass of one kind, what follows is phrased with "next"/"then" or with an
  ordinal of the same kind that counts from the start (convention 3); items that would
  need counting across a pass of the other kind were left out.
- Gold plans are worked out one junction decision at a time; 1 to 15 tokens.
- No two texts are identical after lowercasing and stripping punctuation.

Convention choices (where the docstring leaves room), applied throughout
------------------------------------------------------------------------
C1  One item = one radio transmission.  A readback or a dispatcher's confirmation states
    the route once and is encoded exactly like an instruction; a driver reporting his
    plan ("I'm taking the fourth left", "turning right at the lights now") likewise.
    Call signs, procedure words ("copy", "roger", "affirm", "confirm", "over", "out",
    "ten-four", "I say again", "readback correct", "long one", "sorry", "mate",
    "yeah"), "er"/"uh", ETAs, house
    numbers and phonetic spellings are filler and emit nothing.
C2  A street name, spelled or not, adds nothing: "left into Kilo-Echo-November-Tango
    Road" = the next left = L; "second right onto Mike Alpha India November" = NR R.
C3  A bare turn ("left", "a right", "hang a left", "make a right", "hook a left", "swing
    left", "go left at the crossroads / at the T-junction / at the end of the road")
    is the first available turn of that side: L or R.  A list "left, left, right" is
    successive turns L L R; "right then right again" = R R.
C4  "lights", "set of lights", "signals", "traffic light(s)" are the traffic signal
    (T tokens); "junction", "crossroads", "intersection", "T-junction", "the T" are
    plain junctions.
C5  "number N" after left / right / junction / lights is the Nth (convention 10):
    "lights number two, go left" = TNL TL, "junction number three" = third.  A count of
    turns ("two rights", "3 lefts", "left three times", "four lefts in a row") is
    repetition (convention 9).  "Two" is never used for "second" in any other way.
    Ordinals are also written "1st", "2nd", "3rd", "4th".
C6  Passing the signal and then turning: "left after the lights", "next right after
    the lights", "through the lights, then right", "the right after that" = TN? then a
    plain L/R (convention 2), the passed signal taking the side of that turn
    (convention 4).  "Left after the second set of lights" = TNL TNL L.
C7  A pass whose side is not named ("straight through the lights", "straight over the
    junction", "do not turn at the first set of lights", "without turning") takes its
    side by convention 4: nearest side named after it by a turn or skip, else nearest
    before, else left.  Sides named in arrival remarks do not count.  An instruction
    that is only "keep straight" (plus call sign and procedure words) is NL
    (convention 5).
C8  A landmark only places a turn: "after the church, next left" = L, "past the petrol
    station, take the second left" = NL L, "first left past the hospital" = L.
C9  Negated ordinals: "second left, not the first" (trailing correction) adds nothing
    (NL L); "not the first right, not the second, the third" is a list of passes followed
    by an ordinal from the start (NR NR R); "miss the first two lefts and the third left,
    take the fourth" = NL NL NL L.
C10 A junction ordinal after a turn counts from that turn, like a side ordinal
    ("left at the lights, then right at the fourth junction" = TL NR NR NR R; "right at
    the third crossroads after that").  Sentences whose junction ordinals rise in step
    and so could be read as one global count ("left at the 1st intersection, right at
    the 2nd", "... at the first junction ..., then left at the third junction") were
    left out.  Side ordinals in sequence follow the paper ("first right, second left,
    third right" = R NL L NR NR R).
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({

})

HANDWRITTEN_V26: list[tuple[str, str]] = [
    # ------------------------------------------------------------------ 1-4 tokens
    ("Car two-three, left at the lights, over.", "TL"),
    ("copy control, first right, over", "R"),
    ("Unit four-one, take the third right, over.", "NR NR R"),
    ("left at lights, second right, over", "TL NR R"),
    ("Medic one, right at the signals, out.", "TR"),
    ("Roger that, hang a left at the next junction.", "L"),
    ("Base to taxi niner, skip the first left and take the second, over", "NL L"),
    ("Affirmative, right at the second set of lights.", "TNR TR"),
    ("right then right again, over", "R R"),
    ("Left twice, then a right. Over.", "L L R"),
    ("Delta six, at the T-junction turn right, over.", "R"),
    ("go straight through the lights and hang a left, over", "TNL L"),
    ("Van three, go past the first two rights and take the third, over.", "NR NR R"),
    ("Taxi one-seven, straight over at the crossroads, then right.", "NR R"),
    ("Lights number two, go left, over.", "TNL TL"),
    ("Reading back, next right then left at the lights, over.", "R TL"),
    ("first left first right ovr", "L R"),
    ("Unit five, keep straight, over.", "NL"),
    ("Rescue two, don't take the first right, take the next one, over.", "NR R"),
    ("Control, copy, I'm taking the fourth left, over.", "NL NL NL L"),
    ("make a right at the lights then the next left", "TR L"),
    ("Dispatch to car eight, right at the end of the road then first left.", "R L"),
    ("hook a left after the lights", "TNL L"),
    ("go thru 2 sets of lights and turn right at the 3rd", "TNR TNR TR"),
    ("take two rights, over", "R R"),
    ("ignore the first left and take the next one, over", "NL L"),
    ("Ambulance four, straight through the lights, over.", "TNL"),
    ("Follow the road till the lights then go left, over.", "TL"),
    ("follow signs for the ring road, then first right", "R"),
    ("Past the petrol station, take the second left.", "NL L"),
    ("At the crossroads go left, over.", "L"),
    ("Turn right at junction number three.", "NR NR R"),
    ("Left number two, over.", "NL L"),
    ("next left, then right at the second set of signals", "L TNR TR"),
    ("Do not turn at the first set of lights, turn left at the second, over.", "TNL TL"),
    ("Roger, straight on at the first junction, left at the second, over.", "NL L"),
    ("copy, go straight at two junctions then right", "NR NR R"),
    ("Unit one-two, patient is on your left, take the next right to get there, over.", "R"),
    ("Left at the lights, destination on the right, over.", "TL"),
    ("Pickup's the fourth house on the left after you take the second right.", "NR R"),
    ("THIRD LEFT, OVER", "NL NL L"),
    ("Copy, 1st left, 2nd right, 1st left.", "L NR R L"),
    ("Right at the lights, then right at the next lights.", "TR TR"),
    ("turn left at the next two sets of lights, over", "TL TL"),
    ("Turn left at the lights and left again at the next junction.", "TL L"),
    ("Straight through the first lights, right at the second ones.", "TNR TR"),
    ("Car one, right three times, over", "R R R"),
    ("two lefts and two rights, over", "L L R R"),
    ("Copy, right at the lights, left at the next lights, then right, over", "TR TL R"),
    ("Unit seven, take the second right, not the first one, over.", "NR R"),
    ("Negative, second left, not the first. Over.", "NL L"),
    ("Dispatch, unit nine, turning right at the lights now, over.", "TR"),
    ("After the church, next left, over.", "L"),
    ("Straight past the school, then the third right.", "NR NR R"),
    ("Go down two hundred metres and hang a right.", "R"),
    ("take the next left into Kilo-Echo-November-Tango Road, that's Kent Road, over", "L"),
    ("Roger, right onto Bravo-Alpha-Kilo-Echo-Romeo Street, over.", "R"),
    ("copy second right onto Mike Alpha India November, main street", "NR R"),
    ("Left at the lights onto Papa-India-November-Echo Avenue, then first right.", "TL R"),
    ("Control to six, take left number three, over.", "NL NL L"),
    ("Unit two, straight across the crossroads and take the next left, over", "NL L"),
    ("Roger, at the end of the road left, then right at the lights.", "L TR"),
    ("Follow the bend round and take the first left, over.", "L"),
    ("Keep going until you see the signal, then right, over.", "TR"),
    ("Copy, miss the first right, take the next, then left at the lights, over.", "NR R TL"),
    ("Left, left, right. Over.", "L L R"),
    ("Right, then second left, over.", "R NL L"),
    ("turn rite at the secnd lights", "TNR TR"),
    ("hang a left at the thrid junction", "NL NL L"),
    ("straight thru the lights then take the next right", "TNR R"),
    ("Pass 3 lefts and take the fourth one.", "NL NL NL L"),
    ("Go through the first and second junctions and turn left at the third.", "NL NL L"),
    ("Drive through the first set of lights without turning left, then left at the next junction.", "TNL L"),
    ("Go through two junctions without turning, then right at the next one, over.", "NR NR R"),
    ("unit 3, at the second crossroads, turn left", "NL L"),
    ("Just the one turn, right at the lights, over.", "TR"),
    ("Copy base, left at the lights and I'm there, over.", "TL"),
    ("Next left, destination is the third house on the right.", "L"),
    ("Straight over the next junction, over.", "NL"),
    ("Take the next right, then park on the left.", "R"),
    ("right at the lights then stop on the left thanks", "TR"),
    ("Don't turn left at the lights, then left at the next junction", "TNL L"),
    ("Don't take the first two lefts, take the third, over.", "NL NL L"),
    ("Medic four, affirm, left at the signals then right at the signals, out.", "TL TR"),
    ("Copy, it's right at the T, then right again, over.", "R R"),
    ("Swing left at the next crossroads, over.", "L"),
    ("ten-four, next right after the lights", "TNR R"),
    ("Copy that, left after the second set of lights, over", "TNL TNL L"),
    ("Roger, at lights number three, turn right", "TNR TNR TR"),
    ("Take the second left at the traffic lights.", "TNL TL"),
    ("u want the 2nd right mate", "NR R"),
    ("Unit 8, right at the lights, straight through the next set, then left at the set after that.", "TR TNL TL"),
    ("left, then right at the lights, over", "L TR"),
    ("Roger, first left, then keep straight through two sets of lights, then right.", "L TNR TNR R"),
    ("Reading back: third right, then left. Over.", "NR NR R L"),
    ("Affirm, readback correct, skip one left and take the next, out.", "NL L"),
    ("Car six, left at the intersection, then straight through the lights, over.", "L TNL"),
    ("first right then straight through the lights, drop off on the left", "R TNR"),
    ("Through the lights, then the right after that, over.", "TNR R"),
    ("Straight at the crossroads, straight at the next, then left.", "NL NL L"),
    ("At the first junction go straight, at the second go right, over", "NR R"),
    ("Right at the lights, then right at the third junction.", "TR NR NR R"),
    ("Take the third left, spelled Hotel Alpha Lima Lima, Hall Road.", "NL NL L"),
    ("Copy, second left, first right, over.", "NL L R"),
    ("Readback correct: second left then first right, out.", "NL L R"),
    ("Dispatch to two-niner, left at the lights, left at the next lights, over.", "TL TL"),
    ("Confirm, left at the lights, then second left.", "TL NL L"),
    ("roger, first left past the hospital", "L"),
    ("Go past the fire station, second right.", "NR R"),
    ("Unit one, right at the lights, over and out.", "TR"),
    ("TAKE THE NEXT LEFT THEN THE NEXT RIGHT", "L R"),
    ("Sierra two, left, then third right, over.", "L NR NR R"),
    ("copy. at the lights turn left, then the first left again", "TL L"),
    ("4th right", "NR NR NR R"),
    ("Make the 2nd left then the 2nd right.", "NL L NR R"),
    ("Straight over the crossroads and left at the lights, over.", "NL TL"),
    ("Through the lights and right at the crossroads.", "TNR R"),
    ("Rescue four, left at the lights then straight over the next junction, out.", "TL NL"),
    ("Copy, skip the next right, then right at the lights.", "NR TR"),
    ("Go left at the crossroads and immediately right.", "L R"),
    ("Left, and then an immediate right at the lights.", "L TR"),
    ("Unit six, junction number two, right, over.", "NR R"),
    ("Base, copy that, third left, over.", "NL NL L"),
    ("Stay on this road past the park, then the second left, over.", "NL L"),
    ("Head north on Foxtrot Road for a mile, then left at the lights.", "TL"),
    ("After about half a mile, turn right at the crossroads.", "R"),
    ("Continue to the end of the road and turn left, over.", "L"),
    ("Carry on till you hit the T-junction, then go right.", "R"),
    ("Take the next right, then the next right, then the next left, over.", "R R L"),
    ("Right at the signals, then left after the next signals.", "TR TNL L"),
    ("Second right, over.", "NR R"),
    ("Two-one copies, third right, out.", "NR NR R"),
    ("Dispatch to unit four, er, turn left at the lights, over.", "TL"),
    ("Go straight, then turn right, over.", "R"),
    ("Keep straight on for two miles, then hang a left.", "L"),
    ("Follow the main road round the bend, right at the lights.", "TR"),
    ("Copy, past the supermarket, right at the next crossroads, then second left.", "R NL L"),
    ("uh, left at the lights, then, uh, third right", "TL NR NR R"),
    ("First left after the bridge, then left at the lights.", "L TL"),
    ("Taxi four-four, next left, next right, next left, over.", "L R L"),
    ("Roger, not the first right, not the second, the third, over.", "NR NR R"),
    ("The second left at the lights, then the next right.", "TNL TL R"),
    ("Left at the third junction, over.", "NL NL L"),
    ("Go right at the lights and left at the lights after that.", "TR TL"),
    ("Straight through the lights and through the next lights, then left at the third set.", "TNL TNL TL"),
    ("Unit two-two, straight through two junctions, over.", "NL NL"),
    ("Miss the first left, miss the second, take the third.", "NL NL L"),
    ("rgr, 2nd left", "NL L"),
    ("left at the lites ovr", "TL"),
    ("Copy copy, right at the lights, then straight over at the crossroads, over.", "TR NR"),
    ("I say again, second left then right at the lights, over.", "NL L TR"),
    ("Engine two, respond via the second left, then right at the lights, over.", "NL L TR"),
    ("Fire one, approach from the north, left at the lights then third right.", "TL NR NR R"),
    ("yeah control, that's a right at the lights for me, over", "TR"),
    ("Courier five, follow the signs for the industrial estate, then next right, over.", "R"),
    ("Unit three, the patient is at number one-four, take the third left, house on the right.", "NL NL L"),
    ("Copy, first right then left at the T, over.", "R L"),
    ("left at the next set of lights then left again", "TL L"),
    ("Medic six, second right at the lights, over.", "TNR TR"),
    ("Ok so take a left, go under the railway bridge, then take the next right", "L R"),
    ("affirm, make a left at the crossroads, then 3rd left", "L NL NL L"),
    ("Taxi one-one-two, right at the lights, drop-off is on the left, over.", "TR"),
    ("Rescue eight, skip the next two rights, over.", "NR NR"),
    ("Van one, don't turn right at the lights, over.", "TNR"),
    ("Go past the lights without turning right, take the next right.", "TNR R"),
    ("Right, left, right at the lights, left at the lights, over", "R L TR TL"),
    ("Second right at the lights, then second left at the lights.", "TNR TR TNL TL"),
    ("Go through the first three sets of lights and turn right at the fourth, over.", "TNR TNR TNR TR"),
    ("Left at the fourth set of lights, over.", "TNL TNL TNL TL"),
    ("Go straight at the next three junctions, then right", "NR NR NR R"),
    ("Unit two, miss the first three lefts, take the fourth, over.", "NL NL NL L"),
    ("copy that, take four lefts in a row, over", "L L L L"),
    ("Turn left at the next three sets of lights, then right.", "TL TL TL R"),
    ("Go left at the lights, then go through two junctions and turn right at the third.", "TL NR NR R"),
    ("Take the first right, go through the next two sets of lights, then left at the third set.", "R TNL TNL TL"),
    ("Pass the first left, take the second, pass the first right, take the second, over.", "NL L NR R"),
    ("Go past the first right, and the second right, and take the third one, then left.", "NR NR R L"),
    ("Straight over the first two crossroads, left at the third, then right at the next junction.", "NL NL L R"),
    ("Unit one-zero, turn right at the lights, then go straight at the next junction, then left.", "TR NL L"),
    ("Go right at the lights, through the next two sets of lights, then left at the following junction.", "TR TNL TNL L"),
    ("Medic one, take the 2nd right, then go thru the lights without turning right, then next right, over", "NR R TNR R"),
    ("After the hospital, second left, then right at the lights, then right again.", "NL L TR R"),
    # ------------------------------------------------------------------ 5-9 tokens
    ("Unit tree-four, third left, then second right, over.", "NL NL L NR R"),
    ("Fifth right, over.", "NR NR NR NR R"),
    ("Copy, left at the lights, then third right, then left, over.", "TL NR NR R L"),
    ("Second left, second right, second left.", "NL L NR R NL L"),
    ("Rescue six, right at the second lights, then fourth left, over.", "TNR TR NL NL NL L"),
    ("Skip three lefts, take the fourth, then right at the lights, over", "NL NL NL L TR"),
    ("Roger, readback: first right, second left, right at the lights, third left.", "R NL L TR NL NL L"),
    ("left three times then second right", "L L L NR R"),
    ("Straight through two sets of lights, left at the third, then second right, over.", "TNL TNL TL NR R"),
    ("Go past the first three rights, take the fourth, then the next left, over.", "NR NR NR R L"),
    ("Dispatch to unit twelve: right at the lights, left at the next lights, then third right. Over.", "TR TL NR NR R"),
    ("copy, 3rd right, 3rd left, over", "NR NR R NL NL L"),
    ("Take the sixth left.", "NL NL NL NL NL L"),
    ("Right at junction number four, then left at the lights.", "NR NR NR R TL"),
    ("Left at the third set of lights then the second right, over.", "TNL TNL TL NR R"),
    ("Ok base, second right, then straight through the lights and left, then right at the next lights", "NR R TNL L TR"),
    ("Medic two-one, take the second left, the second right and then the third left, over.", "NL L NR R NL NL L"),
    ("Don't take the first two rights, take the third, then left at the second lights.", "NR NR R TNL TL"),
    ("Roger: left, right, left, right, left. Over.", "L R L R L"),
    ("Cross three junctions, turn right at the fourth, then left at the lights", "NR NR NR R TL"),
    ("first left, then straight over two crossroads and take the next right, then left at the lights.", "L NR NR R TL"),
    ("Copy, going past two lefts, taking the third, then the second right and the second left, over.", "NL NL L NR R NL L"),
    ("Affirm: 2nd left, 4th right, then left at lights.", "NL L NR NR NR R TL"),
    ("right at the second traffic light then left at the third junction", "TNR TR NL NL L"),
    ("Unit nine, right at the fourth set of lights, then next left, over.", "TNR TNR TNR TR L"),
    ("Left at the lights, right at the lights, left at the lights, then second right.", "TL TR TL NR R"),
    ("Car seven, fourth left then third right, over.", "NL NL NL L NR NR R"),
    ("Go thru three sets of lights, turn left at the fourth, then right at the end of the road", "TNL TNL TNL TL R"),
    ("Reading back: skip the first right, take the second, left at the lights, then the third left, over.", "NR R TL NL NL L"),
    ("Correct, that's second right, left at the lights, then third left, out.", "NR R TL NL NL L"),
    ("Miss two rights, take the third, miss two lefts, take the third", "NR NR R NL NL L"),
    ("Taxi eight-one, second left onto Charlie-Hotel-Uniform-Romeo-Charlie-Hotel Street, then third right, over.", "NL L NR NR R"),
    ("Right twice, left twice, then right at the lights.", "R R L L TR"),
    ("Unit five, left at the second lights, right at the second lights, over.", "TNL TL TNR TR"),
    ("Copy, through the lights, next right, then left at the third junction, over.", "TNR R NL NL L"),
    ("uh control, i got third left then fourth right, confirm, over", "NL NL L NR NR NR R"),
    ("Confirmed, third left and fourth right, out.", "NL NL L NR NR NR R"),
    ("Left, then fifth right, over", "L NR NR NR NR R"),
    ("right at the lights, then the second left, then the third right", "TR NL L NR NR R"),
    ("Go past two rights and take the third, then skip a left and take the next, over.", "NR NR R NL L"),
    ("Dispatch to rescue one, route: left, left, second right, left at the lights, out.", "L L NR R TL"),
    ("4th left 2nd right 3rd left", "NL NL NL L NR R NL NL L"),
    ("pass the first 2 lights, right at the 3rd, then first left, then straight through the next lights", "TNR TNR TR L TNL"),
    ("Copy, I'm going right at the lights, then the sixth left.", "TR NL NL NL NL NL L"),
    ("Right at the T-junction, then left at the fourth crossroads.", "R NL NL NL L"),
    ("Left at the end of the road, then the third right, then the third left, over.", "L NR NR R NL NL L"),
    ("Roger, straight through the lights, straight through the next lights, then left, then second right.", "TNL TNL L NR R"),
    ("Medic three, take the third right at the lights, then the second left, over.", "TNR TNR TR NL L"),
    ("Next right, next left, next right, next left, next right, over.", "R L R L R"),
    ("Affirm, two rights then two lefts then left at the lights, over.", "R R L L TL"),
    ("Car nine, after the bridge take the second left, then right at the lights, then third right.", "NL L TR NR NR R"),
    ("left at the 2nd lights, then 5th right", "TNL TL NR NR NR NR R"),
    ("Straight on at the crossroads, then right at the lights, then the third left, then right.", "NR TR NL NL L R"),
    ("Pass the first and second lefts and take the third, then right, then right again, over", "NL NL L R R"),
    ("Through two sets of lights and right at the third, then left at the second set after that.", "TNR TNR TR TNL TL"),
    ("Readback, unit four: third right, left at lights, second right, over.", "NR NR R TL NR R"),
    ("Fourth right then left at the lights then the second left", "NR NR NR R TL NL L"),
    ("Taxi two, second right, then follow the road for about a mile, then third left, over.", "NR R NL NL L"),
    ("Control, en route, I've got left at the signals, then second right, then fourth left, over.", "TL NR R NL NL NL L"),
    ("Negative, it's the fourth left, not the third, then right at the lights, over.", "NL NL NL L TR"),
    ("Take the 3rd left, 2nd right, then the 3rd right.", "NL NL L NR R NR NR R"),
    ("Skip four rights and take the fifth, over", "NR NR NR NR R"),
    ("Left at lights number three then right at lights number two.", "TNL TNL TL TNR TR"),
    ("First left, second right, third left.", "L NR R NL NL L"),
    ("SECOND LEFT THEN THIRD RIGHT THEN LEFT AT THE LIGHTS, OVER", "NL L NR NR R TL"),
    ("Take a left at the crossroads, a right at the lights and then the fourth left.", "L TR NL NL NL L"),
    ("Roger, left after the lights, then right after the next lights, then second left.", "TNL L TNR R NL L"),
    ("after the second set of lights go right, then take the third left", "TNR TNR R NL NL L"),
    ("go past four lefts then take the fifth, then right at the lights, over", "NL NL NL NL L TR"),
    ("Copy, straight across two intersections, right at the third, then left twice.", "NR NR R L L"),
    ("Second left, then through two sets of lights, then next right, then left at the lights.", "NL L TNR TNR R TL"),
    ("Dispatcher here, confirm: right, then right at the third lights, then second left. Over.", "R TNR TNR TR NL L"),
    ("right at the lights, then the seventh left", "TR NL NL NL NL NL NL L"),
    ("three rights, then left at the lights, then second right", "R R R TL NR R"),
    ("Van two, don't turn at the first two junctions, turn left at the third, then first right, then left at the lights.", "NL NL L R TL"),
    ("Fourth right, fourth left, over.", "NR NR NR R NL NL NL L"),
    ("Turn left at junction number five then right at the next lights.", "NL NL NL NL L TR"),
    ("Unit 4-2, left, right at the lights, then the third left and the second right", "L TR NL NL L NR R"),
    ("Take the first left, then left at the lights, then go straight through the next two sets of lights, then right.", "L TL TNR TNR R"),
    ("copy base, second left after the park then third right", "NL L NR NR R"),
    ("Go right at the crossroads, left at the lights, and right at the third crossroads after that.", "R TL NR NR R"),
    ("Second right, third right, over.", "NR R NR NR R"),
    ("Readback: 3 lefts then 2 rights, then right at lights, over", "L L L R R TR"),
    ("Rescue nine, left at the lights, then right at the fourth junction, then left at the next lights, over.", "TL NR NR NR R TL"),
    ("Alright driver, second left at the signals, then the third right at the signals.", "TNL TL TNR TNR TR"),
    ("Roger, route is left, left, left, right, right.", "L L L R R"),
    ("Delta one, proceed to the lights and turn left, then third right, then second left, over.", "TL NR NR R NL L"),
    ("left at the T, then right at the second lights, then left at the fourth junction", "L TNR TR NL NL NL L"),
    ("Take the sixth right, over.", "NR NR NR NR NR R"),
    ("Go through the first junction, left at the second, then right at the lights, then the second left, over.", "NL L TR NL L"),
    ("Copy, two lefts, then the third right, then straight through the lights.", "L L NR NR R TNR"),
    ("Right at the lights, second left, second right, over.", "TR NL L NR R"),
    ("Unit five-five, miss the next two lefts, take the third left, then right at the lights and right again.", "NL NL L TR R"),
    ("First right, first left, first right, first left, second right.", "R L R L NR R"),
    ("straight through 2 lights, then left, then 3rd right, then left at the lights", "TNL TNL L NR NR R TL"),
    ("fifth left then right", "NL NL NL NL L R"),
    ("Copy control, reading back, left at the lights, third left, fourth right, over.", "TL NL NL L NR NR NR R"),
    ("Correct, left at the signals, then the third left and the fourth right, out.", "TL NL NL L NR NR NR R"),
    ("Take the third right, then go through the lights and take the next left, then second right, over.", "NR NR R TNL L NR R"),
    ("Second left, then right at the third lights, then left.", "NL L TNR TNR TR L"),
    ("Do not turn at the first three lights, turn right at the fourth, then second left.", "TNR TNR TNR TR NL L"),
    ("Past the hospital, third left, past the school, second right, over.", "NL NL L NR R"),
    ("Turn left, turn left, turn right at the lights, turn left at the second junction.", "L L TR NL L"),
    ("Straight on at the first junction, right at the second, left at the lights, then the third left, then right at the end of the road.", "NR R TL NL NL L R"),
    ("Taxi three, left onto Juliet-Oscar-Hotel-November Street, then right at the second lights, then third left, over.", "L TNR TR NL NL L"),
    ("Courier one, right at the end of the road, fourth left, then right at the lights, parcel goes to the second house on the left.", "R NL NL NL L TR"),
    ("rgr that, 2nd rite, 2nd left, 2nd rite, ovr", "NR R NL L NR R"),
    ("Medic eight, I say again, right at the third lights, then second left, then left again, over.", "TNR TNR TR NL L L"),
    ("Base, unit six, taking the second left, then through two junctions and right at the third, over.", "NL L NR NR R"),
    ("Go thru the lights, then the next left, then the fourth right", "TNL L NR NR NR R"),
    ("Skip the first left, take the second, then at the lights go right, then third left", "NL L TR NL NL L"),
    ("Ten-four, left at the third signals, then right at the second signals, over.", "TNL TNL TL TNR TR"),
    ("Copy, seventh left, over.", "NL NL NL NL NL NL L"),
    ("Don't take the first right or the second right, take the third, then the fourth left.", "NR NR R NL NL NL L"),
    ("turn left at the lights and then right at junction number four", "TL NR NR NR R"),
    ("Engine four, respond via third left, second right, second left, over.", "NL NL L NR R NL L"),
    ("Right at the lights, right at the next lights, then fifth left.", "TR TR NL NL NL NL L"),
    ("two-six copies: right, left at the lights, third right, left, over", "R TL NR NR R L"),
    # ------------------------------------------------------------------ 10-15 tokens
    ("Unit four, route is: third left, second right, left at the lights, fourth right, over.", "NL NL L NR R TL NR NR NR R"),
    ("Fifth left, fourth right, third left, second right, then first left. Over.", "NL NL NL NL L NR NR NR R NL NL L NR R L"),
    ("Copy, reading back: skip two lefts, take the third, right at the second lights, fourth left, then right, over.", "NL NL L TNR TR NL NL NL L R"),
    ("Car two, third right, third left, third right, then left at the lights, over", "NR NR R NL NL L NR NR R TL"),
    ("Left at the second lights, then the fourth right, then left at the third lights, then right.", "TNL TL NR NR NR R TNL TNL TL R"),
    ("Dispatch to medic one: first right, second left, third right, fourth left, over.", "R NL L NR NR R NL NL NL L"),
    ("right at the lights, then sixth left, then third right", "TR NL NL NL NL NL L NR NR R"),
    ("Go through the first three junctions, left at the fourth, then second right, then second left, then right at the lights and then left, over.", "NL NL NL L NR R NL L TR L"),
    ("Roger, left twice, right twice, then the fourth left and the third right.", "L L R R NL NL NL L NR NR R"),
    ("Pass two sets of lights, right at the third set, then third left, then right at the second set of lights, then next left, then second right.", "TNR TNR TR NL NL L TNR TR L NR R"),
    ("Unit one-six, long one, copy: second right, third left, left at the lights, second right, fourth left, over.", "NR R NL NL L TL NR R NL NL NL L"),
    ("Readback correct, unit one-six: second right, third left, left at the signals, second right, fourth left. Out.", "NR R NL NL L TL NR R NL NL NL L"),
    ("4th right, 4th left, 4th right, over", "NR NR NR R NL NL NL L NR NR NR R"),
    ("Take the seventh right, then the third left, over.", "NR NR NR NR NR NR R NL NL L"),
    ("Left at the third lights, right at the third lights, left at the third lights, then right.", "TNL TNL TL TNR TNR TR TNL TNL TL R"),
    ("ok so its second left then second right then second left then second right then second left", "NL L NR R NL L NR R NL L"),
    ("Rescue two, miss the first three rights, take the fourth, then go through two sets of lights and turn left at the third set, then third right, over.", "NR NR NR R TNL TNL TL NR NR R"),
    ("Route for unit eight: left, right, left, right, left, right, left, right, left, right. Over.", "L R L R L R L R L R"),
    ("Take the third left, then right at the lights, then the fifth left, then right at the second lights, over.", "NL NL L TR NL NL NL NL L TNR TR"),
    ("Copy, I have: right at lights number two, left at junction number four, right at junction number three, then left at the lights. Over.", "TNR TR NL NL NL L NR NR R TL"),
    ("Base to taxi one-one, straight over three crossroads, right at the fourth, then left at the lights, then third left, then second right, over.", "NR NR NR R TL NL NL L NR R"),
    ("Second left, second right, third left, third right, over.", "NL L NR R NL NL L NR NR R"),
    ("Go past the first four lefts and take the fifth, then right at the third set of lights, then second left.", "NL NL NL NL L TNR TNR TR NL L"),
    ("left at the lights, right at the lights, then sixth right, then left at the next lights, then the second left", "TL TR NR NR NR NR NR R TL NL L"),
    ("Medic five, take the fourth right, then go straight through two sets of lights and take the next left, then third right, then left at the lights.", "NR NR NR R TNL TNL L NR NR R TL"),
    ("Fifth right, then fifth left, over.", "NR NR NR NR R NL NL NL NL L"),
    ("uh dispatch, confirm route, third right, second left, left at 2nd lights, 3rd right, over", "NR NR R NL L TNL TL NR NR R"),
    ("Affirm, that's third right, second left, left at the second set of lights, then third right, out.", "NR NR R NL L TNL TL NR NR R"),
    ("Right three times, then the fourth left, then left at the third set of lights.", "R R R NL NL NL L TNL TNL TL"),
    ("Skip two rights, take the third, skip two lefts, take the third, skip two rights, take the third, then left at the lights, over.", "NR NR R NL NL L NR NR R TL"),
    ("Right at the lights, third left, right at the lights, fourth left, right at the lights, over.", "TR NL NL L TR NL NL NL L TR"),
    ("Car one-four, through the lights, next right, then through two junctions and left at the third, then second right, then right at the lights, then third left.", "TNR R NL NL L NR R TR NL NL L"),
    ("first left, second right, third left, fourth right, fifth left", "L NR R NL NL L NR NR NR R NL NL NL NL L"),
    ("Take the sixth left then the sixth right over", "NL NL NL NL NL L NR NR NR NR NR R"),
    ("Ambulance two, at the end of the road left, then third right, then left at lights number three, then the fourth right, over.", "L NR NR R TNL TNL TL NR NR NR R"),
    ("Control, reading back: two lefts, three rights, then second left at the lights, then fourth right. Over.", "L L R R R TNL TL NR NR NR R"),
    ("Left, then seventh right, then left at the lights, then second left", "L NR NR NR NR NR NR R TL NL L"),
    ("Unit three, miss the first two lefts and the third left, take the fourth, then right at the lights, then 5th left, over.", "NL NL NL L TR NL NL NL NL L"),
    ("Taxi six, fourth left, third right, left at the second lights, right at the lights, over.", "NL NL NL L NR NR R TNL TL TR"),
    ("right, right, left, left, right at the lights, left at the lights, then fourth right", "R R L L TR TL NR NR NR R"),
    ("Go through the first three sets of lights and turn left at the fourth, then second right, then third left, then right.", "TNL TNL TNL TL NR R NL NL L R"),
    ("Base to rescue one, route: third left into Oscar-Alpha-Kilo Road, Oak Road, then second right, then fourth left, then right at the lights, over.", "NL NL L NR R NL NL NL L TR"),
    ("copy that, its the eighth right then the fifth left", "NR NR NR NR NR NR NR R NL NL NL NL L"),
    ("Don't take the first three lefts, take the fourth, then don't take the first two rights, take the third, then left at the second lights, then right, over.", "NL NL NL L NR NR R TNL TL R"),
    ("Unit nine-two, fifth left, third right, right at lights, second left, fourth right, over.", "NL NL NL NL L NR NR R TR NL L NR NR NR R"),
    ("Left at the lights, left at the lights, left at the lights, then fourth right, then third left.", "TL TL TL NR NR NR R NL NL L"),
    ("Readback: right, second left, third right, fourth left, right at lights. Over.", "R NL L NR NR R NL NL NL L TR"),
    ("Dispatch confirming unit one: right, then second left, third right, fourth left, then right at the lights, out.", "R NL L NR NR R NL NL NL L TR"),
    ("second right at the lights, third left at the lights, fourth right, then left", "TNR TR TNL TNL TL NR NR NR R L"),
    ("Take the third left. Then the third right. Then the third left again. Then left at the lights. Over.", "NL NL L NR NR R NL NL L TL"),
    ("right at the sixth lights then left at the fourth lights", "TNR TNR TNR TNR TNR TR TNL TNL TNL TL"),
    ("Fourth right, fourth left, third right, over.", "NR NR NR R NL NL NL L NR NR R"),
    ("Turn left twice, then skip three rights and take the fourth, then left at the second lights, then right twice.", "L L NR NR NR R TNL TL R R"),
    ("Go past two sets of lights, left at the third set, past two junctions, right at the third, then left at the lights, then the second right, then left.", "TNL TNL TL NR NR R TL NR R L"),
    ("MEDIC TWO, THIRD RIGHT, FOURTH LEFT, SECOND RIGHT, LEFT AT THE LIGHTS, OVER", "NR NR R NL NL NL L NR R TL"),
    ("copy, 5th right, 2nd left, 3rd right, then straight thru the lights", "NR NR NR NR R NL L NR NR R TNR"),
    ("Courier four, long route, sorry: second left, then right at the second lights, then fifth left, then right, then left, over.", "NL L TNR TR NL NL NL NL L R L"),
    ("Roger, reading back: left at the T, fourth right, third left, right at the third lights, over.", "L NR NR NR R NL NL L TNR TNR TR"),
    ("Affirm, left at the T, fourth right, third left, and right at the third set of lights, out.", "L NR NR NR R NL NL L TNR TNR TR"),
    ("Go past the first five rights and take the sixth, then the fourth left, over.", "NR NR NR NR NR R NL NL NL L"),
    ("Engine one, left at the lights, third right, left at the lights, third right, left at the lights, over.", "TL NR NR R TL NR NR R TL"),
    ("Unit seven-seven, second right, second left, left at the second lights, second right, then second left, over.", "NR R NL L TNL TL NR R NL L"),
    ("Four rights, then the third left, then right at the third lights", "R R R R NL NL L TNR TNR TR"),
    ("Taxi two-eight, third left, straight through two sets of lights, right at the third set, then fourth left, over.", "NL NL L TNR TNR TR NL NL NL L"),
    ("Right at lights number four, left at lights number three, then second right, then left.", "TNR TNR TNR TR TNL TNL TL NR R L"),
]

HANDWRITTEN_V26_NO_BEHAVIOUR: list[str] = [
    "Control, unit three-one, on scene, over.",
    "Copy, en route, ETA zero-five minutes, over.",
    "Readback correct, out.",
    "Say again your last, over.",
    "Follow signs for the general hospital, over.",
    "Stay on the motorway for eight kilometres, then pull over on the right.",
    "Follow the road round the bend, pickup is the blue house on the left.",
    "Head north on Kilo-Lima Road for two miles, destination on your right, over.",
    "Patient is on the second floor, entrance on the left side of the building, over.",
    "Be advised, road works on Echo-Lima-Mike Street, use caution, over.",
    "Unit niner, your fare is waiting outside the station, over.",
    "Negative, I do not copy, say again, over.",
    "Go past the church and the school, pickup is the house with the red door on your left.",
    "Drive two hundred metres and stop by the bus shelter on the right.",
    "Head towards the harbour, follow signs for terminal two, out.",
    "Roger, standing by at the rank, over.",
    "Copy that, parcel goes to number one-seven, leave it with the neighbour on the left.",
    "Follow the bend round to the right, then park up on the left, thanks.",
    "Proceed to four-two Bravo Street, caller is waiting outside, over.",
    "Stand by, unit six, over.",
    "Follow the coast road for about ten minutes, drop-off on the right, over.",
]
