"""Hand-written validation set v23: 351 route instructions with gold Table I encodings, and 21 that name no
junction decision (must be refused).

A **validation split**, like v3-val and the other hand-written validation sets: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 11 from the conventions of :mod:`kitti_lang.language.tokens` and the
paper alone, without seeing any other hand-written set or project file, as back-seat passengers give directions in
real time as the car goes, pointing at this junction and these lights. It was measured once, with the gold as
written, before anything was changed for it: 234/351 (66.67 %) at f72419e (notes of session 11; that commit already
held the readings made for v17-v20).

The writer's own notes follow.

Hand-written validation set v23 (draft).

Author: a helper session of kitti-lang, 2026-12-22

Style
-----
Back-seat passengers giving directions in real time while the car moves, one bit at a
time: "okay keep going... keep going... not this one... the next one, left here", "go
through these lights", "right at the next lights, yeah, these ones", "and straight over
this one".  They point with "here", "this one", "these (lights)", confirm ("yep, this
one"), correct themselves before a turn is made ("left here - no, sorry, not this one,
the next one"), chat about landmarks, and finish with an arrival remark.  Each item is the
whole utterance of one drive, written as one string; the gold is the sequence of junction
decisions it describes.  Typos, shouting capitals, missing apostrophes and ellipses are
kept where a reader still understands them.

Sources used
------------
Only the module docstring of kitti_lang/language/tokens.py (tokens L R NL NR TL TR TNL
TNR and conventions 1-10) and the paper "Talk to the Vehicle" (shared/paper/
talk-to-the-vehicle.txt: Tables I and II, Section III.A).  No other file of the project
was opened and no encoder, parser or model of the project was run on these sentences;
Python was used only to check token spelling, the 1-15 length range and duplicate texts.
Every gold was worked out by hand, one junction decision at a time.

Rules written under
-------------------
* Only items whose encoding is determined under conventions 1-10 plus the choices below.
* No roundabouts, U-turns, forks, lanes, "bear left/right", exits or hypotheticals.
* Landmarks never count as junctions; distances, times, "follow the road", bends and
  sign-following are travel.  Arrival remarks emit nothing even when they name a side.
* Counting restarts after every turn ("take second right and then third left" = NR R NL
  NL L).  After a pass of one kind, what follows is phrased with "next" or with an ordinal
  of the same kind counted from the start (convention 3).  No item counts an ordinal
  across a pass of the other kind.
* No two texts are identical after lowercasing and stripping punctuation.
* 1 to 15 tokens per gold.

Convention choices (where the tokens.py docstring leaves room), applied throughout
---------------------------------------------------------------------------------
C1  Deixis.  "here", "this", "this one", "this junction / corner / crossroads" denote the
    next ordinary junction the car reaches after the decision before it; "these lights",
    "these (ones)" / "this set" whose antecedent is lights, "this signal", "the lights
    here" denote the next set of traffic lights.  A turn at such a referent is L / R, or
    TL / TR when the referent is lights.
C2  Kind.  A decision is a signal token (T..) only when its junction is called lights,
    traffic lights, signal, set (of lights), or "these / ones" with lights as antecedent.
    Junction, crossroads, corner, T-junction, "the end (of the road)", "one", "here" are
    ordinary junctions (L R NL NR).
C3  Passes.  "not this one", "not here", "don't turn here", "straight over this one",
    "straight across here", "through these lights", "skip these lights", "not these
    lights" are each one pass (N? / TN?), whose side follows convention 4: the nearest side
    named after it by a turn or skip, else the nearest named before it, else left.  Sides
    named in arrival remarks ("that's us on the left") are never used.  Successive
    deictic passes marked "either", "too", "nor this one", "and this one", "the next
    (ones)" are successive junctions.
C4  Confirmations.  A confirmation of the decision just named ("yeah, these ones", "yep,
    this one", "yes, here", "that's it", "the next one, left here") refers to the same
    junction and adds nothing.  A further decision of the same side is always marked by
    "again", "another", "then", "too", "twice" or a new junction reference.
C5  Corrections.  A turn cancelled before it is made ("left here - no, sorry, not this
    one, the next one"; "right at the lights... no, not these, the next ones") is not
    emitted: the junction it named becomes a pass and the replacement is emitted
    (NL L; TNR TR).  Only junctions are corrected, never the side.
C6  Counting after deictic passes.  An ordinal after passes of the same kind counts from
    the start ("not this left, not this one either, the third one" = NL NL L); "the next
    one" counts from the passed ones ("not this right, the next one" = NR R).
C7  After a pass of lights, an ordinary turn is phrased only with "next", "first", "once
    you're past them" or "after them" (N = 1).  "Left after them" / "left once you're
    through" refers to the lights just passed and does not pass them again:
    "straight through these lights, left after them" = TNL L.
C8  "the lights", "the next lights", "the signal" = the first set of lights after the
    decision before; "the ones after (that)" after lights = the next set.  "at the end
    (of the road)", "at the T-junction", "at the junction", "at the next one" = the first
    junction ahead.
C9  Travel, emitting nothing: "keep going", "carry on", "keep on", "go on", "then
    straight" / "go straight on" followed by a turn, "slow down", "follow the road",
    "till the end of the road", "past <landmark>", "over the bridge", "round the bend",
    distances and times.  "left after the pub", "right by the church" = L / R.
C10 Arrival and filler ("that's us", "we're there", "stop here", "pull in on the right",
    "it's on the left", "done", "ok", "sorry", "thanks") emit nothing.
C11 Wording avoided because it is ambiguous: bare "right here" (= "exactly here"),
    "right" as a discourse word, "right after" (= "immediately after"), "over here", a
    repeated side word used as emphasis, and an ordinal narrated again by deixis
    ("it's the second left: not this one, this one").
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({

})

HANDWRITTEN_V23: list[tuple[str, str]] = [
    # ------------------------------------------------------------------ one decision
    ("left here", "L"),
    ("ok turn right here", "R"),
    ("this one, go left", "L"),
    ("yep this one, hang a right", "R"),
    ("left at these lights", "TL"),
    ("right at the next lights, yeah, these ones", "TR"),
    ("straight over this one", "NL"),
    ("go through these lights", "TNL"),
    ("keep going... keep going... and left here", "L"),
    ("carry on down here past the chip shop and it's this left", "L"),
    ("OK LEFT HERE", "L"),
    ("take this right, the one by the postbox", "R"),
    ("next left, this one coming up", "L"),
    ("hang on... yes, here, turn left", "L"),
    ("rigth at the lights", "TR"),
    ("swing left at these lights please", "TL"),
    ("follow the road round the bend and then right at the lights", "TR"),
    ("keep going till you see the lights, then go left", "TL"),
    ("up the hill, over the bridge, and turn left here", "L"),
    ("left here mate, just after the bus stop", "L"),
    ("straight across here", "NL"),
    ("keep straight at these lights", "TNL"),
    ("lights are green, just go straight through them", "TNL"),
    ("ok yeah, this left", "L"),
    ("right at the signal, this one", "TR"),
    ("you want the next right... yeah, here", "R"),
    ("next left, yep, that's it", "L"),
    ("go left at this crossroads", "L"),
    ("turn right at this junction, yeah this one", "R"),
    ("straight over the crossroads here and then we're there, it's on the right", "NL"),
    ("left at the traffic lights coming up", "TL"),
    ("um take a right at this corner", "R"),
    ("left here, by the church", "L"),
    ("turn left here and we're there, it's on the left", "L"),
    ("these lights, go left", "TL"),
    ("the lights up ahead, turn right there", "TR"),
    ("slow down... slow down... this one, left", "L"),
    ("ok its this right coming up, indicate now", "R"),
    ("Right turn here.", "R"),
    ("just go straight over at this junction", "NL"),
    ("when you get to the lights, left", "TL"),
    ("keep on along here for a bit... and a right at the lights", "TR"),
    ("left at this signal", "TL"),
    ("through the lights here, yep straight on", "TNL"),
    ("past the petrol station and then it's the first left", "L"),
    ("go rihgt at this one", "R"),
    ("follow this road until the end and turn left", "L"),
    ("at the T-junction go left, then it's just up there on the right", "L"),
    ("straight thru these lights pls", "TNL"),
    ("LEFT AT THESE LIGHTS MATE", "TL"),
    ("lfet here sorry", "L"),
    # ------------------------------------------------------------------ two decisions
    ("not this one... the next one, left here", "NL L"),
    ("keep going, not this right, the next one", "NR R"),
    ("skip this left, it's the one after", "NL L"),
    ("nope not here. next right", "NR R"),
    ("go through these lights and right at the next ones", "TNR TR"),
    ("straight through these lights, then left", "TNL L"),
    ("left here, then right", "L R"),
    ("turn right here... and right again at the next one", "R R"),
    ("left at these lights and then left again at the next junction", "TL L"),
    ("right at the lights, then first left", "TR L"),
    ("straight over this one, then left at the lights", "NL TL"),
    ("not these lights... these ones, go right", "TNR TR"),
    ("left here- no wait sorry, not this one, the next one", "NL L"),
    ("turn right once you're past the lights, not at them", "TNR R"),
    ("ignore this right, take the second", "NR R"),
    ("you're taking two lefts, this one and then the next one", "L L"),
    ("left twice, starting with this one", "L L"),
    ("keep going past the garage... not this one... yeah go left at this one", "NL L"),
    ("turn left here then the very next right", "L R"),
    ("straight through these lights and take a right at the next set", "TNR TR"),
    ("over the crossroads here and then left after the pub", "NL L"),
    ("right at this one, then left at the lights", "R TL"),
    ("left at the lights here, then right at the next lights", "TL TR"),
    ("go left after these lights", "TNL L"),
    ("right at the lights, and then it's the next right", "TR R"),
    ("keep going.. keep going.. dont turn here.. ok go right at this one", "NR R"),
    ("left here, and left again at the lights", "L TL"),
    ("this right, then straight through the lights, and that's us on the left", "R TNR"),
    ("left here please, and then the next left", "L L"),
    ("not this left, there's another one in a sec, take that", "NL L"),
    ("straight on at these lights and then hang a left", "TNL L"),
    ("take the next right... wait, not this one, the one after", "NR R"),
    ("turn left at the lights then right at the end of the road", "TL R"),
    ("first right then first left", "R L"),
    ("go right at these lights, yep, these, then left at the next lights", "TR TL"),
    ("straight over this crossroads and over the next one", "NL NL"),
    ("through these lights and through the next lights too", "TNL TNL"),
    ("nah not these lights, go left at the next ones", "TNL TL"),
    ("a right here, and another right after that", "R R"),
    ("left at this junction and right at the lights", "L TR"),
    ("just go straight over this one, we want the left after", "NL L"),
    ("ok not this junction but the next one, turn right", "NR R"),
    ("skip the first set of lights and go right at the second", "TNR TR"),
    ("right at the lights, then left here", "TR L"),
    ("go past the school, left at the lights, then a right by the park", "TL R"),
    ("straight through the lights here, and go right at the next junction", "TNR R"),
    ("left at this corner and left again at the next corner", "L L"),
    ("dont go left here, its the second left", "NL L"),
    ("uh, not these lights, sorry, the next ones, and turn left", "TNL TL"),
    ("turn right, and then it's left at the signal", "R TL"),
    ("ok this is it, left, and then a quick right", "L R"),
    ("right at these lights and right again at the ones after", "TR TR"),
    ("go straight at this one and the left is the one after", "NL L"),
    ("Left at the lights. Then left at the end and we're home", "TL L"),
    ("hmm... not this one... yes this one, go right", "NR R"),
    # ------------------------------------------------------------------ three or four
    ("left here, right at the lights, then left again", "L TR L"),
    ("not this one, not this one either, left at the third", "NL NL L"),
    ("go through these lights, and the next ones, and turn left at the ones after", "TNL TNL TL"),
    ("turn right here... then the second left", "R NL L"),
    ("ok straight over this one and this one too and then right", "NR NR R"),
    ("take this left, then the third right", "L NR NR R"),
    ("right at these lights, straight through the next lights, left at the ones after", "TR TNL TL"),
    ("keep going, not this right, not this one either, yeah this one", "NR NR R"),
    ("left here, then right, then left at the end", "L R L"),
    ("turn left at these lights, then right at the next lights, then right again at the end", "TL TR R"),
    ("left at this one, then not the next left but the one after", "L NL L"),
    ("straight on at these lights, straight over the next junction, then right", "TNR NR R"),
    ("you'll go left here, and then left again at the lights, and then a right", "L TL R"),
    ("ok first right, then skip two lefts and take the third", "R NL NL L"),
    ("not this left... nor this one... ok this one", "NL NL L"),
    ("two rights coming up, this one and the next, then left at the lights", "R R TL"),
    ("hang a left here, then it's straight through these lights and turn right once you're through", "L TNR R"),
    ("not these lights, not the next ones either, right at the third set", "TNR TNR TR"),
    ("go left once you're through these lights, then right once you're through the next lights", "TNL L TNR R"),
    ("left here... now right at the lights... yep, these... then next left", "L TR L"),
    ("turn right at this junction and then go through two sets of lights", "R TNR TNR"),
    ("go left here and then right at the third junction", "L NR NR R"),
    ("this left, then the next right, then left at the lights, and we're there", "L R TL"),
    ("straight across here, across the next one, then it's a left", "NL NL L"),
    ("turn right at these lights, then left twice", "TR L L"),
    ("right at the signal, left at the next signal, and right at the signal after that", "TR TL TR"),
    ("left now, then straight on at the lights, then left, then right", "L TNL L R"),
    ("ok... not this one... not this one... hmm not this one either, the fourth right", "NR NR NR R"),
    ("turn left here, then right, then right again at the lights", "L R TR"),
    ("straight over the crossroads, then first right, then left at the lights", "NR R TL"),
    ("left at the lights, then second left, then right", "TL NL L R"),
    ("through these lights, left at the next lights, then the next left", "TNL TL L"),
    ("turn right here, then through the lights and left once you're past them", "R TNL L"),
    ("take this left, then not the first right but the second", "L NR R"),
    ("turn right at the junction, left at the next junction, right at the one after", "R L R"),
    ("ok a left at these lights, yeah these ones, then straight over the next two junctions, then right", "TL NR NR R"),
    ("this right... then left... then this left too, then right at the lights", "R L L TR"),
    ("skip these lights, left at the next set, then first right", "TNL TL R"),
    ("left here. then third left", "L NL NL L"),
    ("right at the lights, then through the next lights, and then a right once you're through them", "TR TNR R"),
    ("don't turn here... nor here... ok next right", "NR NR R"),
    ("a left at this crossroads, then a right, then straight over the next crossroads", "L R NR"),
    ("left. left again. and left at the lights", "L L TL"),
    ("hang a right, then straight on through two sets of lights and left after them", "R TNL TNL L"),
    ("left here and then right at the second lights", "L TNR TR"),
    ("go right at the lights and then take the second right and then left", "TR NR R L"),
    ("straight through these lights, left at the next junction, and straight over the one after", "TNL L NL"),
    ("over this junction, right at the next, over the one after, left at the lights", "NR R NL TL"),
    ("careful, it's a left at this junction, then a right at the lights, then a left at the next lights", "L TR TL"),
    ("turn left, no sorry, not this one, the next left, and then right at the lights", "NL L TR"),
    ("left at these lights, yeah these. keep going. right at the next junction. then the second left. then stop at the shop on the right", "TL R NL L"),
    ("this left, then not these lights, the lights after, go right there, then left by the church", "L TNR TR L"),
    ("keep going... ok left at these lights... then through the next ones... then through the next ones too... right at the third set", "TL TNR TNR TR"),
    ("left at these traffic lights, right at the next lights, then left at the next lights, and right at the lights after that", "TL TR TL TR"),
    ("left here. right at the end. left at the end. right at the lights", "L R L TR"),
    ("take this right please... then go through these lights... and take the next right... then the left at the lights... and that's it", "R TNR R TL"),
    ("right at these lights and straight over the next lights and then right again at the lights after", "TR TNR TR"),
    ("left at these lights, and then two rights, then left", "TL R R L"),
    ("right at this one. then left, and left, and left again", "R L L L"),
    ("ok take a left at these lights and then the next left too and then right at the lights", "TL L TR"),
    ("go left after the church, then right at the signal, then straight over the next crossroads, and left at the next one", "L TR NL L"),
    ("go right at the signal and then go straight through the next two signals and turn left after them", "TR TNL TNL L"),
    ("go left at these traffic lights, then at the next traffic lights go straight, then right at the traffic lights after", "TL TNR TR"),
    ("straight through these lights, left at the next lights, right at the lights after, and left at the end", "TNL TL TR L"),
    ("go straight at this one, right at the next one, straight at the lights, left after them", "NR R TNL L"),
    ("left here! ok now straight on at these lights and at the next ones and then left at the lights after those", "L TNL TNL TL"),
    ("turn right at these lights, yeah, now. then the next left. then the left after that. then straight through this junction, then right", "TR L L NR R"),
    ("not this left.. not this left either.. this one!! then right at the lights", "NL NL L TR"),
    ("go on, go on... this corner, left. then right at the lights", "L TR"),
    ("Ok so it's left at these lights, then the next right, and it's the house with the green gate on the left", "TL R"),
    # ------------------------------------------------------------------ five to nine
    ("left here, then right at the lights, then straight over this one, then left, then right at the end", "L TR NL L R"),
    ("ok turn right here... now not this left, not this one either... third left, yep. then through these lights and right once we're past them", "R NL NL L TNR R"),
    ("straight through these lights... and these ones too... left at the third lights, then left again at the next corner, then right", "TNL TNL TL L R"),
    ("take this right, then left at the lights, then go straight through the next lights and the ones after, and left once you're past them", "R TL TNL TNL L"),
    ("turn left at this one. ok now keep going past the park... not this right... this one, go right. then left at the lights. then through two sets of lights. and thats us on the left", "L NR R TL TNL TNL"),
    ("first left here, then second right, then third left, then right at the lights", "L NR R NL NL L TR"),
    ("ok straight over this one... and over this one... left at this one. right at the lights. then not this left... the next left. and right at the end of the road", "NL NL L TR NL L R"),
    ("right at these lights, then right again at the next lights, then left, left again, and straight over the crossroads", "TR TR L L NL"),
    ("go left, then through these lights, then right, then through the next lights, then left", "L TNR R TNL L"),
    ("uh left here. then straight over this one and this one too. right at the next. through the lights. left at the next lights", "L NR NR R TNL TL"),
    ("right at the lights... no not these, the next ones... then left, then left at the end, then a right at this one", "TNR TR L L R"),
    ("left here, no, sorry, next one. then right at the lights, left at the next lights, and first right", "NL L TR TL R"),
    ("skip these lights... skip these too... right at the third. then the second left. then stop wherever", "TNR TNR TR NL L"),
    ("ok take this left. now we go through three junctions... one... two... three... and left at the fourth", "L NL NL NL L"),
    ("turn right, then right again at the lights, then the second left, then the second right", "R TR NL L NR R"),
    ("not this one, not this one either... yeah this left. then right at the lights, then through the next lights, then left", "NL NL L TR TNL L"),
    ("ok here, left. next right. through the lights. then left once you're through. then right at the end. and first left", "L R TNL L R L"),
    ("right at this crossroads, over the next crossroads, and left at the one after. then right at the lights. then left", "R NL L TR L"),
    ("through these lights, right at the next junction, then left at the lights, then through the next lights, and right at the end", "TNR R TL TNR R"),
    ("turn left here... and right... and left again at the signal... and right at the next signal... then over this one and left", "L R TL TR NL L"),
    ("not these lights... right at the next ones. then second left. then straight over this junction. then right", "TNR TR NL L NR R"),
    ("left at this corner... now right... now left at these lights... now not this right... right at the next one", "L R TL NR R"),
    ("skip two rights and take the third, then left at the lights, then left again at the next corner", "NR NR R TL L"),
    ("keep going til the end of the road and go left, then first right, then through two sets of lights, then left", "L R TNL TNL L"),
    ("go right at these lights. then not this left, the next. then straight across this crossroads. then right, and right again", "TR NL L NR R R"),
    ("left here, and then you want the third right, then left at the lights, then right", "L NR NR R TL R"),
    ("we're going right at the lights here, then over the next two junctions, left at the third, then left again", "TR NL NL L L"),
    ("take this left. then at the lights go right. then straight on at the next lights. and left at the ones after that", "L TR TNL TL"),
    ("turn right at this junction, then through the lights, then left at the next junction, then right at the lights, then straight over this one", "R TNL L TR NR"),
    ("hang a left, then it's first right, then go through these lights, and these, and turn left at the next lights", "L R TNL TNL TL"),
    ("not here... not here either... take this right. then left at the lights. then left. then second right", "NR NR R TL L NR R"),
    ("ok left at these lights. yes. now keep going until the end of the road and turn right. then left at the next lights. then straight over this one. then right", "TL R TL NR R"),
    ("left at the lights and then straight through two junctions and then right and then left at the lights", "TL NR NR R TL"),
    ("take this right... and the next left... and not this right... the one after... then straight through these lights and left once you're through", "R L NR R TNL L"),
    ("left... yes, this one... then keep going past the shops... right at the lights... then skip the next two lefts... third left... then right", "L TR NL NL L R"),
    ("turn left at the lights, these ones, then right at the next lights, then through the lights after that, and left once you're past them, then right", "TL TR TNL L R"),
    ("go left at this one and then right at the next lights and then the second left and the second right", "L TR NL L NR R"),
    ("right at this one, then the next right, then the next right again, then left at the lights, then left", "R R R TL L"),
    ("first right, then through the lights, then first right again, then through the next lights, then left", "R TNR R TNL L"),
    ("ok, at these lights go left. then straight over this junction and the next one, then right. then left at the end", "TL NR NR R L"),
    ("not this left, not the next left, the third left, then right at the lights, then right again at the end", "NL NL L TR R"),
    ("right at the lights, then first left, second right, and left at the end", "TR L NR R L"),
    ("left at this junction. through the next lights and take the first right after them. then left at the lights. then over this one and right", "L TNR R TL NR R"),
    ("keep going, keep going... ok now, turn right. then not this left, nor the next, left at the third. then right at the lights", "R NL NL L TR"),
    ("take a left at these lights, then the next right, then a left at the following lights, then straight over the next junction and right at the one after", "TL R TL NR R"),
    ("um left, no, sorry, not this one, the next left. then right at the lights. then through these lights. then left once past them. then right", "NL L TR TNL L R"),
    ("Left at the lights. Right at the next lights. Left at the junction. Right at the junction. Left at the lights.", "TL TR L R TL"),
    ("ok, this right, then skip the next three lefts, then take the fourth left", "R NL NL NL L"),
    ("take this left... careful... and then this right... then straight over this one... and this one too... and left at the lights", "L R NL NL TL"),
    ("left at this corner, right at the next corner, left at the lights, then over the next crossroads, and right at the one after", "L R TL NR R"),
    ("go right... this one... ok now left at the lights... ok now second right... now left again", "R TL NR R L"),
    ("we'll take the next left, then the third right, and then left at the lights", "L NR NR R TL"),
    ("not this one... not this one either... right at the third. then left. then through the lights, and left at the next lights", "NR NR R L TNL TL"),
    ("skip this right. take the next. then the second left. then right at the lights", "NR R NL L TR"),
    ("over these lights, left at the next lights, through the following lights, right once you're past them, and left at the end", "TNL TL TNR R L"),
    ("turn left at the lights then take the fourth right", "TL NR NR NR R"),
    ("ok, straight over this one. and this one too. and this one. left at the next one. then right at the lights. then through the lights after that, and that's us on the right", "NL NL NL L TR TNR"),
    ("left here. then not these lights, the next lights, go right. then second left", "L TNR TR NL L"),
    ("third left, then first right, then second left", "NL NL L R NL L"),
    ("hmm... yes, this one, go left. then right at the lights. then a right at the end. then straight through the next lights. then left", "L TR R TNL L"),
    ("carry on past the hospital and take the second right, then left at the lights, then straight over the next junction and left", "NR R TL NL L"),
    ("right at the lights, yep these, then right at the next corner, then left at the lights, then not this right, the next", "TR R TL NR R"),
    ("left. then through these lights. then through the next lights. then right. then left. then right.", "L TNR TNR R L R"),
    ("right at the end, then left at the lights, then skip two rights, then right", "R TL NR NR R"),
    ("go right at these lights. then right again at the next lights. then through three junctions, and left at the fourth", "TR TR NL NL NL L"),
    ("ok so first you're going left at this junction, then through the lights, then right, then through the lights after, then right again", "L TNR R TNR R"),
    ("turn right. then straight on at this one. then straight on at this one too. then left at the lights. then first right", "R NL NL TL R"),
    ("not this right... this one. left at the lights. not this right... this one. left at the lights.", "NR R TL NR R TL"),
    ("keep going till the lights and turn right, then second left, then right at the end, then left", "TR NL L R L"),
    ("straight over this crossroads... straight over this one too... right at this one... left at the lights... right", "NR NR R TL R"),
    ("nope not these lights. nope not these either. left at these. then right. then right again", "TNL TNL TL R R"),
    ("take the left here. then right once you're through the lights. then left at the next lights. then through this junction and right", "L TNR R TL NR R"),
    ("hang a right at the lights, then a left, then through the lights, then a left at the lights after, then over the crossroads", "TR L TNL TL NL"),
    ("left at this signal, then left again at the next signal, then right at the signal after, then straight through the next signal, then left", "TL TL TR TNL L"),
    ("left here... no, sorry sorry, not this one, the next. then right at the lights. then left at these lights- no, the next lights, go left there. straight over this one. right at the end. then the second right. ok", "NL L TR TNL TL NR R NR R"),
    ("yep, turn right at these lights... and now, a left... now through this junction... and this one too... then right at the next one... then left at the lights", "TR L NR NR R TL"),
    ("ok slow down. not this left. this left. then second right. then third left. then right at the lights", "NL L NR R NL NL L TR"),
    ("go through the lights here, and the next ones, and then go right once you're past them, and then first left, and then left again", "TNR TNR R L L"),
    ("left at this one, right at this one, left at this one, and right at the lights", "L R L TR"),
    ("so it's right at the crossroads, then the next left, then you go straight on at the lights, and left after them. then right at the end", "R L TNL L R"),
    ("RIGHT AT THESE LIGHTS. LEFT AT THE NEXT LIGHTS. THEN NOT THIS LEFT... THIS ONE. THEN RIGHT", "TR TL NL L R"),
    ("uhh left here i think. yeah. then right at the lights. then through the next lights. and then the next right, yeah", "L TR TNR R"),
    ("go left at the end of the road. then not this right, nor this one, take the third right. then straight over at the lights. and left after them", "L NR NR R TNL L"),
    ("take a left at the lights, another left at the next lights, then a right, then a right at the lights", "TL TL R TR"),
    ("ok first right... now second left... now third right... and stop there", "R NL L NR NR R"),
    ("left once you're past these lights, then second right, then through the lights, and right once you're through them", "TNL L NR R TNR R"),
    ("a right at this corner- no wait, not this one, the next corner, go right. then left. then left at the lights", "NR R L TL"),
    ("keep going along here for about a mile... then left at the lights... then first right... then straight over two junctions and left at the third", "TL R NL NL L"),
    ("at the lights go right. at the next lights go right. at the next lights go left. then over this junction, and right at the next", "TR TR TL NR R"),
    ("ok now left... and then right at the signal... and then left... and then straight through this one and the next, and left at the third", "L TR L NL NL L"),
    ("rigth at the lights, then lft, then skip the next rigth and take the one after", "TR L NR R"),
    ("um so, left here, then it's a right at the lights, then we go over the next lights and turn left once we're past them, and then it's the second right", "L TR TNL L NR R"),
    ("straight over this one, then right, then straight over this one, then left, then straight over this one, then right", "NR R NL L NR R"),
    ("left at the lights, right at the next junction, straight through the next lights, right at the lights after those, and left at the end", "TL R TNR TR L"),
    ("turn right here, yep. not this left. nor this one. left at this one. then right at the lights. and right again at the next lights", "R NL NL L TR TR"),
    ("right at the lights, then the first left after the school, then the second right, then left at the lights", "TR L NR R TL"),
    ("not this one... nope... not this one either... take the third right. then left. then through the lights and first left after them", "NR NR R L TNL L"),
    ("Right at the junction, right at the lights, left at the lights, left at the junction, and through the next lights", "R TR TL L TNL"),
    ("left here, then through these lights and these too, then right at the next lights, then left", "L TNR TNR TR L"),
    ("ok you'll go straight through these lights, and then left after them, and then right, and right again, and then left at the lights", "TNL L R R TL"),
    ("turn left at this t junction then second left then through the lights then right", "L NL L TNR R"),
    ("so the plan: right at the lights here- yeah these ones. then first left, then first right, then through two sets of lights, then left", "TR L R TNL TNL L"),
    ("take the second left, then the second right, then right at the lights, then left", "NL L NR R TR L"),
    ("ok go left... then ignore this right... and this one... and take the third... then left at the lights", "L NR NR R TL"),
    ("left at the lights... keep going... keep going... not this right... right at the next... then over the lights and left once youre past them", "TL NR R TNL L"),
    ("just carry on over the bridge and then its left at the lights, right at the next lights, and straight through the lights after, then left", "TL TR TNL L"),
    ("turn right at these lights, then left at this junction, then right at the next one, then through these lights, and right at the next lights", "TR L R TNR TR"),
    ("LEFT, then through this crossroads, then left again, then right at the lights, then right", "L NL L TR R"),
    ("right at the end. left at the end. then through the lights. then right at the next lights. then second left", "R L TNR TR NL L"),
    ("left now... ok now straight across this one... and right at the next... then left at the signal... then through the signal after... then right", "L NR R TL TNR R"),
    ("right at the lights then through these next two junctions, then right, then left at the lights, then straight through the lights after that", "TR NR NR R TL TNL"),
    ("not this left. ok, this one. then right at the lights here. then the next right. then through the lights and then first left", "NL L TR R TNL L"),
    ("ok so left here. then right at the lights. then not this left, nor this one, third left. then right at the end. then through the next lights and left once you're past them", "L TR NL NL L R TNL L"),
    ("right at this one. left at the next one. right at the lights. left at the next lights. then straight over this crossroads, and the next, and right at the third", "R L TR TL NR NR R"),
    ("take the second right... then left at the signal... then through these lights... and these... and right at the next ones... then left", "NR R TL TNR TNR TR L"),
    ("hmm ok, not this one... this one, left. then first right. then left at these lights, yeah these. then through this junction, this one too, and left at the third", "NL L R TL NL NL L"),
    ("turn left at the end of the road. through the lights. right once you're past them. then third left. then right at the lights, and we're there", "L TNR R NL NL L TR"),
    ("left here... now right... now left at the lights... then skip three rights... and take the fourth... then left", "L R TL NR NR NR R L"),
    ("keep going... keep going... ok left at these lights. not this right. not this one either. this right, yep. then straight through the lights and left after them. then right", "TL NR NR R TNL L R"),
    ("first right at the lights, then second left, then third right, then left at the end, and stop by the post office", "TR NL L NR NR R L"),
    ("right at the signal, then right at the next signal, then left, then not this right... nor this one... right at the third. then left at the lights", "TR TR L NR NR R TL"),
    ("turn right at this junction. then skip these lights, and the next lights, left at the third lights. then the next right. then left. then right at the end", "R TNL TNL TL R L R"),
    ("left, yep this one. ok now over the crossroads. right at the next one. left at the lights. then through two junctions, and right at the third. then left", "L NR R TL NR NR R L"),
    ("right at the lights... no, not these ones, the next lights... then left at this junction... then the second right... then through these lights... and left once you're past them", "TNR TR L NR R TNL L"),
    ("go left at the lights and then not this right and not the next right but the third right, then left, then left at the signal, then through the next signal and right once you're past it", "TL NR NR R L TL TNR R"),
    ("STRAIGHT OVER THIS ONE. LEFT AT THE NEXT. RIGHT AT THE LIGHTS. STRAIGHT THROUGH THE NEXT LIGHTS. LEFT AT THE ONES AFTER. THEN RIGHT. THEN LEFT", "NL L TR TNL TL R L"),
    # ------------------------------------------------------------------ ten to fifteen
    ("ok left here... now keep going... not this one... right at the next one, yep. straight through these lights. left after them. then left again here. straight over this one, and this one too. right at the lights. and then the second left, that's us", "L NR R TNL L L NR NR TR NL L"),
    ("right at these lights. over the bridge... left here. now straight over this one... not this right either... take this right. left at the lights, yeah these. through the next lights, and the next right after them. then left here and another left, and stop by the blue car", "TR L NR NR R TL TNR R L L"),
    ("okay so... left here. keep going. keep going. right at these lights. then not this left, not this left either, the third one. yep. now straight across here, and right at the next one. then left at the lights, and turn right once you're through the next lights, nearly there", "L TR NL NL L NR R TL TNR R"),
    ("left at the lights... then straight over this one, this one too, and this one too... right at the end. then the second left. then a right at this one? yes, this one. then through these lights, and left after, and we're there on the right", "TL NR NR NR R NL L R TNL L"),
    ("ok first bit: right at the lights. then left. then left again at the next lights. then not this right, not this one, right at the third one. through these lights. straight across here. then left, and another left, and that's home", "TR L TL NR NR R TNL NL L L"),
    ("turn left here. right at these lights. straight over this one. left at the next one. through the lights. right at the next lights. not this left... not this one either... third left, yes. then right at the end of the road and pull in on the right", "L TR NL L TNR TR NL NL L R"),
    ("okay here we go, left here. right at the lights, yeah these ones. keep going... not this left, take the next one. then turn right at the end. through these lights, and left at the next lights. not this right... the next right, yep. then take this left. then skip two lefts and take the third. then right at the signal. and right once more at the end, and stop", "L TR NL L R TNL TL NR R L NL NL L TR R"),
    ("go right at this one. then left at the lights. then straight through the next lights. and the next lights. then left. then right at this junction. then second right. then left at the lights. then through these lights, and right once you're through. that's it", "R TL TNL TNL L R NR R TL TNR R"),
    ("hang a left here... yep. ok now right at the lights. keep going past the Aldi... not this one... not this one either... left at the third left. then right, then right again. through these lights... and these ones... left at the next ones. and left at the end", "L TR NL NL L R R TNL TNL TL L"),
    ("Right at the signal. Left at the next junction. Not this right... not this right either... take the third. Through the lights. Left once you're past them. Over this crossroads, and the next. Right at the lights. Then the second left and we're there.", "TR L NR NR R TNL L NR NR TR NL L"),
    ("ok so left here, then left again... then right at the lights, these ones yeah. now keep going over the hill... not this left... this one, go left. through these lights, through the next ones too, and right at the third set. then right, then left, then second right, and we're on the left", "L L TR NL L TNR TNR TR R L NR R"),
    ("turn right at this junction. left at the lights. keep going... straight over this one... and this one... left at the next. right at the lights, yep these. then not the next lights but the ones after, go left there. then first right, second left, and the first right after that. then left at the lights and you're done", "R TL NL NL L TR TNL TL R NL L R TL"),
    ("ok slow down... left here first. then right at this one. then through two sets of lights, and left after them. then right at the next lights. then over this junction, and the next one, and left at the third. and a right at the end, then stop wherever", "L R TNL TNL L TR NL NL L R"),
    ("first of all, left at these lights. keep going... keep going... go right at this one- sorry, not this one, the next one, right. then left at the lights. and then left. and then not this right, nor this one, right at the third. through these lights. left once we're through. then right at the next lights. and left after that", "TL NR R TL L NR NR R TNL L TR L"),
    ("left at the lights. yes these. then straight over this one, and this one, and this one, and right at the fourth one. left at the signal. right at the next lights. left at the end of the road. and a right at the next one, that's us", "TL NR NR NR R TL TR L R"),
    ("ok so, from here: left at these lights. then go straight on... past the big Sainsbury's... and right at the next lights. then not this left, this one, yep. then left again. then right at the junction. over the next lights. and right once you're past them. then left at the lights, then first right, and it's the house on the left", "TL TR NL L L R TNR R TL R"),
    ("go left at this one. keep going, keep going... now right at the lights here. then not this left. not this left either. take this one. then straight across this crossroads and the next. then turn left at the lights. then right at the next lights. then first left, and you're there", "L TR NL NL L NL NL TL TR L"),
    ("ok let me guide you. left at the lights. then first right. second left. straight over the crossroads. then right at the lights, yeah these. then not this left... not this one either... ok this one. then through the lights and left once past them. stop here", "TL R NL L NR TR NL NL L TNL L"),
    ("hang a right here. then left. then left at the lights. then right. skip these lights. skip the next ones too. left at the third set. then right, then right again. then through this junction. then left, and another left, and right at the lights", "R L TL R TNL TNL TL R R NL L L TR"),
    ("ok, left here. now right at the lights. now left. then through these lights, and through these ones, and turn right after. then not this left, not this left either, third left. ok now right at the signal. then straight over this one. then left. left again at the lights. then right, and you're there", "L TR L TNR TNR R NL NL L TR NL L TL R"),
    ("um okay... straight over this one. left at the next one. right at the lights. straight through the next lights. left at the ones after. then right. then skip two rights. take the third right, then left at the end. done", "NL L TR TNL TL R NR NR R L"),
    ("Left here. Yep this one. Then right at the lights. Keep going. Not this left. Not this one either. This one. Then right. Then over the lights, and left after them. Then straight across the next two junctions and right at the third. And left at the lights.", "L TR NL NL L R TNL L NR NR R TL"),
    ("through these lights... right at the next junction... then left, then left at the lights, then through the next two junctions, left at the third one, then right, then left at the signal, then right once you're through the next lights", "TNR R L TL NL NL L R TL TNR R"),
    ("left at this one, and straight over the next. right at the one after. then through the lights. then skip a left, take the next left. then right at the lights. then first left. then right, then left, stop there", "L NR R TNL NL L TR L R L"),
    ("right at the lights, yeah, these ones... now keep going... left here? yeah, here. then not this right, not this right either, the third one, yep, this. through these lights, through the next lights, and right at the lights after that. then left. then left. and then right at the end", "TR L NR NR R TNR TNR TR L L R"),
    ("go left here, then it's right at the lights, then we go over the next junction, over the next one, and left at the third junction. then right at these lights. then through these lights, and the next lights, and left at the third lights. and then right.", "L TR NL NL L TR TNL TNL TL R"),
    ("ok first left. then first right. then left at the lights. then straight on at the next lights. right at the junction after. skip the next right, take the one after. left at the signal. then over this crossroads, and left at the next. then right, then left, and you're there.", "L R TL TNR R NR R TL NL L R L"),
    ("okay, left at these lights. then right. not this left. nor this one. the next one, left. then through these lights and through the next ones. turn right once you're past them. then left. then left at the lights. then straight over this junction. right at the next. then second left. done", "TL R NL NL L TNR TNR R L TL NR R NL L"),
    ("take a right at this one. and a left at the lights- not these lights, the next ones, sorry, left there. then the second right. then over the crossroads, and right at the end. then left at the lights and then the next left. and right once more", "R TNL TL NR R NR R TL L R"),
    ("keep going... keep going... left here. now right at these lights. now straight over this one... and this one... and this one... then right at the next. then left at the lights, then go straight on at the next two sets, then turn right once you're past them", "L TR NR NR NR R TL TNR TNR R"),
    ("Ok so you're gonna go right at the lights here, then first left, then second right, then through the next lights, and left once you're past them, then third right, and left at the end", "TR L NR R TNL L NR NR R L"),
    ("left here please. then right at the lights. then straight, over this junction, over this one too, and over this one too. then left. then right at the lights, then left at the next lights. then right at the end, then the second left, and stop outside the bakery on the right", "L TR NL NL NL L TR TL R NL L"),
    ("right at the next lights. yep these. keep going. left at the next junction. yes this one. now through these lights. and through these. left at the next lights. yeah these. then not this right, this one, go right. then right at the end of the road. then left at the lights, and left, and we're there", "TR L TNL TNL TL NR R R TL L"),
    ("left at these lights, right at the next lights, left at the next lights after that. then over two junctions, left at the third. then right. then through the lights, and right once past them. then left at the next lights", "TL TR TL NL NL L R TNR R TL"),
    ("hang on... yes, left here. right at the end. then not the first left, not the second left, the third. then through these lights. right once you're through. then left at the lights, and right at the lights after that. and then a left, and another left", "L R NL NL L TNR R TL TR L L"),
    ("OK. right at this junction. left at the lights. right at the next junction. then not these lights, not the next lights, right at the third lights. then first left. then second right. then left at the end. then right", "R TL R TNR TNR TR L NR R L R"),
    ("ok left here, and then another left. then right at the lights, these ones. then through the next lights. then left. then not this right... nor this one... the next one, right. then left at the lights. then over this crossroads. then right. and then the second left, and the second right", "L L TR TNL L NR NR R TL NR R NL L NR R"),
    ("keep going down here... right at these lights... then left... then through these lights... then through these too... then left at the next lights... then right, then right, then skip two lefts and take the third, that's it", "TR L TNL TNL TL R R NL NL L"),
    ("left at the lights. no not these, the next lights. then right. then straight on over the next junction. then left at the one after. then right at the lights, and left at the next lights, and straight through the lights after those. then right at the end. then the next left and we're there", "TNL TL R NL L TR TL TNR R L"),
    ("ok lft here. then rigth at teh lights. then stright over this one and left at the next. then throgh these lights. then left once ur past them. then 2nd right. then left at the lights. then right", "L TR NL L TNL L NR R TL R"),
    ("LEFT HERE. THEN RIGHT AT THE LIGHTS. NOT THIS LEFT... NOT THIS ONE EITHER... THIS ONE. THROUGH THESE LIGHTS. RIGHT AT THE NEXT LIGHTS. THEN LEFT, THEN RIGHT, THEN SECOND LEFT", "L TR NL NL L TNR TR L R NL L"),
    ("turn right at the lights here, yes these. then left at this one. then not this right, not this one, not this one either, fourth right, yep. then left at the lights. then over these lights and right once you're through. then left", "TR L NR NR NR R TL TNR R L"),
    ("so left, then through the lights, then left, then through the lights, then right, then through the lights, then right, then left at the end, and we're there", "L TNL L TNR R TNR R L"),
    ("go left here. then the third right. then left at the lights. then through the next two sets of lights, and left once you're past them. then right. then right again at the lights", "L NR NR R TL TNL TNL L R TR"),
    ("not this one... the next one, left here. then right at the lights. then the next right, yeah, this one. then not these lights... these ones, go left. then over this junction, and right at the next. then left, then left again at the end", "NL L TR R TNL TL NR R L L"),
    ("ok you want to go straight over this one, then left at the next one, then right at the lights, then left at the next lights, then straight over the next two junctions, right at the third, then left, then right at the signal", "NL L TR TL NR NR R L TR"),
    ("take this left... keep going... now straight on at these lights... and at these... then right at the next lights... then third left... then right at the end... then first left... and pull in behind the van", "L TNR TNR TR NL NL L R L"),
    ("right at the lights please. now left. not this right, not this one either, right at the third one. then left at the lights. through the next lights, and right once you're past them. then over the crossroads, and right at the next. then left and stop", "TR L NR NR R TL TNR R NR R L"),
    ("Left at the T-junction. Right at the lights. Left at the next lights. Straight over this junction and the next one. Left at the third. Right at the signal. Then through two sets of lights and turn right after them. Then left.", "L TR TL NL NL L TR TNR TNR R L"),
]

HANDWRITTEN_V23_NO_BEHAVIOUR: list[str] = [
    "follow this road for a bit, it's a while yet",
    "ok we're nearly there, it's on the left somewhere",
    "slow down, slow down, it's one of these houses on the right",
    "just stay on this road for about two miles",
    "you can drop me here, thanks!",
    "past the church, past the school, and it's the big house by the park",
    "follow the road round the bends for ten minutes or so",
    "um hang on let me check my phone",
    "its just down here on the right, with the red door",
    "pull in behind that van please",
    "follow the signs for the town centre",
    "stay on this road for ages, like five minutes",
    "ok drive along here till you see the big Tesco, that's us",
    "cheers mate, anywhere along here is fine",
    "follow the river road for a couple of km",
    "we're here, park on the left",
    "up the hill, over the bridge, and it's on your right",
    "drive on for another 500 metres or so and stop outside the bakery",
    "sorry, i'm not sure, let me look at the map",
    "just follow that blue car, it's going to the same place",
    "thanks so much, this is perfect",
]
