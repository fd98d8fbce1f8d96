"""Hand-written validation set v27: 391 route instructions with gold Table I encodings, and 21 that name no
junction decision (must be refused).

A **validation split**, like v3-val and the other hand-written validation sets: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 11 from the conventions of :mod:`kitti_lang.language.tokens` and the
paper alone, without seeing any other hand-written set or project file, as people make polite, indirect and hedged
requests whose route is still clear. It was measured once, with the gold as written, before anything was changed for
it: 364/391 (93.09 %) at 5101db8 (notes of session 11; that commit already held the readings made for v17-v24).

The writer's own notes follow.

Hand-written validation set v27 (draft).

Author: a helper session of kitti-lang, 2026-12-22.

Style
-----
Polite, indirect and hedged passengers: people who would rather not sound bossy and so wrap every
instruction in a request, a suggestion or a guess, while the route itself stays clear.  Typical
frames: "could you possibly ...", "would you mind ...", "if you could ... that'd be great",
"I think it's the third left, yes, the third", "maybe take the next right? yes, the next right",
"it might be easiest to ...", "you'll want to ...", "what you need to do is ...", "I'd suggest ...".
They hesitate ("erm", "um"), reassure themselves ("I'm fairly sure", "if I remember correctly"),
apologise ("sorry, it's a long one"), and type casually (lower case, missing apostrophes, a few
typos such as "rigth", "secnd", "thrid", "tunr", "trafic", "sugest", "agian", "lefy", "rihgt").

Sources used (and nothing else in the repository)
-------------------------------------------------
* the module docstring of kitti_lang/language/tokens.py (tokens L R NL NR TL TR TNL TNR and
  conventions 1-10);
* the paper shared/paper/talk-to-the-vehicle.txt (Tables I and II, Section III.A).
No encoder, parser, model, corpus, test or other hand-written set of the project was opened or
run; Python was used only to check token spelling, the 1-15 length range and duplicate texts.

Rules written under
-------------------
* Only unambiguous items; anything a careful reader could encode two ways under the conventions
  was left out.  No roundabouts, U-turns, forks, lanes, "bear left/right", exits, hypotheticals.
* Gold is worked out by hand, one junction decision at a time, under conventions 1-10.
* Landmarks (church, post office, bakery, school, petrol station ...) never count as junctions;
  distances, times, "follow the road", bends and sign-following are travel and emit nothing.
* Arrival remarks ("it's on your left", "park on the right", "the third house on the right")
  emit nothing even though they name a side.
* Counting restarts after every turn ("take second right and then third left" = NR R NL NL L).
* After a pass (skip / go through / cross) of one kind, what follows is phrased either with
  "next" / "the one after" or with an ordinal of the same kind counted from the start
  (convention 3); items that would need counting across a pass of the other kind were left out.
* Lengths 1-15 tokens; no two texts identical after lowercasing and stripping punctuation.

Convention choices (where the tokens.py docstring leaves room), applied throughout
-------------------------------------------------------------------------------------
1. Politeness and hedging are filler.  "could you (possibly)", "would you mind", "would it be
   possible to", "you'll want to", "what you need to do is", "I'd suggest", "I think / I believe /
   I reckon", "maybe / perhaps", "it might be easiest to", and courtesy conditionals ("if you
   could ... that'd be great", "if you don't mind", "if you would", "if you wouldn't mind", "if
   that's alright", "if I remember correctly") are not conditions: the request is encoded exactly
   as if it had been given as a plain command.
2. Confirmation echoes add nothing.  A restatement introduced by "yes" / "yeah" / "I'm pretty
   sure it's" / "definitely" that repeats the very decision(s) just stated ("the third left, yes,
   the third"; "the next right? yes, the next right"; "second left then second right? yes, second
   left then second right") is one decision, not two.  Repetition is signalled only by "again",
   "once more", "another", "twice", "N times", "in a row", "two more", or by listing the decision
   anew without a confirming "yes" ("the second right, the second right, the second left").
   "that sounds right" / "I think that's correct" mean "correct", not a turn.
3. Signal vocabulary: "lights", "traffic light(s)", "set(s) of lights", "signal", "traffic signal"
   give T tokens; "junction", "crossroad(s)", "intersection", "turning", "end of the road" and a
   turn with no place named give plain tokens.  "left at the end of the road" = L (convention 5).
4. A turn with no ordinal ("turn left", "a left", "the left", "take the right", "left at the
   lights", "left at the next crossroads") is N = 1: L / R / TL / TR.  "the Nth turning on the
   left" = the Nth left; "junction/right/left number N" = the Nth (convention 10).
5. An ordinal after a turn counts from that turn, including ordinal sets of lights ("then right at
   the second set of lights" after a turn = TNR TR).  "the next lights" after a turn = the first
   set after it.
6. "X after the (Nth set of) lights" = N x TN? then X, with ? the side of X (convention 2); only
   "the first / next / the" X is used after a signal pass.  "the junction after the lights" = TN? +
   the turn.  "the one after (that)" following a skip or straight-through = the next one of the
   same kind (convention 3's "next").
7. Straight-through with no side named ("go straight over the crossroads", "through the lights",
   "cross two junctions", "without turning") takes its side by convention 4 literally: nearest side
   named after it; else nearest before; else left.  A signal pass gives TN?, a junction pass N?.
8. Repetition over places repeats the whole decision: "right at the next two sets of lights" =
   TR TR; "left at the next three junctions" = L L L; "the next four rights" = R R R R.
9. "not / don't take / avoid / miss / ignore / skip / go past / pass the first K lefts" = K x NL;
   "not the first right, or the second, but the third" = NR NR R (convention 10 list); a trailing
   correction ("the second left, not the first one", "the fourth right, not the third") adds
   nothing.
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({

})

HANDWRITTEN_V27: list[tuple[str, str]] = [
    # ---- one decision -------------------------------------------------------------------------
    ("could you possibly turn left when we get to the lights", "TL"),
    ("It might be easiest to turn right at the next junction.", "R"),
    ("you'll want to take the first left", "L"),
    ("I'd suggest turning right at the lights", "TR"),
    ("it'd be great if you could hang a right at the traffic lights", "TR"),
    ("If you don't mind, left at the traffic signal.", "TL"),
    ("Sorry, could you go left at the next crossroads?", "L"),
    ("I'd probably go right at the end of the road, if you don't mind", "R"),
    ("if it's not too much trouble, the next left please", "L"),
    ("maybe take the next right? yes, the next right", "R"),
    ("if you could go straight over the next crossroads that'd be great", "NL"),
    ("Would you mind going straight through the next set of lights", "TNL"),
    ("would you mind not turning left at the lights", "TNL"),
    ("Could I ask you to take the next right, please?", "R"),
    ("you'll probably want to turn left at the next intersection", "L"),
    ("what you need to do now is take a right at the signal", "TR"),
    ("could you turn right at the crossroads for me", "R"),
    ("Would you be so kind as to turn left at the traffic lights?", "TL"),
    ("i think it's left at the lights, yes, left", "TL"),
    ("follow the road round for a bit and then, if you could, take the first right", "R"),
    ("I'd keep going until the end of the road and then turn left, I think", "L"),
    ("perhaps turn right at the next intersection? that should do it", "R"),
    ("Would you mind not taking the first right?", "NR"),
    ("It'd be easiest just to go straight across at the crossroads, I think.", "NL"),
    ("could you carry straight on through the lights, please", "TNL"),
    ("when we get to the junction could you go right", "R"),
    ("after about half a mile, you'll want to turn left", "L"),
    ("I'd suggest following the signs for the town centre and then turning right at the lights", "TR"),
    ("If you could turn left by the post office that'd be perfect.", "L"),
    ("could you turn left, please", "L"),
    ("I believe you need to go left at the lights", "TL"),
    ("you'll want to head right at the next intersection", "R"),
    ("might be easiest to turn left at the first set of lights", "TL"),
    ("If you could keep going past the school and then turn right at the lights, please.", "TR"),
    ("I think you go rigth at the lights", "TR"),
    ("you'll want to tunr left at the junction", "L"),
    ("left at the crossroads would be best, I think", "L"),
    ("in about five minutes you'll want to turn right at the lights", "TR"),
    ("follow the road round the bend and then, if you would, take the first left", "L"),
    ("follow signs for the motorway and you'll want to turn left at the crossroads", "L"),
    ("could you keep going till you see the traffic lights and turn right", "TR"),
    ("follow the road until the lights and, I'd say, go left there", "TL"),
    ("What you'll want to do is go right at the end of the road, and it's just there on the left.", "R"),
    ("would you mind turning right at the next crossroads? the hotel's on the left after that", "R"),
    ("Could you go straight ahead at the next junction, please?", "NL"),
    ("I'd go straight through at the signal, if that's alright", "TNL"),
    ("you might want to swing left at the next crossroads", "L"),
    ("maybe the next left? yeah, the next left, then we're there", "L"),
    ("would you mind turning right when you reach the junction", "R"),
    ("um, it's a right at the lights i think", "TR"),
    ("Could you possibly take the next left after the bakery?", "L"),
    ("I'd suggest you keep going for about 300 metres and then take a left", "L"),
    ("what you need to do is take the right, and then it's the third house on your left", "R"),
    ("you'll want to turn left at the next crossroads and then park on the right", "L"),
    ("it might be easiest to just turn right at the intersection", "R"),
    ("Could you drive through the next signal without turning right?", "TNR"),
    ("could you go straight past the first right, please", "NR"),
    ("Would you mind skipping the next left?", "NL"),

    # ---- ordinals, one turn ------------------------------------------------------------------
    ("would you mind taking the second right", "NR R"),
    ("I think it's the third left, yes, the third", "NL NL L"),
    ("What you need to do is take the second left.", "NL L"),
    ("Would it be possible to take the fourth left?", "NL NL NL L"),
    ("I believe it's the second turning on the right", "NR R"),
    ("i think its the 2nd left", "NL L"),
    ("maybe the third right? yeah, third right", "NR NR R"),
    ("could you kindly turn right at the third junction", "NR NR R"),
    ("you'll want to turn left at the second intersection", "NL L"),
    ("could you take the 3rd left please", "NL NL L"),
    ("It's the second right, I'm fairly sure. Yes, the second right.", "NR R"),
    ("I'd suggest taking the fourth right", "NR NR NR R"),
    ("would you mind turning left at junction number three", "NL NL L"),
    ("could you go for right number two, please", "NR R"),
    ("you'll need the fifth left, if you could", "NL NL NL NL L"),
    ("Could you possibly take the second left at the lights?", "TNL TL"),
    ("I'd go left at the third set of lights, please", "TNL TNL TL"),
    ("would you mind taking a right at the second traffic light", "TNR TR"),
    ("you'll want the third right at the lights", "TNR TNR TR"),
    ("I think you turn right at the fourth crossroads", "NR NR NR R"),
    ("could you please turn left at the second crossroad", "NL L"),
    ("it's the third turning on the left, if you wouldn't mind", "NL NL L"),
    ("you'll want to make a right at the second signal", "TNR TR"),
    ("The second lights, could you turn left there?", "TNL TL"),
    ("perhaps the fourth left? I'm pretty sure it's the fourth", "NL NL NL L"),
    ("coud you take the secnd left plz", "NL L"),
    ("would you mind taking the thrid right", "NR NR R"),
    ("Would you be able to turn right at the fourth set of lights?", "TNR TNR TNR TR"),
    ("It'd be easiest to take the second left, not the first one.", "NL L"),
    ("would you mind taking the third right, not the second", "NR NR R"),
    ("if you could take the third left at the lights that'd be great", "TNL TNL TL"),
    ("take the second right, if you would", "NR R"),
    ("it's right at the second junction, if I remember correctly", "NR R"),
    ("Would you mind going past the church and taking the second left?", "NL L"),
    ("you'll want to follow the road for about a mile and then take the second right", "NR R"),
    ("I'd suggest the fifth right, and then you'll see the car park", "NR NR NR NR R"),
    ("what you'll want is the third left... yes, definitely the third", "NL NL L"),
    ("could you turn left at the fourth intersection", "NL NL NL L"),
    ("I think it's left number four", "NL NL NL L"),
    ("Sorry to be a pain, but could you take the third turning on the right?", "NR NR R"),
    ("it might be best to take the second right and then pull in on the left", "NR R"),
    ("you'll need to turn left at the third lights", "TNL TNL TL"),
    ("I'd say right at the 3rd set of lights", "TNR TNR TR"),
    ("could you possibly go left at the fifth crossroads", "NL NL NL NL L"),
    ("would you mind taking the sixth right, I know it's a way down", "NR NR NR NR NR R"),

    # ---- skips and passes ---------------------------------------------------------------------
    ("you might want to skip the first left and take the next one", "NL L"),
    ("I'd suggest skipping the first two rights and taking the third", "NR NR R"),
    ("could you ignore the first left, and take the second one", "NL L"),
    ("It's probably easiest if you pass the first set of lights and turn right at the second.", "TNR TR"),
    ("Could you go straight across the first crossroads and turn left at the second?", "NL L"),
    ("could you not take the first right, and go for the next one instead", "NR R"),
    ("if you could miss the first two lefts and take the third, that'd be great", "NL NL L"),
    ("it's easiest if you go through two sets of lights and turn left at the third", "TNL TNL TL"),
    ("would you mind going past the first right, and the second right, and then turning at the third right", "NR NR R"),
    ("could you drive through the first signal without turning right, then take the right at the next one", "TNR TR"),
    ("you'll want to pass three junctions and then take the next right", "NR NR NR R"),
    ("I'd say go through the first and second junctions, and turn right at the third", "NR NR R"),
    ("could you skip the first right, then take the next right", "NR R"),
    ("Would you mind ignoring the first three lefts and taking the fourth?", "NL NL NL L"),
    ("don't take the first left, if you could, take the second", "NL L"),
    ("skip the next two lights, if you don't mind, and turn right at the third", "TNR TNR TR"),
    ("please could you go straight through the first two junctions and then take the next left", "NL NL L"),
    ("would you mind skipping the first right, then taking the next one after that", "NR R"),
    ("what you need to do is skip the next left and take the following one", "NL L"),
    ("you'll want to not take the first right, or the second, but the third", "NR NR R"),
    ("I'd suggest going through two junctions and then turning right", "NR NR R"),
    ("could you drive through the first set of lights without turning left, then go left at the next set", "TNL TL"),
    ("Could you go straight at the first crossroads, then take the next right please", "NR R"),
    ("could you go straight past the first left and take the second", "NL L"),
    ("I'd miss the first three rights, honestly, and take the fourth", "NR NR NR R"),
    ("might be easiest to go straight through the first three sets of lights and turn left at the fourth", "TNL TNL TNL TL"),
    ("could you go past two lefts and then take the third one", "NL NL L"),
    ("Would you mind ignoring the first set of lights and turning right at the next one?", "TNR TR"),
    ("you'll want to skip a right and take the one after", "NR R"),
    ("It might be easiest to cross three junctions and turn left at the fourth.", "NL NL NL L"),
    ("what you need to do is drive through the first two junctions without turning and then turn left at the third", "NL NL L"),
    ("Could you go straight on at the first two junctions, please, and then right at the third", "NR NR R"),
    ("could you keep straight on at two crossroads and then, erm, turn left at the next one", "NL NL L"),

    # ---- a few decisions (2-4 tokens) ---------------------------------------------------------
    ("what you'll need to do is go through the lights and then turn left", "TNL L"),
    ("could you maybe turn left after the lights?", "TNL L"),
    ("could you go straight on at the lights and then take the first right", "TNR R"),
    ("I reckon right at the lights, then straight over the next lights", "TR TNR"),
    ("I'd suggest left at the lights, and then right at the next junction", "TL R"),
    ("Would you be able to take the right at the lights, then the next left?", "TR L"),
    ("if you could go straight through the lights and then turn right at the next crossroads, that'd be great", "TNR R"),
    ("you'll want to turn left at the lights and then left again at the next lights", "TL TL"),
    ("would you mind going right at the next two traffic lights", "TR TR"),
    ("Umm, I think it's right at the junction, then left at the next one", "R L"),
    ("could you take the next two lefts please", "L L"),
    ("would you mind turning right twice?", "R R"),
    ("you'll want to turn right at the next two sets of lights", "TR TR"),
    ("would you mind taking a left, then a right", "L R"),
    ("what you want to do is turn left, and then left again", "L L"),
    ("could you cross the junction and then take a right please", "NR R"),
    ("I'd suggest left, then right, then left again", "L R L"),
    ("you'll want to turn right, and then left", "R L"),
    ("I'd suggest a left and then another left", "L L"),
    ("It might be easiest to take the next right and then the next left.", "R L"),
    ("could you go right at the lights and left at the next crossroads", "TR L"),
    ("what you need to do is turn left at the end of the road and then right at the lights", "L TR"),
    ("I think it's left, then right, then right again", "L R R"),
    ("would you mind taking the second right, then the next left", "NR R L"),
    ("if you could just take the left at the lights and then the second right", "TL NR R"),
    ("Could you possibly turn right after the second set of lights?", "TNR TNR R"),
    ("you'll probably want to turn left, then take the right at the lights", "L TR"),
    ("I'd go straight through the lights and then right", "TNR R"),
    ("the lights, could you go right there, and then take the next left", "TR L"),
    ("could you turn left twice, please", "L L"),
    ("would you mind making a right at the traffic lights, then a left at the next traffic lights", "TR TL"),
    ("sorry, could you take a right at the crossroads and then a left at the lights", "R TL"),
    ("could you go straight through the next two junctions, then take a right", "NR NR R"),
    ("its the first left after the trafic lights i think", "TNL L"),
    ("I'd suggest taking the right at the end of the road, then the left at the lights", "R TL"),
    ("what you'll want to do is take a left at the lights, then another left at the next lights", "TL TL"),
    ("could you take the next left, then the next right, then the next left", "L R L"),
    ("I'd turn right at the junction after the lights", "TNR R"),
    ("would you mind going straight on at the junction and then turning left at the lights", "NL TL"),
    ("would you mind turning right at the next junction, and then right again at the next one", "R R"),
    ("could you go straight over the first two crossroads and turn right at the third, then left at the lights", "NR NR R TL"),
    ("maybe the second left, then the second right? yes, second left then second right", "NL L NR R"),
    ("I'd go through the lights, take the next left, and then the second right", "TNL L NR R"),
    ("you might want to take the next right, then skip two lefts and take the third", "R NL NL L"),
    ("could you go straight across the next crossroads and then take a left, then the second right", "NL L NR R"),
    ("Would you mind going right at the signal, then left at the third signal?", "TR TNL TNL TL"),
    ("I'd suggest skipping the next right, taking the one after, then left at the lights and left again at the next lights", "NR R TL TL"),
    ("you'll want to go straight through the next junction, turn right at the one after, and then left at the lights", "NR R TL"),
    ("if you could skip the first left at the lights and take the second, then turn right at the crossroads", "TNL TL R"),
    ("would you mind turning right at the lights, then left at the lights, then right at the lights, and then left at the next crossroads", "TR TL TR L"),
    ("Would you mind not taking the first two lefts, taking the third, and then turning right at the lights, please?", "NL NL L TR"),
    ("maybe left at the lights and then the third right? yeah, the third right", "TL NR NR R"),
    ("what I'd suggest is turning right after the lights, then left after the next lights", "TNR R TNL L"),
    ("i'd go left at the lights then the 2nd rihgt then left at the lights agian", "TL NR R TL"),
    ("would you mind going straight through the first two sets of lights and turning right at the third, and then right again at the next junction", "TNR TNR TR R"),
    ("What you'll want to do is go straight through two sets of lights, turn right at the third, then take the next left", "TNR TNR TR L"),
    ("would you mind skipping the first left and taking the next, then skipping the first right and taking the next", "NL L NR R"),
    ("It'd be best if you took the second left, went through the lights, and took the next right", "NL L TNR R"),
    ("could you go right at the next crossroads, then through the lights, then left at the next junction", "R TNL L"),
    ("if you could take the next four rights that'd be wonderful", "R R R R"),
    ("would you mind turning left at the next three junctions and then right at the lights", "L L L TR"),
    ("What you need to do is turn left, go through two sets of lights, and turn right at the third set", "L TNR TNR TR"),
    ("maybe take the second left and then right at the second lights? yes, I think that's correct", "NL L TNR TR"),
    ("perhaps go left at the next junction and then right at the next one", "L R"),
    ("you'll want the second left, and then just park on the right", "NL L"),
    ("could you take the second right, and it's on your left after that", "NR R"),
    ("turn left at the lights if you would, and then it's the third house on the right", "TL"),
    ("I'd take the first right, then the first left, and you'll see it on the left", "R L"),
    ("would you be able to turn left at the crossroads and then left again at the lights?", "L TL"),
    ("you'll need to go left, right, right", "L R R"),
    ("it might be easiest to turn right and then right again at the lights", "R TR"),
    ("Could you go straight through the junction and straight through the next one, and then turn left", "NL NL L"),
    ("what you need to do is go right at the third junction and then left at the lights", "NR NR R TL"),
    ("I think it's the second left and then the first right. yes.", "NL L R"),
    ("could you turn right at the second junction, then left at the next", "NR R L"),
    ("would you mind taking the left at the lights, going straight through the next lights, and then taking the right after that", "TL TNR R"),
    ("you'll want to go past the first set of lights, then turn left at the next lights and right at the end of the road", "TNL TL R"),
    ("if you could turn left, then right at the second crossroads, that would be brilliant", "L NR R"),
    ("um so could you take the left after the second set of lights", "TNL TNL L"),
    ("I'd suggest turning left at the lights and then the second left", "TL NL L"),
    ("It'd be easiest if you went right at the lights, then right at the lights again", "TR TR"),
    ("Could you take three rights, please", "R R R"),
    ("you'll want to turn left three times", "L L L"),
    ("would you mind going straight over at the lights and then turning left at the end of the road", "TNL L"),
    ("I think it's the third right and then a left", "NR NR R L"),
    ("could you turn right at the next intersection and then left at the third intersection", "R NL NL L"),
    ("What you'll need is left at the first crossroads and then right at the lights after that", "L TR"),
    ("if you don't mind, take the second turning on the left and then the first on the right", "NL L R"),
    ("you'll want to skip the first right, take the second, then left at the lights", "NR R TL"),
    ("could you take the fourth left and then straight on at the next junction", "NL NL NL L NL"),
    ("I'd go right at the lights and then right again after the next lights", "TR TNR R"),
    ("would you mind passing the first two sets of lights and turning left at the next set", "TNL TNL TL"),
    ("it's left at the lights and then, I believe, the third left", "TL NL NL L"),
    ("Could you take a right at the end of the road and then straight through the lights?", "R TNR"),

    # ---- middling routes (mostly 5-9 tokens) --------------------------------------------------
    ("could you take the second right and then the third left", "NR R NL NL L"),
    ("Would you mind taking the second left, then the right at the lights, and then the third right?", "NL L TR NR NR R"),
    ("I think what you need to do is take the third left, then the second right, then left at the lights", "NL NL L NR R TL"),
    ("you'll want to go right at the lights, then the second left, then the second right", "TR NL L NR R"),
    ("It might be easiest to skip the first two lefts, take the third, and then turn right at the second set of lights.", "NL NL L TNR TR"),
    ("if you could take the fourth right and then the next left that'd be brilliant", "NR NR NR R L"),
    ("would you mind taking three lefts in a row and then the second right", "L L L NR R"),
    ("I'd suggest the third right, then the third left", "NR NR R NL NL L"),
    ("you'll need to take five rights in a row, and then the third left", "R R R R R NL NL L"),
    ("Would you mind skipping the first two lefts, taking the third, then skipping the first two rights and taking the third, then turning left at the lights?", "NL NL L NR NR R TL"),
    ("Would you mind turning left three times, then right three times, then left at the lights and right at the next lights", "L L L R R R TL TR"),
    ("it's probably simplest to go left at the lights, then right at the next lights, then the third left", "TL TR NL NL L"),
    ("Could you turn right at the end of the road, then left at the third junction, then right at the lights", "R NL NL L TR"),
    ("you'll want to turn left, then take the fourth right, then left at the second set of lights", "L NR NR NR R TNL TL"),
    ("what you need is the second right, then the next left, then the second right again, then the next left again", "NR R L NR R L"),
    ("It'd be lovely if you could take the third left, and then turn right twice.", "NL NL L R R"),
    ("could you go past the first two junctions, turn left at the third, and then right at the second set of lights", "NL NL L TNR TR"),
    ("I'd suggest going through the first set of lights, turning left at the second, then taking the third right", "TNL TL NR NR R"),
    ("i think you want the 4th left and then the 4th right", "NL NL NL L NR NR NR R"),
    ("Could you please go left at the crossroads, then right at the second set of traffic lights, then the second left", "L TNR TR NL L"),
    ("so, erm, could you take the second left, then the third right, and then left at the end of the road", "NL L NR NR R L"),
    ("it might be easiest to turn left at the second junction, right at the third junction, and left at the lights", "NL L NR NR R TL"),
    ("if you could turn left at the signal, then take the second right and then the second left, that'd be ideal", "TL NR R NL L"),
    ("would you mind taking the first left, then the first right, then the third left, then the first right", "L R NL NL L R"),
    ("could you do the third right and then, if you don't mind, the third right again", "NR NR R NR NR R"),
    ("I think you'll need to turn right at the third set of lights, then take the second left", "TNR TNR TR NL L"),
    ("would you be able to take the third left, then right at the second set of lights, then the third left again", "NL NL L TNR TR NL NL L"),
    ("you'll want to miss the first three rights, take the fourth, then turn left at the lights", "NR NR NR R TL"),
    ("It might be easiest to take two rights, then two lefts, then right at the lights.", "R R L L TR"),
    ("Could you turn left at the third junction, and then right at the third junction, please", "NL NL L NR NR R"),
    ("I reckon it's the fifth left and then the second right, yeah", "NL NL NL NL L NR R"),
    ("could you take the 2nd left then the 3rd right then the 2nd left", "NL L NR NR R NL L"),
    ("What you want is right at the lights, straight over the next lights, and then left at the next junction", "TR TNL L"),
    ("would you mind taking the second right, then going straight through two sets of lights and turning left at the third", "NR R TNL TNL TL"),
    ("I think it's right, right, then left at the lights, then the fourth right", "R R TL NR NR NR R"),
    ("could you possibly go left twice and then right three times", "L L R R R"),
    ("You'll want to take the next left, the next right, the next left, and then the third right.", "L R L NR NR R"),
    ("it'd be great if you could take the third right, turn left after the lights, and then take the second right", "NR NR R TNL L NR R"),
    ("what you need to do is go past two sets of lights, turn right at the third, then take the third left, then the second right", "TNR TNR TR NL NL L NR R"),
    ("I'd suggest turning right at the second junction, then left at the lights, then the fourth left, then right at the end of the road", "NR R TL NL NL NL L R"),
    ("if you wouldn't mind, go left at the lights, then the third right, then the third left, then straight over the next crossroads", "TL NR NR R NL NL L NL"),
    ("you'll want to go left, then left at the second set of lights, then right, then right at the second set of lights", "L TNL TL R TNR TR"),
    ("It's the fourth right, then the lights, turn left there, then the second right, I think", "NR NR NR R TL NR R"),
    ("could you take the first left after the lights, and then the third right", "TNL L NR NR R"),
    ("I think you need the second right, the second left, and then the lights, where you'll turn right", "NR R NL L TR"),
    ("Perhaps go through the first three junctions and take a left at the fourth, then a right at the lights", "NL NL NL L TR"),
    ("you'll want to turn right at the second crossroads, then left at the second crossroads, then right at the second crossroads", "NR R NL L NR R"),
    ("What you need to do is left at the end of the road, right at the lights, left at the next lights, then the fifth right", "L TR TL NR NR NR NR R"),
    ("Could you kindly take the third left, then the right after the lights", "NL NL L TNR R"),
    ("It might be simplest to take the second left, the second right and the second left", "NL L NR R NL L"),
    ("could you do two lefts, then the third right, then two more lefts", "L L NR NR R L L"),
    ("I'd suggest going straight over three crossroads and turning left at the fourth, then right twice", "NL NL NL L R R"),
    ("You'll want the fourth left at the lights and then the next right", "TNL TNL TNL TL R"),
    ("could you take the third right, then the fourth left, yes, the fourth, and then right at the lights", "NR NR R NL NL NL L TR"),
    ("If you'd be so kind, turn left at the third crossroads, then take the next right, then the next left, then the next right", "NL NL L R L R"),
    ("would you mind taking the fifth right, then the fourth left", "NR NR NR NR R NL NL NL L"),
    ("could you ignore the first two sets of lights and turn left at the third, then take the fifth right", "TNL TNL TL NR NR NR NR R"),
    ("I think the easiest way is the second right, then right at the lights, then the second left, then left at the lights", "NR R TR NL L TL"),
    ("you'll need to go left at the next junction, then right at the next one, and then the third left", "L R NL NL L"),
    ("could you turn right at the crossroads, right at the lights, and right at the third junction", "R TR NR NR R"),
    ("I'd suggest skipping the first three lefts and taking the fourth, then skipping the first three rights and taking the fourth", "NL NL NL L NR NR NR R"),
    ("you'll want to cross two junctions and turn left at the third, then cross two more and turn right at the third", "NL NL L NR NR R"),
    ("I think you take the third left, then right at the lights, then the third left, then right at the lights, and that's it", "NL NL L TR NL NL L TR"),
    ("so if you wouldn't mind taking the second right, then the fifth left", "NR R NL NL NL NL L"),
    ("would it be easiest to take the third right and then the third right again? yes, I think so", "NR NR R NR NR R"),
    ("Could you pass the first right, take the second, then the next left, then pass two lights and turn right at the third", "NR R L TNR TNR TR"),
    ("you'll want to turn left at the second lights, then right at the second junction, and then it's on the left", "TNL TL NR R"),
    ("What I'd do is take the second left, then the fourth right, then left at the end of the road", "NL L NR NR NR R L"),
    ("could you go straight over two crossroads, turn left at the third, and then turn right after the lights", "NL NL L TNR R"),
    ("maybe the third left, then the second right, then left at the lights? that sounds right", "NL NL L NR R TL"),
    ("I'd suggest turning left at the lights, then the fifth right, then the next left", "TL NR NR NR NR R L"),
    ("would you mind going right at the third crossroads and left at the fourth", "NR NR R NL NL NL L"),
    ("it might be easiest to go through three sets of lights, turn right at the fourth, and then take the second left", "TNR TNR TNR TR NL L"),
    ("you'll want to take two lefts, then three rights", "L L R R R"),
    ("could I ask you to turn right at the second set of lights and then left at the third junction", "TNR TR NL NL L"),
    ("If you could take the third right, then the second left, then the second right, that'd be perfect.", "NR NR R NL L NR R"),
    ("Would you mind skipping the next two rights, taking the third, and then going left at the lights and left again at the end of the road", "NR NR R TL L"),
    ("what you'll need to do is take the left at the lights, then the right at the lights, then the fourth left", "TL TR NL NL NL L"),
    ("i think its the 3rd rigth, then the 2nd lefy, then the lights and right there", "NR NR R NL L TR"),
    ("You'll want to go straight at the first junction and left at the second, then straight at the next junction and right at the one after", "NL L NR R"),
    ("would you mind taking the second left, the third right, and then right again at the lights", "NL L NR NR R TR"),
    ("could you go right at the fourth junction, then left twice", "NR NR NR R L L"),
    ("I'd suggest the next right, then left at the third set of lights, then the third right", "R TNL TNL TL NR NR R"),
    ("It'd be simplest if you went through the lights, took the next right, then the second left and the second right", "TNR R NL L NR R"),
    ("what you need to do is go past the first three lefts and turn at the fourth left, then take the second right", "NL NL NL L NR R"),
    ("Could you possibly turn left at the lights, right at the lights, left at the lights and right at the lights?", "TL TR TL TR"),
    ("you'll want to take the third left at the lights, then the third right", "TNL TNL TL NR NR R"),
    ("could you go right, then the fourth left, then right at the lights, then the next right", "R NL NL NL L TR R"),
    ("I think you'll need to take the fourth right, not the third, and then the third left", "NR NR NR R NL NL L"),
    ("would you mind going straight through the lights, turning left at the next crossroads, then going straight over two junctions and turning right at the third", "TNL L NR NR R"),
    ("it might be easiest if you took the right at the end of the road, the second left, the second right and then the left at the lights", "R NL L NR R TL"),
    ("could you please take the 4th rigth and then the 3rd left, and park on the left", "NR NR NR R NL NL L"),
    ("You'll want to turn right at the next three sets of lights, then take the second left", "TR TR TR NL L"),
    ("i'd suggest left at the lights, then left at the next lights, then the third right, then the next left", "TL TL NR NR R L"),
    ("What you need to do is skip two lefts, take the third, skip two rights, take the third, and then turn left at the lights", "NL NL L NR NR R TL"),

    # ---- long routes (10-15 tokens) ----------------------------------------------------------
    ("could you take the second left, then the third right, then the second left, then the fourth right, please", "NL L NR NR R NL L NR NR NR R"),
    ("Would you mind taking the third right, then the third left, then the right at the second set of lights, then the second left?", "NR NR R NL NL L TNR TR NL L"),
    ("I think what you need is the fourth left, then the third right, then left at the third set of lights", "NL NL NL L NR NR R TNL TNL TL"),
    ("you'll want to skip the first two rights and take the third, then go left at the lights, then take the fourth right, and then the second left", "NR NR R TL NR NR NR R NL L"),
    ("it might be easiest to go through three sets of lights and turn left at the fourth, then take the third right, and then the third left", "TNL TNL TNL TL NR NR R NL NL L"),
    ("What you need to do is: second right, second left, second right, second left, and then the second right once more.", "NR R NL L NR R NL L NR R"),
    ("could you possibly turn left at the lights, then take the fifth right, then the third left, then right at the second set of lights", "TL NR NR NR NR R NL NL L TNR TR"),
    ("I'd suggest the third left, then the right at the third set of lights, then the fourth left, and then right at the end of the road", "NL NL L TNR TNR TR NL NL NL L R"),
    ("would you mind going straight over the first three crossroads, turning right at the fourth, then taking the third left and the second right, and finally right at the lights?", "NR NR NR R NL NL L NR R TR"),
    ("ok so if you could take the second left, then the second right, then the third left, then the third right, that'd be great", "NL L NR R NL NL L NR NR R"),
    ("You'll want to go left at the second set of lights, right at the third set of lights, then take the fourth left and then the next right", "TNL TL TNR TNR TR NL NL NL L R"),
    ("what I'd do is skip the first three lefts, take the fourth, then take the third right, then turn left at the third crossroads", "NL NL NL L NR NR R NL NL L"),
    ("could you turn right at the lights, then left at the lights, then take the fifth left, and then the fourth right?", "TR TL NL NL NL NL L NR NR NR R"),
    ("Would you be able to take the third left, the third right, the third left again, and then the fourth right", "NL NL L NR NR R NL NL L NR NR NR R"),
    ("I think you need to go through two sets of lights and turn right at the third, take the second left, pass two junctions and turn left at the third, then right at the lights, and finally the second right", "TNR TNR TR NL L NL NL L TR NR R"),
    ("maybe take the fourth right, then the fourth left, then the fourth right again? yes, I'm fairly sure that's it", "NR NR NR R NL NL NL L NR NR NR R"),
    ("If you wouldn't mind: left at the lights, then the second right, then the third left, then right at the second lights, then the next left and the next right", "TL NR R NL NL L TNR TR L R"),
    ("It'd be easiest to take the second left, turn right at the third set of lights, take the fourth left and then turn right twice", "NL L TNR TNR TR NL NL NL L R R"),
    ("what you need to do is turn left, then the third right, then the fifth left, and then right at the fourth set of lights", "L NR NR R NL NL NL NL L TNR TNR TNR TR"),
    ("could I ask you to take the second right, then the third right, then the second left, then the third left, and then right at the lights", "NR R NR NR R NL L NL NL L TR"),
    ("i'd sugest the 3rd left then the 2nd rigth then the 4th left and then the 2nd right", "NL NL L NR R NL NL NL L NR R"),
    ("could you go left at the next three sets of lights, then take the fourth right, then the third left", "TL TL TL NR NR NR R NL NL L"),
    ("I'd go straight through the first two sets of lights and turn right at the third, then take the second right, then turn left at the fourth junction, and then the third right", "TNR TNR TR NR R NL NL NL L NR NR R"),
    ("you'll want to take the right at the lights, then the right at the next lights, then the fifth left, then the fifth right", "TR TR NL NL NL NL L NR NR NR NR R"),
    ("it might be best to take the fourth left, then the second right, then the fourth left, then the second right", "NL NL NL L NR R NL NL NL L NR R"),
    ("So what you need to do is, erm, the third right, then left at the second set of lights, then the third right, then left at the second set of lights again", "NR NR R TNL TL NR NR R TNL TL"),
    ("could you possibly take the second left, then turn right at the third junction, then left at the third junction, then right at the second set of lights, and then the second left", "NL L NR NR R NL NL L TNR TR NL L"),
    ("would you mind doing left, right, left, right, left, right, left, right, left, right? sorry, I know it's a lot of turns", "L R L R L R L R L R"),
    ("I think it's the fifth right, then the fifth left, then the third right. Yes, that's it.", "NR NR NR NR R NL NL NL NL L NR NR R"),
    ("you'll probably want to turn right at the lights, take the second left, take the second right, turn left at the lights, take the third right, and then turn left at the end of the road", "TR NL L NR R TL NR NR R L"),
    ("If you could take the third left, then right at the third set of lights, then left at the third set of lights, then the third right, that would be amazing", "NL NL L TNR TNR TR TNL TNL TL NR NR R"),
    ("what you'll need to do is go past the first three rights, turn at the fourth right, then take the fourth left, then right at the lights, then the next left", "NR NR NR R NL NL NL L TR L"),
    ("could you go through four sets of lights and turn left at the fifth, then take the fourth right, then left at the end of the road", "TNL TNL TNL TNL TL NR NR NR R L"),
    ("I'd suggest taking the second right, then the second right again, then the second right once more, then the third left, and then the third left again", "NR R NR R NR R NL NL L NL NL L"),
    ("would it be ok to take the third left, then the fourth right, then the fifth left, then right at the lights, then right at the lights again", "NL NL L NR NR NR R NL NL NL NL L TR TR"),
    ("you'll want the fifth left, then the fifth right, and then the fifth left again, sorry it's a long one", "NL NL NL NL L NR NR NR NR R NL NL NL NL L"),
    ("it's easiest if you go through the first two junctions and turn left at the third, then go straight over the next two crossroads and turn right at the third, then left at the lights, then the third right", "NL NL L NR NR R TL NR NR R"),
    ("Could you take the next left, and then the second right, then the third left, then the fourth right, then the lights, turn left there", "L NR R NL NL L NR NR NR R TL"),
    ("I'd suggest you take the second left at the lights, then the third right, then the second left at the lights again, then the third right again", "TNL TL NR NR R TNL TL NR NR R"),
    ("i think what you need to do is turn right at the 4th junction, then left at the 4th junction, then right at the 3rd", "NR NR NR R NL NL NL L NR NR R"),
    ("could you possibly go straight at the next two lights and turn left at the third, then take the third right, then the fourth left, and then turn right after the lights", "TNL TNL TL NR NR R NL NL NL L TNR R"),
    ("you'll want to take the second right, third left, fourth right, and then the next left, then right at the lights", "NR R NL NL L NR NR NR R L TR"),
    ("What you need to do, if you don't mind, is take the fourth right, then left at the second lights, then the fourth right again, then left at the second lights again", "NR NR NR R TNL TL NR NR NR R TNL TL"),
    ("Would you mind going right twice, left twice, then the third right, then the third left, then right at the lights", "R R L L NR NR R NL NL L TR"),
    ("could you do me a favour and take the sixth left, then the fifth right", "NL NL NL NL NL L NR NR NR NR R"),
    ("It might be easiest to skip three rights and take the fourth, then skip three lefts and take the fourth, then turn right at the second set of lights", "NR NR NR R NL NL NL L TNR TR"),
    ("you'll need to go left at the end of the road, then the fourth right, then left at the third set of lights, then the fourth right again", "L NR NR NR R TNL TNL TL NR NR NR R"),
    ("if you could turn right at the third intersection, left at the third intersection, right at the third intersection and left at the lights that'd be lovely", "NR NR R NL NL L NR NR R TL"),
    ("I believe it's the second left, then the second right, then the third left, then the third right, then left at the lights, then right at the lights, yes", "NL L NR R NL NL L NR NR R TL TR"),
    ("what you'll want to do is go past the first and second junctions and turn right at the third, then the fourth left, then the fourth right, then left at the lights", "NR NR R NL NL NL L NR NR NR R TL"),
    ("Could you turn left at the lights, then straight on through the next two sets of lights and right at the third, then the second left, then the third right, then the next left", "TL TNR TNR TR NL L NR NR R L"),
    ("would you mind taking the fourth left, going right at the lights, then the fourth left again, then right at the lights again, and then the next left", "NL NL NL L TR NL NL NL L TR L"),
    ("maybe the third right first? yes, the third right, then the second left, then the fifth right, then left at the end of the road", "NR NR R NL L NR NR NR NR R L"),
    ("I'd suggest three lefts, then three rights, then the second left and the second right", "L L L R R R NL L NR R"),
    ("you'll want to go straight over the first four crossroads and turn left at the fifth, then right at the fourth set of lights, then the third left", "NL NL NL NL L TNR TNR TNR TR NL NL L"),
    ("so it's, um, right at the lights, then the third left, then the third right, then the third left, then right at the lights, then left at the lights", "TR NL NL L NR NR R NL NL L TR TL"),
    ("could you kindly take the second left, then the third right, then the fourth left, then the fifth right", "NL L NR NR R NL NL NL L NR NR NR NR R"),
    ("it'd be great if you could do the second right, the second right, the second left and the second left, then left at the lights", "NR R NR R NL L NL L TL"),
    ("I think it's the fourth left, then the right at the lights, then the fourth right", "NL NL NL L TR NR NR NR R"),
    ("could you go right at the lights, then the fifth left, then the third right?", "TR NL NL NL NL L NR NR R"),
    ("it'd be best to do the second left, the second right, then right at the lights, then the fourth left", "NL L NR R TR NL NL NL L"),
    ("if you could take the fourth left, then the fourth right, then the fifth left, that'd be grand", "NL NL NL L NR NR NR R NL NL NL NL L"),
    ("what you'll need to do is take the fifth right, then the fifth left, then the fourth right", "NR NR NR NR R NL NL NL NL L NR NR NR R"),
    ("would you mind taking the third left, the third right, the third left, the third right, and then the third left again", "NL NL L NR NR R NL NL L NR NR R NL NL L"),
    ("Could you turn right at the fifth set of lights, then left at the fifth set of lights, then take the fifth right? I know, it's miles", "TNR TNR TNR TNR TR TNL TNL TNL TNL TL NR NR NR NR R"),
    ("you'll want to go through three sets of lights and turn left at the fourth, then the fourth right, then the fifth left", "TNL TNL TNL TL NR NR NR R NL NL NL NL L"),
]

HANDWRITTEN_V27_NO_BEHAVIOUR: list[str] = [
    "could you just follow this road for a bit, please?",
    "would you mind following the road for about two miles, thanks",
    "it's on the left, I think, just past the bakery",
    "If you could pull over on the right somewhere here, that'd be great.",
    "you'll want to park on the left, by the blue door",
    "I think we're nearly there, it should be on your right",
    "follow the signs for the station, if you don't mind",
    "would you mind slowing down a little, please",
    "maybe just stop here? yes, here's fine",
    "thanks so much, you've been really helpful",
    "what you need to do is follow the road round the bend and you'll see it",
    "it might be easiest to follow the road for another ten minutes or so",
    "could you drop me off just after the church, on the left",
    "I'd suggest following the river road for a couple of kilometres, and then it's the big building on the right",
    "sorry, I'm not sure, could you just follow the road until we see the hospital",
    "please could you stop outside the red house on the right",
    "you'll want to keep following the road past the supermarket, and the hotel is on the left",
    "erm, it's somewhere around here, I think, on the left-hand side",
    "if you could pull in by the petrol station, that would be lovely",
    "would you mind following the coast road for a while, thanks",
    "your destination is just ahead on the right, if I'm not mistaken",
]
