"""Hand-written validation set v12: 312 route instructions with gold Table I encodings, and 21 that name no
junction decision (must be refused).

A **validation split**, like v3-val and the other hand-written validation sets: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 10 from the conventions of :mod:`kitti_lang.language.tokens` and the paper alone, without seeing any other hand-written set or project file, as the people a research team would recruit to talk to a car say it: English learners, older people and children, dictation to a phone. It was measured once, with the gold as written, before anything was changed for it (notes of session 10).

The writer's own notes follow.

Hand-written validation set v12 (draft).

Author: a helper session of kitti-lang, 2026-12-22.

Style: instructions as spoken by the people a research team would recruit to talk to a car:
English learners and non-native speakers (dropped articles, unusual prepositions and word
order, "after" used for "then", present tense), older people and children, people dictating
to a phone (speech-to-text slips, run-on sentences without punctuation, numbers as digits),
and people who repeat themselves. Lengths 1-15 decisions, most 1-6; plain junctions and
traffic signals mixed.

Rules written under
-------------------
* Sources: only the module docstring of ``kitti_lang/language/tokens.py`` (tokens L R NL NR
  TL TR TNL TNR and conventions 1-10) and the paper "Talk to the Vehicle" (IROS 2019),
  Tables I-III and Section III.A. No other hand-written set, encoder, parser, corpus, test
  or report of the project was read, and no encoder, model or parser was run on these
  sentences. Python was used only to check token spelling, the 1-15 length range and
  duplicate texts.
* Every gold was worked out by hand, decision by decision, under conventions 1-10 and the
  choices below. Gold = tokens separated by single spaces.
* Any sentence whose encoding a careful reader could dispute under the conventions was left
  out. A slip (speech-to-text, grammar) is kept only where a careful reader is still sure
  what was meant.
* Landmarks never count as junctions; distances and times are travel (emit nothing);
  arrival remarks emit nothing even when they name a side (convention 6).
* HANDWRITTEN_V12_NO_BEHAVIOUR holds instructions that name no junction decision at all
  (travel, arrival, filler only); the encoder must refuse them (convention 7). None of
  them is a bare "go straight" / "keep straight", which convention 5 encodes as NL.

Convention choices (where the docstring leaves room)
----------------------------------------------------
1. Counting restarts after every completed turn: an ordinal named after a turn counts
   junctions from that turn on (the paper's Table III: "take second right and then third
   left" = NR R NL NL L). Within one stretch, ordinals after skips / straight-throughs of
   the same kind count from the start (convention 3). Left out as disputable: "at the Nth
   junction / crossing" right after a turn made at a junction (is the turning junction
   number one?), "first junction ... second junction" chains, and a bare ordinal of plain
   turns right after passing signals ("go through the lights and take the second left").
2. A turn named after signals have been passed, without "at the signal / lights", is a
   plain turn: "go through two sets of lights, after that turn right" = TNR TNR R, as
   convention 2's "turn left after the lights" = TNL L. "Take the Nth left after the
   lights" counts from the lights: TNL, then (N-1) x NL, then L. Only "at the (next / Nth)
   signal / light(s)" gives TL / TR. "Drive until the stop light and then right" is TR
   (convention 2: "keep going till you see the signal and turn left" = TL).
3. "after", "and after", "after that", "after this" joining two clauses means "then"
   (spoken order kept). "after the lights / the signal / <landmark>" keeps its place
   sense. Sentences where "after" could be read as reversing the order were left out.
4. A restatement flagged by "I repeat", "I said", "I mean", "like I said", "yes", "that
   is", "so", "did you hear me?" adds nothing. "again" attached to a turn ("right again",
   "left again") is a further turn (convention 9). Unflagged doublings ("left, left") were
   left out.
5. Speech-to-text slips read as: write / rite = right, lift = left, than = then, too / to =
   two, for = four, threw = through, passed = past, strait = straight, fist = first,
   nest = next, their = there; "light" (singular) = the lights / the signal.
6. Junction words: junction, crossing, crossroad(s), intersection, corner, street / road /
   turning on a side. Signal words: signal(s), traffic light(s), traffic signal(s),
   light(s), set of lights, red light, stop light.
7. "go through / over / past / across / cross / drive N junctions (or signals)", "don't turn,
   go straight", "no turning" = N straight-throughs, side by convention 4. "Always
   straight", "go on and on", "carry on", "go go go", "until the end", "go until X" are
   travel (convention 5).
8. A turn at or by a landmark ("left at the church", "right by the old mill") is a plain turn
   (or a signal turn where the landmark is at the lights); the landmark adds no token.
9. "the one after (it)", "the right after it" = the next junction of the kind just named.
10. A list of consecutive turns in run-on dictation ("turn right turn left turn right") is a
    list of separate decisions.
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    'left', 'two lefts', 'when you reach the lights turn right',
})

HANDWRITTEN_V12: list[tuple[str, str]] = [
    # --- single plain turns -------------------------------------------------------------
    ("Take first left.", "L"),
    ("Left.", "L"),
    ("You turn to right at the junction.", "R"),
    ("At crossing go left.", "L"),
    ("Next road on right side, you take it.", "R"),
    ("Follow the road until the junction and go left there.", "L"),
    ("Go to end of road and turn right.", "R"),
    ("In the end of this street you go to left.", "L"),
    ("Take the first turning on your left.", "L"),
    ("When road is finish, turn to the right.", "R"),
    ("At the corner make right.", "R"),
    ("first right", "R"),
    ("Please you take the left at the crossroad.", "L"),
    ("Continue on this road, at junction you turn right.", "R"),
    ("Make a left on next street.", "L"),
    ("Drive until junction, there turn to the left side.", "L"),
    ("Hang a left at the crossroads.", "L"),
    ("Turn right where the road ends.", "R"),
    ("The next right one, that one you take.", "R"),
    ("Go on and on until the crossing and then to the right.", "R"),

    # --- ordinals at plain junctions -----------------------------------------------------
    ("Take 2nd left.", "NL L"),
    ("Take the third right.", "NR NR R"),
    ("You take second road on right hand.", "NR R"),
    ("Turn left in the third junction.", "NL NL L"),
    ("At 4th crossing turn right.", "NR NR NR R"),
    ("The fifth left, take it.", "NL NL NL NL L"),
    ("Turn right at junction number two.", "NR R"),
    ("Right number four please.", "NR NR NR R"),
    ("Go along the road and take the third turning to the left.", "NL NL L"),
    ("In second intersection you go left.", "NL L"),
    ("The 3rd crossroads, turn right there.", "NR NR R"),
    ("Take the sixth right.", "NR NR NR NR NR R"),
    ("turn left on the 2nd junction", "NL L"),
    ("1st left", "L"),
    ("At the fourth intersection, left.", "NL NL NL L"),
    ("Second junction, right.", "NR R"),
    ("Turn right at the seventh junction.", "NR NR NR NR NR NR R"),

    # --- traffic signals -----------------------------------------------------------------
    ("Turn left at the traffic light.", "TL"),
    ("At signal you go right.", "TR"),
    ("At the lights turn to left.", "TL"),
    ("Keep going until you see the signal and go right.", "TR"),
    ("At the second signal you turn to left.", "TNL TL"),
    ("Take the right at the third traffic lights.", "TNR TNR TR"),
    ("Turn right at 2nd light.", "TNR TR"),
    ("Second left at the signals.", "TNL TL"),
    ("When you reach the lights, turn right.", "TR"),
    ("On the fourth signal turn to right.", "TNR TNR TNR TR"),
    ("At next two signals you turn right.", "TR TR"),
    ("Third light, left.", "TNL TNL TL"),
    ("Left at the red light.", "TL"),
    ("At the 5th traffic light turn left.", "TNL TNL TNL TNL TL"),
    ("Right at signal number two.", "TNR TR"),
    ("You will see a signal, there you go left.", "TL"),
    ("Turn left at the third set of lights.", "TNL TNL TL"),
    ("Go to the signal. At the signal, right.", "TR"),
    ("Signal number three, turn to left side.", "TNL TNL TL"),

    # --- passing signals, turns after them -----------------------------------------------
    ("Turn left after the traffic light.", "TNL L"),
    ("After the signal take first right.", "TNR R"),
    ("Go straight at the light then turn right.", "TNR R"),
    ("Cross the signal and take left.", "TNL L"),
    ("Go through the lights, then at the junction turn right.", "TNR R"),
    ("Pass 2 signals and at third one go left.", "TNL TNL TL"),
    ("Go straight through the first traffic light and turn right at the second.", "TNR TR"),
    ("You cross the first signal without to turn left.", "TNL"),
    ("Straight through two sets of lights, after that turn right.", "TNR TNR R"),
    ("Don't turn right at the signal, go straight.", "TNR"),
    ("At the signal no turning, go straight, then turn left at the next junction.", "TNL L"),
    ("Pass the traffic lights and turn right at the next lights.", "TNR TR"),
    ("Go through three signals and turn left at the fourth.", "TNL TNL TNL TL"),
    ("Turn right after the second traffic light.", "TNR TNR R"),
    ("After 2 lights turn left.", "TNL TNL L"),
    ("Do not turn left at the lights.", "TNL"),
    ("Go past the lights and then first right.", "TNR R"),
    ("Take the second left after the lights.", "TNL NL L"),
    ("At the signal go straight, not right.", "TNR"),
    ("Through the light, then left at the next light.", "TNL TL"),
    ("Go straight across the signal, at the crossroad after it turn left.", "TNL L"),
    ("Straight at the first two signals and right at the third.", "TNR TNR TR"),

    # --- skipping ------------------------------------------------------------------------
    ("Skip first left, then the second left you take.", "NL L"),
    ("Don't take first right, take the next one.", "NR R"),
    ("Ignore first two lefts, take the third.", "NL NL L"),
    ("Miss the first right then take a right.", "NR R"),
    ("Pass the first three rights and turn at the fourth.", "NR NR NR R"),
    ("Skip first signal and turn left at the next signal.", "TNL TL"),
    ("Don't turn left at the first light, turn at second light.", "TNL TL"),
    ("Not the first left, the second left.", "NL L"),
    ("You should take 3rd right not the 1st or 2nd.", "NR NR R"),
    ("Skip two right turns and take next right.", "NR NR R"),
    ("Ignore the first signal, at the next signal turn right.", "TNR TR"),
    ("Skip 1st right, take 2nd.", "NR R"),
    ("Don't take the first left or the second left, take the third left.", "NL NL L"),
    ("Go past the first left and turn at the second left.", "NL L"),
    ("Skip one left.", "NL"),
    ("Don't take the next right.", "NR"),
    ("Skip the first four lefts and turn at the fifth.", "NL NL NL NL L"),
    ("Leave the first right, take the right after it.", "NR R"),
    ("Skip the first two signals and turn right at the third.", "TNR TNR TR"),
    ("Ignore the lefts at the first two signals and turn left at the third.", "TNL TNL TL"),
    ("Don't take the right at the first junction, wait for the second.", "NR R"),

    # --- straight through junctions whose side is not named ------------------------------
    ("Cross the first junction, turn right at the second.", "NR R"),
    ("Go straight on at the crossroads, then left.", "NL L"),
    ("Cross two intersections and turn right.", "NR NR R"),
    ("Go straight at two crossings and after go left.", "NL NL L"),
    ("At the next junction go straight, at the one after turn right.", "NR R"),
    ("Go straight across three junctions then turn left at the fourth.", "NL NL NL L"),
    ("Turn right, then go straight at the next junction.", "R NR"),
    ("Take a left and then go straight at the next crossroad.", "L NL"),
    ("Turn left at the signal, and after go straight at next signal.", "TL TNL"),
    ("Go straight at the next junction.", "NL"),
    ("Straight on please.", "NL"),
    ("Go through two junctions without turning and then turn right.", "NR NR R"),
    ("Go straight at the signal and straight at the next junction then right.", "TNR NR R"),
    ("At the first crossroad don't turn, go straight, at second crossroad turn left.", "NL L"),
    ("Go straight at the junction and after turn right.", "NR R"),
    ("Straight over the crossroad and take the left at the lights.", "NL TL"),
    ("Continue straight through four intersections, turn right at the fifth.", "NR NR NR NR R"),
    ("Go straight, after turn to the right.", "R"),
    ("Don't turn at the next crossing, just go straight, then left at the lights.", "NL TL"),

    # --- repetition of a decision ----------------------------------------------------------
    ("Turn left two times.", "L L"),
    ("Take right twice.", "R R"),
    ("Go left three times.", "L L L"),
    ("Turn right then right again.", "R R"),
    ("Two lefts.", "L L"),
    ("At the lights turn left, and at next lights left again.", "TL TL"),
    ("Turn left twice then right.", "L L R"),
    ("Right, left, then right twice.", "R L R R"),
    ("At the next three signals turn right.", "TR TR TR"),
    ("Take two rights and then two lefts.", "R R L L"),
    ("Four times right.", "R R R R"),
    ("Turn left, then left again, then left again.", "L L L"),
    ("First right, then right again at the lights.", "R TR"),

    # --- sequences of turns ----------------------------------------------------------------
    ("Take first left, after take first right.", "L R"),
    ("Turn right at junction, and after turn left at signal.", "R TL"),
    ("First you go left, then second right.", "L NR R"),
    ("Take second left and then third right.", "NL L NR NR R"),
    ("Left at first crossing, right at the next.", "L R"),
    ("At lights go left, after that the second right.", "TL NR R"),
    ("Take the second right at the lights then the first left.", "TNR TR L"),
    ("Turn left then take the third left.", "L NL NL L"),
    ("Go right, after that left, after that right.", "R L R"),
    ("Left, then right at the signal.", "L TR"),
    ("Take the third right and then the second left.", "NR NR R NL L"),
    ("Right at the traffic lights then left at the junction after.", "TR L"),
    ("Turn left at the lights, then go through the next lights and turn right.", "TL TNR R"),
    ("Take the first right followed by a left at the next crossroad.", "R L"),
    ("Go left at the junction and right at the light.", "L TR"),
    ("Second right, then left, then right.", "NR R L R"),
    ("At the signal turn right, and then skip the next left and take the one after.", "TR NL L"),
    ("First left and first right and first left.", "L R L"),
    ("You take left, after this you take right, after this at the light you take left.", "L R TL"),
    ("Turn right, go through the lights, then turn left.", "R TNL L"),
    ("Take the fourth right then turn left at the lights.", "NR NR NR R TL"),
    ("Left at the traffic signal and then the third right.", "TL NR NR R"),
    ("Turn left and skip the first right, take the second right.", "L NR R"),
    ("Go right at the crossing, straight at the next crossing, and left at the one after.", "R NL L"),
    ("Take the second left, then the second right.", "NL L NR R"),
    ("First go to the signal and turn left there, then take the next right.", "TL R"),
    ("Right at the junction then left at the second signal.", "R TNL TL"),
    ("Turn left at the crossroad, turn right at the signal, and turn left at the crossroad after that.", "L TR L"),
    ("The third left and after it the first right.", "NL NL L R"),
    ("Turn right at the second lights and then left at the next junction.", "TNR TR L"),
    ("Left at the lights, right at the lights, left at the lights.", "TL TR TL"),
    ("Take the 2nd right and then go straight at the next two junctions and turn left.", "NR R NL NL L"),
    ("Turn left, then ignore the next right, then take the right after.", "L NR R"),
    ("At the first signal turn right and then take the third left.", "TR NL NL L"),
    ("Take right at lights, then go straight at next lights, after that left at the junction.", "TR TNL L"),
    ("Take the right at the third signal and then the left at the first junction.", "TNR TNR TR L"),
    ("Take the next left and the right after that.", "L R"),
    ("Go right at the lights and then take the fourth left.", "TR NL NL NL L"),
    ("First right, then at the traffic light straight, then the left after the light.", "R TNL L"),
    ("Skip the first left, take the second, then right at the signal.", "NL L TR"),
    ("Turn right at the crossroad, go straight at the signal and then turn right again.", "R TNR R"),
    ("Third right, then second left, then first right.", "NR NR R NL L R"),
    ("Left, then at the lights, right.", "L TR"),
    ("Turn left and then after the signal turn right.", "L TNR R"),
    ("Take second left then go through the lights and take the first right.", "NL L TNR R"),
    ("turn left at the signal then right at the next signal then left at the next signal then right at the next signal", "TL TR TL TR"),

    # --- people who repeat themselves (flagged restatements add nothing) ------------------
    ("Take the first left. I repeat, first left.", "L"),
    ("Turn right at the signal, yes at the signal, right.", "TR"),
    ("Second right, I mean the second one, not the first.", "NR R"),
    ("Turn left at the third junction, like I said, third junction.", "NL NL L"),
    ("Left at the lights then right. I repeat: left at the lights, then right.", "TL R"),
    ("Take the second left, I said the second left.", "NL L"),
    ("Go right at the next crossroad. Yes, right at the next crossroad.", "R"),
    ("The third right. Did you hear me? The third right.", "NR NR R"),
    ("Turn left at the second light, I repeat second light, left.", "TNL TL"),
    ("First left then second right, that is, first left and then second right.", "L NR R"),
    ("Take the right at the lights. At the lights, I mean, not before.", "TR"),
    ("Turn left twice, I repeat, two times left.", "L L"),
    ("Go through the signal and turn right, through the signal I said, then right.", "TNR R"),
    ("Second left. Second. Not first.", "NL L"),

    # --- dictated to a phone (speech-to-text slips, run-on, digits) -----------------------
    ("turn write at the next junction", "R"),
    ("take the second write", "NR R"),
    ("turn left at the traffic light then turn write at the next traffic light", "TL TR"),
    ("go through the light and turn write", "TNR R"),
    ("take the fist left", "L"),
    ("skip to lefts and take the third", "NL NL L"),
    ("turn left than right", "L R"),
    ("take the 3rd write than the 1st left", "NR NR R L"),
    ("at the 2nd light turn left", "TNL TL"),
    ("go strait through the lights and turn left at the next junction", "TNL L"),
    ("turn rite at the signal", "TR"),
    ("take a write at the lights then a left at the junction", "TR L"),
    ("write at the 3rd junction", "NR NR R"),
    ("skip the 1st too rights and take the third write", "NR NR R"),
    ("go passed the first left and take the second left", "NL L"),
    ("turn left at the traffic signals then the next write then the next left", "TL R L"),
    ("take the next write and then the next write again", "R R"),
    ("at the crossroads turn write then at the light turn write", "R TR"),
    ("go threw the signal and turn left", "TNL L"),
    ("turn left at the 4th light", "TNL TNL TNL TL"),
    ("go through for signals and turn right at the 5th", "TNR TNR TNR TNR TR"),
    ("take the first left and than the first write and than left at the light", "L R TL"),
    ("turn write after the traffic light", "TNR R"),
    ("okay um take the second left um and then uh right at the lights", "NL L TR"),
    ("go straight at the next 2 junctions then turn write", "NR NR R"),
    ("turn left at the traffic light not the 1st one the 2nd one", "TNL TL"),
    ("make a write turn at the crossing and a left turn at the light", "R TL"),
    ("when you see the light turn left their", "TL"),
    ("take the second left at the lights and than right", "TNL TL R"),
    ("ignore the first write take the next", "NR R"),
    ("turn left at the second intersection and write at the third light", "NL L TNR TNR TR"),
    ("pass too junctions and turn left at the third", "NL NL L"),
    ("left at the 1st light write at the next light", "TL TR"),

    # --- children and older people ---------------------------------------------------------
    ("Go left at the big crossing then right then right again and stop at my school.", "L R R"),
    ("Now dear, take the second turning on the left, and then it's right at the lights by the post office.", "NL L TR"),
    ("Left at the traffic light where the ice cream shop is!", "TL"),
    ("Turn right, and right again, and then left, then we are at grandma's.", "R R L"),
    ("Mummy says turn left at the lights and then right.", "TL R"),
    ("Carry on down this road, take the third on the right, and mind the bus stop.", "NR NR R"),
    ("Right at the crossroads, young man, then second left, then you'll see the library on your left.", "R NL L"),
    ("Go go go until the end and then turn left!", "L"),
    ("Pass the lights, pass the next lights, and at the third lights go right.", "TNR TNR TR"),
    ("Take the right by the old mill, then the left at the traffic signal.", "R TL"),
    ("I think it is the second left, yes the second left, after the pub.", "NL L"),
    ("Now, you want to go past the first two junctions, then turn right.", "NR NR R"),
    ("The first right, dear, and then straight through the lights and left at the next junction.", "R TNL L"),
    ("Can you go left at the lights please car?", "TL"),
    ("Turn right at the lights, then left, then left again, and that's my friend's house.", "TR L L"),
    ("You'll go through two sets of lights and then take the next right.", "TNR TNR R"),
    ("Go right at the corner shop then left at the big crossroads.", "R L"),
    ("Take the first right and then the third left, then you stop at the swimming pool.", "R NL NL L"),
    ("Turn left at the second set of lights, and then it's the third house on the right.", "TNL TL"),

    # --- landmarks, distances and times, arrival remarks ----------------------------------
    ("Turn left at the church.", "L"),
    ("Pass the school, then take the second right.", "NR R"),
    ("Go past the petrol station and the bank and turn left at the lights.", "TL"),
    ("After the hospital, first right.", "R"),
    ("After 500 metres turn right.", "R"),
    ("Drive 2 km then turn left at the signal.", "TL"),
    ("In 5 minutes you see lights, there turn right.", "TR"),
    ("Go 100 m and take the second left.", "NL L"),
    ("Turn left at the junction and my house is on the right.", "L"),
    ("Take the second right, then park on the left.", "NR R"),
    ("Right at the lights and stop at the school.", "TR"),
    ("Drive 3 kilometres, take the third left, then after 200 metres your destination is on your right.", "NL NL L"),
    ("Turn right at the crossroad by the supermarket, then left at the signal near the bridge, and park on the right.", "R TL"),
    ("Go past the big mosque, at the second junction turn left.", "NL L"),
    ("Follow the road for ten minutes and at the signal turn left, destination is on the left side.", "TL"),
    ("Take the right after the gas station.", "R"),
    ("After the bridge, turn left at the third junction.", "NL NL L"),
    ("Turn left at the lights next to the park and then stop in front of the bakery.", "TL"),
    ("Drive for one kilometer, turn left, drive two more kilometers, turn right.", "L R"),
    ("Turn left by the pharmacy, then after 300 m right at the traffic light.", "L TR"),
    ("Pass the police station and at the next lights go right.", "TR"),

    # --- non-native word order and prepositions -------------------------------------------
    ("To left you turn at the first junction.", "L"),
    ("Second signal, there to the right you go.", "TNR TR"),
    ("You go until second crossing and there you make left.", "NL L"),
    ("On the traffic light you take right.", "TR"),
    ("Always straight, at the third junction to right.", "NR NR R"),
    ("Right you take at the lights, after left at next crossing.", "TR L"),
    ("By the signal make left, after that first right.", "TL R"),
    ("Go until signal, in signal you make right, and after that you make left in second street.", "TR NL L"),
    ("The lights, you go over them, and after you turn right.", "TNR R"),
    ("You not take first left, you take second left.", "NL L"),
    ("Straight you go in first signal, in second signal left.", "TNL TL"),
    ("He must turn to right in the third crossroads.", "NR NR R"),
    ("Take left in the crossroad and after, right in the signal.", "L TR"),
    ("Into the second right road you go.", "NR R"),
    ("At crossing number 2 is left, and after at signal is right.", "NL L TR"),
    ("Please you go to straight at the lights and then you go right at junction.", "TNR R"),
    ("After traffic light you take left.", "TNL L"),
    ("You drive the first and the second junction, at the third you go right.", "NR NR R"),
    ("Turn right on the third, the third crossing I mean.", "NR NR R"),
    ("Until the end you go and there left.", "L"),
    ("You make left at signal and right at the next signal and left at the next crossing.", "TL TR L"),
    ("Leave the first crossing, in the second crossing go to left.", "NL L"),

    # --- longer routes (6-15 decisions) ---------------------------------------------------
    ("Take the second left then the third right then at the lights turn left.", "NL L NR NR R TL"),
    ("First right, second left, third right, and then at the second signal turn left.", "R NL L NR NR R TNL TL"),
    ("skip two lefts take the third then go through 2 signals and turn right at the third signal after that take the first left", "NL NL L TNR TNR TR L"),
    ("turn right turn left turn right turn left turn right", "R L R L R"),
    ("Take the fourth left and then the fourth right.", "NL NL NL L NR NR NR R"),
    ("Go through 3 traffic lights, turn left at the 4th, then take the 2nd right and the 3rd left.", "TNL TNL TNL TL NR R NL NL L"),
    ("At signal turn right, at next signal turn right again, after that take the third left, after that the second right, after that the first left, and at the signal left.", "TR TR NL NL L NR R L TL"),
    ("take the fifth right then the fifth left then at the light turn right", "NR NR NR NR R NL NL NL NL L TR"),
    ("Skip the first three rights take the fourth after that skip the first two lefts take the third after that at the second traffic light turn right after that left twice", "NR NR NR R NL NL L TNR TR L L"),
    ("Take the 5th left, then the 5th right, then the 3rd left, then at the 2nd signal go right.", "NL NL NL NL L NR NR NR NR R NL NL L TNR TR"),
    ("Left, right, left, right, left, right, left, right, left, right.", "L R L R L R L R L R"),
    ("Go straight through five junctions and turn right at the sixth one, then at the lights left.", "NR NR NR NR NR R TL"),
    ("Take second right, after that third left, after that second right, after that third left.", "NR R NL NL L NR R NL NL L"),
    ("You go through 2 lights and at 3rd light you turn left then you take 2nd right then you go through 1 light and turn left at next light then you take 3rd right", "TNL TNL TL NR R TNL TL NR NR R"),
    ("Right at the first junction, left at the next, right at the next, left at the next, right at the next, left at the next.", "R L R L R L"),
    ("please take the third left and then the second right and then skip two lights and at the third light turn left and then turn right twice", "NL NL L NR R TNL TNL TL R R"),
    ("First take the sixth right, after that the sixth left.", "NR NR NR NR NR R NL NL NL NL NL L"),
    ("Turn left at the lights, go straight at the next two lights, turn right at the one after, then the second left, then the second right, then left at the lights.", "TL TNR TNR TR NL L NR R TL"),
    ("go past seven junctions and turn left at the eighth then at the signal turn right", "NL NL NL NL NL NL NL L TR"),
    ("Take the 3rd left, the 3rd right, the 3rd left, the 3rd right and the 3rd left.", "NL NL L NR NR R NL NL L NR NR R NL NL L"),
    ("At the lights go left, then at the junction right, then at the lights left, then at the junction right, then at the lights left, then at the junction right, and then you are there.", "TL R TL R TL R"),
    ("Skip four rights and take the fifth, then go through three signals and turn left at the fourth, then left twice.", "NR NR NR NR R TNL TNL TNL TL L L"),
    ("Turn right at the crossroads, take the second left, go through the lights, turn right at the next junction, take the third left, and turn right at the signal.", "R NL L TNR R NL NL L TR"),
    ("Go left at the junction, and after that right at the signal, and after that left at the junction, and after that right at the signal, and after that left at the junction.", "L TR L TR L"),
    ("take the 4th left then the 3rd right then the 2nd left then the 1st right", "NL NL NL L NR NR R NL L R"),
    ("Take the first right, then the second left, then the third right, then the fourth left, then the fifth right.", "R NL L NR NR R NL NL NL L NR NR NR NR R"),
]

HANDWRITTEN_V12_NO_BEHAVIOUR: list[str] = [
    "Drive for 2 km and you are there.",
    "Follow this road until the end.",
    "You go straight until the traffic light.",
    "Your destination is on the left side.",
    "Park on the right please.",
    "Thank you driver.",
    "Um okay so yes.",
    "Drive slowly please, my grandmother is in the car.",
    "Hello car, can you hear me?",
    "Follow the road for 5 minutes.",
    "My home is on left side after 200 metres.",
    "Continue until end of road and then stop.",
    "The school is on the right, stop there.",
    "Wait wait I don't know the way.",
    "Drive along the river for three kilometres.",
    "Stop here stop here.",
    "Go slow, there is many children.",
    "We are arriving, the building on right side.",
    "Follow this street until you see the big church.",
    "okay car let's go",
    "Just follow the road, it will take you there.",
]
