"""Hand-written validation set v10: 313 route instructions with gold Table I encodings, and 22 that name no
junction decision (must be refused).

A **validation split**, like v3-val and the other hand-written validation sets: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 10 from the conventions of :mod:`kitti_lang.language.tokens` and the paper alone, without seeing any other hand-written set or project file, as locals give directions on the phone or at the roadside: landmarks, hesitations, places named first, counting, checks back. It was measured once, with the gold as written, before anything was changed for it (notes of session 10).

The writer's own notes follow.

Hand-written validation set v10 (draft).

Author: a helper session of kitti-lang, 2026-12-22.

Style: directions as locals give them on the phone or at the roadside to a driver
who is lost -- landmarks as decoration, hesitations and fillers, self-corrections,
place-first ordering ("At the first lights, go straight. At the second lights,
turn left."), counting of junctions and lights, "the one after", "right after the
lights", check-backs ("you with me?") and the odd unhelpful remark.

Rules written under
-------------------
* Sources: only the module docstring of ``kitti_lang/language/tokens.py`` (tokens
  L R NL NR TL TR TNL TNR, conventions 1-10) and the paper (Tables I and II,
  Section III.A; Section IV.B's "take second right and then third left" =
  NR R NL NL L).  No other hand-written set, encoder, parser, corpus, test or
  report was opened, and no encoder, model or parser was run on these sentences.
* Every gold was worked out by hand, one junction decision at a time.  Python
  was used only to check token spelling, the 1-15 length range and duplicates.
* Landmarks (shops, churches, petrol stations, bridges, trees) never count as
  junctions; distances and times are travel and emit nothing; arrival remarks
  emit nothing even when they name a side or an ordinal ("the third house on the
  left").
* Sentences whose encoding a careful reader could dispute under the conventions
  were left out (see the choices below for what was avoided).
* HANDWRITTEN_V10_NO_BEHAVIOUR holds instructions that name no junction decision
  at all (travel, arrival, filler only); the encoder must refuse them (rule 7).
  None of them is a bare "go straight" (rule 5's exception).

Convention choices (where the docstring leaves room)
----------------------------------------------------
C1. Counting after a turn.  An ordinal after a turn counts from that turn (the
    paper's "take second right and then third left" = NR R NL NL L).  To keep
    every item undisputed, each ordinal above "first" that follows a turn in this
    set carries an explicit anchor ("after that", "from there", "after them",
    "after the lights", "once you've turned").  "first" and "next" after a turn
    need no anchor, and an ordinal that closes a run of straight-throughs stated
    after the turn counts from the start of that run (rule 3: "left at the
    T-junction, straight over two sets of lights, right at the third set" =
    L TNR TNR TR).  Place-first ordinals ("at the second lights") are used only
    before any turn of the instruction, or with such an anchor.
C2. Ordinals across a signal.  "The Nth left after the lights" passes the signal
    (TN? with the turn's side, rule 2) and then counts plain junctions from it:
    TNL (N-1)xNL L.  A plain ordinal ("the second left", "the third junction") is
    never used across a signal without "after the lights"/"after them", so no item
    turns on whether a signal counts as "the first left".  Signals are counted
    only by signal words ("the second lights", "the third set").
C3. Place-first ordering and "the one after".  "At the first X, go straight. At
    the second X, turn left." is one count of X from the start (rule 3): the
    straight-throughs then the turn (TNL TL; NR R).  "The one(s) after" is the
    next of the same kind after the one named: "not the first right, the one
    after it" = NR R; "the lights after the ones by the station, go left" =
    TNL TL; "the left after the petrol station - not straight after, the one
    after that" = NL L.
C4. Self-corrections.  A correction marker ("no", "sorry", "I mean", "actually",
    "no wait", "hang on", "I tell a lie", "my mistake", a doubt followed by an
    answer) withdraws exactly the decision it corrects; only the corrected
    version is encoded, and a restatement that only confirms adds nothing.  Items
    whose correction scope is unclear (does it replace one decision or the whole
    rest?) were left out.
C5. Side words that are not sides emit nothing: "right" meaning immediately
    ("right after the lights", "turn left right at the lights"), meaning correct
    ("right?"), or as a discourse marker ("Right, so ..."); "all right"; "left" as
    the past tense of leave ("the café I left my umbrella in").  "Straight after"
    means immediately after and is not a straight-through.
C6. Landmarks.  A turn placed at or by a landmark ("left at the church", "the
    right just past the Esso", "first right after the post office") is the next
    junction offering that side: L / R; "go past / pass the Tesco" emits nothing.
    Counting after a landmark ("the second left after the garage") is (N-1)xNL L.
    Sides that locate a landmark or the destination ("a pub on your left", "it's
    on your right", "the third house on the left") are neither turns nor skips, so
    they emit nothing and are never rule 4's side (a few items test this, e.g.
    "Straight across at the crossroads, and it's the house on your right." = NL).
    Traffic lights are never landmarks: "the lights by the school" is a signal.
C7. Rule 4 and rule 2 together.  A turn placed "after the lights" gives the passed
    signal its own side (rule 2: "the left right after the lights" = TNL L).
    Items where another side word stands between such a turn and the next
    decision in a way that would make rule 4 give a different side were left out.
C8. Repetition.  "again" always adds one decision of the side it repeats, at the
    kind of junction named with it ("left again at the lights" = TL; "then right,
    then right again" = R R).  Phrases that could be either a confirmation or a
    new decision ("the next right. Yeah, the next right.") were left out.
C9. "N sets of lights" / "two junctions" passed with no ordinal after them are
    N straight-throughs; "more" ("two more sets of lights") is used only where no
    ordinal follows it.
C10. Junction words: junction, crossroads, intersection, T-junction, turning,
    road, street, "the end of the road", "the bottom of the hill" are plain
    junctions; lights, traffic lights, set/lot of lights, signal, stoplight are
    signals.  Turn verbs include turn, take, go, head, make, hang, swing.
C11. Avoided altogether: roundabouts and exits, forks and "bear", lanes, stop
    signs, pedestrian and level crossings, U-turns, "blocks", bare "go straight".
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    'at the lights turn left', 'right at the second signal',
})

HANDWRITTEN_V10: list[tuple[str, str]] = [
    # --- one decision at a plain junction, landmarks as decoration -------------
    ("Erm, let me think... take the first left.", "L"),
    ("You want the next right, just after the Shell garage.", "R"),
    ("Take the left just past the church.", "L"),
    ("Right by the bakery. You can't miss it.", "R"),
    ("Turn left at the end of this road.", "L"),
    ("Follow this road all the way down to the end and then hang a right.", "R"),
    ("Oh, you're nearly there, love, just take the next left.", "L"),
    ("Go past the big Tesco and turn right.", "R"),
    ("Hang a left at the crossroads by the Red Lion.", "L"),
    ("At the T-junction, go right.", "R"),
    ("It's the first turning on the right after the post office.", "R"),
    ("Carry on for about half a mile and take the left by the garden centre.", "L"),
    ("Left at the church, and then you're basically there.", "L"),
    ("Keep on this road past the school, past the playing fields, and then it's a left.", "L"),
    ("Go right where the chippy is.", "R"),
    ("When you get to the end, by the war memorial, swing left.", "L"),
    ("Make a left just after the gas station.", "L"),
    ("You'll see a pub on your left, the Crown, and just after it you take the right.", "R"),
    ("There's a petrol station on the right, and just beyond it is your left turn.", "L"),
    ("Once you've left the retail park behind you, take the next right.", "R"),
    ("About two hundred yards on you'll want the right.", "R"),
    ("Right, so, erm, you take the next left, okay?", "L"),
    ("It's a right turn just before the bridge.", "R"),
    ("Take a left at the little crossroads with the duck pond.", "L"),
    ("Go down the hill, past the vets, and turn right at the bottom.", "R"),
    ("You go over a little humpback bridge and then it's the first left.", "L"),
    ("Take the next right. It's a bit hidden behind a hedge, so go slow.", "R"),
    ("Turn left by the café, the one I left my umbrella in last week.", "L"),
    ("Hmm, where are you now, by the library? Okay, then you want the left just past it.", "L"),
    ("Take the right opposite the Chinese takeaway.", "R"),
    ("Make a right onto Station Road, it's just after the car wash.", "R"),
    ("Go left at the bottom of the hill, where the old cinema was.", "L"),
    ("After two minutes or so you'll hit a crossroads. Go right there.", "R"),
    ("Turn right by the old cinema, which is a Wetherspoons now, obviously.", "R"),
    ("Go left at the Shell garage. Well, it used to be Shell, it's something else now.", "L"),
    ("Right at the T-junction, all right?", "R"),
    ("Right, so you take the first right, right?", "R"),

    # --- one decision at a signal ------------------------------------------------
    ("At the lights, turn left.", "TL"),
    ("Go right at the traffic lights by the Co-op.", "TR"),
    ("Keep going till you hit the lights and then go left.", "TL"),
    ("Carry on until you see the signal, then take a right there.", "TR"),
    ("Left at the lights. You can't miss them, they take forever to change.", "TL"),
    ("Hang a right at the stoplight.", "TR"),
    ("When you get to the lights by the school, take the left.", "TL"),
    ("Turn right at the lights, the ones outside the hospital.", "TR"),
    ("At the signal take right, sir.", "TR"),
    ("Erm, the lights, yeah, when you get to the lights you turn left.", "TL"),
    ("Follow the road round the bend and at the traffic lights go right.", "TR"),
    ("It's left at the next set of lights.", "TL"),
    ("Make a right at the light, there's a McDonald's on the corner.", "TR"),
    ("You turn left right at the lights, by the bank.", "TL"),
    ("So you come down past the Aldi, and when you reach the lights, head right.", "TR"),
    ("Straight down here about a mile, and left at the lights.", "TL"),
    ("At the lights, the big ones with the camera, go left.", "TL"),
    ("In about three hundred metres you'll come to some lights. Turn right there.", "TR"),
    ("Turn right at the lights. And don't listen to your sat nav, it always sends people into the farm.", "TR"),
    ("Turn left at the lights and park anywhere on the right, it's free after six.", "TL"),

    # --- counting: ordinals, junction numbers, repetitions -----------------------
    ("Second left, then you're there.", "NL L"),
    ("It's the third turning on the right.", "NR NR R"),
    ("Second right, the one just past the church.", "NR R"),
    ("Let me count... one, two, three... yeah, it's the fourth left.", "NL NL NL L"),
    ("Turn left at the third junction.", "NL NL L"),
    ("Take the second road on the right, by the butcher's.", "NR R"),
    ("Turn right at the second crossroads.", "NR R"),
    ("Go left at the third intersection, where the diner is.", "NL NL L"),
    ("It's left number two.", "NL L"),
    ("Fifth left. I know, it's miles.", "NL NL NL NL L"),
    ("It's the sixth turning on the right, sorry, it's a long road.", "NR NR NR NR NR R"),
    ("Take the second left after the garage.", "NL L"),
    ("Erm, second junction, turn left there.", "NL L"),
    ("First of all, take the second right.", "NR R"),
    ("Go past the church and then it's the second left.", "NL L"),
    ("Turn left at the second junction after the pub.", "NL L"),
    ("Drive for about five minutes, then it's the second right.", "NR R"),
    ("Third left, then you'll see the sign for the car park.", "NL NL L"),
    ("Take the third left. Honestly, you'd be quicker walking.", "NL NL L"),
    ("It's the second right, I think. Don't quote me on that.", "NR R"),
    ("Turn right at the second lights.", "TNR TR"),
    ("It's the third set of lights, and you go left there.", "TNL TNL TL"),
    ("Take the left at the second traffic light.", "TNL TL"),
    ("At the fourth lights, turn right.", "TNR TNR TNR TR"),
    ("Count the lights. At the third set, turn left.", "TNL TNL TL"),
    ("Right at the second signal.", "TNR TR"),
    ("Make a left at the third stoplight.", "TNL TNL TL"),
    ("You want the second right at the lights.", "TNR TR"),
    ("Take the first left and after that the second right.", "L NR R"),
    ("Second left, and then once you've turned, it's the first right.", "NL L R"),
    ("Third right, then after that the next left.", "NR NR R L"),
    ("Take the second right, and from there it's the third left.", "NR R NL NL L"),
    ("Left at the second lights and then the next right.", "TNL TL R"),
    ("Turn right at the third lights and after that the second left.", "TNR TNR TR NL L"),
    ("Two lefts, then a right.", "L L R"),
    ("Turn left twice, then right at the lights.", "L L TR"),
    ("Take the next two rights.", "R R"),
    ("Turn left at the next two sets of lights.", "TL TL"),
    ("Right three times. Sounds silly but it works.", "R R R"),
    ("First left, and then the second right after that. Easy. Well, easy if you know it.", "L NR R"),

    # --- place-first ordering ----------------------------------------------------
    ("At the first lights, go straight. At the second lights, turn left.", "TNL TL"),
    ("At the first junction go straight on, and at the second one, turn right.", "NR R"),
    ("First crossroads, straight over. Second crossroads, left.", "NL L"),
    ("First lights, straight on. Second lights, straight on. Third lights, right.", "TNR TNR TR"),
    ("At the first set of lights you go straight across, and at the next set you turn right.", "TNR TR"),
    ("At the lights go left, and at the junction after that, go right.", "TL R"),
    ("At the end of the road, right. At the lights, left.", "R TL"),
    ("At the crossroads, straight over, then at the lights, right.", "NR TR"),
    ("At the first junction don't turn, just keep going. At the second one, turn left.", "NL L"),
    ("At the T-junction go left, then at the lights go straight, then at the next lights go right.", "L TNR TR"),
    ("At the second lights go left, and at the next junction after that go right.", "TNL TL R"),
    ("At the Shell garage go right, then at the lights by the library go left.", "R TL"),
    ("At the third junction, take the left.", "NL NL L"),
    ("By the church, left. By the pub, right. And at the lights, left again.", "L R TL"),
    ("At the lights, right. At the next lights, right again.", "TR TR"),
    ("At the first crossroads go left, and at the next crossroads go left again.", "L L"),
    ("At the first lights, left. At the first junction after that, right.", "TL R"),
    ("At the second junction, right, and at the lights after that, straight over.", "NR R TNR"),
    ("At the lights, straight on. At the crossroads, straight on. At the end, left.", "TNL NL L"),
    ("At the first lights you turn right, and at the first lights after that you turn left.", "TR TL"),
    ("At the junction by the Esso, right. At the junction by the Spar, left. At the lights, right.", "R L TR"),
    ("At the second crossroads, left, and then at the end of that road, right.", "NL L R"),
    ("At the end of the road you go right, and at the second lights after that, left.", "R TNL TL"),
    ("First set of lights, carry straight on, you with me? Second set, left.", "TNL TL"),
    ("At the third crossroads, turn right, it's by the fish and chip shop.", "NR NR R"),
    ("At the lights by the station, go straight, then at the next lights, go left.", "TNL TL"),
    ("At the first left, don't take it. At the second left, take it.", "NL L"),
    ("At the lights by the fire station, right, and at the T-junction after that, left.", "TR L"),

    # --- self-corrections --------------------------------------------------------
    ("Take the first right, sorry, I mean the first left.", "L"),
    ("Turn left at the lights, no wait, right at the lights.", "TR"),
    ("It's the second left, no, hang on, the third left.", "NL NL L"),
    ("Go right at the next junction, or, no, sorry, left. It's left.", "L"),
    ("Take the third right, erm, actually no, the second right.", "NR R"),
    ("Turn right at the second lights, sorry, the first lights.", "TR"),
    ("Take the first left, no, the one after.", "NL L"),
    ("It's the third junction, no, I tell a lie, the fourth, and you go right there.", "NR NR NR R"),
    ("Right at the crossroads, sorry, I always mix them up, left at the crossroads.", "L"),
    ("Go straight through the lights, no, actually, turn left at the lights.", "TL"),
    ("Take the second right, hmm, or is it the third? No, it's definitely the second right.", "NR R"),
    ("First left, then first right, no wait, not the first right, the second right after that.", "L NR R"),
    ("Left at the lights, sorry, not the lights, the junction before them.", "L"),
    ("Turn right at the first lights... no, hold on, the lights after those.", "TNR TR"),
    ("It's the fourth left, sorry, I mean the third.", "NL NL L"),
    ("Second right, no, second left, my mistake.", "NL L"),
    ("Turn left at the church, no, hang on, it's right at the church.", "R"),
    ("Go left at the lights, and then the second right, no, sorry, the first right.", "TL R"),
    ("Right at the lights, then first left, erm, no, second left after that.", "TR NL L"),
    ("Three lefts, no, two lefts, and then you're there.", "L L"),
    ("Turn right at the third lights, or actually, the second, they've put new lights in.", "TNR TR"),
    ("Take the left after the petrol station, well, not straight after, the one after that.", "NL L"),
    ("Right at the lights, sorry, left at the lights, and then the next right.", "TL R"),

    # --- "the one after", "right after the lights", "just past" ----------------
    ("Take the left right after the lights.", "TNL L"),
    ("Right after the lights there's a left. Take that.", "TNL L"),
    ("Turn right just past the church, by the lychgate.", "R"),
    ("The right you want is the one after the lights.", "TNR R"),
    ("Not the first right, the one after it.", "NR R"),
    ("Don't take the left by the pub, take the one after.", "NL L"),
    ("Go through the lights and it's the left right after them.", "TNL L"),
    ("Turn left at the lights after the ones by the station.", "TNL TL"),
    ("Skip the first left, and the one after that is yours.", "NL L"),
    ("It's not the first lights, it's the ones after, and you go right there.", "TNR TR"),
    ("Take the right just before the lights.", "R"),
    ("Just past the Esso take the left, and then the right just after the church.", "L R"),
    ("Right after the lights, go right.", "TNR R"),
    ("Just past the garden centre take the left, then it's the one after the school on the right.", "L R"),
    ("The left is just past the big oak tree, and the right straight after that.", "L R"),
    ("The second left after the lights.", "TNL NL L"),
    ("Go past the lights, then it's the first right.", "TNR R"),
    ("Right after the second lights, turn left.", "TNL TNL L"),
    ("Take the right that's just past the first set of lights.", "TNR R"),
    ("It's the left straight after the railway bridge, then the right just after the lights.", "L TNR R"),
    ("The turning you want is the one after the Indian restaurant, on the right.", "R"),
    ("The lights after the ones by the cinema, go left there.", "TNL TL"),
    ("Go through the lights by the Sainsbury's, and the lights after that, and then left.", "TNL TNL L"),
    ("Turn right at the lights, go through the next lights, take the left right after them, and that's it.", "TR TNL L"),
    ("Not the lights by the school, the ones after, and hang a left.", "TNL TL"),

    # --- skips and straight-throughs (rule 4 sides) ------------------------------
    ("Go straight over the crossroads and take the next right.", "NR R"),
    ("Straight through the lights, then left.", "TNL L"),
    ("Cross the first junction, then turn left at the lights.", "NL TL"),
    ("Just go straight through the lights and you're there.", "TNL"),
    ("Straight across at the crossroads, and it's the house on your right.", "NL"),
    ("Go through two sets of lights, then turn right.", "TNR TNR R"),
    ("Go past two junctions and then take a right.", "NR NR R"),
    ("Keep straight on over the next two crossroads and take the left after that.", "NL NL L"),
    ("Go straight at the first lights, and at the second, hang a left.", "TNL TL"),
    ("Turn right, then go straight through the lights.", "R TNR"),
    ("Take the second left and then straight over at the lights.", "NL L TNL"),
    ("Left at the lights, then straight on at the next junction, then right.", "TL NR R"),
    ("Right at the end, then straight over the crossroads, then left at the lights.", "R NL TL"),
    ("Go straight through the lights, then straight over the junction, then turn left.", "TNL NL L"),
    ("Don't turn left at the lights, just keep going, and take the next left.", "TNL L"),
    ("Don't go right at the lights, go straight, and then take the second right after that.", "TNR NR R"),
    ("Go past the first right and the second right, and take the third one.", "NR NR R"),
    ("Ignore the first two lefts and take the third.", "NL NL L"),
    ("Miss the first right, it's only a car park, and take the one after.", "NR R"),
    ("Drive through the first lights without turning, then left at the second.", "TNL TL"),
    ("Go through two junctions without turning, then right at the lights.", "NR NR TR"),
    ("Skip the first left, it's a dead end, and take the second.", "NL L"),
    ("Don't take the first right, or the second, take the third.", "NR NR R"),
    ("Pass the first set of lights and turn left at the next.", "TNL TL"),
    ("Go straight through three sets of lights, and at the fourth, turn right.", "TNR TNR TNR TR"),
    ("Go over the crossroads, over the next crossroads, and then it's left.", "NL NL L"),
    ("Straight on at the lights, erm, straight on again at the next lights, then right.", "TNR TNR R"),
    ("Go straight over at the lights. Then it's on the left.", "TNL"),
    ("Go straight through the lights, past the cinema, and then you'll see it on your right.", "TNL"),
    ("Go straight at the next junction, then right at the lights after.", "NR TR"),
    ("Ignore the lights, go straight through, and take the first left.", "TNL L"),
    ("Don't turn at the first junction, go straight on, and turn right at the next one.", "NR R"),
    ("Don't turn off at the crossroads, keep going, then left at the T-junction.", "NL L"),
    ("Go straight at the crossroads, and straight again at the lights.", "NL TNL"),
    ("Turn left, then straight over two crossroads.", "L NL NL"),
    ("Go straight through the lights, turn right, then straight through the next lights, and it's on your left.", "TNR R TNR"),
    ("Straight over the crossroads and left at the lights, then straight over the next lights.", "NL TL TNL"),
    ("Don't turn right at the first lights, you'll end up on the bypass. Right at the second.", "TNR TR"),

    # --- check-backs, unhelpful remarks, arrival sides (short) ------------------
    ("Second left, you with me? Then right at the lights.", "NL L TR"),
    ("First right, then left at the lights, got that?", "R TL"),
    ("Take the next left, okay? Then the next right, okay?", "L R"),
    ("Left at the lights. You with me so far? Then the second right after that.", "TL NR R"),
    ("Left at the church, and after that, I don't know, you'll have to ask someone.", "L"),
    ("Take the left by the Co-op, then the right by the church, and we're the third house on the left.", "L R"),
    ("Second right, and we're the blue door on the right, number twelve.", "NR R"),
    ("Erm, left at the lights, then, let me think, yeah, first right, and it's there on your left.", "TL R"),
    ("Oh, you're miles out. Okay, left at the next junction, then right at the lights. Got it?", "L TR"),
    ("Left, then left again, then you'll see the sign. Can you hear me?", "L L"),
    ("Right at the lights, yeah? Then the first left. Yeah? Lovely.", "TR L"),
    ("Go right at the lights, then first left. My brother-in-law says it's quicker the other way, but he's wrong.", "TR L"),
    ("Take the next right, it's about a mile, then left at the lights, and it's the big grey building, horrible thing.", "R TL"),
    ("Right at the lights, then right again at the church, and ring me when you're outside.", "TR R"),
    ("Second left, then second right after that. I'd come and get you but I've had a glass of wine.", "NL L NR R"),

    # --- four to eight decisions -------------------------------------------------
    ("Take the first left, then the second right after that, then left at the lights.", "L NR R TL"),
    ("Right at the lights, left at the next lights, then the first right, then the first left.", "TR TL R L"),
    ("Erm, okay, so, second left, then right at the T-junction, then left at the lights, and it's on your right.", "NL L R TL"),
    ("At the first lights go straight, at the second lights go right, then take the next left and the next right.", "TNR TR L R"),
    ("Go past two junctions, turn left at the third, then right at the lights.", "NL NL L TR"),
    ("Left by the church, right by the pub, left at the lights, and then go right just after the bridge.", "L R TL R"),
    ("Take the third right, then go straight through the lights, then the second left after that.", "NR NR R TNL NL L"),
    ("Okay, you with me? Straight over the crossroads, left at the lights, then the first right, then left at the end.", "NL TL R L"),
    ("Take the next right, then the next left, then straight through two sets of lights, then right.", "R L TNR TNR R"),
    ("Left at the lights, right at the lights, left at the lights. It's a town of lights, this.", "TL TR TL"),
    ("Second left, then first right, then the second left after that, then right at the signal.", "NL L R NL L TR"),
    ("Go through the lights, take the second right after them, then at the T-junction go left, and then it's the third right after that.", "TNR NR R L NR NR R"),
    ("At the church turn left, at the pub turn right, at the lights go straight, and at the next lights turn left.", "L R TNL TL"),
    ("So, erm, left at the bottom here, then right at the lights, then after that go through two sets of lights and turn left at the third.", "L TR TNL TNL TL"),
    ("Next left, next right, next left, next right. Zigzag, basically.", "L R L R"),
    ("Take the second left, go straight over the crossroads, turn right at the lights, and then the third left after that.", "NL L NR TR NL NL L"),
    ("Left at the lights, then straight through the next lights, then right, then right again.", "TL TNR R R"),
    ("Right, listen. First right, then left at the T-junction, then you'll go past a Lidl, and take the second right after it.", "R L NR R"),
    ("Take the first left, then the first right, then the first left, then the second right after that, and you're on our road.", "L R L NR R"),
    ("At the lights turn left, at the next junction go straight, at the one after that turn right, and then left at the lights.", "TL NR R TL"),
    ("Erm, let me think. Right at the lights, then, erm, straight over at the next lights, then the second left after that, then right at the end.", "TR TNL NL L R"),
    ("Straight over the first two crossroads, left at the third, right at the lights, and then the next left.", "NL NL L TR L"),
    ("Right at the Shell, left at the Texaco, right at the BP, then it's the second left after that.", "R L R NL L"),
    ("Go through the first lights, turn right at the second, then left, then through two more sets of lights, and you're there.", "TNR TR L TNL TNL"),
    ("Left at the lights, then right at the lights, then straight through the next three lights, then left.", "TL TR TNL TNL TNL L"),
    ("Skip the first right, take the second, then left at the lights, then straight over the crossroads, and right at the end.", "NR R TL NR R"),
    ("At the first crossroads go left, at the lights go right, at the T-junction go left, and at the next lights go right.", "L TR L TR"),
    ("You with me? Okay. Third left, then the second right after that, then first left.", "NL NL L NR R L"),
    ("Take a right at the church, a left at the school, and a right at the lights, and then you want the fourth left after that.", "R L TR NL NL NL L"),
    ("So you go down past the Morrisons, take the second left, go through two lots of lights, and turn right at the third.", "NL L TNR TNR TR"),
    ("Left, left, right, left. Or is it left, right? No, left, left, right, left.", "L L R L"),
    ("Right at the lights by the Tesco, then left at the lights by the Asda, then right at the lights by the Lidl. Supermarket tour, basically.", "TR TL TR"),
    ("Erm, second right, then straight over at the crossroads, then right again at the lights, then first left.", "NR R NR TR L"),
    ("Take the first right, go straight through the lights, take the first right again, then left at the end, and we're on the left.", "R TNR R L"),
    ("Go straight over the crossroads, straight over the next crossroads, straight through the lights, and take the second left after that.", "NL NL TNL NL L"),
    ("At the lights by the church go right, then the third left, no, sorry, the second left after that, then right at the end.", "TR NL L R"),
    ("Left at the first lights, right at the first lights after that, and left at the first junction after those.", "TL TR L"),
    ("Take the next left, then the second right after that, then through the lights, then the next left and the next right.", "L NR R TNL L R"),
    ("Okay, so, from the petrol station: left, then the second left after that, then right at the lights, then first right, then you're there.", "L NL L TR R"),
    ("Turn right at the second lights, then left at the next lights, then go straight at the crossroads, then right.", "TNR TR TL NR R"),
    ("Go left at the T-junction, straight over two sets of lights, right at the third set, and then left by the church.", "L TNR TNR TR L"),
    ("Take the second right, then the first left, then straight over at the lights, then the next right.", "NR R L TNR R"),
    ("First left, then at the lights go right, then at the crossroads go straight, then at the next crossroads go left.", "L TR NL L"),
    ("Left at the lights, then left at the lights again, then right at the end, then the next left.", "TL TL R L"),
    ("Go past the church and turn left, then past the school and turn right, then past the park and turn left at the lights.", "L R TL"),
    ("Through the lights, first right, through the next lights, first left, then through one more set of lights and you're there.", "TNR R TNL L TNL"),
    ("Take the third left, turn right at the end, take the first left, go through the lights, and then the second left after them.", "NL NL L R L TNL NL L"),
    ("Right at the lights. Left at the lights. Straight through the lights. Right at the lights. That's four lights, you with me?", "TR TL TNR TR"),
    ("Hmm, let me think, from the station... yeah, second left, third right after that, then left at the lights, then straight on at the lights after.", "NL L NR NR R TL TNL"),
    ("Skip the first two rights, take the third, then left at the lights, and then the second right after that.", "NR NR R TL NR R"),
    ("Go straight over the first crossroads and turn right at the second, then left at the next junction, then right at the lights.", "NR R L TR"),
    ("At the lights turn right, and then you take the next left, the next left again, and the next right.", "TR L L R"),
    ("Don't take the first left, it's a private road, take the second, then right at the lights, then straight through the next two lights.", "NL L TR TNR TNR"),
    ("Left at the lights, yeah, then right, then right again, then left at the next lights, then straight over the crossroads and you're there on the right.", "TL R R TL NL"),
    ("Take the first right after the church, then the third left after that, then straight through the lights, and left at the end.", "R NL NL L TNL L"),
    ("You go through three sets of lights, then turn left, then left again at the lights, then the second right after that.", "TNL TNL TNL L TL NR R"),
    ("Second left. Then the second left again after that. Then right at the lights.", "NL L NL L TR"),
    ("Take the fourth right, then the next left, then right at the lights.", "NR NR NR R L TR"),
    ("Right at the end of this road, erm, left at the crossroads, go straight at the lights, straight at the next lights, then right.", "R L TNR TNR R"),
    ("Turn left, then turn right twice, then left at the lights.", "L R R TL"),
    ("Go straight through two sets of lights, turn left at the third, go past the church, then the second right after that, then left.", "TNL TNL TL NR R L"),
    ("First left, first right, then straight over three crossroads, then right at the fourth.", "L R NR NR NR R"),
    ("Left at the lights by the station, then straight through the next lights, then the first right, then the first left, then right at the lights.", "TL TNR R L TR"),
    ("Turn right, take the second left after that, turn right at the lights, take the next left, and take the third right after that.", "R NL L TR L NR NR R"),
    ("Second right, then left at the lights, then, you with me, straight through the next two lights, then right.", "NR R TL TNR TNR R"),
    ("Go through the first lights, turn left at the second lights, then skip the first right after that and take the second, then right at the lights.", "TNL TL NR R TR"),
    ("Okay, so you're by the Asda? Great. Go straight through the lights, straight over the crossroads, straight through the next lights, then left, then right at the lights, then right again at the next lights, then the second left after that.", "TNL NL TNL L TR TR NL L"),
    ("Turn left at the church, right at the pub, left at the school, right at the lights, left at the next lights, right at the end, and left at the crossroads, then we're the second house on the right.", "L R L TR TL R L"),
    ("Right, erm, let me think. Okay: at the first lights go straight, at the second lights go right, then the second left after that, then at the crossroads go straight, then at the T-junction go left, then the next right, then left at the lights, and then you'll see us on the right.", "TNR TR NL L NL L R TL"),
    ("Past the Texaco take the left, then the right after the primary school, then straight through two lots of lights, then left at the end.", "L R TNL TNL L"),
    ("Right at the lights, then the left straight after the bridge, then the right straight after the church, then left at the next lights.", "TR L R TL"),

    # --- nine to fifteen decisions -----------------------------------------------
    ("It's complicated, sorry. Third left, then the second right after that, then through the lights, and then the fourth right after them.", "NL NL L NR R TNR NR NR NR R"),
    ("Right, so, second left, then right at the lights, then the first left after that, go straight through the next two sets of lights, and take the third right after them.", "NL L TR L TNR TNR NR NR R"),
    ("Okay, got a pen? Left at the end, right at the lights, second left after that, straight over the crossroads, right at the next lights, first left, then the third right after that, and we're the white house on the corner.", "L TR NL L NR TR L NR NR R"),
    ("From where you are: first right, second left after that, right at the lights, straight through the next three lights, then the second left after the last of them, then right at the end.", "R NL L TR TNL TNL TNL NL L R"),
    ("Next left, next right, next left, next right, then left at the lights, right at the next lights, then the second left after those, and right at the end. It's a maze, honestly.", "L R L R TL TR NL L R"),
    ("Erm, so, skip the first two lefts, take the third, then right at the lights, then the second left after that, then through two sets of lights, and right at the third set, then first left.", "NL NL L TR NL L TNR TNR TR L"),
    ("Take the second right, and after that, at the first lights go straight and at the second lights go left, then the next right, the next left, and the third right after that.", "NR R TNL TL R L NR NR R"),
    ("Oh, you're on the wrong side of town. Right, okay, left at the next junction, left again at the lights, then right at the T-junction, straight over two crossroads, right at the lights, then the second left after that, then left again, and then the first right.", "L TL R NR NR TR NL L L R"),
    ("Right, this is a long one, so write it down. First left, first right, second left after that, right at the lights, left at the next lights, straight through two sets of lights, then the third right after them, then left at the end, and then the next right.", "L R NL L TR TL TNR TNR NR NR R L R"),
    ("Okay, it's a long way, sorry. Second right, second left after that, second right after that, then left at the lights, right at the next lights, then the third left after those, then straight through two lights, then right at the end, and then the first left.", "NR R NL L NR R TL TR NL NL L TNR TNR R L"),
    ("Let me think... you'll go past the church, past the school, then the third right, then left at the lights, then straight through the next lights, then the next left, the next right, the next left, and then right at the lights by the retail park.", "NR NR R TL TNL L R L TR"),
    ("From the station, erm: right, then left, then right at the lights, left at the lights, then through two lights, then the second right after them, then first left, and you're there, it's on your left.", "R L TR TL TNR TNR NR R L"),
    ("Left at the lights, go through the next two lights, then the left after them, then right twice, then the fourth left after that, and then left at the T-junction.", "TL TNL TNL L R R NL NL NL L L"),
    ("Listen carefully, the sat nav's useless here. Second left, then right at the lights, then the third left after that, then right at the T-junction, then straight through two lights, then left at the third set, then the second right after that.", "NL L TR NL NL L R TNL TNL TL NR R"),
    ("First right, second left after that, third right after that, fourth left after that. Sounds like a riddle, I know.", "R NL L NR NR R NL NL NL L"),
    ("Erm, right, you'll want to go left at the Co-op, right at the lights, left at the next lights, straight over at the crossroads, left at the T-junction, then the second right after that, then straight through the lights, then left, and then the first right by the church.", "L TR TL NL L NR R TNL L R"),
]

HANDWRITTEN_V10_NO_BEHAVIOUR: list[str] = [
    "It's about ten minutes from here, you can't miss it.",
    "Erm, let me think... no, sorry, I'm not from round here.",
    "Just follow the road for a couple of miles and you're there.",
    "You'll find it on your left, opposite the church.",
    "Park on the right, by the bakery, it's free after six.",
    "Keep on this road until you see the big Sainsbury's, and that's us.",
    "Honestly, I'd just follow the signs for the town centre.",
    "Oh, you're practically there, love. Look for the blue door.",
    "Hang on, let me ask my husband... he says he doesn't know either.",
    "It's the third house on the left, the one with the red door.",
    "Carry on down here for about half a mile and it's on your right.",
    "Sorry, you're breaking up. Can you hear me? Hello?",
    "Just keep following this road past the church and the school, and we're just there.",
    "Stay on the main road for a bit, you'll see the sign for the garden centre.",
    "Right, okay, let me think. Where are you calling from?",
    "Thanks so much, see you in a bit.",
    "Follow the river road all the way along, about five minutes, and you'll see the car park on the left.",
    "Don't trust the sat nav, it'll send you into a field.",
    "We're the second shop on the right after the bank.",
    "You'll pass a pub, then a petrol station, and then you're here.",
    "Just keep coming, I'll wave at you from the gate.",
    "It's a bit of a nightmare round here, to be honest, everyone gets lost.",
]
