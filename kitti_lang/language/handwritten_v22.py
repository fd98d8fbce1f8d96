"""Hand-written validation set v22: 376 route instructions with gold Table I encodings, and 22 that name no
junction decision (must be refused).

A **validation split**, like v3-val and the other hand-written validation sets: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 11 from the conventions of :mod:`kitti_lang.language.tokens` and the
paper alone, without seeing any other hand-written set or project file, as engineers write instructions for a robot
car in a controlled style: numbered steps, key-value lines, JSON- and CSV-like text. It was measured once, with the
gold as written, before anything was changed for it: 301/376 (80.05 %) at f72419e (notes of session 11; that commit
already held the readings made for v17-v20).

The writer's own notes follow.

Hand-written validation set v22 (draft).

a helper session of kitti-lang, 2026-12-22

Style
-----
Engineers and researchers writing instructions for a robot car in a controlled,
formal or semi-formal register: numbered steps ("Step 1: ...", "1) ...", "1/ ..."),
"At intersection 1: proceed straight. At intersection 2: turn left.", action /
location pairs ("Action: turn right. Location: second traffic signal."), key-value
lines ("turn=right at=junction_2"), bullet points ("- ", "* ", "->"), JSON-like and
CSV-like fragments pasted as plain text, "Proceed through N intersections",
"Execute a left turn at the next signalised junction", mixed with ordinary
sentences, telegraphic notes ("rt @ 3rd int."), some typos, capitals and odd
punctuation as such writers produce them.

Sources used
------------
Only the module docstring of kitti_lang/language/tokens.py (tokens L R NL NR TL TR
TNL TNR and conventions 1-10) and the paper "Talk to the Vehicle" (IROS 2019),
Tables I and II and Section III.A.  No other file of the project was opened, and
no encoder, model or parser of the project was run on these sentences; Python
was used only to check token spelling, the 1-15 length range and duplicate texts.
Gold encodings were worked out by hand, one junction decision at a time.

Rules written under
-------------------
* Only items whose encoding is unambiguous under conventions 1-10; no roundabouts,
  U-turns, forks, lanes, "bear left/right", exits or hypotheticals.
* Landmarks (school, bridge, petrol station, hospital ...) are never junctions;
  distances, times, "follow the road", bends and sign-following are travel and emit
  nothing; arrival remarks ("destination on the right", "park on the left",
  "stop at the kerb") emit nothing even though they name a side.
* Counting restarts after every turn (paper: "take second right and then third
  left" = NR R NL NL L).  After a pass of one kind, what follows is phrased with
  "next" / "the one after" or with an ordinal of the same kind counted from the
  start (convention 3); items that would need counting across a pass of the other
  kind (e.g. "pass the lights and take the second left") are left out.
* Gold: 1 to 15 tokens separated by single spaces; no two texts identical after
  lowercasing and stripping punctuation.  Lengths spread over 1-4, 5-9 and 10-15.

Convention choices (where the docstring leaves room), applied throughout
-----------------------------------------------------------------------
1. Kinds.  "junction", "intersection", "crossroad(s)", "jct", "int.", "T-junction",
   "unsignalised junction/intersection" are plain junctions (L R NL NR).  "signal",
   "traffic signal", "(traffic) light(s)", "set of (traffic) lights",
   "signalised/signalized junction/intersection" are traffic signals (TL TR TNL TNR).
2. A turn with no place ("turn right", "Action: turn left", "left", "R", a bare
   "left" line in a list) is the first available one: L / R.  "At the end of the
   road turn left" and "left at the T-junction" are L.  "First turning on the
   right" = R; "second turning on the left" = NL L.
3. Numbered labels ("intersection 3", "junction #2", "jct 1", "signal 1",
   "traffic light no. 2", "junction number two", "nth": 3, "5th junction") are
   ordinals under conventions 1/2: "left at intersection 3" = NL NL L.  A
   numbered label is used only where global and per-leg numbering agree: before
   the first turn of the instruction, or as an ordinal explicitly counted "after
   that turn" / "after it".  Thus "At intersection 1: straight. At intersection 2:
   turn left." = NL L, and later legs use "next" or ordinals, never
   "intersection 3" after a turn at intersection 2.
4. Every step, bullet, CSV row, JSON element or "Action/Location" pair is one leg,
   read in order; its ordinal counts from the previous turn (or the start).
   "At the junction after that" / "the one after" / "the following one" = the next
   junction of that kind after the previous decision.
5. Passing straight ("proceed straight at intersection 1", "go through 2 sets of
   lights", "cross the next intersection", "do not turn at the first signal",
   "without turning", "skip the next signal", CSV "straight") emits N? / TN? with
   the side from convention 4: the nearest side named after it by a turn or skip,
   else the nearest named before it, else left.  Sides named only in arrival
   remarks are never used for this.
6. "Proceed through N intersections and turn left at the (N+1)th" = N x NL, L;
   "proceed to the third signal and turn right there" = TNR TNR TR; "turn right
   just after the second traffic signal" / "at the junction after the lights" =
   pass the signal(s) first, then R (convention 2, "after the lights").
7. Repetition: "twice", "x2", "three times in succession", "at each of / both of /
   the next two ..." repeat the whole decision (convention 9): "turn right at each
   of the next two signals" = TR TR.
8. "Take the 2nd left (not the 1st)" and similar trailing corrections add nothing.
9. "Go straight" / "proceed straight" / "drive N m" with no junction or signal
   named is travel; no item relies on the bare "go straight" = NL exception, and
   the no-behaviour items avoid "straight", "continue", "proceed" and every
   junction or signal word.
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({

})

HANDWRITTEN_V22: list[tuple[str, str]] = [
    # --- numbered steps / intersection labels (labels only before the first turn) ---
    ("At intersection 1: proceed straight. At intersection 2: turn left.", "NL L"),
    ("At intersection 1: turn right. At the next intersection: turn left.", "R L"),
    ("At intersection 1: straight. At intersection 2: straight. At intersection 3: turn right.", "NR NR R"),
    ("1. Turn left at the first intersection.\n2. Turn right at the second intersection after that.", "L NR R"),
    ("Step 1 - turn right at the first signal. Step 2 - turn left at the next junction. Step 3 - stop at the kerb.", "TR L"),
    ("1) Proceed through the first intersection. 2) Turn left at the second intersection.", "NL L"),
    ("1. Go through 2 sets of lights. 2. Turn right at the 3rd set.", "TNR TNR TR"),
    ("Step 1: Take the second left. Step 2: Take the first right. Step 3: Take the third left.", "NL L R NL NL L"),
    ("Instruction 1: turn right at the next traffic light. Instruction 2: turn right at the next traffic light.", "TR TR"),
    ("(1) left at junction 1 (2) right at the following junction (3) left at the lights", "L R TL"),
    ("Step one, turn left. Step two, turn left again. Step three, turn right at the 2nd intersection.", "L L NR R"),
    ("At signal 1: go straight. At signal 2: turn left.", "TNL TL"),
    ("At signal 1: straight on. At signal 2: straight on. At signal 3: turn right. Then stop.", "TNR TNR TR"),
    ("1. right at the 1st crossroad 2. left at the 3rd crossroad 3. park on the right", "R NL NL L"),
    ("Step 1: Leave the depot and follow the road. Step 2: Turn left at the first traffic signal. Step 3: Turn right at the second intersection.", "TL NR R"),
    ("1. Proceed through the next 3 intersections without turning.\n2. Turn left at the 4th.", "NL NL NL L"),
    ("1. Turn right.\n2. Turn right.\n3. Turn left.", "R R L"),
    ("Steps: (a) skip the first right, (b) take the second right, (c) take the next left.", "NR R L"),
    ("1/ left at the lights 2/ second right 3/ first left 4/ arrive", "TL NR R L"),
    ("Step 1: go straight at the lights. Step 2: go straight at the next lights. Step 3: turn left at the lights after that.", "TNL TNL TL"),
    ("Intersection 1 -> straight; intersection 2 -> right.", "NR R"),
    ("At junction 1 go straight, at junction 2 go straight, at junction 3 go straight, at junction 4 turn left.", "NL NL NL L"),
    ("Step 1. At the first set of traffic lights, turn left.\nStep 2. At the third intersection, turn left.", "TL NL NL L"),
    ("1 - Turn left at the end of the road.\n2 - Turn right at the second junction.\n3 - Stop outside building 4.", "L NR R"),
    ("Stage 1: right at the signalised junction. Stage 2: left at the next signalised junction. Stage 3: left at the next unsignalised junction.", "TR TL L"),
    ("STEP 1: TURN RIGHT AT THE NEXT INTERSECTION. STEP 2: TURN RIGHT AT THE NEXT INTERSECTION.", "R R"),
    ("step 1 - through the intersection\nstep 2 - right at the intersection after that", "NR R"),
    ("1. Pass the first signal.\n2. Turn left at the second signal.\n3. Take the first right.\n4. Take the first left.", "TNL TL R L"),
    ("At intersection 1, go straight; at intersection 2, go straight; then at the next signal turn right.", "NR NR TR"),
    ("Step 1: turn left at the traffic light. Step 2: go straight at the next traffic light. Step 3: turn right at the traffic light after that.", "TL TNR TR"),
    ("1. Take the 2nd left\n2. Take the 2nd left\n3. Take the 2nd left", "NL L NL L NL L"),
    ("Waypoint 1: left at first junction. Waypoint 2: right at first junction. Waypoint 3: destination, on the left.", "L R"),
    ("step 1) third right   step 2) second left   step 3) right at the lights", "NR NR R NL L TR"),
    ("1. Cross the next intersection.\n2. Turn right at the traffic signal.\n3. Park.", "NR TR"),
    ("Task 1: turn left. Task 2: go through the next junction. Task 3: turn left at the junction after that.", "L NL L"),

    # --- action / location, key-value ---
    ("Action: turn right. Location: second traffic signal.", "TNR TR"),
    ("Action: turn left. Location: next intersection.", "L"),
    ("Action: left turn | Location: 3rd junction", "NL NL L"),
    ("action: right; where: first signalised intersection", "TR"),
    ("Manoeuvre: left. Position: traffic light no. 2.", "TNL TL"),
    ("Action = turn right, location = intersection 4", "NR NR NR R"),
    ("action: straight, location: next signal; action: turn left, location: following intersection", "TNL L"),
    ("Action: proceed straight. Location: intersection 1. Action: turn right. Location: intersection 2.", "NR R"),
    ("turn=right at=junction_2; turn=left at=next_signal", "NR R TL"),
    ("direction: left / location: second crossroad / then: right at next traffic light", "NL L TR"),
    ("ACTION: TURN LEFT. LOCATION: FIRST TRAFFIC SIGNAL.", "TL"),
    ("Action: turn left. Location: 3rd signal. Action: turn left. Location: 1st intersection.", "TNL TNL TL L"),
    ("Leg 1 - action: right, location: 2nd intersection. Leg 2 - action: right, location: 2nd intersection. Leg 3 - action: left, location: next signal.", "NR R NR R TL"),
    ("Action: turn right. Location: just after the traffic light.", "TNR R"),
    ("manoeuvre=left, node=intersection 2, remarks=destination on right", "NL L"),
    ("Action: right turn. Where: the next set of lights. Then: stop.", "TR"),
    ("Direction: R. Junction: 1st.", "R"),
    ("action - turn left ; location - 4th intersection ; note - drive slowly", "NL NL NL L"),
    ("Action: go straight. Location: next 2 signals. Action: turn right. Location: third signal.", "TNR TNR TR"),
    ("Action: turn left. Location: T-junction at the end of the road. Action: turn left. Location: second junction.", "L NL L"),
    ("Manoeuvre 1: left at lights. Manoeuvre 2: right at lights. Manoeuvre 3: right at 2nd junction.", "TL TR NR R"),
    ("Turn: right | Count: 3rd right | Type: intersection", "NR NR R"),
    ("Action: turn right. Location: third signalised intersection.", "TNR TNR TR"),
    ("Action: turn left. Location: junction number two.", "NL L"),
    ("Location: first crossroads. Action: go straight. Location: second crossroads. Action: turn left.", "NL L"),
    ("action=right, location=signal #1; then action=right, location=2nd signal after that turn", "TR TNR TR"),

    # --- JSON-like ---
    ('{"action": "turn_left", "location": "next_signal"}', "TL"),
    ('{"turn": "right", "junction": 3}', "NR NR R"),
    ('[{"turn": "left", "at": "2nd intersection"}, {"turn": "right", "at": "next traffic light"}]', "NL L TR"),
    ('{"steps": ["right at first junction", "left at first junction", "left at second signal"]}', "R L TNL TL"),
    ('{action: "straight", at: "signal 1"}, {action: "right", at: "signal 2"}', "TNR TR"),
    ('{"cmd": "take", "dir": "left", "ordinal": "second"}', "NL L"),
    ('route = [ "skip first right", "take second right", "left at lights" ]', "NR R TL"),
    ('{"maneuvers": [{"type": "left", "where": "next junction"}, {"type": "left", "where": "next junction"}, {"type": "right", "where": "next junction"}]}', "L L R"),
    ('{"instruction": "turn right at the second set of lights", "then": "turn left at the third intersection"}', "TNR TR NL NL L"),
    ('{"go_through": "2 intersections", "then": "turn right"}', "NR NR R"),
    ('{"plan": [{"at": "signal 1", "do": "straight"}, {"at": "signal 2", "do": "straight"}, {"at": "signal 3", "do": "left"}], "arrival": "right side"}', "TNL TNL TL"),
    ('[ {"dir":"right","nth":1}, {"dir":"left","nth":3} ]', "R NL NL L"),
    ('{"turn":"left","at":"traffic_signal","n":2}', "TNL TL"),
    ("{'action': 'turn right', 'location': 'end of road'}", "R"),
    ('{"legs": ["3rd left", "2nd right", "1st left", "left at signal"]}', "NL NL L NR R L TL"),
    ('{"skip": "first two lefts", "take": "third left"}', "NL NL L"),

    # --- CSV-like ---
    ("step,action,location\n1,left,junction 1\n2,right,next signal", "L TR"),
    ("seq;turn;where\n1;right;2nd intersection\n2;left;next light\n3;right;3rd intersection", "NR R TL NR NR R"),
    ("1,straight,intersection\n2,straight,intersection\n3,left,intersection", "NL NL L"),
    ("action,where: right,lights; left,lights; right,junction", "TR TL R"),
    ("left@signal1, right@2nd-junction, left@next-junction", "TL NR R L"),
    ("n,turn\n1,right\n2,left\n3,left\n4,right", "R L L R"),
    ("turn,ordinal,type\nleft,2,junction\nright,1,signal", "NL L TR"),
    ("step, action, location\n1, straight, first signal\n2, right, second signal", "TNR TR"),
    ("RIGHT,2ND,INTERSECTION; LEFT,1ST,INTERSECTION; LEFT,3RD,SIGNAL", "NR R L TNL TNL TL"),
    # --- formal / semi-formal sentences ---
    ("Proceed through 2 intersections and execute a left turn at the third.", "NL NL L"),
    ("Execute a left turn at the next signalised junction.", "TL"),
    ("Execute a right turn at the next signalized intersection, then a left turn at the second unsignalised intersection.", "TR NL L"),
    ("The vehicle shall turn right at the first junction.", "R"),
    ("The vehicle should proceed straight through the first signal and turn right at the second.", "TNR TR"),
    ("Vehicle is to turn left at the second crossroads and then right at the traffic lights.", "NL L TR"),
    ("Follow the main road until the end and turn left.", "L"),
    ("Continue until the end of the road, then make a right turn, then stop.", "R"),
    ("Keep going till the traffic signal and take a right.", "TR"),
    ("Travel 500 m, then take the first right.", "R"),
    ("After approximately 200 metres, turn left at the intersection.", "L"),
    ("Drive for two minutes and take the second left.", "NL L"),
    ("Follow signs for the ring road and then turn right at the third set of lights.", "TNR TNR TR"),
    ("Pass the petrol station and turn left at the next junction.", "L"),
    ("Go past the school; turn right at the lights.", "TR"),
    ("Turn left at the intersection by the hospital.", "L"),
    ("At the second traffic light, turn right.", "TNR TR"),
    ("At the third junction turn left, then at the lights turn left again.", "NL NL L TL"),
    ("Proceed straight at the first intersection and turn right at the second.", "NR R"),
    ("Do not turn at the first signal; turn right at the second signal.", "TNR TR"),
    ("Ignore the first two left turns and take the third.", "NL NL L"),
    ("Pass the first right, then take the next right.", "NR R"),
    ("Miss the first left and the second left, and take the third left.", "NL NL L"),
    ("Go through the first and the second intersections and turn left at the third one.", "NL NL L"),
    ("Drive through the first set of lights without turning left.", "TNL"),
    ("Go through three junctions without turning and then turn right.", "NR NR NR R"),
    ("Proceed across the next two intersections, then stop at the depot.", "NL NL"),
    ("Go straight at the lights.", "TNL"),
    ("Drive straight through the next signal and stop.", "TNL"),
    ("Take a right at the lights followed by a left at the next intersection.", "TR L"),
    ("Take the first left, then the first right, then the first left.", "L R L"),
    ("Right, right, then left at the traffic light.", "R R TL"),
    ("turn left then turn left again then right at the 2nd lights", "L L TNR TR"),
    ("Make three right turns.", "R R R"),
    ("Turn left at the next three intersections.", "L L L"),
    ("Turn right at each of the next two signals.", "TR TR"),
    ("Right turn number 2 - not number 1 - then left at the lights.", "NR R TL"),
    ("Take right number two.", "NR R"),
    ("Right at junction number three.", "NR NR R"),
    ("Take left no. 4, please.", "NL NL NL L"),
    ("The car must not turn right at the first junction; it should take the second right.", "NR R"),
    ("Upon reaching the traffic signal, execute a left turn.", "TL"),
    ("Upon reaching the end of the road, execute a right turn, then take the second left.", "R NL L"),
    ("Please proceed through the signalised intersection and take the next left.", "TNL L"),
    ("Kindly turn right at the 3rd crossroad.", "NR NR R"),
    ("It is required that the vehicle turns left at the fourth traffic light.", "TNL TNL TNL TL"),
    ("Turn right at the junction after the lights.", "TNR R"),
    ("Make a left just past the traffic signal.", "TNL L"),
    ("Go straight through two sets of traffic lights, then turn left.", "TNL TNL L"),
    ("Cross the first intersection; at the second one turn right; then stop.", "NR R"),
    ("First left, second right, third left.", "L NR R NL NL L"),
    ("Take the second left and then the third right.", "NL L NR NR R"),
    ("2nd right, then 3rd left.", "NR R NL NL L"),
    ("Left at crossroad no. 1, followed by right no. 3.", "L NR NR R"),
    ("Turn right at the traffic signal followed by the second left.", "TR NL L"),
    ("Drive until you reach the lights, turn right there, then take the first left.", "TR L"),
    ("Drive on until the signal is visible, turn left at it, then turn right at the next signal.", "TL TR"),
    ("Follow the road up to the junction, turn right, and at the next crossroad turn left.", "R L"),
    ("Do not take right turning no. 1; take the next right; afterwards turn right at the signal.", "NR R TR"),
    ("Second left at the intersection, then a right at the next intersection, then a left.", "NL L R L"),
    ("Go straight over the crossroads, then the next right.", "NR R"),
    ("Proceed over the intersection; at the subsequent traffic signal, do not turn left.", "NL TNL"),
    ("Traverse the first signalised junction with no right turn.", "TNR"),
    ("Traverse two intersections without changing direction.", "NL NL"),
    ("Go by the 1st and 2nd left-hand turnings and turn into the 3rd.", "NL NL L"),
    ("Left turn, followed by another left turn.", "L L"),
    ("Execute a right turn three times in succession.", "R R R"),
    ("Left at both of the next two signals.", "TL TL"),
    ("Execute two consecutive right turns at the next two intersections.", "R R"),
    ("Turn left twice, then right once.", "L L R"),
    ("Take two rights and then a left at the signal.", "R R TL"),
    ("Take the 3rd right at the traffic lights.", "TNR TNR TR"),
    ("Take the second left at the signal, then the first right.", "TNL TL R"),
    ("Cross the signal without turning, then make a right.", "TNR R"),
    ("Proceed straight at the next junction and then turn left at the traffic signal.", "NL TL"),
    ("Head along the road for 1 km and take the second turning on the right.", "NR R"),
    ("Take the first turning on the left and the first turning on the right.", "L R"),
    ("After 5 min you will see a set of lights; turn right there.", "TR"),
    ("Turn left at the lights by the bank, then turn right at the lights by the post office.", "TL TR"),
    ("Pass the church, then turn left at the second junction.", "NL L"),
    ("Go round the bend and take the next right.", "R"),
    ("Drive over the bridge and turn left at the first intersection.", "L"),
    ("Follow the signs for the hospital and turn right at the traffic lights.", "TR"),
    ("After the railway bridge take the third left.", "NL NL L"),
    ("Continue for 400 m and turn right at the second set of lights.", "TNR TR"),
    ("The route: right at the lights, left at the lights, right at the lights.", "TR TL TR"),
    ("Route: left, right, left, right.", "L R L R"),
    ("Route summary: 2nd left, 2nd right.", "NL L NR R"),
    ("Plan: third right, then left at the signal, then second right.", "NR NR R TL NR R"),
    ("Sequence: pass 1 junction, right at the next junction, left at the first traffic signal.", "NR R TL"),
    ("Objective: reach the lab. Route: turn left at the intersection, then turn right at the lights. The lab is on the left.", "L TR"),
    ("Requested behaviour: go straight at the first two junctions, then turn left at the third.", "NL NL L"),
    ("Expected behaviour: no turn at the first traffic light, left at the second.", "TNL TL"),
    ("Expected: right at junction 1.", "R"),
    ("Proceed to the second intersection and turn left there.", "NL L"),
    ("Proceed to the third signal and turn right there; the destination is on the left.", "TNR TNR TR"),
    ("Turn left at the crossroad, then straight at the next crossroad, then right.", "L NR R"),
    ("Turn right at the lights, go straight over the next junction and turn left at the one after.", "TR NL L"),
    ("Turn right, then keep straight through the next two traffic lights, then turn right at the third one.", "R TNR TNR TR"),
    ("Drive straight at the first junction, then straight at the second junction, then turn left; finally go straight at the lights.", "NL NL L TNL"),
    ("Turn left at the second crossroads, then go straight at the next crossroads.", "NL L NL"),
    ("Go straight at the next intersection, turn left at the following one, and at the signal go straight.", "NL L TNL"),
    ("Right at the first signal, then straight at the next signal, then right at the one after.", "TR TNR TR"),
    ("Do not take the first right. Do not take the second right. Take the third right.", "NR NR R"),
    ("Avoid the first left turn; take the second.", "NL L"),
    ("Pass 2 traffic lights; left at light 3.", "TNL TNL TL"),
    ("Ignore the first three rights and take the next one.", "NR NR NR R"),
    ("Skip the first two signals, turn right at the next one.", "TNR TNR TR"),
    ("Take the 2nd left (not the 1st).", "NL L"),
    ("Take the third left, not the first or the second.", "NL NL L"),
    # --- bullet lists ---
    ("- left at 1st intersection\n- right at 2nd intersection\n- stop", "L NR R"),
    ("- pass 2 signals\n- turn right at 3rd signal", "TNR TNR TR"),
    ("- Turn right at the lights.\n- Take the third left.\n- Destination is on the left.", "TR NL NL L"),
    ("- straight through junction\n- straight through junction\n- left at junction", "NL NL L"),
    ("- first right\n- first left\n- first right\n- first left", "R L R L"),
    ("- follow the road for 800 m\n- turn left at the traffic signal", "TL"),
    ("- right at the end of the road\n- second left\n- right at the lights\n- park on the right", "R NL L TR"),
    ("- Take the 4th right.", "NR NR NR R"),
    ("- skip the first left\n- take the second left\n- skip the next signal\n- turn right at the signal after it", "NL L TNR TR"),
    ("- go straight at the next 2 lights\n- then turn left", "TNL TNL L"),
    ("- cross intersection\n- turn right at the following intersection\n- turn right again at the next traffic light", "NR R TR"),
    ("- left\n- left\n- right\n- right at the signal", "L L R TR"),
    ("* turn left at signalised junction #1\n* turn right at the 2nd junction after that turn", "TL NR R"),
    ("- 3rd left\n- 2nd right\n- 1st left", "NL NL L NR R L"),
    ("- do not turn at the first crossroads\n- turn left at the second crossroads\n- then stop", "NL L"),
    ("* Right at the 2nd traffic light * Left at the 3rd junction * Arrive", "TNR TR NL NL L"),
    ("- turn left twice\n- turn right at the lights", "L L TR"),
    ("- pass through 3 signals without turning left\n- take the next left", "TNL TNL TNL L"),
    ("-> right at the next junction -> straight at the signal -> right at the next junction", "R TNR R"),
    ("- Execute left turn at signalised intersection.\n- Execute left turn at signalised intersection.\n- Execute right turn at the 2nd intersection.", "TL TL NR R"),

    # --- typos, casing, telegraphic ---
    ("turn rigth at the secnd intersection", "NR R"),
    ("Take the thrid left.", "NL NL L"),
    ("turn left at the trafic light then take the 2nd rihgt", "TL NR R"),
    ("TAKE THE SECOND LEFT AT THE TRAFFIC LIGHTS", "TNL TL"),
    ("go thru the 1st two intersections, left at the 3rd", "NL NL L"),
    ("R at jct 1, then L at the 2nd jct after the turn", "R NL L"),
    ("left @ lights, right @ next lights", "TL TR"),
    ("procede through the intersetion and turn right at the next one", "NR R"),
    ("Turn Right At The Signal, Then Left At The Next Intersection.", "TR L"),
    ("turn left at the 2nd signalised juntion", "TNL TL"),
    ("skip 1st rt, take 2nd rt", "NR R"),
    ("Rt at the lights; then 2nd Lt; then 1st Rt", "TR NL L R"),
    ("turn rt @ 3rd int.", "NR NR R"),
    ("pls turn left at the 1st traffic signal and then right at the 2nd crossroad", "TL NR R"),
    ("go stright at the lights then turn right", "TNR R"),
    ("turn left att the next intersection, then right, then left again", "L R L"),
    ("2nd left then right at teh signal", "NL L TR"),
    ("take the fourth rigth pls", "NR NR NR R"),
    ("left at the lihgts, right at the lights, left at the lights", "TL TR TL"),
    ("ignore the frist right and take the second one", "NR R"),
    ("NEXT LEFT, THEN THIRD RIGHT, THEN LEFT AT SIGNAL.", "L NR NR R TL"),
    ("straight at intersection1, straight at intersection2, left at intersection3", "NL NL L"),
    ("tl at 2nd lights... i.e. turn left at the 2nd set of lights", "TNL TL"),
    ("Turn L at next junction, turn R at next junction, turn L at 2nd signal.", "L R TNL TL"),
    ("Drive to the 3rd traffic lihgt and turn left ther.", "TNL TNL TL"),

    # --- medium plans (5-9), assorted styles ---
    ("Take the second left, then the second right, then turn left at the traffic signal.", "NL L NR R TL"),
    ("Turn right at the first intersection, then turn left at the third intersection, then turn right at the second traffic light.", "R NL NL L TNR TR"),
    ("Proceed through four intersections and turn right at the fifth.", "NR NR NR NR R"),
    ("Go through the first two signals, turn left at the third, then take the second right.", "TNL TNL TL NR R"),
    ("At the end of the road turn left, take the 3rd right, then the 2nd left.", "L NR NR R NL L"),
    ("Left at the lights, right at the next lights, left at the second intersection, right at the next intersection.", "TL TR NL L R"),
    ("The vehicle will take the third left, then the third right.", "NL NL L NR NR R"),
    ("Step 1: 2nd right. Step 2: 2nd left. Step 3: 2nd right.", "NR R NL L NR R"),
    ("Pass the first three traffic lights, then turn right at the fourth, then take the first left.", "TNR TNR TNR TR L"),
    ("Turn left at the fifth intersection.", "NL NL NL NL L"),
    ("Turn right at the fourth signal and then left at the second junction.", "TNR TNR TNR TR NL L"),
    ("Skip two lefts, take the third left, then skip one right and take the second right.", "NL NL L NR R"),
    ("Right at the T-junction, left at the next crossroads, then straight through the next two sets of lights and left at the third.", "R L TNL TNL TL"),
    ("Cross 3 intersections, then turn left at the next signal, then turn right at the second intersection.", "NL NL NL TL NR R"),
    ("Take a left, then a right at the 2nd signal, then a left at the 2nd signal.", "L TNR TR TNL TL"),
    ("First: turn right at the traffic signal. Second: take the third left. Third: take the first right.", "TR NL NL L R"),
    ("Route: straight at junction 1, straight at junction 2, right at junction 3, left at the next signal, left at the next junction.", "NR NR R TL L"),
    ("Execute a left turn at the 3rd signalised junction, followed by a right turn at the 3rd unsignalised junction.", "TNL TNL TL NR NR R"),
    ("Go straight at the first two lights, then turn right at the third, and turn left at the third intersection after that.", "TNR TNR TR NL NL L"),
    ("Turn right three times, then turn left twice.", "R R R L L"),
    ("Turn left at the next two intersections, then turn right at the next three signals.", "L L TR TR TR"),
    ("Take the fourth right, then the fourth left.", "NR NR NR R NL NL NL L"),
    ("Ignore the first two rights; take the third right; at the second traffic light turn left.", "NR NR R TNL TL"),
    ("Follow the road to the end, turn left, then take the second right, then the second left, then stop.", "L NR R NL L"),
    ("Left at the lights, then skip the next two lefts and take the third.", "TL NL NL L"),
    ("At the first signal go straight, at the second signal go straight, at the third signal turn left, then at the first junction turn right.", "TNL TNL TL R"),
    ("Right at intersection 2, left at the lights, right at the lights, left at the 2nd intersection.", "NR R TL TR NL L"),
    ("Drive 1 km, turn right at the third crossroads, drive 500 m, turn left at the second set of lights.", "NR NR R TNL TL"),
    ("Take the first left, the second right, the third left and the first right.", "L NR R NL NL L R"),
    ("Turn right at the signal, go straight through the next three intersections and turn right at the fourth.", "TR NR NR NR R"),
    ("Proceed straight through the next junction, turn right at the following junction, then proceed straight through two signals and turn left at the third signal.", "NR R TNL TNL TL"),
    ("Do not turn at the first two intersections; turn left at the third. Then turn left at the lights.", "NL NL L TL"),
    ("Take the 2nd right. Then the 3rd left. Then right at the traffic light.", "NR R NL NL L TR"),
    ("Left, left, right, left, right.", "L L R L R"),
    ("Turn right at the next signal, then left at the 4th junction.", "TR NL NL NL L"),
    ("Pass the first traffic light and turn left at the second; take the next right; pass one junction and turn left at the next.", "TNL TL R NL L"),
    ("Go straight at the crossroads, straight again at the next crossroads, then turn right, then turn right at the second signal.", "NR NR R TNR TR"),
    ("Make a right at the end of the road, a left at the second intersection, and a right at the third set of traffic lights.", "R NL L TNR TNR TR"),
    ("1st right, 1st left, 2nd right, 2nd left.", "R L NR R NL L"),
    ("Action: turn left. Location: 2nd signal. Action: turn right. Location: 3rd junction. Action: stop. Location: kerb on the right.", "TNL TL NR NR R"),
    ('{"route": ["left at 3rd intersection", "right at 2nd signal", "right at next intersection"]}', "NL NL L TNR TR R"),
    ("step,turn,at\n1,right,lights\n2,left,3rd junction\n3,right,2nd junction", "TR NL NL L NR R"),
    ("Proceed through 2 signals without turning right. Turn right at the 3rd signal. Proceed through 1 intersection. Turn left at the following intersection.", "TNR TNR TR NL L"),
    ("Turn left after the lights, then take the third right.", "TNL L NR NR R"),
    ("Execute a right turn just after the second traffic signal.", "TNR TNR R"),
    ("Drive through the crossroad, then through the next crossroad, then through the one after, then turn left.", "NL NL NL L"),
    ("At the first junction go left; at the next one go right; at the next one go left; at the next one go right.", "L R L R"),
    ("Take the first right and then keep straight at the next two junctions before turning left.", "R NL NL L"),
    ("Turn right at the third traffic light and go straight through the next one.", "TNR TNR TR TNR"),
    ("Drive until the end of the road and turn right, then take the 2nd left at the lights.", "R TNL TL"),
    ("Turn left at the lights, then at the next lights, then at the lights after that.", "TL TL TL"),
    ("Right at the crossroads, right again at the crossroads after, then the third left.", "R R NL NL L"),
    ("Move through three sets of traffic signals and take the next right turn.", "TNR TNR TNR R"),
    ("Take the second turning on the left, then the second turning on the right, and turn left at the lights.", "NL L NR R TL"),
    ("Pass two intersections and turn right at the 3rd; pass one signal and turn left at the 2nd.", "NR NR R TNL TL"),
    # --- long plans (10-15) ---
    ("Step 1: proceed through 3 intersections and turn right at the 4th. Step 2: turn left at the 2nd traffic light. Step 3: take the third right. Step 4: turn left at the next junction.", "NR NR NR R TNL TL NR NR R L"),
    ("1. Take the 3rd left. 2. Take the 3rd right. 3. Take the 3rd left. 4. Turn right at the lights.", "NL NL L NR NR R NL NL L TR"),
    ("Route plan:\n- right at the 2nd signal\n- left at the 4th intersection\n- right at the 2nd intersection\n- left at the next signal\n- right at the next intersection", "TNR TR NL NL NL L NR R TL R"),
    ("Action: turn left. Location: 4th signal. Action: turn right. Location: 3rd intersection. Action: turn right. Location: 2nd signal. Action: turn left. Location: next intersection.", "TNL TNL TNL TL NR NR R TNR TR L"),
    ("Take the second left, the second right, the second left, the second right and then the second left.", "NL L NR R NL L NR R NL L"),
    ("Go straight through five intersections and turn left at the sixth, then take the fourth right.", "NL NL NL NL NL L NR NR NR R"),
    ("Sequence of turns (each at the next available junction): right, left, right, right, left, left, right, left, right, left.", "R L R R L L R L R L"),
    ('{"legs": [{"turn": "right", "at": "3rd signal"}, {"turn": "left", "at": "2nd intersection"}, {"turn": "left", "at": "3rd intersection"}, {"turn": "right", "at": "next signal"}, {"turn": "right", "at": "2nd intersection"}]}', "TNR TNR TR NL L NL NL L TR NR R"),
    ("step,action,location\n1,left,3rd junction\n2,right,3rd junction\n3,left,2nd signal\n4,right,2nd signal\n5,left,next junction", "NL NL L NR NR R TNL TL TNR TR L"),
    ("Proceed through two signals and turn right at the third. Then proceed through three intersections and turn left at the fourth. Then turn right at the next signal, turn left at the next intersection, and take the second right.", "TNR TNR TR NL NL NL L TR L NR R"),
    ("- 4th left\n- 4th right\n- 2nd left\n- 1st right", "NL NL NL L NR NR NR R NL L R"),
    ("Please turn right at the end of the road, take the third left, go straight through the next two sets of lights and turn right at the third, then take the second left and the second right.", "R NL NL L TNR TNR TR NL L NR R"),
    ("At intersection 1: straight. At intersection 2: straight. At intersection 3: left. Then: right at the 2nd signal, left at the 3rd junction, left at the lights, right at the next junction.", "NL NL L TNR TR NL NL L TL R"),
    ("The vehicle shall execute the following manoeuvres in order: a left turn at the third intersection; a right turn at the second traffic signal; a right turn at the fourth intersection; a left turn at the next traffic signal.", "NL NL L TNR TR NR NR NR R TL"),
    ("Turn left at the lights, then left at the next lights, then pass through the following three signals and turn right at the fourth, then take the third left, then right.", "TL TL TNR TNR TNR TR NL NL L R"),
    ("Skip the first three rights and take the fourth; skip the first two lefts and take the third; then go through two signals and turn left at the third; stop.", "NR NR NR R NL NL L TNL TNL TL"),
    ("1) 2nd right 2) 2nd left 3) 3rd right 4) 3rd left 5) right at the lights", "NR R NL L NR NR R NL NL L TR"),
    ("Action: go straight; Location: next 4 intersections. Action: turn right; Location: 5th intersection. Action: turn left; Location: 3rd signal. Action: turn left; Location: 2nd intersection.", "NR NR NR NR R TNL TNL TL NL L"),
    ("Turn right at the second junction, left at the third junction, right at the second signal, left at the third signal, and right at the next junction.", "NR R NL NL L TNR TR TNL TNL TL R"),
    ("First left, then second right, then third left, then fourth right.", "L NR R NL NL L NR NR NR R"),
    ("- Depart.\n- Cross 3 signals.\n- Turn left at the 4th signal.\n- Cross 2 intersections.\n- Turn right at the 3rd intersection.\n- Turn left at the end of the road.\n- Turn right at the next traffic light.\n- Take the second left.\n- Arrive; destination on the right.", "TNL TNL TNL TL NR NR R L TR NL L"),
    ("Turn left, then turn left again, then turn right at the fourth intersection, then turn right at the fourth signal, then turn left at the lights.", "L L NR NR NR R TNR TNR TNR TR TL"),
    ("Execute the following: proceed straight at signals 1 and 2, turn right at signal 3; proceed straight through the next two intersections, turn left at the third; turn left at the next signal; turn right at the next intersection; then take the third right.", "TNR TNR TR NL NL L TL R NR NR R"),
    ("Go 200 m and take the second right. After 1 km take the third left. Pass the hospital and turn right at the second set of lights. Follow the road and take the fourth left.", "NR R NL NL L TNR TR NL NL NL L"),
    ("Route for test run 7: L at the next intersection, R at the 3rd intersection, R at the 2nd traffic light, L at the 2nd traffic light, L at the 3rd intersection, R at the next intersection.", "L NR NR R TNR TR TNL TL NL NL L R"),
    ("Drive through the first four junctions without turning, turn left at the fifth, drive through the next three signals without turning, turn left at the fourth signal, then turn right at the third junction.", "NL NL NL NL L TNL TNL TNL TL NR NR R"),
    ("Take the fifth right, then the fifth left, then turn right at the traffic signal.", "NR NR NR NR R NL NL NL NL L TR"),
    ("Left at the lights, right at the lights, left at the lights, right at the lights, left at the lights, right at the lights, then the second left and the second right.", "TL TR TL TR TL TR NL L NR R"),
    ("1. Turn right at the 3rd traffic light.\n2. Turn left at the 3rd traffic light.\n3. Turn right at the 3rd intersection.\n4. Turn left at the 3rd intersection.\n5. Park on the left.", "TNR TNR TR TNL TNL TL NR NR R NL NL L"),
    ("At the first crossroads go straight, at the second turn right, at the next signal go straight, at the signal after that turn right, then take the second left, then the third right, then the next left.", "NR R TNR TR NL L NR NR R L"),
    ("Sequence: skip 2 rights, take the 3rd right; skip 2 lefts, take the 3rd left; skip 2 signals, turn right at the 3rd signal; skip 1 left, take the 2nd left; take the next right.", "NR NR R NL NL L TNR TNR TR NL L R"),
    ('{"instructions": ["pass 3 lights", "left at 4th light", "3rd right", "2nd left", "right at next light", "left at next light", "next right"]}', "TNL TNL TNL TL NR NR R NL L TR TL R"),
    ("Turn left at the third junction, then right at the third junction, then left at the third junction, then right at the third junction, then left at the lights.", "NL NL L NR NR R NL NL L NR NR R TL"),
    ("Execute: right turn at 2nd signalised intersection; left turn at 2nd unsignalised intersection; right turn at 3rd unsignalised intersection; left turn at 3rd signalised intersection; right turn at next unsignalised intersection; left turn at next unsignalised intersection.", "TNR TR NL L NR NR R TNL TNL TL R L"),
    ("- right\n- right\n- second left\n- third right\n- left at signal\n- right at 2nd signal\n- fourth left", "R R NL L NR NR R TL TNR TR NL NL NL L"),
    ("Proceed through 3 signals; turn left at the 4th signal; proceed through 3 intersections; turn right at the 4th intersection; proceed through 1 signal; turn left at the 2nd signal; turn right at the next intersection.", "TNL TNL TNL TL NR NR NR R TNL TL R"),
    ("First right, first left, first right, first left, then the second right, the second left, the second right and the second left.", "R L R L NR R NL L NR R NL L"),
    ("Turn left at the end of the road, right at the second set of lights, straight through the next junction and left at the one after, straight through the next two signals and right at the third, then the fourth left.", "L TNR TR NL L TNR TNR TR NL NL NL L"),
    ("Leg A: 3rd left. Leg B: right at the 3rd signal. Leg C: 2nd right. Leg D: left at the 2nd signal. Leg E: 3rd right. Leg F: stop at the gate.", "NL NL L TNR TNR TR NR R TNL TL NR NR R"),
    ("Turn right at the next intersection, then left at the fifth intersection, then right at the fifth signal, then left at the next signal.", "R NL NL NL NL L TNR TNR TNR TNR TR TL"),
    ("Please do the following in order: take the third right; take the third left; at the traffic lights turn right; at the next lights turn left; take the third right; take the next left; and finally turn right at the signal.", "NR NR R NL NL L TR TL NR NR R L TR"),
    ("step;dir;where\n1;left;4th junction\n2;right;4th junction\n3;left;3rd lights\n4;right;next lights", "NL NL NL L NR NR NR R TNL TNL TL TR"),
    ("Take the fifth left, then the fifth right, then turn left at the fifth set of lights.", "NL NL NL NL L NR NR NR NR R TNL TNL TNL TNL TL"),
    ("1. 2nd left 2. 2nd right 3. 3rd left 4. 3rd right 5. 4th left", "NL L NR R NL NL L NR NR R NL NL NL L"),
    ("Turn right at the lights. Pass the next four junctions without turning and take the fifth left. Then right at the second signal. Then right at the third junction. Then left at the lights. Then stop.", "TR NL NL NL NL L TNR TR NR NR R TL"),
    ("Action: turn left, Location: 3rd intersection; Action: turn right, Location: 3rd intersection; Action: turn left, Location: 3rd signal; Action: turn right, Location: 3rd signal; Action: turn left, Location: 3rd intersection.", "NL NL L NR NR R TNL TNL TL TNR TNR TR NL NL L"),
    ("Go through the first two intersections, turn right at the third, go through the next two sets of lights, turn left at the third, go through the next junction, turn right at the one after, then take the fourth left and stop.", "NR NR R TNL TNL TL NR R NL NL NL L"),
    ("Left, then right, then left at the 2nd traffic signal, then right at the 2nd traffic signal, then the 3rd left, then the 3rd right, then left.", "L R TNL TL TNR TR NL NL L NR NR R L"),
    ("Turn right at each of the next three intersections, then turn left at each of the next three traffic signals, then take the fourth right.", "R R R TL TL TL NR NR NR R"),
    ("Proceed straight through 6 intersections, then turn right at the 7th intersection, then turn left at the 3rd signal.", "NR NR NR NR NR NR R TNL TNL TL"),
    # --- medium plans (7-9) ---
    ("Take the 4th left, then turn right at the 3rd signal.", "NL NL NL L TNR TNR TR"),
    ("Step 1: right at the 2nd junction. Step 2: left at the 2nd junction. Step 3: right at the 3rd signal.", "NR R NL L TNR TNR TR"),
    ("Pass 3 intersections, turn left at the 4th, then left at the 3rd traffic light.", "NL NL NL L TNL TNL TL"),
    ("Turn left at the lights, then right at the lights, then take the third left, then the second right.", "TL TR NL NL L NR R"),
    ("action: left, at: 5th junction; action: right, at: 2nd signal", "NL NL NL NL L TNR TR"),
    ("- 3rd right\n- 3rd left\n- right at the lights\n- left at the lights", "NR NR R NL NL L TR TL"),
    ("Go straight over the first two crossroads, turn right at the third, turn left at the second signal, then take the next right and the next left.", "NR NR R TNL TL R L"),
    ("Turn right at the fourth junction and then left at the fourth junction.", "NR NR NR R NL NL NL L"),
    ('{"sequence": ["2nd right", "4th left", "left at signal", "right at signal"]}', "NR R NL NL NL L TL TR"),
    ("Proceed through the first three signals. Turn right at the fourth. Proceed through the next two intersections. Turn left at the third.", "TNR TNR TNR TR NL NL L"),
    ("At the end of the road go left, take the second right, take the second left, take the second right, then stop at the barrier.", "L NR R NL L NR R"),
    ("The vehicle will pass two signalised junctions, turn left at the third, pass two unsignalised junctions and turn right at the third one, then turn left at the next unsignalised junction.", "TNL TNL TL NR NR R L"),
    ("Right at the lights, then 4th left, then right at the 2nd lights.", "TR NL NL NL L TNR TR"),
    ("Left at intersection 3, then right at the 3rd intersection after it, then left at the lights.", "NL NL L NR NR R TL"),
    ("1. Skip 2 lefts. 2. Take the 3rd left. 3. Skip 2 rights. 4. Take the 3rd right. 5. Turn left at the next traffic light. 6. Stop.", "NL NL L NR NR R TL"),
    ("Drive through the next four intersections without turning left, then take the next left, then the second right.", "NL NL NL NL L NR R"),
    ("Turn right, right again, then left at the third signal, then right at the third signal.", "R R TNL TNL TL TNR TNR TR"),
    ("Step 1: pass 2 junctions. Step 2: right at the 3rd. Step 3: pass 2 signals. Step 4: left at the 3rd. Step 5: right at the next junction. Step 6: park.", "NR NR R TNL TNL TL R"),
    ("Take the second left, then go straight through the next junction, then turn right at the one after, then the third left.", "NL L NR R NL NL L"),
    ("Turn left at the lights, straight at the next lights, left at the following lights, straight at the next junction, right at the junction after that, right at the signal, then left at the second junction.", "TL TNL TL NR R TR NL L"),
    ("Make a left at the fifth intersection and a right at the fourth.", "NL NL NL NL L NR NR NR R"),
    ("Take the 3rd right, the 3rd left and the 3rd right.", "NR NR R NL NL L NR NR R"),
    ("route: right@3rd-light, left@3rd-light, right@3rd-junction", "TNR TNR TR TNL TNL TL NR NR R"),
    ("Proceed through 5 intersections without turning, then turn right at the 6th, then turn right at the 3rd signal.", "NR NR NR NR NR R TNR TNR TR"),
    ("At the first junction: left. At the next junction: straight. At the junction after that: right. At the second signal: left. At the next junction: right. At the following junction: left.", "L NR R TNL TL R L"),
    ("Turn right twice, then left twice, then right at the lights, then left at the 2nd lights, then take the 2nd right.", "R R L L TR TNL TL NR R"),
    ("Key points: (1) third left, (2) second right, (3) left at the third set of traffic lights.", "NL NL L NR R TNL TNL TL"),
    ("Right at the second signal. Left at the second signal. Right at the second signal. Left at the junction.", "TNR TR TNL TL TNR TR L"),
    ("Go through the first three junctions and turn left at the fourth; at the lights turn right; then take the third left.", "NL NL NL L TR NL NL L"),
    ("Cross the next signal without turning right, turn right at the one after, and then turn right at the fifth junction.", "TNR TR NR NR NR NR R"),
]

HANDWRITTEN_V22_NO_BEHAVIOUR: list[str] = [
    "Follow the road for 2 km and stop.",
    "Destination: on the right. ETA 4 min.",
    "Follow signs for the airport.",
    "Park on the left, please.",
    "Action: follow road. Distance: 800 m. Then: stop.",
    '{"action": "follow_road", "distance_m": 450}',
    "Stay on this road past the petrol station, then stop outside the bakery.",
    "Follow the road around the bend and park.",
    "- follow the road\n- stop at the destination\n- end of route",
    "Your destination is on the left, thanks.",
    "Step 1: follow the road for 1 km. Step 2: pull over on the right.",
    "Hold position and wait for the passenger.",
    "Thank you, that is all.",
    "Follow the road until it ends and park there.",
    "Route: follow the main road; destination: library, on the right-hand side.",
    "Please follow the bus ahead for 500 m, then pull in.",
    "status,ok\ndistance,1.2 km\narrival,left side",
    "Follow the road for about five minutes, then stop; the hotel is on the left.",
    "Follow the signs to the city centre and stop at the car park entrance.",
    "Drive 300 metres and stop by the kerb.",
    "Action: park. Location: left side of the road, outside the lab.",
    "Mission start. Follow the road. Mission end.",
]
