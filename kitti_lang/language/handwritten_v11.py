"""Hand-written validation set v11: 330 route instructions with gold Table I encodings, and 22 that name no
junction decision (must be refused).

A **validation split**, like v3-val and the other hand-written validation sets: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 10 from the conventions of :mod:`kitti_lang.language.tokens` and the paper alone, without seeing any other hand-written set or project file, as written directions: e-mails and invitations, route sheets of a rally or a delivery round, forum posts, numbered steps and abbreviations. It was measured once, with the gold as written, before anything was changed for it (notes of session 10).

The writer's own notes follow.

Hand-written validation set v11 (draft).

Author: a helper session of kitti-lang, 2026-12-22.

Style: written directions -- e-mails and invitations telling guests how to drive to a
house, printed rally route sheets and tulip notes, delivery-round sheets, forum posts,
formal notices; numbered / bulleted steps, semicolons, terse abbreviations ("L at the
2nd lights", "R @ T", "SO x-rds", "x2", "approx."), parenthetical remarks and written
self-corrections.

Rules written under
-------------------
* Sources read: only the module docstring of ``kitti_lang/language/tokens.py``
  (tokens L R NL NR TL TR TNL TNR, conventions 1-10) and the paper (Tables I and II,
  Section III.A; the Table III example "take second right and then third left" =
  NR R NL NL L).  No other hand-written set, encoder, parser, corpus, test or report of
  the project was opened, and no encoder, model or parser of the project was run on
  these sentences.  Python was used only to check token spelling, the 1-15 length
  range and duplicate texts.
* Every gold was worked out by hand, decision by decision, under conventions 1-10 and
  the choices below.  Gold = tokens separated by single spaces, 1 to 15 tokens.
* Landmarks (pubs, churches, garages, bridges, signs, street names, controls) never
  count as junctions; distances, times and odometer readings are travel and emit
  nothing; arrival remarks emit nothing even when they name a side or an ordinal
  ("we're the third house on the left"); greetings, sign-offs, step numbers and leg /
  drop / tulip headers are filler.
* Sentences a careful reader could encode in two ways under the conventions were left
  out.  In particular the set avoids: roundabouts and exits, forks, "bear / keep
  left", U-turns, leaving a drive, car park or motorway, pedestrian and level
  crossings, junctions said to have lights but not called lights, numbered lights
  whose numbering may or may not restart after a turn, a struck-out (corrected) side
  that would be the side rule 4 picks, arrival sides that would change rule 4's
  default, and the count disputes listed under C2.
* HANDWRITTEN_V11_NO_BEHAVIOUR holds texts that name no junction decision at all
  (travel, arrival, filler, gibberish); the encoder must refuse them (rule 7).  None
  of them is a bare "go straight" / "keep straight" (rule 5's exception = NL).

Convention choices (where the docstring leaves room)
----------------------------------------------------
C1  Counts restart after a turn: an ordinal after a turn counts from that turn (the
    paper: "first left ... followed by the third right" = L NR NR R; "second right and
    then third left" = NR R NL NL L).  "1st R" / "next R" after a turn = R.
C2  After going straight through or skipping junctions, an ordinal is used only in
    rule 3's own pattern "through / skip the first K, turn at the (K+1)th" of the same
    kind (plain junction vs signal), which counts from the start ("straight through
    2 sets of lights, R at the 3rd set" = TNR TNR TR).  Otherwise such a straight-
    through is followed only by "next", "a", an unqualified turn or "at the T / at
    the lights" (= the next one).  An ordinal anchored on a landmark or on passed
    lights with "after" counts from that point: "2nd R after the church" = NR R;
    "first L after the lights" = TNL L (rule 2); "the 2nd lights after that" counts
    lights after the previous step.
C3  "lights", "set of lights", "traffic lights", "signals", "@ lights" = one traffic
    signal (T-tokens).  "junction", "jn", "T-junction", "TJ", "T", "crossroads",
    "x-rds", "x-roads", "turning", "end of the road" = a plain junction.
C4  "SO" / "straight over" / "straight on" / "straight through" / "through" / "cross"
    / "don't turn at" a named junction or signal is a straight-through (N? / TN?), its
    side chosen by rule 4; "x2", "x3", "two sets of lights" repeat it (rule 9).  A
    list entry "SO x2" in a route sheet = straight over the next two junctions.
C5  A written self-correction ("sorry", "no wait", "edit:", "make that", "correction:",
    "I mean", "scratch that", "oops") replaces the decision(s) it corrects; the
    struck-out version emits nothing.  A trailing "not the first one" / "NOT the
    third" adds nothing (rule 3).  Quoted old wording that a note says was replaced
    emits nothing.
C6  A street name or landmark attached to a turn ("R into Station Rd", "L at the
    church", "R at the lights by the Asda") changes nothing: the plain turn.
C7  "then immediately L", "L again", "R straight away" are plain next turns.
C8  "Pass / go past / straight past" a landmark ("pass a garage on your left") is
    travel, not a skip: only junctions and signals are skipped.
C9  Bare list items in a terse sheet ("L, R, R at lights, L") are one decision each,
    in order; "R; R" = R R.
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    'continue until the end of the road', 'take the first right take the second',
})

HANDWRITTEN_V11: list[tuple[str, str]] = [
    # ------------------------------------------------------------------
    # E-mails and invitations to a house (chatty / friendly)
    # ------------------------------------------------------------------
    ("Hi all! From the station: turn left at the lights, then take the 2nd right; "
     "we're the third house on the left. See you Saturday!", "TL NR R"),
    ("Directions to ours: 1) At the end of the slip road turn right. 2) Straight over "
     "the crossroads. 3) Left at the lights. 4) First right after the pub. Park anywhere "
     "on the street.", "R NL TL R"),
    ("After about 4 miles on the A42, turn left at the second set of lights, then take "
     "the third left. We're at the end of the cul-de-sac.", "TNL TL NL NL L"),
    ("Dear guests, when you reach the village green, turn right, then turn left at the "
     "T-junction. The venue is approx. 300 yards on the left.", "R L"),
    ("It's easy really: right at the lights, left at the next lights, and then the first "
     "right. Ours is the one with the yellow door.", "TR TL R"),
    ("Directions (from the north): follow the A6 for approx. 10 miles; at the Red Lion "
     "turn left; take the 2nd right; then right again at the end of the lane. Our gate "
     "is on the left after the cattle grid.", "L NR R R"),
    ("Party at ours on the 14th! From town: L at the 2nd lights, R at the next lights, "
     "then 3rd L. Parking on the road is fine.", "TNL TL TR NL NL L"),
    ("If you're coming from the school, take the first left, the second right and then "
     "the first left again; number 42 is halfway down on the right.", "L NR R L"),
    ("From the ring road: go straight through three sets of lights and turn right at the "
     "fourth. Then take the next left and you'll see the hall in front of you.",
     "TNR TNR TNR TR L"),
    ("Hi Sam, directions as promised. Go straight on at the retail park lights, then "
     "turn right, then left at the T-junction, and left again at the next junction. "
     "We're the bungalow at the end. Cheers, Jo", "TNR R L L"),
    ("Wedding guests travelling from Derby: at the lights in Duffield turn left, continue "
     "for approx. 2 miles, turn right at the crossroads by the pub, then take the second "
     "left. The church is on your right; parking is signed.", "TL R NL L"),
    ("Kids' party directions: past the big Tesco take the first right, then the second "
     "left, then left at the lights. Come round the back, the front door sticks!",
     "R NL L TL"),
    ("Christmas drinks at ours! Easy from the high street: turn left at the bank, right "
     "at the lights, second left, and we're number 9 (blue car outside).", "L TR NL L"),
    ("To find us: from the village sign carry on for about half a mile, take the 3rd "
     "turning on the right, then first left, and the cottage is at the very end. "
     "Looking forward to it!", "NR NR R L"),
    ("From the bypass: right at the lights (signposted Hilltop), left at the next "
     "lights, straight over the crossroads, then the next right. If you reach the "
     "garage you've gone too far!", "TR TL NR R"),
    ("BBQ Sunday from 2pm. From the A road take the first left after the bridge, then "
     "right at the end, then left, then right. Bring a chair!", "L R L R"),
    ("Directions for the book club: turn right at the second set of traffic lights, go "
     "past the library and take the next left, then the fourth right. We're in the "
     "flats at the end, flat 3.", "TNR TR L NR NR NR R"),
    ("Hello everyone -- follow the A34 south for approx. 6 miles, then at the lights "
     "turn right, at the next lights turn right again, then take the first left. The "
     "barn is straight ahead.", "TR TR L"),
    ("Our new address! From the old place it's: left at the end of our old road, "
     "straight through two sets of lights, left at the third, then immediately right. "
     "Cuppa waiting.", "L TNL TNL TL R"),
    ("RSVP reminder + directions: turn left at the church, take the second right, go "
     "over the little bridge and take the first left after it; we're on the right by "
     "the post box.", "L NR R L"),
    ("Coming from the station? Right at the lights, then left at the lights, then right "
     "at the lights again, then the first left. Sorry, lots of lights!", "TR TL TR L"),
    ("From the leisure centre it's 2 minutes: second left, first right, second left. "
     "House on the corner.", "NL L R NL L"),
    ("Directions for Saturday (please print!): 1. Turn right at the T-junction at the "
     "bottom of the hill. 2. Take the first left. 3. Turn right at the traffic lights. "
     "4. Take the third left. 5. We are the fourth house on the right.",
     "R L TR NL NL L"),
    ("From the A50: at the first set of lights go straight on, at the second turn left, "
     "then take the 2nd right and then the 1st left. Plenty of parking.",
     "TNL TL NR R L"),
    ("Hiya! It's left at the Co-op, left again at the lights, then the 3rd right and "
     "we're the end terrace. Text me if you get lost!", "L TL NR NR R"),
    ("Dear all, the reception is at Oakfield Hall. From the town centre, head out on "
     "the Malvern road for approx. 3 miles, turn left at the crossroads, right at the "
     "T-junction, and the hall gates are on the left after half a mile.", "L R"),
    ("From yours it's simple: first right, then left at the lights, then right at the "
     "lights, and we're opposite the park.", "R TL TR"),
    ("Gran's 80th -- directions from the church: right at the junction, second left, "
     "straight over at the lights, first left after the lights, then right. Her house "
     "is the white one.", "R NL L TNL L R"),
    ("From the hospital: left at the lights, then straight over the next three "
     "junctions, then right. If in doubt ring me.", "TL NR NR NR R"),
    ("Short version: R, L, 2nd R, L at lights. Long version: I'll send a map.",
     "R L NR R TL"),
    ("Hey! Directions from the big Sainsbury's: left at the lights, right at the "
     "lights, then the 3rd left, which is Elm Grove. We're number 17.",
     "TL TR NL NL L"),
    ("Directions to the allotment open day: from the Fox & Hounds go up the hill, turn "
     "right at the top, then take the second left, then first right. Follow the "
     "bunting!", "R NL L R"),
    ("Welcome pack -- getting to the cottage: in the village turn left by the phone "
     "box, then right at the T-junction, then the first left. The track is bumpy, go "
     "slowly. Key is under the mat.", "L R L"),
    ("From the golf club: straight on at the crossroads, right at the lights, left, and "
     "we're the second house after the bend.", "NR TR L"),
    ("Mum's directions (she insists): go to the lights, turn right. Go to the next "
     "lights, turn right. Take the first on the left. Take the second on the right. "
     "Then you're there.", "TR TR L NR R"),
    ("Hi both, from the park-and-ride: L at the lights, 2nd R, L at the T, R at the "
     "lights, R. See you at 7!", "TL NR R L TR R"),
    ("Hello neighbours! Street party directions for friends coming by car: turn right "
     "at the lights on the main road, take the third left, then the first right, and "
     "the road is closed from there so park up.", "TR NL NL L R"),
    ("Directions (avoid the satnav!): 1. Right at the T-junction. 2. Through the "
     "village, straight over the crossroads. 3. Right at the lights. 4. Second left. "
     "5. Left at the end.", "R NR TR NL L L"),
    ("From the north it's just: left at the lights, left at the lights, left at the "
     "lights! Then first right.", "TL TL TL R"),
    ("Dinner at ours Friday 7.30 -- from your office, right at the end of the road, "
     "left at the second lights, then the first right, and we're the flats on the "
     "left.", "R TNL TL R"),
    ("Directions to the christening: Turn left at the church (not the big one, the "
     "little chapel), then right at the lights, then the second right. Parking behind "
     "the hall.", "L TR NR R"),
    ("Guys -- house-warming Sat! From the ring road: L at lights, SO at next lights, R "
     "at the lights after that, 2nd L. Bring a bottle!", "TL TNR TR NL L"),
    ("If you are coming from the Bristol direction: after Hambrook village go approx. 1 "
     "mile, then left at the crossroads, right at the T-junction and we're the farm on "
     "the right.", "L R"),
    ("From the station (it's walkable but if driving): right at the lights, first left, "
     "first left again, and it's the end house.", "TR L L"),
    ("Directions for the quiz night: 2nd R, L at the T, straight over 2 x-roads, R at "
     "the lights. Hall on left.", "NR R L NR NR TR"),
    ("Our address is a bit hidden: from the dual carriageway take the left at the "
     "lights, then the second left, then straight over the crossroads and right at the "
     "next junction, then left. House on the corner.", "TL NL L NR R L"),
    ("Hi! The venue is tricky to find. From the A3 turn L at the lights, then R at the "
     "next lights, then under the bridge and the 1st L, then R at the T-junction.",
     "TL TR L R"),
    ("Heading to Nan's: at the bottom of the hill L; at the lights R; at the pub L; 2nd "
     "R; 1st L; house with the gnomes.", "L TR L NR R L"),
    ("Carpool plan -- I'll drive, you navigate: L at lights, R at lights, then 3rd R, "
     "then L at the T, then R at the lights.", "TL TR NR NR R L TR"),
    ("Garden party: from the vicarage, L at the junction, R at the junction, then the "
     "2nd L (signposted 'Manor'), and the manor is up the drive.", "L R NL L"),
    ("Re the school run: it's quicker to go R at the lights then 1st L then L at the "
     "next lights.", "TR L TL"),
    ("Car boot sale directions: 1) At the lights by the bank go straight on 2) L at the "
     "next lights 3) 2nd R 4) Field on your left.", "TNL TL NR R"),
    ("Hi -- for Saturday's match: left at the lights, second right, second right again, "
     "left at the T. Pitch is behind the clubhouse.", "TL NR R NR R L"),
    ("Uni open day parking: from the main road turn left at the lights, right at the "
     "next lights, then second left into Car Park C.", "TL TR NL L"),
    ("From ours to the pub: R, 2nd L, R at lights, L at lights, the pub car park is on "
     "the left.", "R NL L TR TL"),
    ("Reminder of the quiz route for drivers: L at the lights; straight over the "
     "crossroads; R at the T; 2nd L; straight over at the lights; R at the next "
     "lights; hall on the right.", "TL NR R NL L TNR TR"),
    ("Last bit is easy -- it's the fourth right off the high street, then the first "
     "left.", "NR NR NR R L"),
    ("Notes for the taxi: right at the lights, left, then right at the second lights. "
     "Flat 2B.", "TR L TNR TR"),

    # ------------------------------------------------------------------
    # Formal notices and letters
    # ------------------------------------------------------------------
    ("Guests are kindly requested to turn right at the traffic lights in the village "
     "centre, take the second turning on the left, and proceed to the end of the lane, "
     "where the house is on the left.", "TR NL L"),
    ("Visitors should turn left at the first set of traffic lights, right at the second "
     "set of traffic lights after that, and then take the first turning on the left. "
     "Reception is signposted.", "TL TNR TR L"),
    ("Directions to the Registry Office: At the traffic lights, turn left. Take the "
     "third turning on the right. At the T-junction, turn left. The office is on your "
     "right.", "TL NR NR R L"),
    ("Candidates attending interview should proceed along Station Road, turn right at "
     "the traffic signals, and take the second left, Harrow Way. Parking is available "
     "at the rear.", "TR NL L"),
    ("From the north: Continue along the A49 for approximately five miles. At the "
     "crossroads, proceed straight ahead. Turn right at the next junction. Take the "
     "first left. The hotel entrance is on the left.", "NR R L"),
    ("The funeral cortege will turn left at the church, right at the traffic lights, "
     "and left at the second junction thereafter. Mourners may park in the lay-by.",
     "L TR NL L"),
    ("Route for the procession: left at the first junction; straight ahead at the "
     "traffic lights; right at the second set of traffic lights; left at the "
     "T-junction.", "L TNR TR L"),
    ("Delegates arriving by car: at the traffic signals on the ring road, turn left; at "
     "the following signals, turn right; then take the fourth turning on the left.",
     "TL TR NL NL NL L"),
    ("Please proceed straight across the first two junctions and turn left at the "
     "third. Continue for approximately half a mile and turn right at the traffic "
     "lights.", "NL NL L TR"),
    ("Directions to the surgery: Turn right at the end of the road. Turn left at the "
     "traffic lights. Take the first right after the fire station. The surgery is the "
     "third building on the left.", "R TL R"),
    ("The vehicle should go straight through the first three sets of signals and turn "
     "right at the fourth, and then right again at the next junction.",
     "TNR TNR TNR TR R"),
    ("The examiner will ask you to take the next road on the left, then the second "
     "road on the right, and then to turn left at the traffic lights.", "L NR R TL"),
    ("Coaches must not take the first right turn (low bridge); they should take the "
     "second right, then the first left, and then turn right at the traffic signals.",
     "NR R L TR"),
    ("Emergency access: proceed north on the A12; turn right at the second set of "
     "traffic lights; take the first left; turn right at the T-junction.",
     "TNR TR L R"),
    ("Contractors' route to site: turn left at the traffic lights, pass the first two "
     "junctions on the right, turn right at the third, then left at the T-junction.",
     "TL NR NR R L"),
    ("For satellite navigation, please use the postcode of the church; from the church, "
     "turn left, take the second right, and the hall is at the end.", "L NR R"),
    ("Attendees are asked to turn left at the second set of traffic lights, then right "
     "at the first junction, and left at the third junction. The venue is clearly "
     "signposted thereafter.", "TNL TL R NL NL L"),
    ("Please do not turn right at the first junction; continue to the second junction "
     "and turn right there. Then take the first turning on the left.", "NR R L"),
    ("Parents collecting children should approach from the east, turn left at the "
     "traffic lights, and take the second turning on the right into the school lane.",
     "TL NR R"),
    ("The route proceeds left at the T-junction, right at the crossroads, straight "
     "through two sets of traffic signals, and left at the third set of signals.",
     "L R TNL TNL TL"),
    ("Dear Mr and Mrs Patel, the directions from the hotel are as follows: turn left at "
     "the traffic lights; take the second turning on the right; at the T-junction turn "
     "left; at the next traffic lights turn right; go straight on at the crossroads; "
     "take the next turning on the left; turn right at the end of the road; and the "
     "restaurant is on your left.", "TL NR R L TR NL L R"),
    ("Residents are advised that, during the works, the diversion is: right at the "
     "traffic lights, first left, first right, and left at the traffic lights to rejoin "
     "the main road.", "TR L R TL"),
    ("Drivers for the school trip: on arrival in the town, turn left at the second set "
     "of traffic signals and take the third turning on the right; the museum coach "
     "park is at the end.", "TNL TL NR NR R"),

    # ------------------------------------------------------------------
    # Rally route sheets, tulip notes and navigation cards (terse)
    # ------------------------------------------------------------------
    ("1) L at T-jn. 2) SO x-roads. 3) R at lights. 4) 2nd L. 5) R at TJ.",
     "L NR TR NL L R"),
    ("Stage 2: 1. R at junction. 2. 1st L. 3. Straight over x2. 4. L at lights. 5. 3rd R. "
     "Finish control on left.", "R L NL NL TL NR NR R"),
    ("Tulip 7: R @ T; Tulip 8: L @ lights; Tulip 9: SO @ lights; Tulip 10: R @ x-rds; "
     "Tulip 11: L @ T.", "R TL TNR R L"),
    ("Route card, leg 3: at the junction after MC2 turn R; 2nd L; R at lights; SO at "
     "next lights; next R; TC3 approx. 0.5 mi on right.", "R NL L TR TNR R"),
    ("Regularity: 0.0 km R at jn; 1.4 km L at jn; 2.9 km SO x-rds; 3.6 km L at lights; "
     "5.0 km R at T; 6.2 km arrive TC.", "R L NL TL R"),
    ("Nav notes: L, then 2nd R, then L at lights, then R, R, L.", "L NR R TL R R L"),
    ("Step 1: R at end of road. Step 2: L at 3rd lights. Step 3: next R.",
     "R TNL TNL TL R"),
    ("Section B -- 1) 1st R 2) 1st L 3) 2nd R 4) SO x-rds 5) L at lights 6) R at T-jn "
     "7) 3rd L. PC on right.", "R L NR R NL TL R NL NL L"),
    ("Classic trial route, leg 1: L at lights, SO at lights, SO at lights, R at lights, "
     "then 2nd L. Marshal at the gate.", "TL TNR TNR TR NL L"),
    ("Leg 4 (night section): R at TJ; L at TJ; 2nd R; 2nd R; L at x-rds; R; TC4.",
     "R L NR R NR R L R"),
    ("Leg 2: 0.3 mi L at jn. 1.1 mi L at jn. 1.9 mi SO x-rds. 2.4 mi R at lights. "
     "3.0 mi 2nd L (first is a farm track).", "L L NR TR NL L"),
    ("Treasure run clue sheet: (1) R at the war memorial (2) L at the lights (3) R at "
     "the next lights (4) 1st L after the pub (5) finish in the pub car park.",
     "R TL TR L"),
    ("Stage 5 notes -- R at T; SO x2; L at lights; L at lights; 2nd R; SO x-rds; R at "
     "T; control.", "R NL NL TL TL NR R NR R"),
    ("1. R at jn (signed Kirkby). 2. L at lights. 3. 2nd R. 4. L at T. 5. R at lights. "
     "6. SO at lights. 7. L at lights. 8. 1st R. 9. R at T. 10. Finish.",
     "R TL NR R L TR TNL TL R R"),
    ("Navigator's crib: lights -- L; lights -- SO; lights -- R; T-jn -- L; x-rds -- SO; "
     "then next L.", "TL TNR TR L NL L"),
    ("Marshal's brief: cars arrive from the north, turn R at the lights, then 2nd L, "
     "then R at the T, and the time control is 200 m on the left.", "TR NL L R"),
    ("Tulip 1 R @ jn / Tulip 2 R @ jn / Tulip 3 L @ lights / Tulip 4 SO @ x-rds / "
     "Tulip 5 SO @ x-rds / Tulip 6 L @ T / Tulip 7 R @ lights / Tulip 8 L @ jn",
     "R R TL NL NL L TR L"),
    ("Leg 6: 2nd R; 2nd L; 2nd R; 2nd L; R at lights.", "NR R NL L NR R NL L TR"),
    ("Route sheet (reversed direction): L at T; R at lights; SO lights; SO lights; L at "
     "lights; 4th R; L at T; R; L; finish.", "L TR TNL TNL TL NR NR NR R L R L"),
    ("CP3 to CP4, approx. 4.2 km: R at jn, then SO at x-rds x3, then L at lights.",
     "R NL NL NL TL"),
    ("Test 3 approach: R at jn; R at jn; L at lights; R at lights; L; L; SO x-rds; R at "
     "T.", "R R TL TR L L NR R"),
    ("Tulip 12: L @ x-rds; 13: 2nd R; 14: L @ lights; 15: R @ lights; 16: L @ T; 17: "
     "finish.", "L NR R TL TR L"),
    ("Navigation section C -- R at x-rds, 1st L, SO at lights, L at next lights, 2nd R, "
     "L at T-jn, R at jn. TC at 12.4 km.", "R L TNL TL NR R L R"),
    ("Recce notes (approx.): 1.2 L at T; 3.4 R at lights; 4.0 L; 5.1 SO x-rds; 5.9 SO "
     "x-rds; 6.6 R at lights; 8.0 3rd L; 9.3 stop.", "L TR L NR NR TR NL NL L"),
    ("Night nav, leg 2: L, R, L, R, then R at lights, then SO at lights, then L at "
     "lights.", "L R L R TR TNL TL"),
    ("Route (both directions the same!): R at T-jn, 2nd L, 2nd L, R at lights.",
     "R NL L NL L TR"),
    ("Sheet 4: 1) L @ lights 2) L @ lights 3) R @ x-rds 4) 3rd R 5) L @ T 6) SO @ x-rds "
     "7) L @ lights 8) 2nd R 9) R @ T 10) L 11) arrive.",
     "TL TL R NR NR R L NL TL NR R R L"),
    ("Stage 12 (final): L; R; R at lights; L at lights; SO at lights; SO at lights; R "
     "at lights; 2nd L; L at T; 1st R; R at T; finish arch.",
     "L R TR TL TNR TNR TR NL L L R R"),
    ("Treasure hunt, full sheet: (1) L at T (2) R at church (3) 2nd L (4) L at lights "
     "(5) SO at lights (6) R at lights (7) 3rd R (8) L (9) SO x-rds (10) R at T "
     "(11) finish at the village hall.", "L R NL L TL TNR TR NR NR R L NR R"),
    ("Leg 8 (long one, concentrate): L at TJ; R at TJ; SO x-rds; L at lights; R at "
     "lights; 2nd R; 2nd L; L at T; R at T; SO lights; L at lights; finish control.",
     "L R NL TL TR NR R NL L L R TNL TL"),
    ("Stage 9: R; L; L; R at lights; L at lights; SO x-rds; R; 2nd L; R at T; L at T; "
     "R; R; L at lights; R.", "R L L TR TL NR R NL L R L R R TL R"),
    ("Rally school route: R at lights, L at lights, R at lights, L at lights, then 2nd "
     "R, 2nd L, 2nd R, 2nd L, finish.", "TR TL TR TL NR R NL L NR R NL L"),
    ("Leg 10: L, 3rd R, L at lights, R at lights, SO lights, L at lights, 2nd L, R at "
     "T, 2nd L.", "L NR NR R TL TR TNL TL NL L R NL L"),
    ("Timed section, tulips 20-24: R @ T / 2nd L / L @ lights / SO @ x-rds / R @ "
     "lights.", "R NL L TL NR TR"),
    ("Regularity 2 (approx. distances): 0.6 R at x-rds; 1.3 R at x-rds; 2.0 L at T; "
     "2.8 2nd R; 3.5 L at lights; 4.1 end.", "R R L NR R TL"),

    # ------------------------------------------------------------------
    # Delivery rounds and driver sheets
    # ------------------------------------------------------------------
    ("Drop 1 to Drop 2: R at end of Mill Lane, 2nd L, L at lights. Drop is on left.",
     "R NL L TL"),
    ("Van route, Tue AM (depot to Hill Farm): R at first junction, straight on at the "
     "lights, L at next lights, 4th R, then L at the T. Leave parcels in porch.",
     "R TNL TL NR NR NR R L"),
    ("Next drop approx. 1.2 mi: L at lights; R; R; unit 7 on right.", "TL R R"),
    ("Stop 5 to Stop 6: 2nd R, 2nd R, then 1st L. Back of the shop, ring bell.",
     "NR R NR R L"),
    ("Milk round, Thursday: start at the dairy; L at T-jn; 1st R; 1st R; 2nd L; L at "
     "lights; R at lights; 3rd R; SO x-rds; L at T; finish at depot.",
     "L R R NL L TL TR NR NR R NL L"),
    ("Courier note: customer says 'left at the lights by the school, then the 2nd "
     "right, it's the unit with the green shutter'.", "TL NR R"),
    ("Round 14 -- Drop 3 to Drop 4: L at the T; straight through 2 sets of lights; R at "
     "the 3rd set; 1st L. Gate code 4471.", "L TNR TNR TR L"),
    ("Pharmacy run: 1) R at lights 2) L at lights 3) 2nd L 4) R at T 5) care home on "
     "right, use side door.", "TR TL NL L R"),
    ("Driver sheet: from Drop 9, L at junction; R at junction; L at lights; SO lights; "
     "R at lights; 2nd L; R; drop 10 is the farm shop.", "L R TL TNR TR NL L R"),
    ("Parcel for No. 3 Orchard Close: turn R into Station Rd, L at the lights, 3rd R "
     "into Orchard Close. Leave with neighbour if out.", "R TL NR NR R"),
    ("Takeaway delivery notes: R at lights, L, L, first R after the petrol station. "
     "Flat above the barber's.", "TR L L R"),
    ("Stop 2 to 3: SO at the lights, SO at the next lights, L at the third lights, 2nd "
     "R. Approx. 5 min.", "TNL TNL TL NR R"),
    ("Grocery van, Fri: 1st L, 1st R, L at lights, R at lights, L at lights, 2nd R, 2nd "
     "L, R at T-jn, L. Drop at rear.", "L R TL TR TL NR R NL L R L"),
    ("Skip hire drop: approx. 3 mi on the A614 then R at the lights, 1st L, and the "
     "site entrance is on the right past the barn.", "TR L"),
    ("Florist deliveries (Valentine's): Drop A to B: L at lights, 3rd L, R. Drop B to "
     "C: R at T, SO x-rds, R at lights.", "TL NL NL L R R NR TR"),
    ("Bin round note: at the end of Cherry Walk turn L, then 2nd R, then R again, then "
     "L at the lights.", "L NR R R TL"),
    ("Route 7 -- 1) L 2) L 3) R at lights 4) SO at lights 5) SO x-rds 6) next L 7) R "
     "8) R at T 9) L at lights 10) customer at No. 22.", "L L TR TNL NL L R R TL"),
    ("Drop 12: it's tricky -- R at lights, then immediately L, then 2nd R, then L at "
     "the end. If gate locked call the office.", "TR L NR R L"),
    ("Post round, section 4: L at jn, R at jn, R at jn, L at jn, L at lights, R at "
     "lights, 3rd L, 2nd R, R at T, L at T, SO x-rds, finish.",
     "L R R L TL TR NL NL L NR R R L NL"),
    ("Drop 6: from Drop 5 go L at T, straight over x-roads, R at lights, 1st L. "
     "Customer is deaf, knock loudly.", "L NR TR L"),
    ("Catering van to marquee: R at lights, 2nd L, R, L, marquee on left in field.",
     "TR NL L R L"),
    ("Round B stops 1-2: L at junction, L at junction, 2nd R, R at lights. Stops 2-3: "
     "R at T, SO at lights, then L at the T.", "L L NR R TR R TNL L"),
    ("Laundry pick-up: 4th L, 2nd R, L at lights. Back door.", "NL NL NL L NR R TL"),
    ("Parcel route, drop 8 to 9 (approx. 6 min): R at the T, through the lights, L at "
     "the second lights, 2nd R.", "R TNL TL NR R"),
    ("Meals on wheels, Mrs P next: at the end of Mr K's road L, then R at the lights, "
     "then 1st L, then 2nd R. Key safe by the door.", "L TR L NR R"),
    ("Delivery note 2: R at lights; 2nd L; L; SO at x-rds; SO at x-rds; R at T; 3rd R; "
     "drop at rear of pub.", "TR NL L L NR NR R NR NR R"),
    ("Route to the field (for the marquee lorry): R at the lights, SO at the "
     "crossroads, SO at the crossroads, L at the T, R at the lights, R into the lane.",
     "TR NL NL L TR R"),
    ("Milk tanker route: R at T-jn, L at jn, L at lights, R at 2nd lights, L at T-jn, "
     "3rd R, SO x-rds, L at lights, R.", "R L TL TNR TR L NR NR R NL TL R"),
    ("Delivery round summary (van 3): L at lights, R at lights, SO x-rds x2, L at T, R, "
     "R, L at lights, 3rd R, L.", "TL TR NL NL L R R TL NR NR R L"),
    ("Deliveries, whole round: L, R, R, L at lights, 3rd R, L, SO x-rds, R at lights, "
     "2nd L, R, R, L at T.", "L R R TL NR NR R L NR TR NL L R R L"),
    ("Furniture drop (wide load, no lanes): L at the lights, 2nd R, R at the T, then R "
     "at the lights. Customer will guide you in.", "TL NR R R TR"),
    ("Sandwich round: office park first -- L at the lights, 1st R; then the garage -- "
     "R at the T, L at the lights; then the college -- 2nd L.",
     "TL R R TL NL L"),

    # ------------------------------------------------------------------
    # Forum posts and replies
    # ------------------------------------------------------------------
    ("Re: Directions to the track day? From the A1 lights go left, then take the 3rd "
     "right (yes, the first two are just farm tracks), then left at the T-junction. "
     "Paddock entrance is on your right.", "TL NR NR R L"),
    ("Easiest way IMO: straight over at the first two sets of lights, right at the "
     "third, then the second left. Car park is free after 6.", "TNR TNR TR NL L"),
    ("posted by dave_77: L at the lights, then R at the lights, then L at the lights "
     "lol, it's all lights round there. Then 1st R.", "TL TR TL R"),
    ("Quote: 'how do I get to the meet from the bypass?' -- Right at the lights, second "
     "left, right at the T, then left at the next junction. We're usually by unit 4.",
     "TR NL L R L"),
    ("Don't trust the satnav, it sends you down a farm track. Do this instead: R at the "
     "pub, 2nd L, L at the lights, then the 3rd R. Done.", "R NL L TL NR NR R"),
    ("For anyone coming Sunday from the south: straight through the lights, then right, "
     "then left at the next lights. Loads of parking.", "TNR R TL"),
    ("OP here -- got there in the end! For future reference: L at the 2nd lights, R at "
     "the 2nd lights, then L. The satnav was useless.", "TNL TL TNR TR L"),
    ("Update: the road's reopened so forget my previous post. Now it's just R at the "
     "T-junction, 1st L, 1st R and you're there.", "R L R"),
    ("From the station it's: left, left, right at the lights, and then straight over "
     "the crossroads. Venue on the left.", "L L TR NR"),
    ("Coming from Leeds? Skip the first two lefts off the high street, take the third, "
     "then right at the lights. EDIT: typo, it's the third not the fourth.",
     "NL NL L TR"),
    ("The trick is to miss the first right (dead end), take the second, then R at the "
     "lights and L at the next lights.", "NR R TR TL"),
    ("Posted 2:14pm: from the garden centre, take the 2nd left, then right, then first "
     "left after the school. From there it's about 5 mins.", "NL L R L"),
    ("tl;dr -- R at lights, L at lights, 2nd R, done.", "TR TL NR R"),
    ("Went last year. Route: left at the junction by the chapel, straight on at the "
     "crossroads, right at the lights, right at the next lights, then the 4th left. "
     "Gets busy, go early.", "L NR TR TR NL NL NL L"),
    ("Mods pls pin: directions from the A road -- L at the lights, R at the lights, SO "
     "at the next 2 sets of lights, L at the lights after that, 2nd R, L at the T. Car "
     "park on right.", "TL TR TNL TNL TL NR R L"),
    ("Replying to Kev: not quite, it's L at the T-junction, then the 2nd R, not the "
     "1st, and then R at the lights.", "L NR R TR"),
    ("For the car club run, meet at 9: from the cafe turn left at the lights, go approx. "
     "3 miles, take the 2nd right after the village sign, then left at the T.",
     "TL NR R L"),
    ("Thread: best route to the stadium avoiding the jams? -- My route: R at the lights "
     "by the Asda, L at the next lights, then R, R, and straight over the crossroads to "
     "the car park.", "TR TL R R NR"),
    ("Quick one for anyone lost: 2nd L after the railway bridge, then 1st R, then L at "
     "the lights.", "NL L R TL"),
    ("I've been going there for years. Left at the lights in the village, then right, "
     "then left, then right at the next lights, then second left. Simple.",
     "TL R L TR NL L"),
    ("Re: re: directions -- as others said, it's R at the 2nd lights but THEN it's the "
     "3rd L, not the 2nd (the 2nd is a dead end).", "TNR TR NL NL L"),
    ("For the meet: from the McDonald's lights turn left, take the next right, then "
     "straight on at the lights and left at the following lights. We'll be in the far "
     "corner.", "TL R TNL TL"),
    ("Can confirm, came this way today: 1. L at T 2. R at lights 3. 2nd L 4. SO over "
     "2 x-rds 5. R. Took approx. 25 mins from town.", "L TR NL L NR NR R"),
    ("Not sure why people find it hard lol. First right, first left, first right, first "
     "left, then right at the lights.", "R L R L TR"),
    ("Newbie question answered in the FAQ: from the services, R at the lights, then 3rd "
     "L, then 2nd R. Signs say 'Circuit'.", "TR NL NL L NR R"),
    ("PSA for Saturday: the usual way is shut, so go L at the 3rd lights instead, then "
     "R, then R at the lights.", "TNL TNL TL R TR"),

    # ------------------------------------------------------------------
    # Written self-corrections
    # ------------------------------------------------------------------
    ("Take the third left -- sorry, the second left -- then right at the lights.",
     "NL L TR"),
    ("R at the 2nd lights (edit: make that the 3rd), then 1st L.", "TNR TNR TR L"),
    ("Turn left at the T-junction, then take the first right. Correction: second right, "
     "not the first. Then straight on at the lights.", "L NR R TNR"),
    ("Left at the lights, then -- no, wait, right at the lights, my mistake -- then the "
     "2nd left.", "TR NL L"),
    ("1) R at T 2) L at 3rd lights 3) 2nd R. *Amended: step 2 should say 2nd lights, "
     "not 3rd.", "R TNL TL NR R"),
    ("Go past two lefts and take the third, or rather go past three and take the "
     "fourth, I always forget the new estate road.", "NL NL NL L"),
    ("Take the first right, then left at the lights... actually scratch that, left at "
     "the SECOND lights. Then first right.", "R TNL TL R"),
    ("Turn right at the crossroads (I said left on the phone, sorry, it IS right), then "
     "2nd left.", "R NL L"),
    ("PS -- I wrote '3rd R' in the invite, it should be 2nd R. So: L at lights, 2nd R, "
     "then L.", "TL NR R L"),
    ("Right at the lights, left at the next lights, then the second right (sorry, typo "
     "earlier, NOT the third).", "TR TL NR R"),
    ("Straight over the first crossroads and left at the second (the invite said third, "
     "that was wrong), then right at the lights.", "NL L TR"),
    ("L at 2nd jn -- no, 3rd jn. Then R at lights, then R.", "NL NL L TR R"),
    ("Take the first left, the first right, the second... no, the third left, and then "
     "right at the lights.", "L R NL NL L TR"),
    ("From ours: right, right again, then left at the lights (sorry, I mean the second "
     "set of lights).", "R R TNL TL"),
    ("Turn L at the church, 2nd R, 1st L -- edit: 1st R, not 1st L, sorry -- then L at "
     "the lights.", "L NR R R TL"),
    ("3rd R (not 2nd as I said before), L at lights, L at lights, 2nd R.",
     "NR NR R TL TL NR R"),
    ("Right at the first lights. Oops, left. Left at the first lights, then right at "
     "the next junction.", "TL R"),
    ("Go past the first right and take the second (I think it's the second, yes, "
     "definitely the second), then left at the T.", "NR R L"),
    ("L, L, R -- no hang on, L, R, R -- then SO at the lights and L at the next lights.",
     "L R R TNL TL"),
    ("L at the 3rd set of lights -- no sorry, 4th set! -- then R.",
     "TNL TNL TNL TL R"),
    ("It's the second left, then the second right... or is it the third right? Yes, "
     "third right. Then left at the lights.", "NL L NR NR R TL"),
    ("(Step 3 changed from last year.) 1) 1st R 2) 2nd L 3) R at lights 4) L.",
     "R NL L TR L"),
    ("Take the first right after the lights -- wait, before the lights, sorry -- then "
     "left at the lights.", "R TL"),
    ("Right, right, left (sorry, I meant right, left, left), then left at the lights.",
     "R L L TL"),
    ("R at the 4th x-rds [correction: 3rd x-rds], then L at T.", "NR NR R L"),
    ("Edit for clarity: the 2nd L, NOT the 1st L, after the garage; then R at the "
     "lights; then straight on at the next lights; then L.", "NL L TR TNL L"),
    ("Left at the second junction, I mean the first junction, then right at the lights "
     "and right again at the next lights.", "L TR TR"),

    # ------------------------------------------------------------------
    # Signals-heavy directions
    # ------------------------------------------------------------------
    ("R at the lights, R at the next lights, L at the lights after that.",
     "TR TR TL"),
    ("Left at the 2nd set of lights, then right at the 2nd set.", "TNL TL TNR TR"),
    ("At the signals turn left, straight on at the next signals, right at the signals "
     "after that.", "TL TNR TR"),
    ("Head into town (approx. 10 min), L at the lights by the cinema, R at the lights by "
     "the bus station, straight on at the lights by the museum, L at the next lights.",
     "TL TR TNL TL"),
    ("Straight through the lights x3, then R at the 4th.", "TNR TNR TNR TR"),
    ("Lights: L. Next lights: L. Next lights: straight. Next lights: R.",
     "TL TL TNR TR"),
    ("Turn right at the third traffic light and left at the second traffic light after "
     "it.", "TNR TNR TR TNL TL"),
    ("Go straight at the first signal, turn right at the second, then left at the third "
     "signal after that.", "TNR TR TNL TNL TL"),
    ("R at the lights, then first L after the next lights.", "TR TNL L"),
    ("Keep going till the lights and turn right, then left at the following lights, "
     "then straight over at the lights after that and right at the next ones.",
     "TR TL TNR TR"),
    ("Don't turn left at the first lights; turn left at the second.", "TNL TL"),
    ("At the 1st lights go right; at the 3rd lights after that go left.",
     "TR TNL TNL TL"),
    ("Through the lights, through the next lights, L at the lights after that, R at the "
     "lights after that.", "TNL TNL TL TR"),
    ("Turn left at the lights and keep going straight through the next two sets, then "
     "right at the next set.", "TL TNR TNR TR"),
    ("There are loads of lights on the A6 -- go through five sets and turn left at the "
     "sixth.", "TNL TNL TNL TNL TNL TL"),
    ("Lights #1 straight, #2 straight, #3 right.", "TNR TNR TR"),
    ("L at lights, R at lights, L at lights, R at lights, L at lights.",
     "TL TR TL TR TL"),
    ("Don't turn at the first set of lights; turn right at the second set.",
     "TNR TR"),
    ("Skip the first two sets of lights, L at the third.", "TNL TNL TL"),
    ("Don't take the left at the first lights; take the left at the second lights, then "
     "the second left after that.", "TNL TL NL L"),
    ("At the lights by the Odeon go straight across, at the lights by the Town Hall go "
     "right, and at the lights by the library go left.", "TNR TR TL"),
    ("Right at the lights, straight on at the next two sets, left at the set after "
     "that, and left again at the next lights.", "TR TNL TNL TL TL"),
    ("Miss the first lights (they're only a few yards after the bridge), L at the "
     "second lights, R at the next lights.", "TNL TL TR"),

    # ------------------------------------------------------------------
    # Skips, ordinals, passed turns
    # ------------------------------------------------------------------
    ("Skip the first two rights, take the third, then L at the lights.",
     "NR NR R TL"),
    ("Ignore the first left (it's a private road), take the next one, then right at "
     "the T.", "NL L R"),
    ("Pass the first right and the second right and turn into the third; then left.",
     "NR NR R L"),
    ("Don't take the first two lefts. Take the third left, then the second right.",
     "NL NL L NR R"),
    ("Miss the first turning on the right, take the second, then the first left after "
     "the shop.", "NR R L"),
    ("Go past three turnings on the left and take the fourth, then right at the lights.",
     "NL NL NL L TR"),
    ("Take the 5th R (yes, fifth).", "NR NR NR NR R"),
    ("2nd L, 3rd R, 2nd L, 1st R.", "NL L NR NR R NL L R"),
    ("Take the fourth left, then the second right, then the third left.",
     "NL NL NL L NR R NL NL L"),
    ("Pass two junctions on the left then take the next left, then the third right.",
     "NL NL L NR NR R"),
    ("Left number three, then right number two, then left at the lights.",
     "NL NL L NR R TL"),
    ("Skip one right, take the next, skip one left, take the next.", "NR R NL L"),
    ("Don't turn left at the first junction, turn left at the second, then right at "
     "the lights.", "NL L TR"),
    ("Go through the first and second junctions and turn left at the third; then R at "
     "the T.", "NL NL L R"),
    ("Ignore two rights, take the next right, then ignore one left and take the next "
     "left.", "NR NR R NL L"),
    ("Go past the first two crossroads and turn right at the third.", "NR NR R"),
    ("If coming from the west: R at the 2nd junction, L at the 2nd junction, R at the "
     "lights.", "NR R NL L TR"),
    ("Take the 2nd L, the 2nd L again, and then the 3rd R.", "NL L NL L NR NR R"),
    ("Second left then immediately right then second left again.", "NL L R NL L"),
    ("Right, then left at the 2nd lights, then right at the 2nd junction.",
     "R TNL TL NR R"),
    ("Don't take the first three rights; the fourth is ours, then first left.",
     "NR NR NR R L"),
    ("Junction number three, left; junction number two, right.", "NL NL L NR R"),
    ("Pass the first left, pass the second left, turn at the third left, then R at the "
     "lights, then L.", "NL NL L TR L"),

    # ------------------------------------------------------------------
    # Landmarks and distances (travel emits nothing)
    # ------------------------------------------------------------------
    ("After approx. 3 miles you'll pass a garage on the left; about 200 yds after it "
     "turn right, then left opposite the Swan pub.", "R L"),
    ("Go past the church and the school, then take the 2nd right, then left at the "
     "lights.", "NR R TL"),
    ("Right at the big oak tree, left at the pub, right at the post office.",
     "R L R"),
    ("Drive for approx. 15 mins, over two bridges and under the railway, then left at "
     "the lights.", "TL"),
    ("At the petrol station turn left; after 1/2 mile turn right at the lights; at the "
     "garden centre turn left.", "L TR L"),
    ("Straight past the garage, the pub and the church, then right.", "R"),
    ("Approx. 0.8 miles after the village sign, left; 1.5 miles later, left again; a "
     "further 2 miles, right at the crossroads.", "L L R"),
    ("Pass the Shell garage on your right, then take the next right.", "R"),
    ("Turn left at the Kings Arms, 2nd right after the bus shelter, then left at the "
     "lights.", "L NR R TL"),
    ("It takes approx. 20 mins. L at lights, then after about a mile R at the "
     "crossroads, then 2nd L.", "TL R NL L"),
    ("Follow the river for approx. 2 km, then turn right at the bridge, and left at the "
     "lights next to the fire station.", "R TL"),
    ("At the Esso garage turn R (approx. 5 mi), then at the Plough turn L, then at the "
     "lights by the Co-op turn R.", "R L TR"),
    ("Turn R at the junction with the war memorial, then 3rd L, then R at the lights, "
     "then straight over at the next lights, then L.", "R NL NL L TR TNL L"),
    ("Approx. 2 mins from the garage: left at the crossroads, right at the lights.",
     "L TR"),
    ("Leave the A-road at the lights (turn left there), then right, and right again.",
     "TL R R"),
    ("About a mile after the Little Chef turn left, go over the cattle grid, then right "
     "at the T-junction by the phone box.", "L R"),
    ("Once you see the wind turbines, take the 2nd left, then it's 400 m to the "
     "farm.", "NL L"),

    # ------------------------------------------------------------------
    # Short lines (1-2 decisions)
    # ------------------------------------------------------------------
    ("L at the 2nd lights.", "TNL TL"),
    ("R @ junction.", "R"),
    ("Turn left at the end of the road, approx. 200 yds.", "L"),
    ("Take the 3rd on the right.", "NR NR R"),
    ("Right at the lights, then we're on the left.", "TR"),
    ("From the school: just the first left, we're the last house.", "L"),
    ("2nd L, then it's the 4th house.", "NL L"),
    ("Left at the lights; park on the right.", "TL"),
    ("It's right, then right again -- that's it.", "R R"),
    ("Left number two, opposite the chip shop.", "NL L"),
    ("Junction number four, right.", "NR NR NR R"),
    ("Third set of lights, turn R.", "TNR TNR TR"),
    ("Go through the first lights and turn right at the second.", "TNR TR"),
    ("Don't take the first right -- take the second.", "NR R"),
    ("Straight on at the crossroads, then R.", "NR R"),
    ("Approx. 1 mile past the church, turn left.", "L"),
    ("After the 2nd set of lights turn R.", "TNR TNR R"),
    ("Turn left immediately after the lights.", "TNL L"),
    ("L into Beech Rd.", "L"),
    ("At the T-junction by the garage, right.", "R"),
    ("Pass 2 sets of lights, R at the 3rd.", "TNR TNR TR"),
    ("Left at the lights, follow the road for approx. 2 miles, we're on the right.",
     "TL"),
    ("Keep going till you see the lights, then go left.", "TL"),
    ("Take the first left after the lights, about 100 m.", "TNL L"),
    ("Go straight over at the crossroads.", "NL"),
    ("Straight through the lights, then the house is on the left.", "TNL"),
    ("Miss the first two turnings on the left and take the third.", "NL NL L"),
    ("Right after the pub, then second left.", "R NL L"),
    ("Through the lights, R.", "TNR R"),
    ("R at lights x2.", "TR TR"),
    ("Take the next left, approx. 50 yards after the post box.", "L"),
    ("Go past the first and second lefts and turn in at the third.", "NL NL L"),
    ("R, L, R.", "R L R"),
    ("Left at the lights, right at the next lights.", "TL TR"),
    ("Straight over x2, then L.", "NL NL L"),
    ("It's the 6th right -- it's a long road.", "NR NR NR NR NR R"),
    ("Through 2 sets of lights then L.", "TNL TNL L"),
    ("1) L 2) R", "L R"),
    ("TJ -- turn R; x-rds -- turn L.", "R L"),
    ("L at the end of the road, L again.", "L L"),
    ("Go straight at the lights.", "TNL"),
    ("Straight on at the next two junctions.", "NL NL"),
    ("2nd R @ the lights.", "TNR TR"),
    ("First right, we're the bungalow.", "R"),
    ("R at the Crown, approx. 1/4 mile.", "R"),
    ("Second right after the school, please.", "NR R"),
    ("Left at the T; thanks!", "L"),

    # ------------------------------------------------------------------
    # Longer sheets and e-mails (11-15 decisions)
    # ------------------------------------------------------------------
    ("Full route from the motorway services (print this!): 1) R at the T-junction. "
     "2) L at the lights. 3) Straight over two sets of lights. 4) R at the next lights. "
     "5) 2nd L. 6) 1st R. 7) L at the T. 8) R at the crossroads. 9) 3rd L. Arrive.",
     "R TL TNR TNR TR NL L R L R NL NL L"),
    ("Here's the route for the charity run, stewards at each turn: 1. L at junction "
     "2. R at junction 3. R at lights 4. Straight on at lights 5. Straight on at lights "
     "6. L at lights 7. 1st R 8. 1st L 9. 3rd R 10. L at T-junction 11. Finish on the "
     "left in the school car park.", "L R TR TNL TNL TL R L NR NR R L"),
    ("Sorry it's long! From the airport: R at the first lights, L at the second lights "
     "after that, then go approx. 3 miles, R at the crossroads, L at the T-junction, "
     "2nd R, 2nd R again, L, straight over the next crossroads, R at the lights, and "
     "we're at the end on the left.", "TR TNL TL R L NR R NR R L NR TR"),
    ("Directions for the removal van (driver please follow exactly): left at the "
     "T-junction; right at the lights; left at the next lights; straight through the "
     "next three sets of lights; right at the lights after that; first left; second "
     "right; left at the end of the road. House no. 11.",
     "L TR TL TNR TNR TNR TR L NR R L"),
    ("1) 2nd L 2) 2nd R 3) 2nd L 4) 2nd R 5) L at lights 6) R at lights 7) 3rd L.",
     "NL L NR R NL L NR R TL TR NL NL L"),
    ("Long way round (avoids the roadworks): L, L, 2nd R, L at lights, straight through "
     "2 sets of lights, R at the 3rd set, 1st L, 1st R, R at T.",
     "L L NR R TL TNR TNR TR L R R"),
    ("Bring the trailer this way, it's wider: R at the lights, L at the lights, R at "
     "the lights, straight on at the crossroads, straight on at the next crossroads, L "
     "at the T, R at the lights, 2nd L, R at the T-junction, first left, first right.",
     "TR TL TR NL NL L TR NL L R L R"),
    ("Full directions from the ferry port (approx. 40 mins): right at the first lights, "
     "left at the next lights, straight through the next lights, right at the lights "
     "after that, then the third left, second right, right at the T-junction, left at "
     "the crossroads and first right. We're up the lane on the left.",
     "TR TL TNR TR NL NL L NR R R L R"),
    ("1. R 2. L 3. R 4. L 5. 2nd R 6. 2nd L 7. R at lights 8. L at lights 9. SO at "
     "lights 10. R at T.", "R L R L NR R NL L TR TL TNR R"),
    ("Sorry, this is the only way the lorry can get in: R at the T-junction, L at the "
     "lights, R at the lights, SO at the lights, SO at the lights, L at the lights, 2nd "
     "R, 1st L, R at the T-junction, L at the junction, 2nd R.",
     "R TL TR TNL TNL TL NR R L R L NR R"),
    ("From the north (long but no tolls): L at the junction, R at the lights, straight "
     "on at the next three sets of lights, L at the lights after those, 2nd L, 2nd R, L "
     "at the end. Approx. 50 mins.", "L TR TNL TNL TNL TL NL L NR R L"),
    ("Wedding party coach route: R at the T, L at the lights by the Crown, SO at the "
     "next lights, SO x-rds, R at the 2nd lights after that, then 3rd L, then R at the "
     "T; the venue drive is on the left.", "R TL TNR NR TNR TR NL NL L R"),
    ("Dear Aunt Margaret, here are the directions again, slowly. When you get to the "
     "end of your road, turn left. At the traffic lights, turn right. Go straight on at "
     "the next two sets of lights. At the set after that, turn left. Take the second "
     "right. Then the first left. Then the second left. Our house is the one with the "
     "hanging baskets. Love, Karen.", "L TR TNL TNL TL NR R L NL L"),
    ("Scavenger hunt for the car club, all 12 turns: L, R, L at lights, R at lights, "
     "L, L, R, R, L at lights, R, L, R at T.",
     "L R TL TR L L R R TL R L R"),
    ("Leg 11 (the twisty one): 2nd L; 1st R; 3rd L; 2nd R; L at T; R at lights; SO "
     "lights; L at lights.", "NL L R NL NL L NR R L TR TNL TL"),
    ("Mobile library route, Wednesday: R at lights, 1st L, 2nd R, L at T, R at T, L at "
     "lights, R at lights, 2nd L, R, L at the T-junction, R at the lights, stop at the "
     "village hall.", "TR L NR R L R TL TR NL L R L TR"),
    ("Directions for the band's van (load-in 5pm): L at the lights, L at the lights "
     "again, 3rd R, straight over the crossroads, R at the next junction, L at the "
     "lights, 2nd L, R at the T, and the stage door is round the back.",
     "TL TL NR NR R NR R TL NL L R"),
    ("Harvest supper directions, sorry for the essay: from the A44, right at the "
     "lights; second left; straight through the next lights; first right after the "
     "chapel; left at the T-junction; right at the crossroads; third left; and we're at "
     "the end of the track.", "TR NL L TNR R L R NL NL L"),
    ("Tulip 30-40: R @ T / L @ T / 2nd R / SO @ lights / L @ lights / R @ x-rds / 3rd "
     "L / R @ T / SO x-rds / L @ T / finish.", "R L NR R TNL TL R NL NL L R NL L"),
]


HANDWRITTEN_V11_NO_BEHAVIOUR: list[str] = [
    "Follow the A38 for approx. 12 miles.",
    "Our house has a red door and is on the left.",
    "Park on the right, opposite the post box.",
    "See you Saturday! Bring a bottle.",
    "It takes approx. 25 mins from the station.",
    "Follow signs for the town centre and keep going.",
    "Thanks, Jo",
    "The venue is on your left; parking is at the rear.",
    "Stay on this road for about 3 miles; you'll pass a pub and a church.",
    "Continue until the end of the road.",
    "Leg 7: 4.3 km, no junctions, time allowed 6 min.",
    "Drop 5: leave parcel with neighbour at No. 7.",
    "Follow the road round the bend and up the hill.",
    "asdfgh qwerty",
    "Please drive slowly, there are children and ducks!",
    "Any problems, ring me on the mobile.",
    "Your destination will be on the right after approx. 400 yards.",
    "Edit: fixed the postcode, sorry everyone.",
    "Over the bridge, under the railway, past the church.",
    "Route sheet to follow at signing-on.",
    "Stop at the gate and wait for the marshal.",
    "Follow the car in front, it's the same place as last year.",
]
