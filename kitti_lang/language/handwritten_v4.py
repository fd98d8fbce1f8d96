"""Hand-written validation set v4: 293 route instructions with gold Table I encodings, and 18 that name no
junction decision (must be refused).

A **validation split**, like v3-val (:mod:`kitti_lang.language.handwritten_val`): the encoder's settings may be
chosen on it and its errors may guide the reading; the hand-written test set v2 stays a test split.

It was written by a second helper engineer after the session-8 readings had been made on v3-val, and measured
once before anything was changed for it (reports/nle.md, notes of session 8): the session-7 encoder read
82.59 % of it, the session-8 encoder at that point 90.44 %. One gold was corrected on review (marked). It was
written after the shipped checkpoint was trained; :data:`IN_TRAINING_SPLIT` lists its texts that the
generated training split also holds.

The writer's own notes follow.

Hand-written set v4 of language-conditioned driving instructions with gold Table I encodings.

Written by hand on 2026-12-22 by a helper session of the kitti-lang project, in one sitting, from
scratch.  Rules it was written under:

* Independent of the corpus generator, the rule parser, the trained model and of every other
  hand-written set: none of those files were opened.  The only project sources read were the module
  docstring of ``kitti_lang/language/tokens.py`` (conventions 1-10) and the paper text (Tables I/II).
* Not checked against any encoder or model.  The only software applied to it is
  ``kitti_lang.language.tokens.check_encoding`` (token spelling) and a duplicate check.
* Every gold was worked out by hand, decision by decision, under conventions 1-10.
* The sentences imitate many kinds of speakers: delivery drivers reading a route, a grandparent on the
  phone, teenagers texting, taxi passengers correcting themselves, non-native speakers, a navigation
  app, people going by landmarks, a rally co-driver, a tourist reading hotel directions, British and
  American usage.

Convention choices made while writing (where the docstring left room):

* Landmarks (church, school, gas/petrol station, bakery, pharmacy) and street/route names
  ("onto 5th Street", "Route 9") only decorate a decision and never change it.  "Turn left at the
  lights by the church" is the first signal (TL).  Counts made *from* a landmark ("the first left after
  the school") were left out.
* Distances ("in 300 metres", "after about a mile", "continue for 2 km") are travel phrases: nothing.
* Self-corrections by a passenger ("the third right -- no, sorry, the second right") keep only the
  corrected decision; a trailing "not the first one" adds nothing (convention 3).
* "right," / "right?" / "alright" / "that's right" used as discourse words are not turns.
* "At the end of the road / at the bottom, turn left" = L (travel, then a first turn).
* "Turn X again at the next lights" / "left at the lights again" keeps the signal: TX.
* After a turn, ordinals and "the light after that" count afresh on the new road; so "right at the
  second light, left at the third light" = TNR TR TNL TNL TL.
* Deliberately left out as ambiguous: an ordinal above one right after going straight through a
  junction or signal not in the same count ("straight over the crossroads, then the second right",
  "through the lights, then the second left"), "go two lights, then make a right", "left three"
  (three lefts vs. the third left), mixed-side ordinals after a skip, blocks, roundabouts, exits,
  forks, T-junction geometry, U-turns and conditionals.
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    "at the third set of lights turn right", "continue until the end of the road", "keep straight", "left at the lights",
    "take the first left take the second", "take the first side street on the left", "three rights", "turn left",
    "your destination is on the right",
})


HANDWRITTEN_V4: list[tuple[str, str]] = [
    # ---------------------------------------------------------------- short, plain
    ("Turn left.", "L"),
    ("take a right", "R"),
    ("Hang a left at the light.", "TL"),
    ("Turn right at the traffic lights.", "TR"),
    ("Go straight.", "NL"),
    ("keep straight", "NL"),
    ("Just keep straight, please.", "NL"),
    ("Go straight through the lights.", "TNL"),
    ("Take the second left.", "NL L"),
    ("Take the 2nd right", "NR R"),
    ("third left", "NL NL L"),
    ("Take the fourth turning on the right.", "NR NR NR R"),
    ("Turn left at the second traffic light.", "TNL TL"),
    ("At the third set of lights, turn right.", "TNR TNR TR"),
    ("Turn left after the lights.", "TNL L"),
    ("turn right after the second set of lights", "TNR TNR R"),
    ("Go straight on at the next junction.", "NL"),
    ("Go straight at the next two junctions.", "NL NL"),
    ("Straight across the intersection, then hang a right.", "NR R"),
    ("Turn right at the corner.", "R"),
    ("At the second corner turn left.", "NL L"),
    ("Turn right at the stoplight.", "TR"),
    ("Left at the third stoplight.", "TNL TNL TL"),
    ("When you hit the signal, go right.", "TR"),
    ("when you hit the second signal hang a left", "TNL TL"),
    ("At the red light turn left.", "TL"),
    ("Take the first side street on the left.", "L"),
    ("Take the next right.", "R"),
    ("Turn left at the first junction.", "L"),
    ("Turn right at the third intersection.", "NR NR R"),
    ("Turn left at the second crossroads.", "NL L"),
    ("Take the fifth right.", "NR NR NR NR R"),
    ("Turn left at the fourth set of lights.", "TNL TNL TNL TL"),
    ("Go straight through two sets of lights.", "TNL TNL"),
    ("Don't turn left at the lights.", "TNL"),
    ("Don't turn right at the signal, go straight.", "TNR"),
    ("Drive through the first signal without turning left.", "TNL"),
    # ---------------------------------------------------------------- skips, negations, lists
    ("Skip the first right, take the second one.", "NR R"),
    ("Ignore the first two lefts and take the third.", "NL NL L"),
    ("Miss the first turning on the right and take the next one.", "NR R"),
    ("Don't take the first left; take the next.", "NL L"),
    ("Not the first right but the second one.", "NR R"),
    ("Take the second right, not the first.", "NR R"),
    ("Pass the first three turnings on the right, and take the fourth.", "NR NR NR R"),
    ("Don't take the first two rights, take the next one.", "NR NR R"),
    ("Go past two lefts and take the third left.", "NL NL L"),
    ("Go past the first and second rights and take the third.", "NR NR R"),
    ("Pass the first, second and third lefts and turn at the fourth.", "NL NL NL L"),
    ("Skip the first set of lights and turn left at the second.", "TNL TL"),
    ("Don't turn at the first two traffic lights, turn right at the third.", "TNR TNR TR"),
    ("Pass two sets of lights and turn left at the next one.", "TNL TNL TL"),
    ("Ignore the first side street on the right and take the next right.", "NR R"),
    ("Carry on past two side streets on the right and turn down the third.", "NR NR R"),
    ("don't take the first left take the 2nd", "NL L"),
    ("Miss the first two turnings on the left, then take the next left.", "NL NL L"),
    ("Ignore the first light and turn right at the next one.", "TNR TR"),
    ("Go past the first set of lights and turn left at the second set.", "TNL TL"),
    ("Not this left, the next one.", "NL L"),
    ("Skip three lefts and take the fourth.", "NL NL NL L"),
    ("Don't turn at the first junction, turn right at the second one.", "NR R"),
    ("Go through the first and second intersections and turn left at the third.", "NL NL L"),
    ("Go through the first junction and take a right at the second.", "NR R"),
    ("Pass two signals and turn right at the third.", "TNR TNR TR"),
    # ---------------------------------------------------------------- without turning, travel
    ("Go through two junctions without turning, then turn right.", "NR NR R"),
    ("Drive through the first signal without turning right, then turn right at the second.", "TNR TR"),
    ("Go through the lights without turning, then take the first left.", "TNL L"),
    ("Drive through three intersections without turning and then take a right.", "NR NR NR R"),
    ("Cross two intersections and turn left at the third.", "NL NL L"),
    ("Go straight at the crossroads, then turn right.", "NR R"),
    ("Keep going till you see the lights and turn right.", "TR"),
    ("Follow the road to the end and turn left.", "L"),
    ("Go straight, then turn right.", "R"),
    ("Continue along this road and take the first left.", "L"),
    ("Follow this road until you get to the lights, then turn left there.", "TL"),
    ("Keep going straight until the junction and go right.", "R"),
    ("Go straight through the lights and park on the right.", "TNL"),
    ("Go straight at the junction, your destination is on the right.", "NL"),
    ("go straight at the crossroads then park on the left", "NL"),
    ("Straight through the lights, then stop by the bakery on the right.", "TNL"),
    ("Cross the junction, then don't turn right at the lights.", "NR TNR"),
    ("Go straight at the next light and then take a left.", "TNL L"),
    ("Go straight through two lights and then take the first right.", "TNR TNR R"),
    ("Go through the lights and take the next right.", "TNR R"),
    ("At the lights go straight on, and then it's the first left.", "TNL L"),
    ("Straight over at the traffic lights and then it's the first left.", "TNL L"),
    ("Turn right, then go straight at the next junction.", "R NR"),
    ("Take the left at the lights, then straight through the next lights.", "TL TNL"),
    ("Go straight through the next three junctions.", "NL NL NL"),
    # ---------------------------------------------------------------- repetition
    ("Turn left two times.", "L L"),
    ("Take two rights.", "R R"),
    ("go left three times", "L L L"),
    ("Turn right, then right again.", "R R"),
    ("At the next two sets of lights, turn right.", "TR TR"),
    ("Take a right, then do it two more times.", "R R R"),
    ("Turn left at the lights, and again at the next lights.", "TL TL"),
    ("Go left three times, then right.", "L L L R"),
    ("Take the first right twice and then the second left.", "R R NL L"),
    ("Turn left, and then left again, and then right.", "L L R"),
    ("right twice then left twice", "R R L L"),
    ("Turn left at the next three traffic lights.", "TL TL TL"),
    ("Turn right, and then once more right.", "R R"),
    ("Hang a left and then another left.", "L L"),
    ("Take two lefts and then a right at the lights.", "L L TR"),
    # ---------------------------------------------------------------- 'number N'
    ("It's left number three.", "NL NL L"),
    ("Right number two, then left.", "NR R L"),
    ("Junction number four, right.", "NR NR NR R"),
    ("Left number three, then right number two.", "NL NL L NR R"),
    # ---------------------------------------------------------------- two or three decisions
    ("Take the second left, then right at the lights.", "NL L TR"),
    ("Turn left, then take the first right.", "L R"),
    ("Turn right, then the second left.", "R NL L"),
    ("Take the third right and then the first left.", "NR NR R L"),
    ("Turn right at the lights, then left at the light after that.", "TR TL"),
    ("Turn right at the junction, then left at the next set of lights.", "R TL"),
    ("Hang a right at the stoplight, then a left at the second intersection.", "TR NL L"),
    ("Take the second right, there's a church on the corner, and then turn left.", "NR R L"),
    ("Go past the petrol station and take the next left, then the second right.", "L NR R"),
    ("Turn left onto Elm Street and then right onto Baker Street.", "L R"),
    ("Take the second left and then the second right.", "NL L NR R"),
    ("left then right", "L R"),
    ("Go right at the lights and then take the third left.", "TR NL NL L"),
    ("Turn left at the second set of lights and then right after the next lights.", "TNL TL TNR R"),
    ("Skip the first left, take the next one, then go right at the signal.", "NL L TR"),
    ("Go past the first right, then turn left.", "NR L"),
    ("Go straight at the signal, then turn right.", "TNR R"),
    ("Take a left, go through the next two lights, then turn right.", "L TNR TNR R"),
    ("Take the first right and then the second right.", "R NR R"),
    ("Right, then left at the stoplight.", "R TL"),
    ("Take the third left and park on the right.", "NL NL L"),
    ("Turn left at the lights by the church and then take the first right.", "TL R"),
    ("Go down to the end of the road, turn right, then take the second left.", "R NL L"),
    # ---------------------------------------------------------------- delivery drivers reading a route
    ("Okay next stop. Left out of the depot, second right, then left at the lights.", "L NR R TL"),
    ("Right, route says: first right, first left, straight through two sets of lights, then right.", "R L TNR TNR R"),
    ("Drop three: take the third left, then right at the stoplight, then the 2nd left.", "NL NL L TR NL L"),
    ("From the warehouse go straight at the first junction, turn left at the second, then take the next right and park on the left.", "NL L R"),
    ("Next one's easy, just right at the lights and it's on the left.", "TR"),
    ("Left, left again, then past two rights and take the third right.", "L L NR NR R"),
    ("Route 14: turn right, go through the next three lights, turn left at the fourth, second right, first left, stop at number 22.", "R TNL TNL TNL TL NR R L"),
    ("Stop 6 of 9. Leave the yard, turn left, then it's the fourth on the right.", "L NR NR NR R"),
    ("Ok scanner says: right at lights, left at lights, then the 3rd left. Customer's house on the right.", "TR TL NL NL L"),
    ("Last drop: skip the first left, take the second, then right at the lights by the gas station.", "NL L TR"),
    ("Parcel for number 8: turn right twice, then straight through the signal, then left.", "R R TNL L"),
    # ---------------------------------------------------------------- grandparent on the phone
    ("Now, you go down our road and turn left at the bottom, then you want the second on the right, dear.", "L NR R"),
    ("Go along until you get to the traffic lights by the church and turn right there, then it's the first left after that, and we're the house with the blue gate.", "TR L"),
    ("When you come off the main road, oh what is it, you turn right, then you go past the school, and you take the third turning on the left. Have you got that?", "R NL NL L"),
    ("Keep going till you see the lights, turn left, and then left again at the next lights.", "TL TL"),
    ("You go straight over at the crossroads, dear, and then it's the first right.", "NR R"),
    ("Right, you turn left out of the station, go along to the lights and turn right, then it's the second left, then the first right, and then the third left, and we're at the end.", "L TR NL L R NL NL L"),
    ("Grandad says it's the second left after you come off the main road, then you turn right by the post office. Is that right? Yes, that's right.", "NL L R"),
    ("Now don't take the first left, that's the farm track, take the next left, and we're just there on the right.", "NL L"),
    ("You come to the lights and you go straight across, and then you turn left, it's the first one, by the little church.", "TNL L"),
    ("Oh you turn right, and then right again, and then, let me think, yes, left at the lights.", "R R TL"),
    # ---------------------------------------------------------------- teenagers texting
    ("ok so 2nd left then rite at the lights", "NL L TR"),
    ("go left then left again then 1st right", "L L R"),
    ("skip the 1st 2 rights n take the 3rd", "NR NR R"),
    ("straight thru the lights then left", "TNL L"),
    ("left at the lights then 3rd right lol", "TL NR NR R"),
    ("turn r at the 2nd light", "TNR TR"),
    ("its like left left right left", "L L R L"),
    ("right at the stoplight then 1st right after that", "TR R"),
    ("ok so left then 2nd right then left at the lights then skip 2 lefts and take the 3rd then right", "L NR R TL NL NL L R"),
    ("turn r, then 3rd l, then r at lights, then l at the next lights, then 2nd r", "R NL NL L TR TL NR R"),
    ("ur gonna go left twice then right at the light", "L L TR"),
    ("nah not that left the next one", "NL L"),
    ("thru 2 lights then left at the 3rd", "TNL TNL TL"),
    ("alright listen. left at the signal. next signal right. then three lefts in a row. then 1st right. got it?", "TL TR L L L R"),
    ("ok here's the whole thing: R, L, R, L at lights, R at lights, 2nd L, 2nd R, straight at the lights, L, R, L, and ur there", "R L R TL TR NL L NR R TNL L R L"),
    ("omg just go straight", "NL"),
    ("4th right ur welcome", "NR NR NR R"),
    ("left then straight at the lights then right", "L TNR R"),
    # ---------------------------------------------------------------- taxi passengers
    ("Take the second left, not the first one.", "NL L"),
    ("Take the third right... no sorry, the second right.", "NR R"),
    ("Left at the lights, then, uh, the second right, no wait, the first right, sorry.", "TL R"),
    ("Straight on at these lights, then left at the next lights, then stop by the hotel.", "TNL TL"),
    ("Could you take the next left, and then the third right please? Thanks.", "L NR NR R"),
    ("Okay take the next left, then the second right, no, sorry, the third right, then go straight at the lights, then left, then stop.", "L NR NR R TNL L"),
    ("Sorry, not this right, the one after, and then left at the lights.", "NR R TL"),
    ("Oh I should have said, turn left at the lights, not right. Then the first right.", "TL R"),
    ("Right here, driver, I mean, turn right at this junction, then the second left, and you can drop me there.", "R NL L"),
    ("Go right at the light, yeah, and then, um, I think it's left twice.", "TR L L"),
    # ---------------------------------------------------------------- non-native speakers
    ("You go in the second street at left, after you turn at right in the traffic light.", "NL L TR"),
    ("Please to drive straight in two crossings and then to turn on the right.", "NR NR R"),
    ("At the third traffic light you must turn to the left.", "TNL TNL TL"),
    ("First you turn right, then on the second street you turn left, then on the lights again right.", "R NL L TR"),
    ("Not take the first street on left, take the next one.", "NL L"),
    ("First you go the second on right, after you go left on the traffic light, after that you go straight two crossings and at the third you turn to left, and then you take first right, my house is there.", "NR R TL NL NL L R"),
    ("You must turn on left two times, and after on right.", "L L R"),
    ("In the lights you go direct, not turning, and after you take right.", "TNR R"),
    ("Take please the right street number three.", "NR NR R"),
    ("After the second traffic light you turn in left.", "TNL TNL L"),
    ("Go until the end of this street and make the left, after that the first right.", "L R"),
    # ---------------------------------------------------------------- navigation app
    ("In 300 metres, turn left. Then, in 500 metres, turn right.", "L R"),
    ("At the traffic lights, turn right.", "TR"),
    ("In 200 m, take the second left.", "NL L"),
    ("Continue straight for 1.2 km. At the third traffic light, turn left.", "TNL TNL TL"),
    ("In 400 feet, turn right onto Maple Avenue, then turn left onto 5th Street.", "R L"),
    ("Turn left onto Route 9, then in 2 miles take the 3rd right.", "L NR NR R"),
    ("Continue on the current road. At the second traffic signal, turn right. Your destination is on the left.", "TNR TR"),
    ("In 200 metres, turn right. In 400 metres, at the traffic lights, turn left. Then take the second right. Continue for 800 metres, then turn left. At the next traffic signal, turn right. Your destination is on the left.", "R TL NR R L TR"),
    ("Turn left. Then turn right. At the traffic lights, turn left. At the second traffic light, turn right. Take the third right. Then turn left. Then turn left. Then turn right. Your destination is on the right.", "L R TL TNR TR NR NR R L L R"),
    ("In 100 yards, take the first right. Then, at the traffic lights, continue straight. Then take the first left.", "R TNL L"),
    ("After 1 mile, turn right at the fourth intersection.", "NR NR NR R"),
    ("Proceed to the traffic lights and turn left. Then turn right. You have arrived.", "TL R"),
    # ---------------------------------------------------------------- landmarks, from memory
    ("Take a left at the church, then the second right, then a left at the lights by the gas station, then straight through the next lights, then the first right, the school's on the corner.", "L NR R TL TNR R"),
    ("There's a big church, you turn right just there, then it's the third left, I think there's a pharmacy on that corner.", "R NL NL L"),
    ("Go past the school and the gas station, keep going till you hit the lights, turn left, and it's the second right after that.", "TL NR R"),
    ("From the gas station: take the second left, then right, then right, then the third left, then left at the lights, and the school is on your right.", "NL L R R NL NL L TL"),
    ("Turn right at the lights, the ones with the petrol station, then first left, then we're opposite the bakery.", "TR L"),
    # ---------------------------------------------------------------- rally co-driver
    ("Left. Right. Second left. Lights, right.", "L R NL L TR"),
    ("Two lefts, one right, lights straight, right.", "L L R TNR R"),
    ("Three rights.", "R R R"),
    ("L. R. 2nd L. lights R. lights straight. 3rd R.", "L R NL L TR TNR NR NR R"),
    ("Right. Right. Left at lights. Second right. Straight at lights. Left.", "R R TL NR R TNL L"),
    ("Left at lights. Right at lights. Left at lights. Right at lights. Straight at lights.", "TL TR TL TR TNR"),
    ("Second left, second right, second left, second right.", "NL L NR R NL L NR R"),
    ("Right. Left. Right at the lights. Left at the lights. Second right. Third left. Right.", "R L TR TL NR R NL NL L R"),
    ("Left, left, right, right, left.", "L L R R L"),
    ("Fourth left, then first right, then lights left.", "NL NL NL L R TL"),
    # ---------------------------------------------------------------- tourist reading hotel directions
    ("From the airport exit, turn right at the first traffic lights, then pass two sets of lights and turn left at the third, then take the second right; the hotel is on your left.", "TR TNL TNL TL NR R"),
    ("Hotel directions: leaving the station car park, turn right. At the second traffic light turn left. Take the third turning on the right. At the end of the road turn left. The hotel is on your right.", "R TNL TL NR NR R L"),
    ("It says: from the motorway exit, turn left at the lights, go straight over two crossroads and turn right at the third, then second left, first right, left at the lights, right at the next lights, and the hotel is on your left.", "TL NR NR R NL L R TL TR"),
    ("The booking email says to turn left after the bridge, then take the second right and the hotel is at the end of the road.", "L NR R"),
    ("Okay the brochure says: at the traffic lights by the cathedral turn right, then turn left twice, and the car park is on the right.", "TR L L"),
    # ---------------------------------------------------------------- British usage
    ("Take the third turning on the left.", "NL NL L"),
    ("Straight over at the crossroads and first right.", "NR R"),
    ("Turn left at the T-junction at the end of the road, then take the second turning on the right.", "L NR R"),
    ("Carry on through the traffic lights and take the next left.", "TNL L"),
    ("Left at the junction, right at the lights, then straight over at the next lights, and it's the first turning on the left.", "L TR TNL L"),
    ("Take the second turning on the left, then straight over two sets of lights, then left again.", "NL L TNL TNL L"),
    ("From the motorway, first left, second right, straight on at the lights, then first left, park up.", "L NR R TNL L"),
    ("So: right, right, then at the lights left, then second right, then at the lights straight on, then first left, park up.", "R R TL NR R TNL L"),
    # ---------------------------------------------------------------- American usage
    ("Make a left at the light and then a right at the next intersection.", "TL R"),
    ("alright so you're gonna hang a right at the stoplight, then your second left, then go straight at the next light, then it's the first right and then the first left and you'll see us", "TR NL L TNR R L"),
    ("Go down two intersections and make a right at the third one.", "NR NR R"),
    ("Hang a right at the signal, then another right at the next signal.", "TR TR"),
    ("Make your second left, then your third right, then hang a left at the light.", "NL L NR NR R TL"),
    # ---------------------------------------------------------------- longer plans, assorted voices
    ("Take the first left, then the second right, then left at the lights, straight through the next lights, and finally the third right.", "L NR R TL TNR NR NR R"),
    ("Right out of the car park, left at the lights, second left, first right, then right again at the next lights.", "R TL NL L R TR"),
    ("Turn left twice, then right at the lights, then left three times.", "L L TR L L L"),
    ("Skip the first right, take the next one, then left at the second set of lights, then go straight through the next light and turn right after it.", "NR R TNL TL TNR R"),
    ("turn left at the lights then right twice then left at the lights again then right", "TL R R TL R"),
    ("Go past the first left and the second left and turn at the third left, then right at the signal, then right again at the next signal, then the first left.", "NL NL L TR TR L"),
    ("Go through the first and second junctions and turn right at the third, then take the second left, then at the lights turn right, then straight through two sets of lights, then right.", "NR NR R NL L TR TNR TNR R"),
    ("Take left number three, then right number two, then left at the lights, and then left again at the next lights.", "NL NL L NR R TL TL"),
    ("Route for the long run: first right, first left, second right, left at the lights, straight through two lights, right at the third light, then skip two lefts and take the third, then right.", "R L NR R TL TNR TNR TR NL NL L R"),
    ("Turn right, go straight through the lights, take the second left, go past two rights, and take the third right; at the lights turn left; done.", "R TNL NL L NR NR R TL"),
    ("Leaving the school, turn left, follow the road to the end and turn right, then take the third left, then right at the lights, then left again at the lights after that.", "L R NL NL L TR TL"),
    ("Take the first right, then the first left, then the first right, then the first left, then the first right.", "R L R L R"),
    ("Go straight at the first intersection, turn left at the second one, then turn right, then turn right again, then take the fourth left.", "NL L R R NL NL NL L"),
    ("um so first you take the first left, um, then the third right, and then you go left at the signal and right at the next signal, and then um the second left", "L NR NR R TL TR NL L"),
    ("Ignore the first left, take the next left, ignore the next right, take the right after that, then left at the red light.", "NL L NR R TL"),
    ("Pass two sets of lights and turn left at the third, then go past the first right and take the second, then turn left twice.", "TNL TNL TL NR R L L"),
    ("Drive through the first signal without turning right and turn right at the second signal, then take the third left, then turn right, and right again.", "TNR TR NL NL L R R"),
    ("Turn right, then turn left, then turn right at the lights, then go through three junctions without turning and turn left at the fourth.", "R L TR NL NL NL L"),
    ("Do a right, then a left, then skip three rights and take the fourth, then left at the traffic light.", "R L NR NR NR R TL"),
    ("Go left, then keep going till you see the lights and turn right, then the 2nd left, then keep going to the end of the road and turn left, then 1st right.", "L TR NL L L R"),
    ("Turn right, turn right, turn left, turn left, turn right, turn left.", "R R L L R L"),
    ("After the lights turn left, then turn right after the next lights, then the second left.", "TNL L TNR R NL L"),
    ("Get on the main road by turning left, go straight at the next three junctions, right at the fourth, left at the lights, then take two lefts and you're there.", "L NR NR NR R TL L L"),
    ("First left, then second right, then straight through two sets of lights, then left, then right, then left again, then stop outside the bakery.", "L NR R TNL TNL L R L"),
    ("Take the 2nd right, 3rd left, 2nd right, then at the 2nd light turn left.", "NR R NL NL L NR R TNL TL"),
    ("Turn left, then don't take the first right, take the second, then turn left at the lights, then don't turn left at the next lights, then turn right.", "L NR R TL TNL R"),
    ("Go straight through four intersections and then turn left.", "NL NL NL NL L"),
    ("Take the first right and then straight away the first left, then keep going till you see the lights and turn right, then take the third left and then right at the end of the road.", "R L TR NL NL L R"),
    ("Cross three junctions, turn right at the fourth, then cross two junctions and turn left at the third.", "NR NR NR R NL NL L"),
    ("Right at the second light, left at the third light.", "TNR TR TNL TNL TL"),
    ("Take the first left, the second right, the third left, and the fourth right.", "L NR R NL NL L NR NR NR R"),  # gold corrected on review (it read "NR NR R NR R")
    ("So it's left, then right at the lights, then left at the lights, then right, then the second left, then right at the lights, then straight on at the next lights, then left.", "L TR TL R NL L TR TNL L"),
    ("Turn left at the lights, skip the next two rights, take the third, then left, then left again, then right at the lights.", "TL NR NR R L L TR"),
    ("You turn right, and right again, and right again, and then left, and left again.", "R R R L L"),
    ("At the first lights go left, at the next lights go right, then take the second left and the third right.", "TL TR NL L NR NR R"),
    ("Go straight at the first two junctions, left at the third, then right, then go straight at the lights, then left at the next lights.", "NL NL L R TNL TL"),
    ("Okay um so from here, left, then at the second set of lights right, then um the first left, then the second right, then just keep going till the lights and turn left.", "L TNR TR L NR R TL"),
    ("Take the next left, then go through two sets of lights without turning and take the first right after them, then the second left.", "L TNR TNR R NL L"),
    ("Left at the signal, then at the second signal left again, then third right, then straight through the signal, then left.", "TL TNL TL NR NR R TNL L"),
    ("Turn right. Take the second left. Take the second left again. Turn right at the lights. Turn left.", "R NL L NL L TR L"),
    # ---------------------------------------------------------------- typos, casing, discourse
    ("trun left at teh lights", "TL"),
    ("take the secnod rigth", "NR R"),
    ("lfet then rihgt", "L R"),
    ("TAKE THE THIRD LEFT THEN RIGHT", "NL NL L R"),
    ("Turn Right At The Second Traffic Light Then Left", "TNR TR L"),
    ("ok so um take the first right", "R"),
    ("Alright, so, second left, yeah?", "NL L"),
    ("Right, so, turn left at the lights and then it's the first right.", "TL R"),
    ("yeah that's right, the third left", "NL NL L"),
    ("Take the second left, right? And then right at the lights.", "NL L TR"),
    ("um, go straight through the lights, then turn right, then um, left", "TNR R L"),
    ("thx, just left at the 3rd light pls", "TNL TNL TL"),
    ("go rigth at the trafic light then secnd left", "TR NL L"),
    ("Erm, straight over the crossroads and then left, I think.", "NL L"),
    ("So basically just turn right twice", "R R"),
    ("LEFT AT THE LIGHTS!!", "TL"),
    ("Skip the frist left and tkae the next", "NL L"),
    ("ok ok ok first left and then the second right and then ur basically there", "L NR R"),
]

HANDWRITTEN_V4_NO_BEHAVIOUR: list[str] = [  # name no junction decision: must be refused
    "Thanks so much, see you soon!",
    "Your destination is on the right.",
    "Park on the left just past the bakery.",
    "It's the second house on the left, the one with the red door.",
    "Follow the road for about two kilometres.",
    "Continue until the end of the road.",
    "right, so, um, where was I",
    "Left my phone in the car, be there in a sec",
    "You're right, that's the place.",
    "Wait a second, I'll check the map.",
    "the entrance is on your left, second door",
    "ok see u in 5 lol",
    "Stop here please, right here is fine.",
    "The car park is on the right side of the street.",
    "asdf qwerty zxcv",
    "Hold on a second, let me ask my husband.",
    "The left lane is closed, so drive carefully.",
    "Follow the signs for the city centre, the hotel is on the left.",
]
