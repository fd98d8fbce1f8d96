"""Hand-written validation set v16: 302 route instructions with gold Table I encodings, and 21 that name no
junction decision (must be refused).

A **validation split**, like v3-val and the other hand-written validation sets: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 10 from the conventions of :mod:`kitti_lang.language.tokens` and the
paper alone, without seeing any other hand-written set or project file, as crowd workers write directions a friend
could follow after seeing a route on a map (as in the paper's data collection). It was measured once, with the gold
as written, before anything was changed for it (notes of session 10).

The writer's own notes follow.

Hand-written validation set v16 (draft).

Author: a helper session of kitti-lang, 2026-12-22.

Style: directions written the way crowd workers answer "write directions a friend could
follow to drive this route" after seeing a route on a map (the paper's data collection):
some terse, some careful, some chatty; junctions and traffic lights counted; what the
driver will see ("you'll come to a set of lights", "there is a crossroads"), bends, "the
end of the road", "once you've passed ...", "as soon as you ...", "when you reach ...",
"you will then ..."; a few typos a reader would still understand.

Sources used, and nothing else: the module docstring of kitti_lang/language/tokens.py
(tokens L R NL NR TL TR TNL TNR and its conventions 1-10) and the paper "Talk to the
Vehicle" (Tables I and II, Section III.A). No other hand-written set, encoder, parser,
corpus, test or report was read, and no encoder, model or parser of the project was run
on these sentences. Python was used only to check token spelling, the 1-15 length range
and duplicate texts.

Rules written under:
- Every gold is worked out by hand, one junction decision at a time, under conventions
  1-10 of tokens.py; gold = tokens separated by single spaces, 1 to 15 tokens.
- Only unambiguous items: a sentence whose encoding a careful reader could dispute under
  the conventions was left out. No roundabouts, U-turns, forks, lanes, "bear left/right",
  exits, or hypotheticals ("if you reach the river you've gone too far").
- Landmarks (church, bridge, pub, petrol station, ...) never count as junctions; a turn
  placed by a landmark ("the first left after the bank") is the first such turn after it.
- Distances, times, "follow the road", "keep going (until ...)", "drive to ...", bends and
  sign-following are travel and emit nothing.
- Arrival remarks ("the office is on your right", "park on the left", "it's the third house
  on the left") emit nothing, even though they name a side.
- HANDWRITTEN_V16_NO_BEHAVIOUR holds instructions that name no junction decision at all
  (travel, arrival, filler only); the encoder must refuse them (convention 7). None of them
  is a bare "go straight" / "keep straight" / "continue" (convention 5's exception makes that
  NL), and none names a junction or a set of lights.

Convention choices (where the docstring leaves room; applied throughout):
1. Counting restarts after every turn: an ordinal or "next" after a turn counts junctions
   from that turn (the paper: "take second right and then third left" = NR R NL NL L;
   "take the first left at the crossroad followed by the third right" = L NR NR R). The
   same holds for traffic lights: "turn left, then right at the second set of lights" =
   L TNR TR.
2. After going straight through junctions, what follows is phrased with "next" ("go straight
   across the crossroads, then take the next left" = NL L) or with an ordinal of the same
   kind that counts from the start (convention 3: "go through the first junction and turn
   left at the second" = NL L). Items with "first" after a pass, or with an ordinal >= 2
   that would have to count across a pass of the other kind ("go through the lights and take
   the second left"), were left out. An explicit "after" counts after what it names: "the
   first right after the lights" = TNR R; "the second junction after them (the lights)" =
   TNR NR R.
3. A turn with no traffic light named is a plain junction token (L, R, NL, NR); a decision
   at a junction described as having lights ("at the end of the road there are traffic
   lights, turn left there", "a junction with traffic lights") is a signal token (TL, TR,
   TNL, TNR). "Lights", "set of lights", "traffic light(s)", "signal" are all signals.
   Plain-junction ordinals count only plain junctions, signal ordinals only signals.
4. "Turn X after the lights", "once you've passed / gone through the lights, take the next
   X", "as soon as you go through the lights, turn X" = TN X then X (convention 2's "after
   the lights"); "once you've passed two sets of lights, take the next X" = TN X, TN X, X.
5. An announcement of a junction followed by a decision at it ("you'll come to a
   crossroads. Turn right there", "there's a set of lights; go straight through") is one
   decision at that junction, never an extra one.
6. "When you reach / get to / at the end of the road (T-junction), turn X" = X (plain).
   "Drive / go / keep going to (until) the crossroads" is travel; "go straight over / across /
   through / on at" a junction is a decision (convention 4).
7. For convention 4's side, only turns and skips name a side: bends ("the road bends to
   the left"), arrival remarks and landmark positions never do.
8. "Then left again" is used only where the kind is clear (after a plain turn, or with "at
   the lights" / "at the end of the road" stated); "again" after a signal turn with no kind
   stated was left out.
9. "Take a left", "make a left", "hang a right", "go left", "the left turn", "the next left",
   "left at the next junction", "as soon as you can, turn left" all = the first left (N = 1).
   "Take the left just before / just after <landmark>" = the first left there (L).
10. Repetition follows convention 9: "take two lefts" = L L, "turn right three times" = R R R,
    "the next two rights" = R R, "turn right at the next two sets of lights" = TR TR.
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    'at the lights turn right', 'take the first left', 'take the first right take the second',
    'turn left at the second junction', 'your destination is on the right',
})

HANDWRITTEN_V16: list[tuple[str, str]] = [
    # --- one decision at a plain junction ---
    ("Take the first left.", "L"),
    ("Turn right at the next junction.", "R"),
    ("Take the next right.", "R"),
    ("Make a left at the crossroads.", "L"),
    ("At the T-junction, turn right.", "R"),
    ("When you reach the end of the road, turn left.", "L"),
    ("Continue to the end of the road and make a right.", "R"),
    ("Follow the road until the junction, then go right.", "R"),
    ("You'll come to a crossroads. Turn right there.", "R"),
    ("Go about 500 metres and turn left at the junction.", "L"),
    ("Head down the hill and take the next left.", "L"),
    ("After about two minutes you will reach a junction, turn right.", "R"),
    ("Once you've passed the petrol station, take the next right.", "R"),
    ("As soon as you pass the church, turn left.", "L"),
    ("The road bends to the right, just follow it round and take the first left.", "L"),
    ("Don't take the next right.", "NR"),
    ("Cross the next junction without turning.", "NL"),
    ("Just go straight on.", "NL"),
    ("At the crossroads, carry straight on.", "NL"),
    ("Go right at the end of the road and you'll see the hotel on your left.", "R"),
    ("Left at the bottom of the road.", "L"),
    ("Take the right turn just after the bridge.", "R"),
    ("Just past the school there's a junction where you turn left.", "L"),
    ("Skip the next right.", "NR"),
    ("Just take the third right and you're there.", "NR NR R"),

    # --- one decision at traffic lights ---
    ("Turn left at the traffic lights.", "TL"),
    ("At the lights, turn right.", "TR"),
    ("Hang a right at the lights.", "TR"),
    ("Keep going until you come to a set of lights and then turn left.", "TL"),
    ("Carry on until you see a traffic signal, then turn right.", "TR"),
    ("There is a set of traffic lights ahead; turn left at them.", "TL"),
    ("Take a right at the traffic signal, your destination is on the left.", "TR"),
    ("Please turn left at the next set of lights, thanks.", "TL"),
    ("Go straight through the lights.", "TNL"),
    ("Drive through the next set of lights without turning left.", "TNL"),
    ("At the lights, go straight on rather than turning right.", "TNR"),
    ("When you get to the traffic lights, turn left.", "TL"),
    ("Follow this road to the lights and turn right there.", "TR"),
    ("At the end of the road there are traffic lights, turn left there.", "TL"),
    ("Just keep going straight till you see the signal and take a left there.", "TL"),

    # --- ordinals at plain junctions ---
    ("Take the second left.", "NL L"),
    ("Take the third right.", "NR NR R"),
    ("Turn left at the second junction.", "NL L"),
    ("Turn right at the third intersection.", "NR NR R"),
    ("Take the fourth left.", "NL NL NL L"),
    ("Take the 2nd right.", "NR R"),
    ("Take the 3rd turning on the left.", "NL NL L"),
    ("Turn right at the fifth crossroads.", "NR NR NR NR R"),
    ("Go down this road and take the second turning on the right.", "NR R"),
    ("You want the third left off this road.", "NL NL L"),
    ("Take the second on the left, it's quite a narrow street.", "NL L"),
    ("Turn left at junction number three.", "NL NL L"),
    ("Take right number two.", "NR R"),
    ("Follow the road and turn left at the fourth intersection.", "NL NL NL L"),
    ("Drive on for a bit and take the sixth right.", "NR NR NR NR NR R"),
    ("Take the second right, not the first one.", "NR R"),
    ("You need the third left, not the second.", "NL NL L"),
    ("Keep going straight and take the second right.", "NR R"),
    ("Head straight on and turn left at the third crossroads.", "NL NL L"),
    ("Follow this road for a while and turn right at the second junction.", "NR R"),
    ("Turn right at the 4th junction.", "NR NR NR R"),
    ("Take the fifth left.", "NL NL NL NL L"),
    ("Take the second right; it's just after a bus stop.", "NR R"),
    ("Drive for about a mile, past the garden centre, and take the third left.", "NL NL L"),

    # --- ordinals at traffic lights ---
    ("Turn left at the second set of lights.", "TNL TL"),
    ("Take the second left at the traffic lights.", "TNL TL"),
    ("Turn right at the third traffic light.", "TNR TNR TR"),
    ("At the second signal, turn right.", "TNR TR"),
    ("At the 3rd set of lights turn left.", "TNL TNL TL"),
    ("Turn left at the fourth set of lights.", "TNL TNL TNL TL"),
    ("Take the third right at the lights.", "TNR TNR TR"),
    ("Keep going and turn right at the second traffic signal.", "TNR TR"),
    ("Turn right at the fifth set of traffic lights.", "TNR TNR TNR TNR TR"),
    ("Go left at the second lights, not the first.", "TNL TL"),
    ("Follow the signs for the town centre and turn left at the third set of lights.", "TNL TNL TL"),
    ("Head towards the town centre, turn left at the second set of lights, and the office is on your right.", "TNL TL"),

    # --- skipping and passing plain junctions ---
    ("Skip the first left and take the second.", "NL L"),
    ("Skip the first right and take the next one.", "NR R"),
    ("Ignore the first two lefts and take the third.", "NL NL L"),
    ("Pass the first right and turn at the second right.", "NR R"),
    ("Don't take the first left, take the one after it.", "NL L"),
    ("Miss the first two rights, then take the next one.", "NR NR R"),
    ("Go past the first and second lefts and turn at the third left.", "NL NL L"),
    ("Go through the first junction and turn left at the second.", "NL L"),
    ("Go straight over the first two crossroads and turn right at the third.", "NR NR R"),
    ("Cross two intersections, then take a left.", "NL NL L"),
    ("Keep straight at the next junction and then turn right.", "NR R"),
    ("Go straight across the crossroads, then take the next left.", "NL L"),
    ("Don't take the first right, take the second.", "NR R"),
    ("Don't turn left at the first two junctions; turn left at the third.", "NL NL L"),
    ("Pass three junctions and turn left at the fourth.", "NL NL NL L"),
    ("Drive through the first junction without turning right, then take the next right.", "NR R"),
    ("Go through two junctions without turning and then turn right.", "NR NR R"),
    ("Stay on this road through the next three junctions, then turn left.", "NL NL NL L"),
    ("Skip two rights and take the third one.", "NR NR R"),
    ("Ignore the first left and the second left and take the third.", "NL NL L"),
    ("Go straight on at the first crossroads and turn left at the next one.", "NL L"),
    ("There is a crossroads, go straight over it and take the next right.", "NR R"),
    ("Don't take the first three lefts; take the fourth.", "NL NL NL L"),
    ("Miss the first left, it's a dead end, and take the second.", "NL L"),
    ("Go straight on at the next two junctions, then turn left.", "NL NL L"),
    ("Go straight at the next junction and turn left at the one after.", "NL L"),
    ("Pass the first left, pass the second left, and turn left at the third.", "NL NL L"),
    ("Drive straight through three junctions, then take the next left.", "NL NL NL L"),
    ("There are three junctions on this road; go straight over the first two and turn right at the third.", "NR NR R"),
    ("There's a crossroads after the pub; go straight over it, then take the next left.", "NL L"),

    # --- skipping and passing traffic lights ---
    ("Go through two sets of lights and turn left at the third.", "TNL TNL TL"),
    ("Pass the first set of lights and turn right at the second.", "TNR TR"),
    ("Drive through the first two signals without turning right and take a right at the third.", "TNR TNR TR"),
    ("Skip the first set of lights and turn right at the second.", "TNR TR"),
    ("Ignore the first two traffic lights and turn left at the third.", "TNL TNL TL"),
    ("Don't turn at the first lights, turn right at the next ones.", "TNR TR"),
    ("Go straight through the lights, then take the next right.", "TNR R"),
    ("Turn left after the lights.", "TNL L"),
    ("Take the first right after the lights.", "TNR R"),
    ("You'll come to some lights; go straight through them and turn left at the next junction.", "TNL L"),
    ("Go straight over at the lights and turn right at the next set.", "TNR TR"),
    ("Once you've passed two sets of lights, take the next left.", "TNL TNL L"),
    ("Go through three sets of traffic lights and turn right at the fourth.", "TNR TNR TNR TR"),
    ("Don't turn left at the first signal; turn left at the second.", "TNL TL"),
    ("You'll go through two sets of lights; at the third turn left.", "TNL TNL TL"),
    ("Go through the first two sets of lights without turning and turn right at the third.", "TNR TNR TR"),
    ("As soon as you go through the lights, turn right.", "TNR R"),
    ("Keep on this road through the lights and take the next left.", "TNL L"),
    ("Go through the lights and turn right at the second junction after them.", "TNR NR R"),
    ("There are two sets of lights close together; go through both and turn left at the next junction.", "TNL TNL L"),
    ("Go straight through the lights and then turn left at the next lights.", "TNL TL"),

    # --- two or more turns at plain junctions ---
    ("Take the first left and then the first right.", "L R"),
    ("Turn right, then left.", "R L"),
    ("Take the second left and then the third right.", "NL L NR NR R"),
    ("Take the second right and then the third left.", "NR R NL NL L"),
    ("Turn left at the next junction, then right at the next one.", "L R"),
    ("Turn right, then right again.", "R R"),
    ("Take two lefts.", "L L"),
    ("Turn left twice and you're on the high street.", "L L"),
    ("Take the first right followed by the second left.", "R NL L"),
    ("Take the third left and then the next right.", "NL NL L R"),
    ("Go right at the end of the road, then take the second left.", "R NL L"),
    ("At the T-junction turn left, then take the third right.", "L NR NR R"),
    ("Take the next left, then turn right at the second junction.", "L NR R"),
    ("Left, right, left.", "L R L"),
    ("Turn right, take the second left, then the first right.", "R NL L R"),
    ("Take the second left, then the second right, then the second left again.", "NL L NR R NL L"),
    ("Turn left at the end of the road and then take the fourth right.", "L NR NR NR R"),
    ("Take the third right and then immediately left.", "NR NR R L"),
    ("First left, second right, third left.", "L NR R NL NL L"),
    ("Turn right at the first junction, left at the next, then right at the one after that.", "R L R"),
    ("Take a left, then another left, then a right.", "L L R"),
    ("Take the next two rights.", "R R"),
    ("Turn left, and then right three times.", "L R R R"),
    ("Take the second left and then right at the end of the road.", "NL L R"),
    ("Turn right at the second crossroads and left at the third junction after that.", "NR R NL NL L"),
    ("Take the fourth right, then the first left.", "NR NR NR R L"),
    ("Turn left at the crossroads, then the second right, then the third left.", "L NR R NL NL L"),
    ("Go left and then immediately right.", "L R"),
    ("Go right, then second right, then third right.", "R NR R NR NR R"),
    ("Take the next left after the bus station and then the next right after the pub.", "L R"),
    ("Take the first right and then, as soon as you can, turn left.", "R L"),
    ("Take the left just before the petrol station, then the next right.", "L R"),
    ("Take the second left by the post office, then the first right.", "NL L R"),
    ("Straight over at the crossroads and left at the T-junction.", "NL L"),
    ("Turn right at the crossroads and then go straight through the next two junctions and turn left at the third.", "R NL NL L"),
    ("Follow the road until you come to a crossroads, turn left, and then take the second right.", "L NR R"),
    ("At the crossroads go straight ahead, at the next crossroads turn left, then take the first right.", "NL L R"),
    ("Turn right, and after about 300 metres turn left at the second crossroads.", "R NL L"),
    ("Ignore the first right, it's private, and take the next right, then the second left.", "NR R NL L"),
    ("Take the second right, then left at the T-junction, then right at the next T-junction.", "NR R L R"),
    ("Turn right, then take the second left, and at the end of that road turn right again.", "R NL L R"),
    ("Keep going straight until the road ends and then go left, then right at the next junction.", "L R"),
    ("Take the next right, then keep going, the road bends to the left, and take the third left.", "R NL NL L"),
    ("Turn left, then go straight over the next two crossroads.", "L NL NL"),

    # --- traffic lights and plain junctions mixed ---
    ("Turn right at the lights and take the second left.", "TR NL L"),
    ("Take the first left, then at the lights turn right.", "L TR"),
    ("Turn left at the second set of lights and then right at the next junction.", "TNL TL R"),
    ("Turn left at the lights and then right at the next lights.", "TL TR"),
    ("Turn right at the next two sets of lights.", "TR TR"),
    ("Take the second right, then turn left at the traffic lights.", "NR R TL"),
    ("Go left at the lights, then take the third right.", "TL NR NR R"),
    ("Turn right at the end of the road and left at the lights.", "R TL"),
    ("At the first set of lights turn left, then take the second right and at the next lights turn left.", "TL NR R TL"),
    ("Take the next right and then go straight through the lights and take the next left.", "R TNL L"),
    ("Turn left, then right at the lights.", "L TR"),
    ("Take the third left, then turn right at the second set of lights.", "NL NL L TNR TR"),
    ("Turn right at the signal and then turn left at the signal after that.", "TR TL"),
    ("Turn left at the lights, go through the next set of lights, then turn right at the next junction.", "TL TNR R"),
    ("Go straight through two sets of lights, turn right at the third, then take the second left.", "TNR TNR TR NL L"),
    ("Take the first right, then the second left, and at the lights turn right.", "R NL L TR"),
    ("Turn left at the end of the road, then right at the lights, then left at the next lights.", "L TR TL"),
    ("Turn right at the third junction and then left at the second set of lights.", "NR NR R TNL TL"),
    ("Go right at the lights, left at the next junction, and right at the next lights.", "TR L TR"),
    ("At the traffic lights turn left, then take the next right and the next left.", "TL R L"),
    ("Turn left after the lights and then take the second right.", "TNL L NR R"),
    ("Take the second left and then go left again at the lights.", "NL L TL"),
    ("Turn right, then at the second set of lights turn left.", "R TNL TL"),
    ("Skip the first right, take the second, and then turn left at the lights.", "NR R TL"),
    ("Take the second right at the lights and then the third left.", "TNR TR NL NL L"),
    ("Carry straight on through the crossroads and turn right at the lights.", "NR TR"),
    ("Go straight over the crossroads, then straight through the lights, and turn left at the next junction.", "NL TNL L"),
    ("Turn left when you reach the lights, and then right when you reach the end of the road.", "TL R"),
    ("Go left at the lights, then at the end of the road go left again.", "TL L"),
    ("Go through the first junction and turn right at the second one, then left at the lights.", "NR R TL"),
    ("Turn left at the lights, then go straight on at the next lights, then turn right at the lights after that.", "TL TNR TR"),
    ("Turn right at the end of the road and then turn left after the lights.", "R TNL L"),
    ("First right, then left at the lights.", "R TL"),
    ("Next left, then next left again, then right at the lights.", "L L TR"),
    ("Take the second right and then turn left after the lights.", "NR R TNL L"),
    ("Take a left at the end of the street, then a right at the next junction, then another right at the lights.", "L R TR"),
    ("Miss the first two left turns and take the third, then go right at the second set of lights.", "NL NL L TNR TR"),
    ("Second right, then first left, then straight through the lights and right at the next set.", "NR R L TNR TR"),
    ("Left at the T-junction, then right at the lights.", "L TR"),
    ("Turn right at the lights, then go through the next junction, then turn left at the one after.", "TR NL L"),
    ("Take the second right and then go straight through the lights.", "NR R TNR"),
    ("At the next junction turn left, at the next junction turn right, and at the lights go straight on, then take the next right.", "L R TNR R"),
    ("Take the first left, and then at the second junction turn right, then straight on at the lights, and then the next left.", "L NR R TNL L"),
    ("Take the second left, go to the end of the road and turn right, then turn left at the second set of lights.", "NL L R TNL TL"),
    ("Drive to the end of the road and turn left, then take the first right, then the first left, then turn right at the lights.", "L R L TR"),

    # --- chatty directions with landmarks, travel and arrival ---
    ("Leave the car park and go to the end of the road, turn left, then at the lights turn right.", "L TR"),
    ("You'll come to a set of lights, turn left there, then take the second right.", "TL NR R"),
    ("Keep going until the road ends, then turn right, and you'll see a crossroads where you go left.", "R L"),
    ("Once you've passed the school, take the second right, then go left at the end of the road.", "NR R L"),
    ("When you reach the lights, turn left. You will then see a petrol station; take the next right after it.", "TL R"),
    ("The road bends left and then right. Keep going and turn left at the second junction.", "NL L"),
    ("Okay so you take the first right, then keep going until the lights and turn left there.", "R TL"),
    ("Go straight on at the lights and at the end of the road turn right.", "TNR R"),
    ("As soon as you come off the bridge, turn right, then take the second left.", "R NL L"),
    ("It's easy: left at the end of the road, right at the lights, and then it's the third house on the left.", "L TR"),
    ("Follow the road as it bends round to the right; you'll come to a T-junction, turn left there.", "L"),
    ("Go up the hill and at the top there's a set of lights; turn right, then take the next left.", "TR L"),
    ("Carry on past the football ground and turn left at the second crossroads, then right at the next.", "NL L R"),
    ("You will pass a big supermarket on your right, then take the next left.", "L"),
    ("Keep going for about five minutes until you reach some traffic lights, then turn right and park on the left.", "TR"),
    ("Once you've gone under the railway bridge, take the first left and then the first right.", "L R"),
    ("When you get to the end of the road turn left, follow it round the bend and turn right at the lights.", "L TR"),
    ("Drive to the crossroads and go straight across, then turn left at the next junction, then stop outside the bakery.", "NL L"),
    ("Go right at the lights by the cinema and then the first left after the bank.", "TR L"),
    ("Take the first left, which is easy to miss, and then the third right.", "L NR NR R"),
    ("Turn left at the end of this road, then it's the second right, then the first left, and we're the blue house on the corner.", "L NR R L"),
    ("When you see the lights, go straight through, and take the next right.", "TNR R"),
    ("You come to a crossroads with a pub on the corner; turn right there, and then take the third left.", "R NL NL L"),
    ("Drive for about 200 metres, then turn left at the junction and then right at the lights.", "L TR"),
    ("Take the next right, then follow the road for quite a while until you get to the end of it and turn left.", "R L"),
    ("It should take about ten minutes. Take the second left, then the second right.", "NL L NR R"),
    ("Take the first right after the church and then keep going until the lights, where you turn left.", "R TL"),
    ("Turn right at the lights, you will then go over a bridge; take the next left after it.", "TR L"),
    ("Go straight on at the first set of lights, turn left at the second set, and then take the third right.", "TNL TL NR NR R"),
    ("Go to the end of the road and turn right. You will then come to a set of lights; turn left there.", "R TL"),
    ("Take the next left. You will then go through two sets of lights before turning right at the third.", "L TNR TNR TR"),
    ("You'll reach a junction with traffic lights, turn right there. Then take the third left.", "TR NL NL L"),
    ("Take the third left, and then turn right at the second set of lights, and your destination will be on the left.", "NL NL L TNR TR"),
    ("The road goes on for a while and bends to the right; after the bend take the second left.", "NL L"),
    ("Turn left at the end of the road, then keep going for about a mile and turn right at the second set of lights.", "L TNR TR"),
    ("Keep going until you reach a big crossroads and turn left there, then keep going until the lights and turn left again.", "L TL"),
    ("When you reach the crossroads go straight over, and when you reach the lights turn right.", "NR TR"),
    ("Take the second left. Then you'll come to a set of lights; go straight over and take the next right.", "NL L TNR R"),
    ("Once you've passed the hospital, take the third left, then the first right.", "NL NL L R"),

    # --- with typos a reader would still understand ---
    ("Tkae the secnod left.", "NL L"),
    ("Trun rigth at the trafic lights.", "TR"),
    ("Take the frist left and then the thrid right.", "L NR NR R"),
    ("Go strait through the lights and turn left at the nex junction.", "TNL L"),
    ("Turn left at the secont set of lights.", "TNL TL"),
    ("Skip the frist right and take the secnd one.", "NR R"),
    ("At the end of the raod turn rihgt.", "R"),
    ("Take the 2nd rigth then the 1st left.", "NR R L"),
    ("Tunr left at the junciton, then right at the lights.", "L TR"),
    ("go past the first two junctons and turn left at the thrid", "NL NL L"),
    ("take the thrid left then left again at the end of the road", "NL NL L L"),
    ("Turn right at the traffic ligths and then take the second lfet.", "TR NL L"),
    ("Go left at the crosroads and then take the 4th right.", "L NR NR NR R"),
    ("Keep gonig until you see the lights, then trun left.", "TL"),
    ("Ignroe the first left and take the next one.", "NL L"),
    ("Take the first rihgt, second lefft, and first right.", "R NL L R"),
    ("Turn rite at the next junction, then left at the 2nd set of lights.", "R TNL TL"),
    ("Once youve passed the lights take the next left.", "TNL L"),
    ("Take a rigth at the T junction and then the second left", "R NL L"),
    ("tunr left at the lihgts, then go strait over the crossroads and take the nxet right", "TL NR R"),

    # --- long routes (7-15 decisions) ---
    ("Take the third right, then the second left, turn right at the second set of lights, and then take the fourth left.",
     "NR NR R NL L TNR TR NL NL NL L"),
    ("Turn left, then right, then left, then right, then left.", "L R L R L"),
    ("Take the first right, then the second left, go straight over the next three junctions and turn right at the fourth, then turn left at the lights.",
     "R NL L NR NR NR R TL"),
    ("Go through two sets of lights and turn left at the third, then take the second right, then the third left, and turn right at the end of the road.",
     "TNL TNL TL NR R NL NL L R"),
    ("Take the fifth left, then the fifth right, then the second left.",
     "NL NL NL NL L NR NR NR NR R NL L"),
    ("Skip the first two rights and take the third, then turn left at the lights, then right at the next lights, then take the second left and the second right.",
     "NR NR R TL TR NL L NR R"),
    ("Turn left at the end of the road, then take the second right, go straight through the lights and turn left at the next junction, then the third right, and you're there.",
     "L NR R TNL L NR NR R"),
    ("From here take the third left, the third right, the third left and then the third right.",
     "NL NL L NR NR R NL NL L NR NR R"),
    ("Right at the lights, left at the next lights, right at the next lights, left at the next lights.",
     "TR TL TR TL"),
    ("Take the first left, first right, first left, first right, first left, first right, and first left.",
     "L R L R L R L"),
    ("Turn right at the fourth set of lights, then take the fourth left, then the fourth right.",
     "TNR TNR TNR TR NL NL NL L NR NR NR R"),
    ("Pass three junctions and turn left at the fourth, pass two sets of lights and turn right at the third, then take the second left and the next right.",
     "NL NL NL L TNR TNR TR NL L R"),
    ("Go straight across five crossroads and turn right at the sixth, then take the second left, then the next right, then left at the lights.",
     "NR NR NR NR NR R NL L R TL"),
    ("Take the second left, then the second right, then the second left, then the second right, then the second left.",
     "NL L NR R NL L NR R NL L"),
    ("Turn right at the third junction, left at the third junction after that, right at the second set of lights, left at the next lights, then the second right and the third left.",
     "NR NR R NL NL L TNR TR TL NR R NL NL L"),
    ("It's a bit of a trek. Take the sixth right, then the fourth left, then the third right, and at the lights turn left.",
     "NR NR NR NR NR R NL NL NL L NR NR R TL"),
    ("Left at the lights, right at the lights, second left, third right, fourth left.",
     "TL TR NL L NR NR R NL NL NL L"),
    ("Go through the first three sets of lights and turn left at the fourth, then take the fifth right, then the second left, then the third right.",
     "TNL TNL TNL TL NR NR NR NR R NL L NR NR R"),
    ("Take the seventh left, then the seventh right.",
     "NL NL NL NL NL NL L NR NR NR NR NR NR R"),
    ("Take the sixth left, then the sixth right, then turn left at the lights.",
     "NL NL NL NL NL L NR NR NR NR NR R TL"),
    ("Take the eighth left and then the seventh right.",
     "NL NL NL NL NL NL NL L NR NR NR NR NR NR R"),
    ("Skip the first left and take the second, skip the first right and take the second, then turn left at the second set of lights and right at the third set of lights after that.",
     "NL L NR R TNL TL TNR TNR TR"),
    ("When you leave, go to the end of the road and turn left, take the third right, follow the road round the bend and turn left at the lights, then go straight through the next two sets of lights and turn right at the third, then you'll see the park on your left.",
     "L NR NR R TL TNR TNR TR"),
    ("Take the first right, second left, third right, fourth left, and then at the lights turn right.",
     "R NL L NR NR R NL NL NL L TR"),
    ("Right, left, right, left, right, left, right, left, right.", "R L R L R L R L R"),
    ("Turn left at the lights, then take the second right, then left at the end of the road, then the third right, then right at the second set of lights.",
     "TL NR R L NR NR R TNR TR"),
    ("OK, from the hotel follow the road to the end and turn right, take the second left, then you'll come to some lights, turn left there, and then it's the fourth right.",
     "R NL L TL NR NR NR R"),
]

HANDWRITTEN_V16_NO_BEHAVIOUR: list[str] = [
    "Follow the road for about two miles and the hotel is on your left.",
    "Drive on past the church and the car park is on the right.",
    "Just follow the road round, it's a long way.",
    "Thanks, see you soon!",
    "Park on the left outside the shop.",
    "Your destination is on the right.",
    "Keep following the signs for the airport.",
    "Drive for about ten minutes.",
    "Follow the road as it bends to the left and then to the right, and you'll arrive at the station.",
    "The road winds uphill for a couple of miles.",
    "Stop just after the bridge, the house is the third on the left.",
    "Please drive carefully, it gets busy around here.",
    "Head towards the town centre.",
    "Follow this road for 500 metres and then stop.",
    "You'll see the school on your right; we're next door.",
    "It's about a fifteen minute drive from here.",
    "Follow the road past the farm and the pub; the cottage is at the end on the left.",
    "Pull in on the right by the postbox.",
    "Drive on for about a kilometre and you're there.",
    "Follow the signs for the hospital and park in the visitors' car park.",
    "We're the red door opposite the bakery, thanks!",
]
