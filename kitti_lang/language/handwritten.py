"""Hand-written test set v2: 170 instructions written without looking at the generator's templates.

Written for issue 19, after the generator and independently of it: each block imagines a different
person giving directions (a terse local, a chatty passenger, someone counting on their fingers, a
non-native speaker, a British and an American driver, someone typing fast on a phone, someone reading a
whole route off a map), with their own words, orders and sentence shapes. Every gold encoding was
checked by hand against Table I of the paper and the conventions of :mod:`kitti_lang.language.tokens`
(ordinals count junctions offering the named side; after passing junctions, an ordinal counts from the
start; a straight-through whose side is not named takes the side of the nearest turn named after it,
else before it, else left; repetitions repeat the whole decision; landmarks and arrival words emit
nothing).

This is a **test split: training never reads it** (``tests/test_language_model.py`` checks that no
instruction here is a training text). It is still written by one engineer, not collected from users.
"""

from __future__ import annotations

HANDWRITTEN_V2: tuple[tuple[str, str], ...] = (
    # --- a terse local: few words, no verbs
    ("Left, then second right.", "L NR R"),
    ("right twice", "R R"),
    ("Two lefts then a right.", "L L R"),
    ("Straight through the lights, then left.", "TNL L"),
    ("3rd right.", "NR NR R"),
    ("First left, first right, first left.", "L R L"),
    ("Left at lights, right at next lights.", "TL TR"),
    ("Go left. Then right. Then left again.", "L R L"),
    ("right right left", "R R L"),
    ("straight, straight, then right", "NR NR R"),
    ("Lights: left.", "TL"),
    ("Second left after the lights.", "TNL NL L"),
    ("Right, left, left.", "R L L"),
    ("left at the end", "L"),
    # --- a chatty, polite passenger
    ("Could you take the next left for me, and then the second right after that?", "L NR R"),
    ("Hi there! If you could turn right at the traffic lights that would be great.", "TR"),
    ("So what you want to do is take the third turning on the left.", "NL NL L"),
    ("Okay, um, so you're gonna go straight past the first set of lights and then hang a left at the second set.",
     "TNL TL"),
    ("Right, so, carry on and take the second road on your right, cheers.", "NR R"),
    ("Would you mind turning left here and then right at the big crossroads?", "L R"),
    ("Oh, and when we get to the lights I need you to go right, thank you so much.", "TR"),
    ("If it's not too much trouble, the first right and then the first left, please.", "R L"),
    ("Lovely, now just keep going and take the next left when you can.", "L"),
    ("I think it's the second right... yes, the second right, then we're there.", "NR R"),
    # --- repetitions
    ("Turn left twice.", "L L"),
    ("Turn right twice and then left.", "R R L"),
    ("Make three right turns in a row.", "R R R"),
    ("Hang two rights.", "R R"),
    ("Take a left, and another left straight after that.", "L L"),
    ("Go right at the next two junctions.", "R R"),
    ("At the next two sets of lights turn right both times.", "TR TR"),
    ("Left three times and you're there.", "L L L"),
    ("Turn left at the lights, then at the next lights left again.", "TL TL"),
    ("Do two lefts, then go straight at the lights.", "L L TNL"),
    ("Turn right, right again, then left at the lights.", "R R TL"),
    ("Two rights and a left.", "R R L"),
    ("turn left 2 times then right 2 times", "L L R R"),
    ("Turn right at the lights twice.", "TR TR"),
    ("Go left at the lights, then right twice.", "TL R R"),
    ("Take the next two rights, then the left after the lights.", "R R TNL L"),
    ("Four lefts in a row, I know it sounds like a circle.", "L L L L"),
    ("Left, and then left once more.", "L L"),
    # --- ordinals in every form
    ("Take left number three.", "NL NL L"),
    ("Turn right at the 3rd junction.", "NR NR R"),
    ("Left turn number two, please.", "NL L"),
    ("Skip two junctions, then turn left.", "NL NL L"),
    ("Skip the next two side streets and turn right on the third.", "NR NR R"),
    ("The left after the next one.", "NL L"),
    ("You want the second left, then the third right.", "NL L NR NR R"),
    ("Turn off at the second right.", "NR R"),
    ("Turn right on the fifth street.", "NR NR NR NR R"),
    ("Take your 2nd right and 1st left.", "NR R L"),
    ("Second right, then straight over two crossroads, then first left.", "NR R NL NL L"),
    ("At the third set of traffic lights, turn left.", "TNL TNL TL"),
    ("Turn right at the 2nd light.", "TNR TR"),
    ("Go left at the fourth set of lights.", "TNL TNL TNL TL"),
    ("Count three intersections and turn right at the third one.", "NR NR R"),
    ("Your turn is the fourth one on the left.", "NL NL NL L"),
    ("Take right number 2 and then left number 2.", "NR R NL L"),
    ("Turn left at the 1st lights and right at the 3rd junction.", "TL NR NR R"),
    # --- passing, skipping, negations
    ("Go past the first left and the second left and then turn at the third left.", "NL NL L"),
    ("Drive through the first signal without turning right and take a right at the next signal.", "TNR TR"),
    ("Don't take the first right, take the one after it.", "NR R"),
    ("Ignore the first left, it's the second one you want.", "NL L"),
    ("Don't turn at the lights, keep going and turn left at the next junction.", "TNL L"),
    ("Go straight through the lights without turning, then turn right.", "TNR R"),
    ("Not this left but the next one.", "NL L"),
    ("Pass two rights, then take the third.", "NR NR R"),
    ("Miss the first turning on the right and take the second.", "NR R"),
    ("Don't go left at the first junction; carry on and take the second left.", "NL L"),
    ("Go past three junctions and turn left at the fourth.", "NL NL NL L"),
    ("Go straight at the crossroads without turning left, and then right at the lights.", "NL TR"),
    ("Take the third right, skipping the first two.", "NR NR R"),
    ("Take the second right, not the first one!", "NR R"),
    ("Don't turn right at the lights, go straight on and take the next right.", "TNR R"),
    ("Avoid the first two lefts and take the third.", "NL NL L"),
    ("Pass the first and second junctions, then turn right at the third.", "NR NR R"),
    ("Go straight on through two junctions without turning and then turn left.", "NL NL L"),
    ("Ignore the lights, keep going straight, then take the first left.", "TNL L"),
    ("Never mind the first right, take the next one.", "NR R"),
    # --- signals
    ("At the lights, go right.", "TR"),
    ("Turn left at the second set of lights.", "TNL TL"),
    ("Right at the signal.", "TR"),
    ("When the road reaches the traffic lights, make a left.", "TL"),
    ("Go through two sets of lights and take the next right.", "TNR TNR R"),
    ("Take a right at the third traffic light.", "TNR TNR TR"),
    ("Straight on at the first lights, left at the second lights.", "TNL TL"),
    ("Left at the stoplight, then right at the next stoplight.", "TL TR"),
    ("Turn right once you're through the lights.", "TNR R"),
    ("At the traffic signal go straight, then take the first right.", "TNR R"),
    ("Keep on until the lights then turn right.", "TR"),
    ("After the second lights turn left.", "TNL TNL L"),
    ("Take the left at the lights and then the second right.", "TL NR R"),
    ("Right at the traffic lights, and then left at the next set.", "TR TL"),
    # --- landmarks as filler
    ("Turn left by the petrol station.", "L"),
    ("Take the first right after the bakery.", "R"),
    ("Go past the park and take the second left.", "NL L"),
    ("Turn right just before the bridge.", "R"),
    ("Opposite the church, turn left.", "L"),
    ("Left at the lights by the supermarket.", "TL"),
    ("Go down past the hospital, then right at the crossroads.", "R"),
    ("At the McDonald's take a left.", "L"),
    ("Keep going past the school and the church, then turn right at the lights.", "TR"),
    ("Take a left at the second junction, the one with the big oak tree.", "NL L"),
    ("Turn right where the old cinema used to be.", "R"),
    ("Left at the lights near the station, then the second right, the road with the red post box.", "TL NR R"),
    # --- discourse fillers and hesitations
    ("Uh, so, like, take the next right, yeah?", "R"),
    ("Erm, left here, then, um, the second right.", "L NR R"),
    ("Okay okay, turn left at the lights, alright?", "TL"),
    ("So basically you go straight at the junction and then it's a left at the lights.", "NL TL"),
    ("Right, so, first left, then you want the third right.", "L NR NR R"),
    ("Alright then - take a left, go through the lights, and take another left.", "L TNL L"),
    ("Hmm, let me think... yes, second left.", "NL L"),
    ("Well, you know, just turn right at the lights and then, uh, left.", "TR L"),
    ("Sooo, the first left, and, er, that's basically it.", "L"),
    # --- typing fast on a phone: typos, capitals, no punctuation
    ("TAKE THE SECOND LEFT THEN TURN RIGHT AT THE LIGHTS", "NL L TR"),
    ("tun left at the secnd junction", "NL L"),
    ("trun rihgt at teh traffic lihgts", "TR"),
    ("go stright thru the lights then left", "TNL L"),
    ("Take The Third Right Please", "NR NR R"),
    ("left at the intersectoin then rigth", "L R"),
    ("take a lfet after the signal", "TNL L"),
    ("sceond right then frist left", "NR R L"),
    ("turn left twice n then right", "L L R"),
    ("rite at the lights", "TR"),
    ("LEFT LEFT RIGHT", "L L R"),
    ("go str8 at the lights n take 2nd left", "TNL NL L"),
    # --- a non-native speaker: other word orders
    ("At second crossing you go left.", "NL L"),
    ("Please you go right on the lights.", "TR"),
    ("Left you take at the third street.", "NL NL L"),
    ("To the right at the second intersection.", "NR R"),
    ("The lights you pass, then left.", "TNL L"),
    ("Go, go straight, and on the third junction turn right.", "NR NR R"),
    ("First you turn right, after you turn left two times.", "R L L"),
    ("On the traffic light number two you turn to left.", "TNL TL"),
    # --- a British driver
    ("Carry on past the lights and take the first turning on your right.", "TNR R"),
    ("Straight over at the crossroads, then first left.", "NL L"),
    ("Bear right at the fork.", "R"),
    ("Go right at the T-junction.", "R"),
    ("At the top of the road turn left.", "L"),
    ("Take the next left after the pub.", "L"),
    ("Turn left at the lights, then it's second on the right.", "TL NR R"),
    # --- an American driver
    ("Make a right at the stop light.", "TR"),
    ("Hang a left on the second street.", "NL L"),
    ("Make a left at the light, then your second right.", "TL NR R"),
    ("Go straight through the intersection and hang a right at the light.", "NR TR"),
    # --- arrival after the last turn
    ("Turn left, and it's the third house on the right.", "L"),
    ("Take the second right and park on the left.", "NR R"),
    ("First left then you'll see it on your right.", "L"),
    ("Right at the lights and we're the blue building on the left.", "TR"),
    # --- going straight only
    ("Keep straight at the next junction.", "NL"),
    ("Just drive straight on.", "NL"),
    ("Don't turn anywhere, just keep straight through the next three junctions.", "NL NL NL"),
    # --- mixed
    ("Take the first right, and at the second set of lights turn left.", "R TNL TL"),
    ("Right at the end of the road, then left at the lights, then keep straight through the next two sets of lights.",
     "R TL TNL TNL"),
    ("Turn left, then go past two right turns, and take the third right.", "L NR NR R"),
    ("Go straight past the first junction, then turn right at the next one.", "NR R"),
    ("At the junction turn left and at the next junction turn left again.", "L L"),
    ("Take the first left after you go through the lights.", "TNL L"),
    ("Right out of here, second left, and then straight on at the lights.", "R NL L TNL"),
    ("Go right, then left at the second lights.", "R TNL TL"),
    # --- a whole route read off a map: 10-15 decisions
    ("Left, right, left, right, left, right, left, right, left, right.", "L R L R L R L R L R"),
    ("Turn left, then right, then left twice, then right twice, then left at the lights, then right at the next "
     "lights, then straight over the crossroads and finally left.", "L R L L R R TL TR NL L"),
    ("Take the first right, the second left, the third right and then the first left at the lights, then go "
     "straight through two sets of lights and turn right at the next one.", "R NL L NR NR R TL TNR TNR TR"),
    ("Right at the lights, left at the next junction, right, right, left at the second junction, straight at the "
     "lights, then the third left and a right at the end.", "TR L R R NL L TNL NL NL L R"),
    ("Turn right three times, then left three times, then right at the lights, then go straight through two "
     "intersections and turn left at the third.", "R R R L L L TR NL NL L"),
    ("Two lefts, two rights, two lefts, two rights, then left at the lights and right at the next lights.",
     "L L R R L L R R TL TR"),
    ("Take the second left, then the second right, then the second left again, then the second right again, and "
     "finally the second left at the lights.", "NL L NR R NL L NR R TNL TL"),
    ("Left at the lights, right at the lights, left at the lights, right at the lights, then the third left, then "
     "the third right, then straight through the lights, then left, then right twice.",
     "TL TR TL TR NL NL L NR NR R TNL L R R"),
    ("From the hotel turn left, then right at the lights, go straight through the next two junctions, turn left, "
     "take the second right, then left at the traffic lights, right at the following set of lights, straight over "
     "the crossroads and left at the end of the road.", "L TR NL NL L NR R TL TR NL L"),
    ("Left, left, right, then straight at the lights, left, right twice, left at the lights, right at the second "
     "junction, then the first left, right, and left again at the lights, then two more lefts.",
     "L L R TNL L R R TL NR R L R TL L L"),
    ("OK so from here you take the first left, then the first right, then at the lights you go left, then keep "
     "going straight through the next lights, then it's the second right, then left, then left again, then right, "
     "and a right at the lights at the very end.", "L R TL TNR NR R L L R TR"),
    ("Go right, then left at the lights, then skip two lefts and take the third, then right twice, then straight at "
     "the next junction and left at the lights.", "R TL NL NL L R R NL TL"),
    ("First right, first left, second right, second left, third right, then left at the lights.",
     "R L NR R NL L NR NR R TL"),
)

#: hand-written instructions that name no behaviour (the encoder must refuse them)
HANDWRITTEN_V2_NO_BEHAVIOUR: tuple[str, ...] = (
    "Can we stop for coffee somewhere?", "I'm not sure where we are.", "Just get me to the airport, I'm late.",
    "Is it far?", "Mind the cyclist!", "the lights are red", "left my wallet at home", "You're doing great.",
    "Honestly, anywhere is fine.", "zzz qqq",
)
