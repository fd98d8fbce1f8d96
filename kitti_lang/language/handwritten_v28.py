"""Hand-written validation set v28: 372 route instructions with gold Table I encodings, and 22 that name no
junction decision (must be refused).

A **validation split**, like v3-val and the other hand-written validation sets: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 11 from the conventions of :mod:`kitti_lang.language.tokens` and the
paper alone, without seeing any other hand-written set or project file, as Scottish, Irish, Welsh, Australian, New
Zealand, South African and Caribbean drivers say it their way. It was measured once, with the gold as written,
before anything was changed for it: 355/372 (95.43 %) at 5101db8 (notes of session 11; that commit already held the
readings made for v17-v24).

The writer's own notes follow.

Hand-written validation set v28 (draft).

Author: a helper session of kitti-lang, 2026-12-22

Style
-----
Route directions as spoken (or typed into a phone) by drivers from Scotland, Ireland, Wales,
Australia, New Zealand, South Africa and the Caribbean, each with their local ways of giving
directions: "go on up to the lights and take a left", "take the second on your left there",
"hang a left at the lights mate", "chuck a right", "swing right", "keep her lit", "you'll come
to a T", "the next turn-off on your right", "carry on through the next set", "robots" and
"stop street" (South Africa), "stoplight", "tek di / mek a / den" (Caribbean), "tae / ye /
efter / dinnae" (Scotland), "so / grand / sure" (Ireland), "by there / tidy / look / now"
(Wales), "sweet as / eh / bro / chur" (New Zealand), "give way" signs as filler. Typos,
missing capitals and loose punctuation appear as such writers produce them.

Sources used
------------
Only the module docstring of kitti_lang/language/tokens.py (tokens L R NL NR TL TR TNL TNR and
conventions 1-10) and the paper shared/paper/talk-to-the-vehicle.txt (Tables I and II,
Section III.A). No other file of the project was opened, and no encoder, model or parser of
the project was run on these sentences. Python was used only to check token spelling, the
1-15 length range and duplicate texts.

Rules written under
-------------------
* Only items whose encoding follows unambiguously from conventions 1-10 plus the choices below;
  no roundabouts, U-turns, forks, lanes, "bear left/right", exits or hypotheticals.
* Gold is worked out by hand one junction decision at a time; 1 to 15 tokens.
* Landmarks (pub, chippy, servo, dairy, church, chapel, Spar, Engen, rum shop, ...) never count
  as junctions; distances, times, "follow the road", bends and sign-following are travel.
* Arrival remarks ("it's on yer left", "you're there", "yuh reach", "that's you") emit nothing
  even though they name a side.
* Counting restarts after every turn (paper: "take second right and then third left" =
  NR R NL NL L). After a pass of one kind, what follows is phrased with "next" or with an
  ordinal of the same kind counting from the start (convention 3). Items that would need
  counting across a pass of the other kind (e.g. "go through the lights, then the second left")
  were left out.
* Runs of three or more turns with rising ordinals ("first left, second right, third left")
  were avoided, since a reader could take them as one running count; only the paper's own
  two-turn pattern ("second right and then third left") is used.
* No two texts are identical after lowercasing and stripping punctuation.

Convention choices (where the tokens.py docstring leaves room), applied throughout
------------------------------------------------------------------------------------
C1  Signal words: "lights", "set / lot of lights", "the next set", "traffic light(s)",
    "stoplight", "robot(s)" are a traffic signal (T tokens). Every other junction word --
    junction, crossroads, intersection, turn-off, turning, corner, stop street, "a T",
    "T-junction", "the give way", "the end of the road / street", "the bottom" -- is a plain
    junction (L R NL NR).
C2  Turn verbs: take, turn (off), go, hang, swing, chuck, hook, head, tek, mek all mean a turn.
    "the Nth on your left", "the Nth turn-off / turning / corner on the left" = the Nth left
    (convention 1). "Turn left at the Nth turn-off / stop street" = (N-1) x NL, then L.
    Caribbean "a next left" = another left = L. "then it's the Nth right" (after "then", or
    opening the instruction) is an instruction to take the Nth right.
C3  "you'll come to a T, go left", "left at the T", "at the end of the road go right", "give way
    at the bottom, then hang a right" = L / R (like convention 5's "continue until the end of
    the road and turn right" = R). "a right at the next T" = R.
C4  A turn at or by a landmark ("right at the pub", "left by the church", "left at the junction
    by the Spar") is the first turn of that side: L / R. "past the X" is travel.
C5  Travel emits nothing: "keep her lit", "carry on", "keep going", "go on up / down", "head
    up", "go straight down", "follow the road", "drive on", "down to the end". "Go on up to the
    lights and take a left" = TL; "carry on until you get to the robot and turn right" = TR.
C6  Going straight through a junction or signal ("straight through / over / across / on at",
    "go through", "carry on through", "keep her lit through", "go past the first lights",
    "don't turn at", "without turning") emits N? / TN? with the side of convention 4; arrival
    sides are not turns and are ignored when finding that side (convention 6).
C7  "the (next) left after the lights", "the left just after the robot", "right after the
    lights" = TN? then L / R (convention 2); "right after the second set of lights" =
    TNR TNR R.
C8  After a pass of the other kind only "next" (or "the left after it") is used; it counts from
    the passed junction: "go through the lights and take the next left" = TNL L.
C9  "the one after (that)", "the set after (that)", "the next one", "the lights after that"
    refer to the kind just named and mean the next one of that kind: "straight through the next
    set and right at the set after that" = TNR TR.
C10 Ordinals after a turn count from that turn: in "left at the lights, then right at the
    third set of lights" the third set is the third one met after the left turn (TL TNR TNR TR).
C11 "the Nth set / lot of lights", "the Nth robot / stoplight" = (N-1) x TN?, then T?
    (convention 2); "pass / go through K sets of lights and turn left at the (K+1)th / next
    set" = K x TNL, TL.
C12 Trailing corrections ("the third left, not the first or the second") add nothing
    (convention 3). "the next two lefts" = L L; "right at the next two sets of lights" = TR TR
    (convention 9).
C13 Filler emits nothing: "mate", "bro", "sweet as", "she'll be right", "lovely", "tidy",
    "ja", "eish", "shame", "so", "mind the give way", "there's a give way at the end of it".
    An opening "Right," / "Right so," / "Righto," followed by a pause-word or a new clause
    ("Right, listen:", "Right, here's how:", "Right so, take ...", "Righto mate, skip ...") is
    an interjection, not a turn; a real opening turn is always "Right at ..." / "Go right".
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    'take the next two lefts',
})

HANDWRITTEN_V28: list[tuple[str, str]] = [
    # ---------------------------------------------------------------- Scotland
    ("Go on up tae the lights and hang a left.", "TL"),
    ("Take the second on yer right there, son.", "NR R"),
    ("Keep going till ye hit the T and go right, then it's the first left.", "R L"),
    ("Right at the lights, left at the next lights, then straight on through the crossroads "
     "and it's on yer left.", "TR TL NL"),
    ("Ye want the third left, it's a wee road by the church.", "NL NL L"),
    ("Go through two sets of lights an turn right at the third.", "TNR TNR TR"),
    ("Left at the end of the road, then second right, then left again at the lights.",
     "L NR R TL"),
    ("Och it's easy, first right, first left, then right at the lights.", "R L TR"),
    ("Carry on straight through the first junction and take the left at the second.", "NL L"),
    ("Don't take the first turning on the right, take the next one.", "NR R"),
    ("Aye, turn right at the lights and that's you.", "TR"),
    ("Past the Co-op take the next left, then the next right, then hang a left at the lights.",
     "L R TL"),
    ("Straight over at the crossroads, straight over at the next one, then right.", "NR NR R"),
    ("It's the fourth turning on yer left, count them, four.", "NL NL NL L"),
    ("Follow the road round the bend, then take the first right and the second left.",
     "R NL L"),
    ("Turn left at the third set of lights.", "TNL TNL TL"),
    ("At the lights go left, then ye'll come to a T, go right there, then take the second left, "
     "straight through the next lights and it's the next right after.", "TL R NL L TNR R"),
    ("Keep going past the school and take the left just after the lights.", "TNL L"),
    ("Take a wee right at the next junction.", "R"),
    ("Second left, then first right, then second left again.", "NL L R NL L"),
    ("Go left, then left again, then right.", "L L R"),
    ("Turn right twice then left at the lights.", "R R TL"),
    ("Miss the first two rights and take the third.", "NR NR R"),
    ("Go straight through the lights, dinnae turn there, then right at the next junction.",
     "TNR R"),
    ("Take the next left, go through the lights, take the next right, then left at the lights, "
     "then straight through the next two junctions and right at the third, then left at the T.",
     "L TNR R TL NR NR R L"),
    ("Right, listen: second left, first right, third left, then right at the lights, then left "
     "at the next set, and ye're there.", "NL L R NL NL L TR TL"),
    ("Take the third right, then the second left, then the third right again, and at the "
     "lights go left.", "NR NR R NL L NR NR R TL"),
    ("Go through the first two sets of lights and turn left at the third, then take the second "
     "right, then the third left, right at the end o the road, then straight on through the "
     "next lights and it's on yer right.", "TNL TNL TL NR R NL NL L R TNR"),
    ("Ach, just hang a right at the chippy.", "R"),
    ("Go doon the brae and take the first left at the bottom.", "L"),
    ("Go straight on at the first lights, left at the second lights, then right at the next "
     "lights.", "TNL TL TR"),
    ("Take the left at the T, then the first right, and the second left efter that.",
     "L R NL L"),
    ("Right, here's how: take the second left, then right at the lights, go straight through "
     "the next two junctions, turn left at the third, then hang a right, take the second left, "
     "and go left again at the lights.", "NL L TR NL NL L R NL L TL"),
    ("Frae the station it's third left, second right, then straight through three sets of "
     "lights and right at the fourth set, then first left.", "NL NL L NR R TNR TNR TNR TR L"),
    ("Hang a right at the lights, then it's the second left, jist before the Tesco.",
     "TR NL L"),
    ("Och, dinnae take the first left, it's the next one ye want.", "NL L"),
    ("Turn left at the second crossroads.", "NL L"),
    ("Aye, go right, then right again, then first left efter the bridge.", "R R L"),
    ("Left at the T, straight through the lights, and take the next left efter them.",
     "L TNL L"),
    ("Go through the lights at the Cross and turn left at the next lights.", "TNL TL"),
    ("Take the fifth right, it's a long road mind.", "NR NR NR NR R"),
    ("Take the third on the right, then first left, then ye're there.", "NR NR R L"),
    ("Go right at the T, through the next lights, and left at the lights efter that.",
     "R TNL TL"),
    ("Take the next left efter the lights.", "TNL L"),
    ("Go doon tae the lights and turn right, then go through the next two sets of lights an "
     "turn left at the third set, take the second right efter that, then the third left, then "
     "hang a right at the T, and it's the wee hoose on the corner.",
     "TR TNL TNL TL NR R NL NL L R"),
    ("Skip the first two lefts and take the third, then skip the first right and take the next "
     "one, then left at the lights, then right at the second lights, then the fourth left.",
     "NL NL L NR R TL TNR TR NL NL NL L"),
    ("Now, pass the first two sets of lights, left at the third set, pass the next two "
     "junctions, right at the third, pass two lefts, take the third left, then right at the "
     "lights.", "TNL TNL TL NR NR R NL NL L TR"),
    ("Take the third left, then the third right, then the third left again, then the third "
     "right again, then left at the third set o lights.",
     "NL NL L NR NR R NL NL L NR NR R TNL TNL TL"),
    ("Ye go left at the lights, then right, then left, then right, then left, then right at the "
     "lights, then left at the next lights, then the second right.", "TL R L R L TR TL NR R"),
    ("Aye, just follow the road tae the lights and go straight through, then take the next "
     "left ye come tae.", "TNL L"),
    ("Ye'll come tae a T, go left, then first right, then left at the lights, then right at "
     "the lights.", "L R TL TR"),
    ("Go past the first lights, past the second lights, and turn right at the third lights.",
     "TNR TNR TR"),
    ("first left efter the kirk then second right", "L NR R"),

    # ---------------------------------------------------------------- Ireland
    ("Go on up to the lights there and take a left.", "TL"),
    ("Take the second left after the church, it's grand.", "NL L"),
    ("Keep going straight, so, and take the next right.", "R"),
    ("You'll come to a T, go left, then it's the third right.", "L NR NR R"),
    ("Straight through the two sets of lights and swing right at the next set.",
     "TNR TNR TR"),
    ("Take the first right, then the first left, then the first right again, sure you can't "
     "miss it.", "R L R"),
    ("Go on through the crossroads and take the next left, then right at the lights.",
     "NL L TR"),
    ("Turn right at the second set of lights, then left at the end of the road.", "TNR TR L"),
    ("It's the third left, not the first or the second now.", "NL NL L"),
    ("Left at the lights, right at the lights after that, and then left at the next lights "
     "again.", "TL TR TL"),
    ("Head up the road a mile or so and take a right at the pub.", "R"),
    ("Go straight through the next junction and straight through the one after, then hang a "
     "left.", "NL NL L"),
    ("Take your second right and then your third left.", "NR R NL NL L"),
    ("Drive on past the petrol station, through the lights, and take the next left.", "TNL L"),
    ("Take the first left, the second right, the first left again, then right at the lights, "
     "then the second left.", "L NR R L TR NL L"),
    ("Right so, take the first right, then the third left, go on through the next two sets of "
     "lights, turn right at the third set, then the second left, and the first right after "
     "that.", "R NL NL L TNR TNR TR NL L R"),
    ("Take a right at the T and then the next left.", "R L"),
    ("Ignore the first turn-off on the left and take the next one.", "NL L"),
    ("Go left at the lights then straight through the next set and right at the set after "
     "that.", "TL TNR TR"),
    ("The third right past the GAA grounds, ya can't miss it.", "NR NR R"),
    ("Turn left at the next crossroads.", "L"),
    ("Swing right at the lights, then it's the fourth right.", "TR NR NR NR R"),
    ("Go past the first right and the second right and turn at the third right.", "NR NR R"),
    ("Go through the lights without turning left, then take the next right.", "TNL R"),
    ("Ah you just take the second left there and you're on the road.", "NL L"),
    ("Go up to the lights, go straight through, and take the next left after the lights.",
     "TNL L"),
    ("Right at the lights, left at the lights, right at the lights.", "TR TL TR"),
    ("Take the second right, then go left at the T-junction, then take the first right, then "
     "left at the second set of lights, then the third right, and you're there.",
     "NR R L R TNL TL NR NR R"),
    ("Don't turn at the first two crossroads, turn left at the third.", "NL NL L"),
    ("Okay, go up to the lights and take a right, then take the second left, then the second "
     "right, then the third left, then right at the next lights, then left at the T.",
     "TR NL L NR R NL NL L TR L"),
    ("Go straight ahead at the lights and then swing left.", "TNL L"),
    ("Go left at the lights and then it's the second right, ya can't miss it.", "TL NR R"),
    ("Take the next right and then left at the second set of lights.", "R TNL TL"),
    ("Go on straight at the crossroads and turn right at the lights.", "NR TR"),
    ("Turn left at the third turn-off.", "NL NL L"),
    ("Don't mind the first right, it's the second right you want, then left.", "NR R L"),
    ("Take a left at the lights, a right at the next lights, and a left after that.",
     "TL TR L"),
    ("Right, from the church you take the second left, go straight through the lights, take "
     "the next right, then the third left, then left at the second set of lights, then the "
     "second right and you're there.", "NL L TNR R NL NL L TNL TL NR R"),
    ("Take the fifth left, then the fifth right, then left at the lights.",
     "NL NL NL NL L NR NR NR NR R TL"),
    ("Right at the first crossroads, left at the second crossroads, right at the next lights, "
     "then go straight on through the next junction and take the left after it, then the "
     "third right, then left at the lights.", "R NL L TR NL L NR NR R TL"),
    ("Go up to the lights and turn left, go up to the next lights and turn right, then go up "
     "to the next lights and go straight through, then the next left, the second right, and "
     "the first left.", "TL TR TNL L NR R L"),
    ("Second left, second right, second left, second right, then through the lights and the "
     "next left, then right at the second lights.", "NL L NR R NL L NR R TNL L TNR TR"),
    ("Go straight through four sets of lights and turn right at the fifth set, then take the "
     "third left, then the fourth right, then the second left.",
     "TNR TNR TNR TNR TR NL NL L NR NR NR R NL L"),
    ("Go on down there to the end of the road and take a left, and then a right at the lights.",
     "L TR"),
    ("Turn off to the right at the next crossroads.", "R"),
    ("Keep going for a good bit, then it's the third left.", "NL NL L"),
    ("Ya go left, and left again, and then it's the second right.", "L L NR R"),
    ("Take the right turn at the lights and then the left after the church.", "TR L"),
    ("Go straight on through three crossroads and turn left at the fourth.", "NL NL NL L"),
    ("Go past the first left and the second left and the third left and take the fourth.",
     "NL NL NL L"),
    ("Go on up the road and take the first right, then go on up to the lights and take a left.",
     "R TL"),

    # ---------------------------------------------------------------- Wales
    ("Now then, take the second left by there, tidy.", "NL L"),
    ("Turn right at the lights, and then it's the first left, look.", "TR L"),
    ("Go up to the top of the road and go left, then second right.", "L NR R"),
    ("Straight through the first set of lights and left at the second set.", "TNL TL"),
    ("Keep on past the chapel and take the third right.", "NR NR R"),
    ("Left at the junction by the Spar, then right at the lights.", "L TR"),
    ("Take the first right, then go straight through two junctions, and then left at the next "
     "one.", "R NL NL L"),
    ("Go right at the lights, right again at the next lights, and then left.", "TR TR L"),
    ("You don't want the first left, you want the second one, see.", "NL L"),
    ("Down to the end by there, turn right, then take the next left and the next left again.",
     "R L L"),
    ("Turn right at the third junction, then stop by the post office.", "NR NR R"),
    ("At the lights turn left, go straight through the next two sets of lights, then turn right "
     "at the third set.", "TL TNR TNR TR"),
    ("Take the left after the lights.", "TNL L"),
    ("Right, from the school take the second left, then the first right, then go straight "
     "through the next lights and take the next right, then left at the second set of lights "
     "and the third right after that.", "NL L R TNR R TNL TL NR NR R"),
    ("Hang on, it's the first right, not the second.", "R"),
    ("Go left twice, then right at the lights.", "L L TR"),
    ("Straight across the crossroads and take a right at the lights.", "NR TR"),
    ("In a minute now you'll want the second right, then left at the lights.", "NR R TL"),
    ("Follow the road over the bridge and take the next left, then the third left.",
     "L NL NL L"),
    ("Go past the first lights and turn right at the second lights, then right again.",
     "TNR TR R"),
    ("Lush, just go straight on at the crossroads then the next left.", "NL L"),
    ("Take the fourth left and then the third right.", "NL NL NL L NR NR R"),
    ("Turn left at the lights by the rugby club, then take the second right, then the second "
     "left.", "TL NR R NL L"),
    ("Out of the car park go left, then right at the lights, second left, second right, then "
     "through two sets of lights and left at the third, then first right, and it's on the left "
     "there.", "L TR NL L NR R TNL TNL TL R"),
    ("Go straight at the next junction and then turn left at the lights.", "NL TL"),
    ("Now, left at the lights by the Co-op, then third right, tidy.", "TL NR NR R"),
    ("Go straight through the two junctions and right at the third one, now.", "NR NR R"),
    ("Turn right after the second set of lights.", "TNR TNR R"),
    ("Over the bridge, first left, then right at the lights, then straight through the next "
     "lights and take the next left.", "L TR TNL L"),
    ("Go left at the T, then straight through the next junction and left again.", "L NL L"),
    ("From the chip shop go right, then the third left, then straight through the next lights "
     "and take the next left, then the second right, then right at the lights and then the "
     "fourth left.", "R NL NL L TNL L NR R TR NL NL NL L"),
    ("Go left at the lights, right at the lights, left at the lights, then right at the third "
     "set of lights, then left at the next set, then the second right, and then the third left "
     "by there.", "TL TR TL TNR TNR TR TL NR R NL NL L"),
    ("Take the second right, the third right, the second right again and then the fourth "
     "right, then go left at the lights.", "NR R NR NR R NR R NR NR NR R TL"),
    ("Right at the lights, left at the third junction, right at the second junction, left at "
     "the fourth junction, then right at the lights, and you'll see it on the left.",
     "TR NL NL L NR R NL NL NL L TR"),
    ("Go right at the lights and right again at the lights after, then take the fifth left, "
     "then the fourth right, then straight through the next two sets of lights and left at "
     "the third.", "TR TR NL NL NL NL L NR NR NR R TNL TNL TL"),
    ("Go on up there to the lights, turn right, then take the second on the left by the "
     "chapel.", "TR NL L"),
    ("Turn right at the lights, now, then right again at the next lights.", "TR TR"),
    ("Third left after the bridge, then right at the T.", "NL NL L R"),
    ("Second right past the garage, then first left, then the second right again, lovely.",
     "NR R L NR R"),
    ("Take the first left, now, then the first left again, then straight through the lights "
     "and right after the lights.", "L L TNR R"),

    # ---------------------------------------------------------------- Australia
    ("Hang a left at the lights mate.", "TL"),
    ("Chuck a right at the next intersection.", "R"),
    ("Go past the servo and take the second left.", "NL L"),
    ("Straight through the first two sets of lights and hang a right at the third.",
     "TNR TNR TR"),
    ("Take the third left, then hook a right at the lights.", "NL NL L TR"),
    ("Keep her lit for a couple of k's and chuck a left at the pub.", "L"),
    ("Left at the T, then the next right, then left at the lights, easy.", "L R TL"),
    ("Skip the first two turn-offs on your right and take the third.", "NR NR R"),
    ("Chuck a left, then a right, then another left, then right at the lights.", "L R L TR"),
    ("Go through the next set of lights and it's the next left after that.", "TNL L"),
    ("Second right, mate, then first left.", "NR R L"),
    ("Go right at the end of the street, then straight through the lights, then left at the "
     "next lights.", "R TNL TL"),
    ("Righto, chuck a left at the lights, take the second right, the first left, the third "
     "right, go straight through the next lights and hang a left at the set after.",
     "TL NR R L NR NR R TNL TL"),
    ("Take the second left, the second right, the second left again, then the third right, "
     "then left at the second set of lights.", "NL L NR R NL L NR NR R TNL TL"),
    ("Turn left at the fourth intersection.", "NL NL NL L"),
    ("Pass the first left and take the second, then hang a right.", "NL L R"),
    ("Keep her lit through the next set of lights, then chuck a right.", "TNR R"),
    ("Don't turn at the first lights, turn right at the second lights.", "TNR TR"),
    ("Hang a right, another right, then a left.", "R R L"),
    ("Take the next two lefts.", "L L"),
    ("Right at the next two sets of lights.", "TR TR"),
    ("Just chuck a left at the bottlo and she'll be right.", "L"),
    ("Hook a right at the lights by the shops, then the third left.", "TR NL NL L"),
    ("Head down to the T and hang a right, then take the next left.", "R L"),
    ("Drive straight through three sets of lights and turn left at the fourth.",
     "TNL TNL TNL TL"),
    ("First left after the footy ground, then first right.", "L R"),
    ("Righto, from the servo hang a left, second right, straight through two sets of lights, "
     "left at the third set, then the third right, then straight at the next intersection and "
     "take the next left, and you're there.", "L NR R TNL TNL TL NR NR R NL L"),
    ("Take the first right and then hang a left at the second set of lights.", "R TNL TL"),
    ("Chuck a left at the lights, chuck another left at the next lights, then a right.",
     "TL TL R"),
    ("Don't take the first left, mate, it's the one after.", "NL L"),
    ("Go straight through the intersection and then the next right.", "NR R"),
    ("Hook a left at the second intersection, then a right at the lights.", "NL L TR"),
    ("Head up past the Maccas and swing right at the lights.", "TR"),
    ("Go right, then straight through the lights, then hang a left at the T.", "R TNL L"),
    ("Take the fourth left, then the first right, then left at the lights.",
     "NL NL NL L R TL"),
    ("Skip the first set of lights and chuck a left at the next set.", "TNL TL"),
    ("Right at the lights, then pass two lefts and take the third.", "TR NL NL L"),
    ("Chuck a right, then a left, then a right, then left at the lights, then right at the "
     "second set of lights, then the third left, then the second right.",
     "R L R TL TNR TR NL NL L NR R"),
    ("Straight through the first three sets of lights, hang a left at the fourth, then take "
     "the third right, then swing left at the T, then the second left, then the next right.",
     "TNL TNL TNL TL NR NR R L NL L R"),
    ("Righto mate, skip the first three lefts and take the fourth, hang a right at the lights, "
     "then the second left, then the third right, then right at the T.",
     "NL NL NL L TR NL L NR NR R R"),
    ("Take the third left, then straight through two sets of lights, chuck a right at the third "
     "set, then the fourth left, then hang a right at the T, then the next left and the next "
     "right.", "NL NL L TNR TNR TR NL NL NL L R L R"),
    ("Hang a left at the lights, right at the next lights, then the fourth left, then straight "
     "through three intersections and right at the fourth, then left at the T.",
     "TL TR NL NL NL L NR NR NR R L"),
    ("Chuck a left at the T, then skip the first two rights and take the third, then left at "
     "the lights, then skip the next lights and chuck a right at the set after, then the next "
     "left.", "L NR NR R TL TNR TR L"),
    ("Keep her lit through two sets of lights, then hang a left at the third.", "TNL TNL TL"),
    ("Keep her lit till the T, then swing left.", "L"),
    ("Hang a left at the lights mate, then mind the give way and swing right.", "TL R"),
    ("Hang a right at the second lot of lights, then chuck a left, then another left.",
     "TNR TR L L"),
    ("Mate, straight through the first intersection, right at the second, left at the lights.",
     "NR R TL"),
    ("Take the third right, then the next left, then straight through the next intersection "
     "and chuck a right at the one after.", "NR NR R L NR R"),
    ("Go left, then straight through two sets of lights and swing right at the next set, then "
     "the second left.", "L TNR TNR TR NL L"),
    ("hang a right then second left mate", "R NL L"),
    ("TAKE THE SECOND LEFT MATE", "NL L"),
    ("go thru the lights n take the nxt right", "TNR R"),

    # ---------------------------------------------------------------- New Zealand
    ("Take the second on your left there, bro.", "NL L"),
    ("Go right at the lights, then it's the first left past the dairy.", "TR L"),
    ("Head up to the T and swing right, sweet as.", "R"),
    ("Through the lights, then take the next right, eh.", "TNR R"),
    ("Third right, then left at the lights.", "NR NR R TL"),
    ("Go past the first two lefts, take the third.", "NL NL L"),
    ("Left at the second set of lights, then the next right, then the second left.",
     "TNL TL R NL L"),
    ("Swing left at the lights, then go straight at the next two intersections and take a "
     "right at the third.", "TL NR NR R"),
    ("Chur, first left then second right.", "L NR R"),
    ("Keep going past the marae and take the next right.", "R"),
    ("Right at the lights, then left at the T, then right at the next lights.", "TR L TR"),
    ("Take the fourth right.", "NR NR NR R"),
    ("Go straight through two sets of lights then hang a left.", "TNL TNL L"),
    ("Nah not the first left, the second one, eh.", "NL L"),
    ("Swing right, then left, then right again at the lights.", "R L TR"),
    ("Left at the third intersection and then right at the second.", "NL NL L NR R"),
    ("Go through the lights, through the next lights, and left at the set after that.",
     "TNL TNL TL"),
    ("Ok so from the dairy take the third left, then right at the lights, then the second left, "
     "the first right, straight through the next two lights and left at the third lot, and "
     "she's on the right.", "NL NL L TR NL L R TNL TNL TL"),
    ("Take a left at the T and a right at the next T.", "L R"),
    ("Go down past the school, swing left at the lights, and take the first on your right "
     "after that.", "TL R"),
    ("Straight at the first intersection, left at the second.", "NL L"),
    ("Take the next right then the third left, then right at the lights, then second left, then "
     "left again at the next lights.", "R NL NL L TR NL L TL"),
    ("Ok bro, second left, third right, left at the lights, second right, then through "
     "three sets of lights and right at the next set after that.",
     "NL L NR NR R TL NR R TNR TNR TNR TR"),
    ("Swing left at the second set of lights.", "TNL TL"),
    ("Right at the T, then third left, sweet.", "R NL NL L"),
    ("Go straight through the first intersection and take a right at the next one.", "NR R"),
    ("Go past the domain and turn right at the third lot of lights.", "TNR TNR TR"),
    ("Take the next left, the next right, the next left and the next right.", "L R L R"),
    ("From the school go left, second right, left at the lights, then straight through two "
     "intersections and right at the third, then the second left, then right at the T.",
     "L NR R TL NR NR R NL L R"),
    ("Take the left at the lights, then the second left, then the second left again, then the "
     "right at the next lights, then the third right, then straight through the next lights and "
     "left at the set after.", "TL NL L NL L TR NR NR R TNL TL"),
    ("Left, left, right, left at the lights, right at the lights, then the second left and the "
     "second right.", "L L R TL TR NL L NR R"),
    ("Swing left, then fourth right, then second left, then third right, then left at the "
     "lights.", "L NR NR NR R NL L NR NR R TL"),
    ("First right, then skip two lefts and take the third, then skip the first right and take "
     "the second, then left at the lights, then through two sets of lights and right at the "
     "next set.", "R NL NL L NR R TL TNR TNR TR"),
    ("Left at the lights, yeah, then next right, then next left.", "TL R L"),
    ("Keep going past the rugby club and take the second on your right.", "NR R"),
    ("Head straight through the next intersection then swing left.", "NL L"),
    ("Go through the lights and swing left at the next intersection.", "TNL L"),
    ("Swing right at the lights, swing right again at the next lights, then swing left at the "
     "T.", "TR TR L"),
    ("Right at the T, second left, straight through two sets of lights, swing right at the "
     "third set.", "R NL L TNR TNR TR"),
    ("swing left at the lights then swing right at the next set", "TL TR"),
    ("Swing right at the third set of lights, then hang a left at the second intersection.",
     "TNR TNR TR NL L"),

    # ---------------------------------------------------------------- South Africa
    ("At the robots turn left.", "TL"),
    ("Go through two robots and turn right at the third robot.", "TNR TNR TR"),
    ("Take the second left after the garage, then at the robot go right.", "NL L TR"),
    ("Turn right at the next robot, then left at the next robot.", "TR TL"),
    ("Go straight at the first robot and left at the second one.", "TNL TL"),
    ("Ja, just go straight through the robots and then take the next right.", "TNR R"),
    ("Turn left at the third robot, then take the first right.", "TNL TNL TL R"),
    ("At the robot by the Engen, go left, then second right.", "TL NR R"),
    ("Go past the first two robots and turn left at the third one.", "TNL TNL TL"),
    ("Shame, it's easy: first right, then left at the robots.", "R TL"),
    ("Skip the first left and take the second, then right at the robot.", "NL L TR"),
    ("Just carry on until you get to the robot and turn right there.", "TR"),
    ("Turn right after the robot.", "TNR R"),
    ("Go straight over two intersections and left at the next robot.", "NL NL TL"),
    ("Right at the robot, right at the next robot, then the third left.", "TR TR NL NL L"),
    ("Eish, you take the fourth left, hey.", "NL NL NL L"),
    ("From the mall go left at the robots, then the second right, then straight through two "
     "robots and left at the third robot, then the second right, then left at the T, and the "
     "house is on the left.", "TL NR R TNL TNL TL NR R L"),
    ("Ok listen, at the first robot go right, then take the third left, then the second right, "
     "then at the second robot go left, then the first right, then right at the robot, and "
     "then the second left.", "TR NL NL L NR R TNL TL R TR NL L"),
    ("Go left at the stop street, then right at the robots.", "L TR"),
    ("Go through the robot and take the next left.", "TNL L"),
    ("Just after the robots, turn right.", "TNR R"),
    ("Turn left, then left again at the robot, then right.", "L TL R"),
    ("At the second stop street turn right.", "NR R"),
    ("Don't turn at the first robot, go straight, then turn left at the second robot.",
     "TNL TL"),
    ("Take the third right, then left at the robot, then the next right.", "NR NR R TL R"),
    ("Right at the robots, left at the robots, and straight through the next robots, then it's "
     "the next left.", "TR TL TNL L"),
    ("Left at the robot, then the third right, then left at the next robot.",
     "TL NR NR R TL"),
    ("Go straight at the robot and turn right at the stop street.", "TNR R"),
    ("Go through the robots, past the Spar, and take the next left.", "TNL L"),
    ("At the first robot turn left, then at the next robot turn left again, then take the "
     "second right, then the third left, then go straight through two robots and turn right at "
     "the third robot.", "TL TL NR R NL NL L TNR TNR TR"),
    ("Turn right at the robot, left at the next robot, right at the stop street, left at the "
     "second stop street, then straight through three robots and left at the fourth one, then "
     "the first right.", "TR TL R NL L TNL TNL TNL TL R"),
    ("Go through the first robot, turn left at the second robot, then take the third right, "
     "then go through the next two robots and turn right at the third, then the second left, "
     "then left at the T.", "TNL TL NR NR R TNR TNR TR NL L L"),
    ("Turn left at the fourth robot, then turn right at the third robot, then the second left.",
     "TNL TNL TNL TL TNR TNR TR NL L"),
    ("From the garage: right at the robot, then the third left, then the second right, then "
     "left at the second robot, then the fourth right, and you're by the school.",
     "TR NL NL L NR R TNL TL NR NR NR R"),
    ("At the robots, turn right, then at the next robots turn right again.", "TR TR"),
    ("Go straight at the robots, then the robots after that go left.", "TNL TL"),
    ("The second robot, you turn left.", "TNL TL"),
    ("Left at the robot and then right at the robot after that, then it's the first left, ne.",
     "TL TR L"),
    ("Turn left just after the robot by the Shell.", "TNL L"),
    ("righ at the robots, then left", "TR L"),
    ("Turn right, then right again, then at the robot turn left, then second left.",
     "R R TL NL L"),
    ("From the taxi rank take the third left, then right at the robot, hey.", "NL NL L TR"),
    ("Turn left at the second robot, then right at the third robot.", "TNL TL TNR TNR TR"),
    ("Go right at the robot, then the fourth left, then right at the next robot.",
     "TR NL NL NL L TR"),
    ("Go through three robots and turn right at the fourth, then left.", "TNR TNR TNR TR L"),

    # ---------------------------------------------------------------- Caribbean
    ("Go straight down and tek di second left.", "NL L"),
    ("Mek a right at di stoplight.", "TR"),
    ("When yuh reach di T, turn left, then tek di first right.", "L R"),
    ("Pass two corners on di right and tek di third one.", "NR NR R"),
    ("Go through di lights dem and turn left at di next corner.", "TNL L"),
    ("Tek di third right, den left at di stoplight.", "NR NR R TL"),
    ("Go up to di traffic light and turn left, den right at di next light.", "TL TR"),
    ("Mek a left, mek a right, mek a next left.", "L R L"),
    ("Doh take di first left, take di second one.", "NL L"),
    ("Go straight past di rum shop and tek di fourth right.", "NR NR NR R"),
    ("Turn left at di second stoplight.", "TNL TL"),
    ("Go straight through two stoplights, and at di third one turn right.", "TNR TNR TR"),
    ("Right at di junction, left at di stoplight, den second right.", "R TL NR R"),
    ("Leave di market, tek di second left, den right at di stoplight, den di third left, den go "
     "straight through two stoplights and left at di third, den first right, den left again.",
     "NL L TR NL NL L TNL TNL TL R L"),
    ("Go down to di bottom and mek a right, den tek di next left, yuh reach.", "R L"),
    ("Straight through di crossroads, den turn left.", "NL L"),
    ("Tek a left at di stoplight, den a right at di next stoplight, den a left at di one after "
     "dat.", "TL TR TL"),
    ("Tek two rights, den a left.", "R R L"),
    ("Go straight through di first two junctions and tek a left at di third.", "NL NL L"),
    ("Tek di first left after di stoplight.", "TNL L"),
    ("Turn right at di third corner, den left at di stoplight.", "NR NR R TL"),
    ("Tek di second right, den di second left, den di second right again, den go through two "
     "stoplights and mek a left at di third, den di first right, den left at di T.",
     "NR R NL L NR R TNL TNL TL R L"),
    ("Yuh go right at di stoplight, den tek di fourth left, den di third right, den left at di "
     "next stoplight, den right again at di stoplight after dat.",
     "TR NL NL NL L NR NR R TL TR"),
    ("Tek di first right, di first left, di first right, di first left, den go straight through "
     "di stoplight and tek di next right, den di second left, den right at di stoplight, den di "
     "third left an yuh reach.", "R L R L TNR R NL L TR NL NL L"),
    ("Go straight through three stoplights, at di fourth mek a right, den tek di fifth left, "
     "den di next right.", "TNR TNR TNR TR NL NL NL NL L R"),
    ("Mek a left, den a right, den tek di third left, den straight through di stoplight, mek di "
     "next right, den di second left, den di third right.", "L R NL NL L TNR R NL L NR NR R"),
    ("Tek di left by di church, den go straight till yuh reach di T, den mek a right.", "L R"),
    ("Go right at di stoplight by di gas station.", "TR"),
    ("Yuh tek di second corner on di left.", "NL L"),
    ("Go straight through di next junction, tek di right after.", "NR R"),
    ("Tek di first right, den go down till yuh see di stoplight an turn left.", "R TL"),
    ("Tek di right at di stoplight, den di third left, den straight through di next stoplight, "
     "an tek di next right.", "TR NL NL L TNR R"),
    ("Turn left, turn left again, and turn right at di stoplight.", "L L TR"),
    ("Tek di fourth left, den mek a right at di T.", "NL NL NL L R"),
    ("Mek a right at di second stoplight, den tek di third left, den left at di T.",
     "TNR TR NL NL L L"),

    # ---------------------------------------------------------------- mixed voices, typos,
    # "turn-off", "give way" and "carry on through the next set"
    ("hang a left at teh lights then first right", "TL R"),
    ("turn lef at the T junction", "L"),
    ("take the frist left after the bridge", "L"),
    ("Straight thru two sets of lights and left at the 3rd", "TNL TNL TL"),
    ("first rite then second left", "R NL L"),
    ("go left at the lights...then right...then left again", "TL R L"),
    ("ya go right at the lights,, then 2nd left", "TR NL L"),
    ("2nd right then 3rd left", "NR R NL NL L"),
    ("When you get to the lights, go right.", "TR"),
    ("At the bottom of the hill there's a T, you go left there.", "L"),
    ("You'll pass two sets of lights; at the third, swing left.", "TNL TNL TL"),
    ("It's left, then right, then right again.", "L R R"),
    ("Just the first right, that's all.", "R"),
    ("Right at the lights and then you're on the main road, take the third left off it.",
     "TR NL NL L"),
    ("Go on down and take the second turn-off on your left.", "NL L"),
    ("Next turn-off on your right.", "R"),
    ("Take the next turn-off on your right, then the second turn-off on your left.", "R NL L"),
    ("Carry on through the next set, then swing right at the one after.", "TNR TR"),
    ("Carry on through the next set, and take the left straight after it.", "TNL L"),
    ("Go through two sets of lights without turning, then hang a left.", "TNL TNL L"),
    ("Drive through the first crossroads without turning right, then take the next right.",
     "NR R"),
    ("Give way at the bottom, then hang a right.", "R"),
    ("Take the second left, there's a give way at the end of it, then go right.", "NL L R"),
    ("Swing right at the give way, then first left.", "R L"),
    ("Take the second right, then the second left, then right at the lights.", "NR R NL L TR"),
    ("Left at the lights, then the fourth right.", "TL NR NR NR R"),
    ("Third left, second right, then left at the T.", "NL NL L NR R L"),
    ("Pass the first two turn-offs on the left, take the third, then take the second right, "
     "then left at the lights.", "NL NL L NR R TL"),
    ("Second left, second right, second left.", "NL L NR R NL L"),
    ("Left at the lights, left at the next lights, then the third right and the second left.",
     "TL TL NR NR R NL L"),
    ("First right, then go straight through the next two crossroads and turn left at the third "
     "crossroads, then right at the lights.", "R NL NL L TR"),
    ("Go straight through the crossroads and through the lights, then hang a right.",
     "NR TNR R"),
    # ---------------------------------------------------------------- more mid-length plans
    ("Second right, then straight through the lights, then the next left, then left at the T.",
     "NR R TNL L L"),
    ("Take the third left there, then go right at the lights, and the next right after that.",
     "NL NL L TR R"),
    ("Right at the T by the chapel, then the fourth left, then right again.",
     "R NL NL NL L R"),
    ("Chuck a left at the second set of lights, then a right at the third intersection.",
     "TNL TL NR NR R"),
    ("Go straight through the lights, take the next left, then the second right, then left at "
     "the T.", "TNL L NR R L"),
    ("At the robot turn right, then take the second left, then right at the next robot, then "
     "left.", "TR NL L TR L"),
    ("Tek di second left, den di second right, den mek a left at di stoplight.",
     "NL L NR R TL"),
    ("Hang a left at the second crossroads, go through the lights, and take the next right, "
     "then the next left.", "NL L TNR R L"),
    ("Go left at the lights, then skip the next two rights and take the third, then left "
     "again.", "TL NR NR R L"),
    ("Past the rugby ground take the fourth right, then left at the lights, then the next "
     "left.", "NR NR NR R TL L"),
    ("Chuck a right, then straight through three intersections and hang a left at the fourth, "
     "then right at the lights.", "R NL NL NL L TR"),
    ("Swing right at the second set of lights, then left at the second set of lights, then "
     "right.", "TNR TR TNL TL R"),
    ("Go through the first robot, left at the second robot, then the third right, then left at "
     "the stop street.", "TNL TL NR NR R L"),
    ("Tek di third left, den di third right, den straight through di stoplight an tek di next "
     "left.", "NL NL L NR NR R TNL L"),
    ("Take the second left, then the third right, then the second left again, then right at "
     "the lights.", "NL L NR NR R NL L TR"),
    ("Go right at the lights, then straight on at the next two junctions and left at the third, "
     "then right at the T, then the second left.", "TR NL NL L R NL L"),
    ("Through two sets of lights, left at the third set, then the next right, then the third "
     "left.", "TNL TNL TL R NL NL L"),
    ("Take the second right, hang a left at the lights, take the second right again, then the "
     "fourth left.", "NR R TL NR R NL NL NL L"),
    ("Left at the lights, then the third right, then the second left, then right at the next "
     "lights.", "TL NR NR R NL L TR"),
    ("Turn left at the third stop street, then right at the second robot, then the next left.",
     "NL NL L TNR TR L"),
    ("Mek a right, mek a left, tek di third right, den left at di second stoplight.",
     "R L NR NR R TNL TL"),
    ("Skip the first two sets of lights, turn left at the next set, then take the third right "
     "and the next left.", "TNL TNL TL NR NR R L"),
]

HANDWRITTEN_V28_NO_BEHAVIOUR: list[str] = [
    "Keep her lit for about five k's and you're there.",
    "Follow the road round the bends for a few miles, it's on your left.",
    "Just follow the signs for the airport, you can't miss it.",
    "Drive on for ten minutes or so and the house is on the right, the one with the red door.",
    "Park up on the left by the dairy, sweet as.",
    "Thanks a million, see you there.",
    "Cheers mate, no worries.",
    "Follow the coast road for about twenty k and you'll see the servo on your right.",
    "It's just down the road a wee bit, on yer left.",
    "Ag shame, it's not far, maybe five minutes, the house is on the right.",
    "Go along slow slow, di shop deh pon yuh left.",
    "Head on for a mile or two, over the bridge, and stop outside the chapel.",
    "Follow the road along the river and park on the right.",
    "Keep going along here for a good while and you're there, grand.",
    "Drive on past the rugby ground and it's the third house on the left.",
    "Mind the speed bumps, and park round the back.",
    "Follow the signs to the beach and pull in on the left.",
    "Sorry, I've no idea, ask at the pub.",
    "Eish, the traffic is bad, just drive slowly and stop at the gate.",
    "Drive along the main road about two k, past the church, and the place is on your right.",
    "Yuh reach! Stop right here so.",
    "Follow the road up the hill, down the other side, and pull up by the post office.",
]
