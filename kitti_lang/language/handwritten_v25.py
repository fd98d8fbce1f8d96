"""Hand-written validation set v25: 360 route instructions with gold Table I encodings, and 21 that name no
junction decision (must be refused).

A **validation split**, like v3-val and the other hand-written validation sets: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 11 from the conventions of :mod:`kitti_lang.language.tokens` and the
paper alone, without seeing any other hand-written set or project file, as people tell the route they drove or
always drive, in the past tense or as a habit. It was measured once, with the gold as written, before anything was
changed for it: 342/360 (95.00 %) at 5101db8 (notes of session 11; that commit already held the readings made for
v17-v24).

The writer's own notes follow.

Hand-written validation set v25 (draft).

Author: a helper session of kitti-lang, 2026-12-22

Style
-----
People telling someone the route they drove or always drive, as directions the listener
should follow: past tense ("yesterday we turned left at the lights and then took the third
right") or habit ("I usually take the second left, then ...", "what I do is ...", "you'd ..."),
first person singular or plural.  Casual, spoken register: run-on sentences, "then ... then",
list-like recaps ("2nd right, 3rd left, left at the lights"), asides about landmarks, parking and
arrival, and occasional typos ("rigth", "teh", "secnd", "thrid", "trafic", "thru"), odd casing
and loose punctuation that a reader still understands.

Sources used (and nothing else)
-------------------------------
- the module docstring of kitti_lang/language/tokens.py (tokens L R NL NR TL TR TNL TNR and
  conventions 1-10);
- the paper "Talk to the Vehicle" (IROS 2019): Tables I and II and Section III.A.
No other file of the project was opened and no encoder, parser or model of the project was run
on these sentences.  Python was used only to check token spelling, the 1-15 length range and
duplicate texts (after lowercasing and stripping punctuation).

Rules written under
-------------------
- Gold = tokens separated by single spaces, 1-15 tokens, worked out by hand one junction
  decision at a time under conventions 1-10.
- Only items whose encoding is not disputable under the conventions; no roundabouts, U-turns,
  forks, lanes, "bear left/right", exits or hypotheticals.
- Landmarks (church, bridge, pub, school, petrol station, supermarket ...) never count as
  junctions; distances, times, "follow the road", bends and sign-following are travel and emit
  nothing.  Arrival / parking remarks emit nothing, even when they name a side.
- Counting restarts after every turn (paper: "take second right and then third left" =
  NR R NL NL L).
- No two texts identical after lowercasing and stripping punctuation.

Convention choices (where the docstring leaves room), applied throughout
------------------------------------------------------------------------
C1. Signal vs plain.  A decision is a signal token (TL TR TNL TNR) only when the lights are named
    as the place where it happens ("at the lights", "at the second set of lights", "through the
    lights", "at the signal", "at the 3rd lights").  Any other turn is plain (L / R), including a
    bare turn told after passing lights ("go straight through two sets of lights and turn right"
    = TNR TNR R) and "after the lights" ("turn right after the second set of lights" =
    TNR TNR R).  "Junction", "intersection", "crossroads", "T-junction", "turning", "road on the
    right" and a turn "at the end of the road/street" are plain junctions.
C2. Bare turns.  "turn / take / go / hang / make (a) left", "a left", "then left" = the first
    junction offering that side = one L (R).  "the next left", "the one after" (after a skip of
    that side) = also the first such junction from that point.
C3. Ordinals within a segment (the stretch between two turns).  After a pass of one kind, what
    follows is either "next"/"the one after" (counted from after the passed ones) or an ordinal of
    the same kind counted from the start of the segment ("skip the first two rights and take the
    third" = NR NR R; "pass two sets of lights and turn left at the third" = TNL TNL TL; "cross
    two junctions and turn left at the third" = NL NL L).  Kinds are: lefts, rights, junctions of
    unnamed side, sets of lights.  After a pass of another kind the set uses only a bare turn or
    "next" (never an ordinal >= 2), so no item needs counting across a pass of the other kind.
C4. Unnamed-side passes ("straight over the crossroads", "through the lights", "didn't turn at
    the first two lights") follow convention 4 exactly: the side is the nearest side named after
    it by a turn or a skip, else the nearest named before it, else left.  Sides named only in
    arrival/parking remarks, bends or landmark descriptions are not used.  "At the Nth junction
    turn X" = (N-1) x NX, then X (convention 1), and likewise for lights.
C5. Repetition: "twice", "three times", "two rights in a row", "the next two rights", "at two
    sets of lights in a row" repeat the whole decision (convention 9).  "again" after a turn
    ("then right again", "the second left again") is one more such decision.
C6. Trailing corrections ("not the first one") and retrospective remarks ("we didn't take the
    first left, we took the second") add no decision beyond the skip they describe.
C7. Past tense, habit ("I usually", "what I do is", "you'd") and "we" / "I" / "you" all describe
    the ego vehicle's route in the order told.  Travel such as "drove about 2 km", "went down to
    the junction", "kept going till we saw the signal", "followed the road to the end" emits
    nothing (convention 5); the no-behaviour items contain only travel, arrival and filler, name
    no junction or lights, and none is a bare "go straight" / "keep straight" / "continue".
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({

})

HANDWRITTEN_V25: list[tuple[str, str]] = [
    # ---- short plans (1-4 tokens) ----
    ("I always just turn left at the lights", "TL"),
    ("we took the second right", "NR R"),
    ("what I do is take the third left, it's a narrow road next to the pharmacy", "NL NL L"),
    ("yesterday we turned right at the second set of lights", "TNR TR"),
    ("you'd go past the first left and take the next one", "NL L"),
    ("Usually I hang a right at the first junction", "R"),
    ("we went straight through the lights and then turned left", "TNL L"),
    ("I skip the first two rights and take the third", "NR NR R"),
    ("took a left, then a right, easy", "L R"),
    ("I turned left twice and we were there", "L L"),
    ("we just turned right at the end of the road and parked on the left", "R"),
    ("what i do is go straight over the crossroads and then take a right", "NR R"),
    ("honestly I just take the 2nd left and thats it", "NL L"),
    ("we went through two sets of lights and turned right at the third", "TNR TNR TR"),
    ("I follow the main road for about a mile and then turn left at the lights", "TL"),
    ("you'd take the first right after the church", "R"),
    ("we didn't take the first left, we took the second", "NL L"),
    ("turned right at the lights and then left at the next lights", "TR TL"),
    ("I usually go left at the third intersection", "NL NL L"),
    ("we kept going till we saw the signal and turned right", "TR"),
    ("I take the first right then the first left and then I'm basically home", "R L"),
    ("We went straight at the first junction and turned left at the second one", "NL L"),
    ("you'd turn right after the lights", "TNR R"),
    ("I always take the second turning on the left", "NL L"),
    ("we drove through the first signal without turning left", "TNL"),
    ("took two rights in a row, then it's the house with the red door on the left", "R R"),
    ("Last time I went through three junctions and then turned left", "NL NL NL L"),
    ("we went left at the lights and then it was the third right", "TL NR NR R"),
    ("what I normally do is take the 3rd right", "NR NR R"),
    ("I go straight on at the lights", "TNL"),
    ("we turned right at the next two sets of lights", "TR TR"),
    ("i take the second right, not the first one", "NR R"),
    ("we followed the road to the end and turned left", "L"),
    ("I went straight at the crossroads, straight again at the lights, then left", "NL TNL L"),
    ("we turned left and then left again", "L L"),
    ("you'd miss the first right, the next right is the one we always take", "NR R"),
    ("so I drove about 2 km, then took the first left", "L"),
    ("We ignored the first two lefts and turned at the third", "NL NL L"),
    ("at the second junction I turn right", "NR R"),
    ("at the first lights we went left and at the next ones right", "TL TR"),
    ("I took the left just after the bridge", "L"),
    ("we went past the first and the second right and turned at the third right", "NR NR R"),
    ("i usually turn rigth at the lights and then take the first left", "TR L"),
    ("what I did was cross two intersections and turn right", "NR NR R"),
    ("We hung a left at the T-junction", "L"),
    ("I turn left at the fourth junction", "NL NL NL L"),
    ("took the fourth right, the one by the school", "NR NR NR R"),
    ("we passed three sets of lights and turned left at the fourth", "TNL TNL TNL TL"),
    ("we turned right, then right again at the lights", "R TR"),
    ("I take the second left at the lights", "TNL TL"),
    ("Every morning I take the second right and then the first left", "NR R L"),
    ("we went over the crossroads and took the next left", "NL L"),
    ("you'd go through the lights and then take the next right", "TNR R"),
    ("I just follow the signs for the hospital and turn right at the lights", "TR"),
    ("we turned left at the third set of lights", "TNL TNL TL"),
    ("we took a right and then the second left", "R NL L"),
    ("I go left at the lights then right at the lights", "TL TR"),
    ("we drove till the end of the road, went right, then took the third left", "R NL NL L"),
    ("i normally skip the first left and take the second", "NL L"),
    ("I turned left after the second set of lights", "TNL TNL L"),
    ("we passed the first junction without turning and took a left at the next one", "NL L"),
    ("i take the first right, then the second right", "R NR R"),
    ("we went straight through the signal and turned right at the next signal", "TNR TR"),
    ("hung a right, then a left, then a right", "R L R"),
    ("I always turn right at the crossroads and then left at the lights", "R TL"),
    ("we turned left at junction number two", "NL L"),
    ("I drive through the first two junctions and turn right at the third", "NR NR R"),
    ("we took a left at the lights after the petrol station", "TL"),
    ("You'd turn left at the end of the street, then right at the lights", "L TR"),
    ("I take the first left, then the third right", "L NR NR R"),
    ("we took the second road on the right", "NR R"),
    ("i went left at the lights. then straight through the next lights", "TL TNL"),
    ("What I usually do is turn right at the third set of lights and then right again", "TNR TNR TR R"),
    ("we made a left at the first intersection and a right at the next one", "L R"),
    ("I turn left, go through the lights and turn left again", "L TNL L"),
    ("we passed two turnings on the right and took the third", "NR NR R"),
    ("I cross the first junction then take a left", "NL L"),
    ("took the 2nd right then the 2nd left", "NR R NL L"),
    ("we went right at the lights and it's on your left after about 200 m", "TR"),
    ("I take the third left at the lights", "TNL TNL TL"),
    ("you'd go straight across two junctions, then turn left at the lights", "NL NL TL"),
    ("we turned right three times", "R R R"),
    ("i turn left at the lights and then take the second left", "TL NL L"),
    ("We skipped the first left and took the next one, then turned right", "NL L R"),
    ("I went through one set of lights and turned right at the second", "TNR TR"),
    ("we took the first left off the main road", "L"),
    ("I keep going straight till the lights and then turn left", "TL"),
    ("we went down to the junction and turned right, then took the second right", "R NR R"),
    ("I don't take the first right, I take the second", "NR R"),
    ("we turned left at the third crossroads", "NL NL L"),
    ("I usually go right at the lights, then left, then left", "TR L L"),
    ("we went through three junctions without turning and then turned right", "NR NR NR R"),
    ("I go past two sets of lights and turn left after them", "TNL TNL L"),
    ("took the next right after the lights", "TNR R"),
    ("We turned left at the lights and left again at the next junction", "TL L"),
    ("I turn right at the second intersection and then left at the lights", "NR R TL"),
    ("you'd take the first right and we usually park on the right about 100 yards down", "R"),
    ("we went straight through two sets of traffic lights and then turned left at the junction", "TNL TNL L"),
    ("I took the 1st left and then the 1st right", "L R"),
    ("after the school we took the second right", "NR R"),
    ("we turned left at the lights, right at the next lights, and left at the lights after that", "TL TR TL"),
    ("I always go through the first set of lights, then turn right at the next set", "TNR TR"),
    ("we crossed the intersection and turned right at the lights", "NR TR"),
    ("I take a left, then the third right", "L NR NR R"),
    ("we drove past the first two lefts and took the one after", "NL NL L"),
    ("I go right at the end of the road and then right at the lights", "R TR"),
    ("the way we went was left at the second traffic light", "TNL TL"),
    ("i just turn left, then right at the lights", "L TR"),
    ("We turned right at the fifth junction", "NR NR NR NR R"),
    ("I take the fifth left", "NL NL NL NL L"),
    ("we went straight at two crossroads and took the next right", "NR NR R"),
    ("I went through the lights, then left, then right", "TNL L R"),
    ("What I always do: second right, then left at the lights", "NR R TL"),
    ("we turned left at the lights and then right at the second junction", "TL NR R"),
    ("I skip one right and take the next right", "NR R"),
    ("we went straight through the junction and then straight through the lights and turned right", "NR TNR R"),
    ("you'd turn left and then take the fourth right", "L NR NR NR R"),
    ("I turn right at two sets of lights in a row", "TR TR"),
    ("we took a left at the crossroads, then the next left, then the next right", "L L R"),
    ("on the way to work I turn left at the lights by the bank", "TL"),
    ("We went past the first set of lights and turned left at the second set", "TNL TL"),
    ("I normally take the 3rd left and then go right at the lights", "NL NL L TR"),
    ("we turned right onto the high street at the lights and then took the first left", "TR L"),
    ("i take the second left then the next right", "NL L R"),
    ("we passed four junctions and turned right at the fifth", "NR NR NR NR R"),
    ("I go straight over at the first lights and turn left at the next lights", "TNL TL"),
    ("took the first right past the supermarket and then the second left", "R NL L"),
    ("Me, I turn left at the lights and then right at the end of the road", "TL R"),
    ("we didn't turn at the first two lights, we turned right at the third", "TNR TNR TR"),
    ("we ALWAYS turn left at the lights, then its the second right", "TL NR R"),
    ("I go thru the lights and take teh next left", "TNL L"),
    ("we turned rigth at the second junction", "NR R"),
    ("i take the secnd left and then the first rigth", "NL L R"),
    ("we went left at the trafic lights", "TL"),
    ("so yeah I just take the thrid right", "NR NR R"),
    ("we took the right at the lights by the mcdonalds and then the second left", "TR NL L"),
    ("I always turn left at the crossroads..then right at the lights", "L TR"),
    ("You'd pass the first right and turn into the second one", "NR R"),
    ("we went straight through the lights, straight through the next junction and turned left", "TNL NL L"),
    ("I skip the 1st left, take the 2nd", "NL L"),
    ("Went right at the 3rd lights", "TNR TNR TR"),
    ("we turned left at the first junction, went about 3 miles and turned right at the lights", "L TR"),
    ("what I do is just turn right, right and right again", "R R R"),
    ("i take a left at the end of the road then the 2nd right and thats my street", "L NR R"),
    ("we drove past the first two junctions and took a right at the third", "NR NR R"),
    ("I go through 2 sets of lights then left at the 3rd", "TNL TNL TL"),
    ("we went past the left by the pub and took the next left", "NL L"),
    ("you'd take the 4th left", "NL NL NL L"),
    ("we turned left, then right at the lights, and it was on the right", "L TR"),
    ("I go left at the lights then the next left", "TL L"),
    ("we went straight on at the first junction and then went right", "NR R"),
    ("we took the third right and then turned left at the lights", "NR NR R TL"),
    ("we went past two sets of lights and then turned right", "TNR TNR R"),
    ("My usual way: first left, first right, first left", "L R L"),
    ("we didn't turn at the lights, we went straight through and took the next left", "TNL L"),
    ("i take the second right and then the second right again", "NR R NR R"),
    ("we went right at the crossroads, straight over the next crossroads, and left at the lights", "R NL TL"),
    ("I turn left at the second set of lights and then right at the end of the road", "TNL TL R"),
    ("we turned left at the third junction and then left again at the lights", "NL NL L TL"),
    ("You'd take the first right, miss the next two lefts, and take the third left, then it's on the right", "R NL NL L"),
    ("we went past the first right, took the second, went past the first left, took the second", "NR R NL L"),
    ("we turned right twice and then went left at the lights", "R R TL"),
    ("Usually I turn right at the lights, go straight through the next lights, and then turn left", "TR TNL L"),
    ("I go past the first right, take the second, and then turn left twice", "NR R L L"),

    # ---- medium plans (5-9 tokens) ----
    ("I usually take the 2nd left, then go straight through two lots of lights and turn right", "NL L TNR TNR R"),
    ("yesterday we turned left at the lights, took the third right and then the second left", "TL NR NR R NL L"),
    ("we went past two rights, took the third, then went left at the lights and right at the next lights", "NR NR R TL TR"),
    ("what I do is take the first right, the second left, and then the second right", "R NL L NR R"),
    ("we took the third left, turned right at the second set of lights, then took the next left", "NL NL L TNR TR L"),
    ("I drive to the end of the road, turn right, take the second left, then the fourth right", "R NL L NR NR NR R"),
    ("you'd turn right at the lights, go straight through the next two sets and turn left at the third", "TR TNL TNL TL"),
    ("i take the second right, then the second right again, then left at the lights", "NR R NR R TL"),
    ("We skipped the first left, took the second, went through the lights and turned right after them", "NL L TNR R"),
    ("first we took the third right, then at the second lights we went left, then the second right", "NR NR R TNL TL NR R"),
    ("I always go through three sets of lights, turn left at the fourth, and then take the second right", "TNL TNL TNL TL NR R"),
    ("we turned right, then took the third left, then right again at the lights", "R NL NL L TR"),
    ("what I do is cross two junctions, turn left at the third, then take the second right", "NL NL L NR R"),
    ("So we went left at the first lights, skipped two rights, took the third right and then a left", "TL NR NR R L"),
    ("i take the fourth left, go through the lights and then take the next right", "NL NL NL L TNR R"),
    ("you'd take a right, a left, another left and then a right at the lights", "R L L TR"),
    ("we went straight over the crossroads, turned right at the next one, then left at the second set of lights", "NR R TNL TL"),
    ("Every day I take the second right, the third left, and then right at the lights", "NR R NL NL L TR"),
    ("we ignored the first three lefts and took the fourth, then turned right at the lights", "NL NL NL L TR"),
    ("I turn left at the third junction, right at the lights, and left at the second junction", "NL NL L TR NL L"),
    ("last week we took the second left, then the second right, then the second left again", "NL L NR R NL L"),
    ("what we did was go through two sets of lights, turn right at the third, then take the third left", "TNR TNR TR NL NL L"),
    ("we took a left at the lights, went straight through the next lights, took the next right and then the second left", "TL TNR R NL L"),
    ("I turn right at the end of my road, then second left, then straight through the lights and left at the next lights", "R NL L TNL TL"),
    ("we went right at the 2nd intersection, left at the 3rd intersection and right at the lights", "NR R NL NL L TR"),
    ("you'd go straight through the first junction, take a left at the second, then go through the lights and turn right", "NL L TNR R"),
    ("I take the second left, the first right, and then the third left", "NL L R NL NL L"),
    ("We drove through three intersections, turned left at the fourth, then right at the lights and left after that", "NL NL NL L TR L"),
    ("What I do is take the first right, then skip two lefts and take the third", "R NL NL L"),
    ("we turned left, right, left, right, all at the first chance", "L R L R"),
    ("I go left at the lights, then take the second right, and then the fifth left", "TL NR R NL NL NL NL L"),
    ("we passed the first two sets of lights, turned left at the third, then took the fourth right", "TNL TNL TL NR NR NR R"),
    ("i turned left at the second junction and then right at the fourth junction", "NL L NR NR NR R"),
    ("we took the 3rd right, then the 3rd left, and then turned right at the lights", "NR NR R NL NL L TR"),
    ("What I tend to do is go straight through two junctions, take a right at the third, and then turn left at the second set of lights", "NR NR R TNL TL"),
    ("we took the first left, the first right, then the second left and then the second right", "L R NL L NR R"),
    ("we turned left after the lights and then took the third left", "TNL L NL NL L"),
    ("I skip the first right, take the second one, skip the first left, take the next one", "NR R NL L"),
    ("we did a left at the end of the road, then took the fourth right and a left at the lights", "L NR NR NR R TL"),
    ("i take the second right at the lights and then the third right at the lights", "TNR TR TNR TNR TR"),
    ("you'd cross three junctions, take the next right and then the second left", "NR NR NR R NL L"),
    ("we turned right at the third set of lights and then took the second right", "TNR TNR TR NR R"),
    ("I go straight through the crossroads, turn left at the next junction, then take the third right", "NL L NR NR R"),
    ("we always take the second left off the bypass, then the first right, then the second right", "NL L R NR R"),
    ("first left, then third right, then left at the lights, then we parked", "L NR NR R TL"),
    ("I went through the lights, turned right at the next junction, went through the next lights and turned left", "TNR R TNL L"),
    ("we take the fourth left, then the third right", "NL NL NL L NR NR R"),
    ("What I did yesterday was turn right at the lights, take the second left and then go left at the next set of lights", "TR NL L TL"),
    ("i turn left, take the 2nd right, go past two sets of lights and turn left at the third set", "L NR R TNL TNL TL"),
    ("we went straight across two crossroads, turned right at the third one, then left at the lights", "NR NR R TL"),
    ("I take the first right, then turn left at the fourth junction", "R NL NL NL L"),
    ("we turned right at the lights, then left at the next lights, then right at the lights after that, then the second left", "TR TL TR NL L"),
    ("I turn left at the lights, skip the next two lefts and take the one after", "TL NL NL L"),
    ("we drove through the first three junctions and at the fourth we turned left, then took the second right", "NL NL NL L NR R"),
    ("I go right, then right again, then the third left", "R R NL NL L"),
    ("what I usually do: left at the crossroads, right at the second lights, left at the third junction", "L TNR TR NL NL L"),
    ("we took the next right, then went through three sets of lights and turned left at the fourth", "R TNL TNL TNL TL"),
    ("I turn left at the lights, take the third left and then the third right", "TL NL NL L NR NR R"),
    ("we went past two lefts and took the third, then past one right and took the second", "NL NL L NR R"),
    ("you'd take a left at the T junction, then the second right, then a right at the lights", "L NR R TR"),
    ("I go through two sets of lights, turn right after them, then take the second left", "TNR TNR R NL L"),
    ("we turned right at the second set of lights, then right at the next junction, then left at the second junction", "TNR TR R NL L"),
    ("I take the fifth right and then the first left", "NR NR NR NR R L"),
    ("we turned left at the lights, went through the next two junctions and then turned right", "TL NR NR R"),
    ("I usually skip the first two lefts, take the third, then go right at the lights and left at the lights", "NL NL L TR TL"),
    ("we took the second right, went straight on at the lights and then took the next left", "NR R TNL L"),
    ("i go left at the second crossroads, right at the third crossroads", "NL L NR NR R"),
    ("We always turn right at the lights out of the car park, then take the third left and the second right", "TR NL NL L NR R"),
    ("What I do is go through the first lights, turn left at the second, and take the third right after that", "TNL TL NR NR R"),
    ("we went left, then left at the lights, then left again at the next lights, then right", "L TL TL R"),
    ("I pass three rights and take the fourth, then the second left", "NR NR NR R NL L"),
    ("we turned left at the 2nd traffic lights, then right at the 2nd traffic lights", "TNL TL TNR TR"),
    ("I take the third right, then straight through the lights and right after them", "NR NR R TNR R"),
    ("we went through two intersections, turned left at the third, then went through the next two and turned right at the third one", "NL NL L NR NR R"),
    ("i turn right, then turn left at the fourth set of lights", "R TNL TNL TNL TL"),
    ("we took the second left and then the next two rights", "NL L R R"),
    ("Normally I turn left at the third junction, left again at the lights, and then take the fourth right", "NL NL L TL NR NR NR R"),
    ("we went right at the lights, skipped the first left, took the second, and then turned right at the end of the road", "TR NL L R"),
    ("I take the second left, then right at the lights, then the third right, then left at the lights", "NL L TR NR NR R TL"),
    ("we passed the first set of lights, turned right at the second, then took the second left and the first right", "TNR TR NL L R"),
    ("I cross four junctions and take a left at the fifth, then turn right", "NL NL NL NL L R"),
    ("we took the third left, the third right and the third left again", "NL NL L NR NR R NL NL L"),
    ("you'd go straight through the lights, take the next left, go through the next lights and take the next right, then left at the lights", "TNL L TNR R TL"),
    ("what I do is turn right at the first lights, left at the third lights and right at the second lights", "TR TNL TNL TL TNR TR"),
    ("We turned left at the end of the road, right at the lights and then took the fourth left", "L TR NL NL NL L"),
    ("I go past the first and second rights, take the third, then turn left at the lights", "NR NR R TL"),
    ("we went through two crossroads, took a right at the third, then a right at the lights, then a left", "NR NR R TR L"),
    ("i usually take the first left, then the fourth right, then the first right", "L NR NR NR R R"),
    ("I go straight through three sets of lights and turn right at the fourth, then take the second left and the second right", "TNR TNR TNR TR NL L NR R"),
    ("we took the second right, turned left at the lights, took the third right and went left at the next set of lights", "NR R TL NR NR R TL"),
    ("What I did was skip the first right, take the second, go over the crossroads and take the next left", "NR R NL L"),
    ("we went left at the lights then took the 2nd left then the 4th right", "TL NL L NR NR NR R"),
    ("I take the third right, turn right again at the second set of lights, then the second left", "NR NR R TNR TR NL L"),
    ("we passed two junctions, turned left at the third, passed one set of lights and turned right at the second set", "NL NL L TNR TR"),
    ("I turn left, then right, then right at the lights, then left at the third junction", "L R TR NL NL L"),
    ("we took the fourth left, then went right at the third lights", "NL NL NL L TNR TNR TR"),
    ("i take the first left, then skip three rights and take the fourth, and then go left at the lights", "L NR NR NR R TL"),
    ("I go left at the lights on the way out of town, take the third right, then the first left, then straight through the lights and right at the next ones", "TL NR NR R L TNR TR"),
    ("we took the 2nd rigth, the 3rd left and then right at the trafic lights", "NR R NL NL L TR"),
    ("What i did was skip 2 lefts, take the 3rd, then go straight thru the lights and take the next right", "NL NL L TNR R"),
    ("we turned left at the lights then took the second left then the second right then parked on the left", "TL NL L NR R"),
    ("I always go right at the first lights, left at the second junction, then right at the second lights", "TR NL L TNR TR"),
    ("we passed three junctions, turned right at the fourth and then turned left at the lights", "NR NR NR R TL"),
    ("you'd go through the first junction, turn right at the second, and then go left at the third set of lights", "NR R TNL TNL TL"),
    ("i go straight through the lights and straight across the crossroads and then right, then the third left", "TNR NR R NL NL L"),
    ("we took the fifth right, then went left at the lights", "NR NR NR NR R TL"),
    ("I take the first left, turn right at the second lights, then the third left", "L TNR TR NL NL L"),
    ("we went right, then through two sets of lights and left at the third, then right", "R TNL TNL TL R"),
    ("I turn left at the end of the road, go through the first junction and turn right at the second, then the second left", "L NR R NL L"),
    ("we took the second left, went right at the lights, took the second left again and then the third right", "NL L TR NL L NR NR R"),
    ("Normally I skip the first right and the second right and take the third one, then turn left twice", "NR NR R L L"),
    ("we went left at the lights, right at the second lights, left at the third lights", "TL TNR TR TNL TNL TL"),
    ("I cross the first two intersections, turn left at the third, cross the next one and turn right", "NL NL L NR R"),
    ("we turned right after the second set of lights and took the third left", "TNR TNR R NL NL L"),
    ("I go through three junctions, then left, then left at the lights, then the second right", "NL NL NL L TL NR R"),
    ("we took a right at the lights, a left at the next lights, and a right at the lights after that, then the third left", "TR TL TR NL NL L"),
    ("what I do is turn left at junction number three and then right at junction number two", "NL NL L NR R"),
    ("we went straight on at two sets of lights, turned left at the third set and took the fourth right", "TNL TNL TL NR NR NR R"),
    ("i turn right twice, then left at the lights, then the fourth left", "R R TL NL NL NL L"),
    ("we turned right at the second crossroads, then left at the second crossroads, then right at the lights", "NR R NL L TR"),
    ("I went left, then through the lights, then left again, then the 3rd right", "L TNL L NR NR R"),
    ("we drove through four sets of lights and turned left at the fifth, then right at the end of the road", "TNL TNL TNL TNL TL R"),
    ("i take the second right, go through the lights, take the next left and then the third right", "NR R TNL L NR NR R"),
    ("we took the fourth right, went through two sets of lights and turned left at the third", "NR NR NR R TNL TNL TL"),
    ("I turn left at the lights and right at the lights and then left at the second junction and right at the third junction", "TL TR NL L NR NR R"),
    ("we went past the first right, took the second, went past the first left, took the second, and went right at the lights", "NR R NL L TR"),
    ("What I do is: Third left. Second right. Left at the lights.", "NL NL L NR R TL"),
    ("we always went straight over the first two crossroads, turned right at the third, and then turned left after the lights", "NR NR R TNL L"),
    ("I turn right at the lights, then left at the lights, then I take the 4th right", "TR TL NR NR NR R"),
    ("We took the third right, the fourth left", "NR NR R NL NL NL L"),
    ("i go left, left again, then right at the second lights, then the second left", "L L TNR TR NL L"),
    ("We took the second left at the lights, the second right at the lights, and then the third left", "TNL TL TNR TR NL NL L"),
    ("yesterday we skipped three lefts, took the fourth, skipped three rights, took the fourth, then went left at the lights", "NL NL NL L NR NR NR R TL"),

    # ---- long plans (10-15 tokens) ----
    ("What I do is take the second left, then the third right, left at the lights, the second right and the first left, and then through two sets of lights and right at the third", "NL L NR NR R TL NR R L TNR TNR TR"),
    ("we took the third right, then the third left, then turned right at the second set of lights, then the fourth left", "NR NR R NL NL L TNR TR NL NL NL L"),
    ("I always go through two sets of lights and turn left at the third, take the second right, then the third left, then the second right", "TNL TNL TL NR R NL NL L NR R"),
    ("yesterday we turned left at the lights, took the third right, the second left, went right at the lights and then took the fourth left", "TL NR NR R NL L TR NL NL NL L"),
    ("we went through four junctions, turned right at the fifth, then left at the second set of lights, then the third right", "NR NR NR NR R TNL TL NR NR R"),
    ("what I do is: 2nd right, 3rd left, right at the lights, 2nd left, 2nd right, left at the lights", "NR R NL NL L TR NL L NR R TL"),
    ("I take the first right, then the fourth left, then straight through three sets of lights and right at the fourth, then left", "R NL NL NL L TNR TNR TNR TR L"),
    ("we drove to the end of the road and went left, took the third right, turned left at the third set of lights, then took the second right and the second left", "L NR NR R TNL TNL TL NR R NL L"),
    ("i turn right at the lights, take the fifth left, then the fourth right, then left at the lights", "TR NL NL NL NL L NR NR NR R TL"),
    ("we skipped the first two rights, took the third, skipped the first three lefts, took the fourth, and then turned right at the second lights and then left at the end of the road", "NR NR R NL NL NL L TNR TR L"),
    ("You'd go left at the crossroads, right at the second junction, left at the third, right at the fourth and then left at the lights", "L NR R NL NL L NR NR NR R TL"),
    ("I go straight through the first three junctions, turn left at the fourth, go through two sets of lights, turn right at the third set and then take the second left and the third right", "NL NL NL L TNR TNR TR NL L NR NR R"),
    ("we took the second left, then the second right, then the second left, then the second right, then left at the lights, then right at the next lights", "NL L NR R NL L NR R TL TR"),
    ("last time we went left, then the third right, then straight through the lights, left at the next lights, then the fifth right", "L NR NR R TNL TL NR NR NR NR R"),
    ("What I usually do is skip the first left, take the second, turn right at the lights, go through the next three sets of lights, turn left at the fourth and then take the third right", "NL L TR TNL TNL TNL TL NR NR R"),
    ("we turned right at the 3rd junction, left at the 3rd junction, right at the 3rd junction and left at the 2nd junction", "NR NR R NL NL L NR NR R NL L"),
    ("I take the first right, then the first left, then right at the lights, left at the lights, then the second right, the second left, then the third right", "R L TR TL NR R NL L NR NR R"),
    ("we went through two junctions, turned left at the third, through two sets of lights, right at the third set, through another junction and left at the next one, then the fourth right", "NL NL L TNR TNR TR NL L NR NR NR R"),
    ("i go right at the lights, left at the lights, right at the lights, left at the lights and then right at the third junction, left at the second, then right at the end of the road", "TR TL TR TL NR NR R NL L R"),
    ("we took the fourth left, then the fourth right, then the third left", "NL NL NL L NR NR NR R NL NL L"),
    ("What I did was turn left after the lights, take the third right, turn left at the second lights, then take the second right and the first left and park on the left", "TNL L NR NR R TNL TL NR R L"),
    ("we passed three sets of lights, turned right at the fourth, took the third left, passed two sets of lights and turned right at the third, then we took the second left", "TNR TNR TNR TR NL NL L TNR TNR TR NL L"),
    ("I turn right, then left at the third junction, then right at the lights, then the fourth left, then left again at the lights", "R NL NL L TR NL NL NL L TL"),
    ("yesterday we skipped the first right, took the second right, went left at the lights, went through the next two sets of lights and turned right at the third, then took the third left, then the next right", "NR R TL TNR TNR TR NL NL L R"),
    ("we took the second left, the third right, the fourth left, and the fifth right", "NL L NR NR R NL NL NL L NR NR NR NR R"),
    ("you'd go straight through the lights and take the next left, then through the lights again and take the next right, then the third left and the third right", "TNL L TNR R NL NL L NR NR R"),
    ("I take the first left, then the first right, then the first left again, then right at the lights, then left at the lights, then the second right, then the second left and right at the end of the road", "L R L TR TL NR R NL L R"),
    ("We go through four sets of lights and turn right at the fifth, then take the fourth left and then the fourth right", "TNR TNR TNR TNR TR NL NL NL L NR NR NR R"),
    ("what i did: left at the 2nd lights, right at the 2nd junction, left at the 3rd junction, right at the 3rd lights", "TNL TL NR R NL NL L TNR TNR TR"),
    ("we turned right at the end of the road, took the fifth left, turned right at the lights, took the third left and then the second right", "R NL NL NL NL L TR NL NL L NR R"),
    ("i usually take the third right, then the third left, then go straight through the next two sets of lights and turn left after them, then the third right", "NR NR R NL NL L TNL TNL L NR NR R"),
    ("we went right at the first junction, left at the second junction, right at the third junction, then left at the lights, right at the next lights and left at the second set of lights", "R NL L NR NR R TL TR TNL TL"),
    ("What I do every morning is turn left at the lights, go through three junctions and turn right at the fourth, then left at the second set of lights, then right, then left, then right at the lights", "TL NR NR NR R TNL TL R L TR"),
    ("so we took the second left, the second right, the third left, the third right, and then a left at the lights", "NL L NR R NL NL L NR NR R TL"),
    ("I go left, right, left at the lights, right at the lights, then the third left, the second right and the first left", "L R TL TR NL NL L NR R L"),
    ("we skipped the first four lefts, took the fifth, then skipped two rights and took the third, then turned left at the lights and right at the lights", "NL NL NL NL L NR NR R TL TR"),
    ("I turn right at the fourth set of lights, then take the fourth left, then left again at the third set of lights", "TNR TNR TNR TR NL NL NL L TNL TNL TL"),
    ("we crossed two intersections, took a left at the third, crossed three and took a right at the fourth, then crossed one and took a left at the second, then a right at the lights", "NL NL L NR NR NR R NL L TR"),
    ("you'd take the second right, then go left at the lights, then the fifth right, then left at the second lights", "NR R TL NR NR NR NR R TNL TL"),
    ("i take the third left, go through the lights and turn right after them, then take the fourth left, then turn right at the lights", "NL NL L TNR R NL NL NL L TR"),
    ("we took a left, then a right, then the second left, then the second right, then the third left, then the third right", "L R NL L NR R NL NL L NR NR R"),
    ("What I normally do is go through the first two sets of lights, turn left at the third, go through the next two junctions, take a right at the third, then left at the lights and left again at the next lights, then the second right", "TNL TNL TL NR NR R TL TL NR R"),
    ("we went straight over three crossroads, right at the fourth, straight through the lights, left at the next lights, then the fourth right", "NR NR NR R TNL TL NR NR NR R"),
    ("I take the second right, the second left, left at the lights, right at the lights, the second right, the second left and then right at the end of the road", "NR R NL L TL TR NR R NL L R"),
    ("we turned left at the 3rd lights, took the 3rd right, turned left at the 3rd lights again and took the 3rd right again", "TNL TNL TL NR NR R TNL TNL TL NR NR R"),
    ("I turned right, took the fifth left, turned right at the fourth set of lights and took the third left", "R NL NL NL NL L TNR TNR TNR TR NL NL L"),
    ("we went left at the lights, right at the lights, left at the lights, through the next two sets of lights, right at the third, then the fourth left, then the second right", "TL TR TL TNR TNR TR NL NL NL L NR R"),
    ("you'd skip the first three rights and take the fourth, skip the first three lefts and take the fourth, then turn right at the fourth set of lights", "NR NR NR R NL NL NL L TNR TNR TNR TR"),
    ("i turn left, then the fifth right, then the fifth left, then right at the lights", "L NR NR NR NR R NL NL NL NL L TR"),
    ("we took the 2nd left, went through 3 sets of lights and turned right at the 4th, took the 3rd left, then the 4th right, then left at the lights", "NL L TNR TNR TNR TR NL NL L NR NR NR R TL"),
    ("What I always do is turn right at the end of the road, go through the next four junctions and turn left at the fifth, then the fourth right, then right at the lights, then left", "R NL NL NL NL L NR NR NR R TR L"),
    ("we turned left at the second set of lights, right at the third set of lights, left at the second junction, right at the fourth junction and left at the lights", "TNL TL TNR TNR TR NL L NR NR NR R TL"),
    ("first I take the second right, then the third left, then the fourth right, then the fifth left", "NR R NL NL L NR NR NR R NL NL NL NL L"),
    ("we took the first left, the second right, the third left, the fourth right and the first left, then right at the lights", "L NR R NL NL L NR NR NR R L TR"),
    ("i go right at the lights, left after the next lights, then the third right, then through two junctions and left at the third, then right at the lights", "TR TNL L NR NR R NL NL L TR"),
    ("we went straight through five junctions and turned right at the sixth, then left at the fourth junction, then right at the lights", "NR NR NR NR NR R NL NL NL L TR"),
    ("What I do is take the third left, the third right, then the third left, the third right and then the third left", "NL NL L NR NR R NL NL L NR NR R NL NL L"),
    ("we turned right at the fifth set of lights, left at the fifth set of lights, and right at the second set", "TNR TNR TNR TNR TR TNL TNL TNL TNL TL TNR TR"),
    ("i take the first right, the first left, right at the lights, left at the lights, first right, first left, right at the lights, left at the lights, then the second right", "R L TR TL R L TR TL NR R"),
    ("we skipped the first right, took the second, skipped two lefts, took the third, went through the lights and right after them, then left at the next lights and the second right", "NR R NL NL L TNR R TL NR R"),
    ("honestly what I do is left, then the 2nd right, then left at the lights, then straight thru 2 sets of lights and right at the 3rd, then the 3rd left and the 2nd right", "L NR R TL TNR TNR TR NL NL L NR R"),
    ("we went right at the end of the road, left at the lights, the fourth right, the fourth left, and right at the lights", "R TL NR NR NR R NL NL NL L TR"),
    ("I go through the lights, turn left at the next junction, go through the next lights, turn right at the junction after that, then the fourth left, then the third right", "TNL L TNR R NL NL NL L NR NR R"),
]

HANDWRITTEN_V25_NO_BEHAVIOUR: list[str] = [
    "we just followed the road for about ten minutes and it was on the left",
    "I always follow the signs for the city centre and park behind the library",
    "what I do is stay on this road for about 5 km and then you're there",
    "we drove along the river for a couple of miles and stopped outside the cafe",
    "you'd keep following the main road round the bend and the house is on the right",
    "I usually just follow the road past the church and park on the left, thanks",
    "we carried on past the school and the petrol station, then we parked on the right",
    "honestly I just follow the road all the way to the car park",
    "we drove for about 20 minutes along the coast road and it was on our right",
    "I follow the signs to the airport and drop you off at departures",
    "you'd go along this road for about half a mile, the shop is on the left",
    "we kept driving past the football ground and the hotel is on the right",
    "what I do is just follow the road over the bridge and pull in on the left",
    "we went about 300 metres and stopped by the bakery",
    "I drive along the high street for two minutes and that's it, we're there",
    "please just follow the road like we always do, it's the third house on the left",
    "we followed the road round the bend to the left and parked outside the church",
    "I always follow the signs for the motorway and then it's about an hour",
    "you'd carry on past the hospital and our building is on the right, thanks",
    "we just drove along the main road past the park and stopped at the gates",
    "um, I just follow this road up the hill and the entrance is on your left",
]
