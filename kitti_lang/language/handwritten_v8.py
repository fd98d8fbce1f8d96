"""Hand-written validation set v8: 341 route instructions with gold Table I encodings, and 22 that name no
junction decision (must be refused).

A **validation split**, like v3-val and v4-v7: the encoder's settings may be chosen on it and its errors may guide the
reading; the hand-written test set v2 stays a test split.

It was written by a sixth helper engineer in session 9, after the v7 readings had been made, without seeing any
other hand-written set or project file but the conventions of :mod:`kitti_lang.language.tokens` and the paper, as
a corpus of 82 imagined people of many regions and trades. It was measured once, with the gold as written, before
anything was changed for it (reports/nle.md, notes of session 9): the encoder of 149a8ff read 349 of 363 (96.14 %;
327 of the 341 instructions), the model alone 335, the rule parser 347. One gold was then corrected on review
(marked: "take the third left, then the second right" read NL L NR R). :data:`IN_TRAINING_SPLIT` lists its texts
that the generated training split also holds.

The writer's own notes follow.

Hand-written validation set v8 (draft): spoken / typed driving directions with gold encodings.

Author
------
Written by hand by a helper session of kitti-lang on 2026-12-22, working alone in one
sitting. Nothing else in the project was read: only the module docstring of
``kitti_lang/language/tokens.py`` (the eight tokens and conventions 1-10) and the paper text
(Tables I and II, Section III.A). No corpus generator, rule parser, model, test, report or other
hand-written set was opened, and no encoder, model or parser was run on these sentences. Python
was used only to check token spelling, plan length (1-15) and duplicate texts.

Each gold was worked out by hand, decision by decision, under conventions 1-10. The texts are
written as a small corpus from 82 imagined people (a comment above each person's lines
says who they are); each person gives 3-6 instructions in their own voice.

Convention choices where the docstring leaves room
--------------------------------------------------
* Kinds of junction. "junction", "crossroad(s)", "intersection", "crossing", "turning",
  "street / road on the left", "the first on the right" are plain junctions (L / R / NL / NR).
  "traffic light(s)", "lights", "set of lights", "light", "stoplight", "red light", "signal",
  "traffic signal", "signalised junction" are traffic signals (TL / TR / TNL / TNR).
  "Nth street / road / turning on the left" is the Nth left (rule 1).
* "At the end of the road turn left" is a plain turn: L (rule 5's "continue until the end of
  the road and turn right" = R).
* Counting restarts after every turn: "take the second right and then the third left" =
  NR R NL NL L (the paper's own example), and "a left at the third intersection after that"
  counts from the previous turn.
* After a signal turn, "the next one" means the next signal: "right at the light, left at the
  next one" = TR TL.
* "Go straight, then <turn>" and "go straight, take the second left" treat "go straight" as a
  travel phrase (rule 5), so an ordinal after it counts from the start. Only a bare "go
  straight" / "keep straight" / "just go straight" (no turn, no junction) is NL.
* "Go straight at / through / across / over the junction / lights", "cross the signal",
  "proceed through", "straight on at", "don't turn at the first junction", "go past two
  junctions" are junction decisions (rule 4), with the side taken by rule 4: nearest side named
  after it by a turn or a skip, else nearest before, else left. A side named only in an arrival
  remark ("your destination is on the left") does not count (rule 6).
* "When you get to the traffic light, turn right" / "when you arrive at the lights, turn
  left" / "signal will come, there take right" read like rule 2's "keep going till you see the
  signal and turn left": TR / TL. "When" here is temporal, not a conditional.
* Discourse words that contain "right" ("Right, so ...", "Righto", "Alright") are filler, not
  turns. "Third house along", "the blue house", "the farm on the left" are arrival remarks.
* Regional forms read as: "leave the first left" (Indian English) = skip it; "branch left"
  (Nigerian English) = turn left at the named junction; "for the junction / for the light"
  (Nigerian English) = at it; "signal pe right" (Hinglish) = right at the signal; "in the
  traffic light" (Portuguese / Spanish speakers) = at it; "at the red light" (French speaker)
  = at the traffic light; "traffic light number two" = the second traffic light (rule 10's
  "left number three" extended to signals).
* "Turn left after the lights" (rule 2) is used only with a plain or "first" / "next" turn after
  the signal(s): "turn left after the second one" = pass two signals, then L.
* A trailing correction "take the third left, not the second" adds nothing (rule 3).
* "Take two lefts", "turn left twice", "turn right two times", "at the next two sets of lights
  turn right" are repetitions (rule 9).

Left out as ambiguous
---------------------
Roundabouts and exits; U-turns; forks; "bear / keep left" (lane choice); "blocks"; conditionals
("if you see ..."); counts made from a landmark ("second left after the church", "the lights in
the village"), from a distance ("in 200 metres turn left") or from a street name ("turn onto
Baker Street"); "corner" and "T-junction"; an ordinal above one right after going straight
through a junction or signal that is not in the same count ("go through the lights and take the
second left", "the second right after the lights", "straight on at the next two junctions,
third right"); "go through two crossroads and take the third right" (is it the same count?);
enumerations that restart the count ambiguously ("turn left at the first junction, turn right
at the second junction": absolute or relative?); "left again" right after a signal turn (at a
signal or not?); self-repairs ("left, no wait, right") and restated confirmations ("the second
right? Yes, the second right"); stacked "straight, straight"; a bare "keep going straight"
(exception or travel?); "take right from the signal" (at or after?); "the next ones" after
lights (one set or more?).
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    "continue until the end of the road", "just go straight", "keep straight", "your destination is on the right",
})

HANDWRITTEN_V8: list[tuple[str, str]] = [
    # 01. Retired London cabbie, 60s, spoken, patient.
    ("Right, so you want the second left, mate, then first right, and it's on your left.", "NL L R"),
    ("Straight over the crossroads, then first turning on the left.", "NL L"),
    ("Third turning on the right, can't miss it.", "NR NR R"),
    ("Left at the lights, then second right.", "TL NR R"),
    ("Go past the first two turnings on the left and take the third.", "NL NL L"),
    # 02. American teenager, Ohio, typed in a hurry on a phone.
    ("take a left then another left then a right", "L L R"),
    ("make a right at the light then its the 2nd left", "TR NL L"),
    ("go straight thru 2 lights then hang a left", "TNL TNL L"),
    ("right at the stoplight, left at the next one lol", "TR TL"),
    # 03. Auto-rickshaw driver, Chennai, spoken, Indian English.
    ("Go straight, at the signal take left.", "TL"),
    ("Take second right, then first left at the signal.", "NR R TL"),
    ("Take left, then immediately right, then at the third signal take right.", "L R TNR TNR TR"),
    ("Skip the first right, take next one, then take left.", "NR R L"),
    ("Go straight only, then signal will come, there take right.", "TR"),
    ("Follow the road until the junction and take right, then left at the signal.", "R TL"),
    # 04. German mechanical engineer, Stuttgart, careful e-mail.
    ("Please drive through the first two intersections without turning and turn right at the third one.", "NR NR R"),
    ("At the second traffic light, please turn left.", "TNL TL"),
    ("Afterwards you take the fourth road on the right.", "NR NR NR R"),
    ("Turn left at the first traffic light and then at the next traffic light turn left again.", "TL TL"),
    ("From the hotel, turn right at the first traffic light, take the second road on the left, drive through the next three intersections without turning and then turn right at the fourth one.", "TR NL L NR NR NR R"),
    ("Go through the first and the second crossroads and turn left at the third.", "NL NL L"),
    # 05. Farmer, County Clare, Ireland, spoken, rambling.
    ("Ah sure, go on down and take the second left, then the first right after that, and you'll see the house on the left.", "NL L R"),
    ("Go through the crossroads there and take the next right.", "NR R"),
    ("Turn left at the lights and then it's the third left.", "TL NL NL L"),
    ("Go left twice and then right, grand.", "L L R"),
    # 06. Nurse, Lagos, Nigeria, spoken.
    ("When you get to the traffic light, turn right.", "TR"),
    ("Take the second left, then turn right at the next junction.", "NL L R"),
    ("Don't take the first right o, take the second one, then go straight at the light.", "NR R TNR"),
    ("Turn left at the third junction, then you have reached.", "NL NL L"),
    # 07. Japanese exchange student, typed carefully, learner.
    ("Please, first turn right. Then take the second left.", "R NL L"),
    ("Go straight two crossroads, then turn left.", "NL NL L"),
    ("At signal, turn left. Next signal, also turn left.", "TL TL"),
    ("Please take third left, not second left.", "NL NL L"),
    # 08. Courier, Brisbane, Australia, impatient.
    ("Mate, just hang a right at the lights then first left, done.", "TR L"),
    ("Second left, second right, first left at the lights, easy.", "NL L NR R TL"),
    ("Left, left, right, left. Go.", "L L R L"),
    ("Skip the first two rights, take the third, then left at the lights.", "NR NR R TL"),
    ("Through the next two sets of lights, then right.", "TNR TNR R"),
    ("Righto, first right, second left, third right, then left at the lights, then the second right and you're there.", "R NL L NR NR R TL NR R"),
    # 09. Tourist from Valencia, Spain, spoken, learner.
    ("You go straight in the first crossing and in the second crossing you turn to the right.", "NR R"),
    ("Turn to the left in the traffic light.", "TL"),
    ("Take the third street to the right.", "NR NR R"),
    ("After the traffic light, turn to the right.", "TNR R"),
    # 10. Police officer, Kent, UK, formal.
    ("Proceed through the next set of lights, then take the first left.", "TNL L"),
    ("Turn right at the third set of lights.", "TNR TNR TR"),
    ("Proceed straight through two junctions and turn left at the third.", "NL NL L"),
    ("Left at the lights, then continue to the end of the road and turn right.", "TL R"),
    ("Pass the first right and take the second, then the first left at the lights.", "NR R TL"),
    ("It is the second left, not the first.", "NL L"),
    # 11. Primary-school teacher, Ontario, Canada, e-mail to parents.
    ("From the school, take your first right, then your second left.", "R NL L"),
    ("At the third stoplight, turn left.", "TNL TNL TL"),
    ("Go through the first intersection, then turn right at the second one.", "NR R"),
    ("Turn left, then right, then left again, and then right at the lights.", "L R L TR"),
    ("Once you turn left at the light, take the next right.", "TL R"),
    # 12. Office worker, Singapore, typed, Singlish.
    ("Go straight then turn right at the traffic light lah.", "TR"),
    ("Take the 2nd left, then 1st right, then straight at the next traffic light.", "NL L R TNR"),
    ("Turn left at the first junction then right at the next junction.", "L R"),
    ("Right at the traffic light, then second right.", "TR NR R"),
    # 13. Student, Sao Paulo, Brazil, learner.
    ("You must turn on the left in the second street.", "NL L"),
    ("Pass two traffic lights and in the third you turn right.", "TNR TNR TR"),
    ("Turn right, and after turn left, and after turn left again.", "R L L"),
    ("Don't turn in the first left, turn in the second.", "NL L"),
    # 14. Learner of English, Chengdu, China.
    ("First turn left, then go straight at the crossroad, then turn right.", "L NR R"),
    ("At the traffic light turn right, at the next traffic light go straight, then turn left.", "TR TNL L"),
    ("At the third crossroad, turn right.", "NR NR R"),
    ("Turn left two times, then turn right one time.", "L L R"),
    # 15. Mum on the school run, Leeds, UK, spoken.
    ("Go down to the end of the road and turn left, then it's the second right.", "L NR R"),
    ("Left at the lights, right at the next lights, and we're the third house along.", "TL TR"),
    ("Just go straight.", "NL"),
    ("Take the first left after the lights.", "TNL L"),
    # 16. Long-haul trucker, Texas, USA, spoken.
    ("Take a right at the second stoplight, then a left at the next one.", "TNR TR TL"),
    ("Hang a left at the third intersection and you're there.", "NL NL L"),
    ("Go through three lights and hang a right at the fourth.", "TNR TNR TNR TR"),
    ("Make a left, make a right, make another right.", "L R R"),
    ("Alright buddy, go through the first two stoplights, hang a right at the third, then take your second left, then go right at the next two lights.", "TNR TNR TR NL L TR TR"),
    # 17. Grandmother, Glasgow, Scotland, spoken, patient.
    ("Now, son, you take the first left, and then the first right, and then the second left.", "L R NL L"),
    ("Go straight on at the lights and take the next left.", "TNL L"),
    ("It's the fourth street on the right, hen.", "NR NR NR R"),
    ("Turn left at the second set of lights and then right at the end of the road.", "TNL TL R"),
    # 18. Student, Lyon, France, unsure learner.
    ("I think... it is the second street on the right, then the first on the left, maybe.", "NR R L"),
    ("You turn left at the traffic light, then you go straight, and then right.", "TL R"),
    ("Go through the first crossroad, and at the second, turn left.", "NL L"),
    ("Euh... at the light you turn left, and at the next one, right.", "TL TR"),
    # 19. Software engineer, Bengaluru, India, WhatsApp.
    ("bro from main road take 2nd left, then 3rd right, then at signal take left", "NL L NR NR R TL"),
    ("cross 2 signals and take right at the 3rd signal", "TNR TNR TR"),
    ("go straight at the signal, then take 1st left", "TNL L"),
    ("left, then right at the signal, then straight at next junction, then left", "L TR NL L"),
    ("ok so from my office: take the first right, then go through 3 signals without turning, take left at the 4th signal, then the 2nd right, then first left", "R TNL TNL TNL TL NR R L"),
    # 20. Taxi driver, Abuja, Nigeria, spoken.
    ("Oga, take the first right, then you branch left at the second junction.", "R NL L"),
    ("Go straight, at the traffic light turn left, then turn right.", "TL R"),
    ("Pass the first two junctions, then turn right at the third one.", "NR NR R"),
    ("Turn left twice, then right at the traffic light.", "L L TR"),
    # 21. Directions read out from a map app by a passenger, transcribed.
    ("Turn right at the traffic light. Then, turn left. Then, take the third right. Your destination is on the left.", "TR L NR NR R"),
    ("Continue straight through two intersections. Then, turn left.", "NL NL L"),
    ("Turn left. Then, turn left again. Then, turn right at the traffic light.", "L L TR"),
    ("Take the second left. Then, turn right at the second traffic light. Your destination will be on the right.", "NL L TNR TR"),
    ("Turn right. Then, take the second left. Then, continue straight through three traffic lights. Then, turn right. Then, take the first left. You have arrived.", "R NL L TNR TNR TNR R L"),
    ("Turn right. Then, continue straight through the next intersection. Your destination is on the left.", "R NR"),
    # 22. Retiree, Perth, Australia, joking.
    ("Take the third left, then the second right, and pop the kettle on when you get in.", "NL NL L NR R"),  # gold corrected on review (was NL L NR R)
    ("Left at the lights, then first right, then first right again, ha.", "TL R R"),
    ("Straight through the lights and the next right, then you'll see my ute.", "TNR R"),
    ("Left, right, left, like a dance step.", "L R L"),
    ("Here's the scenic route: first left, first right, first left, first right, second left, second right, third left, and then right at the lights. You'll thank me.", "L R L R NL L NR R NL NL L TR"),
    # 23. Bike courier, Montreal, Canada, French-Canadian, hurried.
    ("Take the first left, then straight through the lights, then the next right.", "L TNR R"),
    ("At the second light, turn right, then it's the first left.", "TNR TR L"),
    ("Skip the first right, skip the second right too, and take the third.", "NR NR R"),
    ("Turn right at the lights, and after the next lights turn left.", "TR TNL L"),
    # 24. Nurse, Ohio, USA, tired after a night shift.
    ("ugh ok just take the second right and then the first left", "NR R L"),
    ("Go left at the light, then the third right.", "TL NR NR R"),
    ("turn right twice and I'm the blue house", "R R"),
    ("Go through two intersections and make a right at the third.", "NR NR R"),
    ("Turn left at the second light, not the first one.", "TNL TL"),
    # 25. Student, Berlin, Germany, learner.
    ("You must drive straight over the first intersection and then turn left at the second intersection.", "NL L"),
    ("At the traffic light number two, you turn right.", "TNR TR"),
    ("Take the left number three.", "NL NL L"),
    ("Drive straight at the next three crossroads and then turn right.", "NR NR NR R"),
    # 26. Teenager, Dublin, Ireland, texting.
    ("take the 2nd left then 1st right den left at the lights", "NL L R TL"),
    ("straight thru the lights n then first right", "TNR R"),
    ("left left right lol", "L L R"),
    ("just go right at the 3rd junction", "NR NR R"),
    # 27. Taxi uncle, Singapore, spoken.
    ("Ah, you go straight, at the second traffic light turn left, then first right.", "TNL TL R"),
    ("Don't turn at the first junction, turn right at the second one.", "NR R"),
    ("Turn left, then turn left again, then go straight at the traffic light, reach already.", "L L TNL"),
    ("Okay listen ah: turn right at first traffic light, then second left, then go past two traffic lights, then turn right, then third left, then right.", "TR NL L TNR TNR R NL NL L R"),
    # 28. Businessman from Nagoya, Japan, careful e-mail.
    ("Please turn left at the first traffic signal, and then take the third street on the right.", "TL NR NR R"),
    ("Please go straight through the first two signals and turn right at the third signal.", "TNR TNR TR"),
    ("Please pass the first left and take the second left.", "NL L"),
    ("From the station, please turn right at the second signal, then take the second left, then pass three intersections without turning, then turn right at the fourth intersection, and finally turn left at the signal.", "TNR TR NL L NR NR NR R TL"),
    # 29. University student, Manchester, UK, jokey.
    ("Left at the lights, then like, the third right? Yeah.", "TL NR NR R"),
    ("Take the first left, then the first left, then the first left. Yes, really.", "L L L"),
    ("Skip the first left, it's a dead end, take the next one.", "NL L"),
    ("Go straight at the next two junctions and then right at the lights.", "NR NR TR"),
    ("So basically: left at the lights, second right, second left, straight through the next lights, first right, then left at the lights and we're the flat above the chippy.", "TL NR R NL L TNR R TL"),
    # 30. Police constable, Delhi, India, spoken.
    ("Sir, go straight and take right at the second signal.", "TNR TR"),
    ("Take the third left, then the first right.", "NL NL L R"),
    ("At the crossing go straight, then at the signal take left.", "NL TL"),
    ("Don't take the first two rights, take the third right, then take left at signal.", "NR NR R TL"),
    # 31. Ride-hailing driver, Rio de Janeiro, Brazil, learner.
    ("Turn to the right in the first street, and after, to the left in the second street.", "R NL L"),
    ("Go straight in the traffic light and turn right after.", "TNR R"),
    ("Turn right in the traffic light, after turn right again in the next traffic light.", "TR TR"),
    ("Friend, first you turn left in the traffic light, after you take the second street on the right, after you pass three traffic lights, in the fourth you turn left, after the first to the right and the second to the left.", "TL NR R TNL TNL TNL TL R NL L"),
    # 32. Food-delivery rider, Shanghai, China, typed in a hurry.
    ("turn left at light, then 2nd right, then 1st left", "TL NR R L"),
    ("straight 3 crossroads then left", "NL NL NL L"),
    ("right right left", "R R L"),
    ("at 2nd light turn right", "TNR TR"),
    ("right number 4", "NR NR NR R"),
    # 33. Secondary-school teacher, Madrid, Spain, e-mail.
    ("Take the first street on the left and then the second street on the right.", "L NR R"),
    ("When you arrive at the traffic lights, turn left, and then take the third street on the left.", "TL NL NL L"),
    ("Go past the first two traffic lights and turn right at the third one.", "TNR TNR TR"),
    ("From the train station, take the second street on the right, go straight through the first crossroads, take the next left, turn right at the traffic lights, and then take the third street on the left; the school is on the right.", "NR R NL L TR NL NL L"),
    # 34. Farmer, Iowa, USA, spoken, slow.
    ("Head on down and take your third left, then your first right.", "NL NL L R"),
    ("Go on through the next intersection and take a right after it.", "NR R"),
    ("Turn left at the stoplight and then right at the next crossroads.", "TL R"),
    ("Skip the first two lefts, they're gravel, and take the next one.", "NL NL L"),
    # 35. Parcel courier, Birmingham, UK, impatient.
    ("Second right, third left, right at the lights, done.", "NR R NL NL L TR"),
    ("Straight through two sets of lights and left at the third.", "TNL TNL TL"),
    ("Right at the lights, first left, second right, straight over at the next two junctions, then left, then right at the lights, then the third left.", "TR L NR R NL NL L TR NL NL L"),
    ("Don't take the first left, take the second, then first right.", "NL L R"),
    # 36. Student, Ibadan, Nigeria, spoken.
    ("Please take the second right, then you turn left at the traffic light.", "NR R TL"),
    ("Go straight through the first junction, then take the next left.", "NL L"),
    ("Turn right three times.", "R R R"),
    ("At the third traffic light, turn left.", "TNL TNL TL"),
    # 37. Nurse, Melbourne, Australia, spoken.
    ("Take the next left, then the second right, then left at the lights.", "L NR R TL"),
    ("Go past the first right and the second right, then take the third.", "NR NR R"),
    ("Turn right after the lights.", "TNR R"),
    ("Just keep straight, thanks.", "NL"),
    # 38. Taxi driver, Paris, France, learner.
    ("You take the second on the left, then the first on the right.", "NL L R"),
    ("At the red light, turn left.", "TL"),
    ("Pass two red lights, and at the third, turn right.", "TNR TNR TR"),
    ("Turn left, then right, then right, then left.", "L R R L"),
    # 39. Grandfather, Nova Scotia, Canada, spoken, patient.
    ("You'll want to take the second left, dear, and then the third right.", "NL L NR NR R"),
    ("Go straight through the lights and then take the first left.", "TNL L"),
    ("Turn right at the second set of lights.", "TNR TR"),
    ("Now listen carefully. Take your first right, then your second left, then go straight through the next three intersections, then turn right, then take your second left, and then right at the lights.", "R NL L NR NR NR R NL L TR"),
    # 40. Grandmother, Kolkata, India, translated aloud by her grandson.
    ("She says: go straight, take the second left, then at the signal take right.", "NL L TR"),
    ("Take right, then again right, then left.", "R R L"),
    ("Leave the first left, take the second left.", "NL L"),
    ("After the signal, take left.", "TNL L"),
    ("Keep going till you see the signal, then take left.", "TL"),
    # 41. Nurse, Cork, Ireland, spoken.
    ("Take the first left, the second right and then straight on at the lights.", "L NR R TNR"),
    ("Go through the crossroads and turn left at the next one.", "NL L"),
    ("Right at the lights and then the fourth left.", "TR NL NL NL L"),
    ("Turn left, then right, and you'll see the hospital on your left.", "L R"),
    # 42. College student, California, USA, unsure.
    ("Um, I think it's like a left at the second light?", "TNL TL"),
    ("Okay so take a right, then like maybe the third left, I think, yeah.", "R NL NL L"),
    ("Go through like three intersections and then turn left.", "NL NL NL L"),
    ("Right at the light, then left, then left again, I think.", "TR L L"),
    # 43. Teacher, Cardiff, Wales, newsletter for a school concert.
    ("Take the first turning on the right, then the second turning on the left.", "R NL L"),
    ("Go straight over at the lights and take the first turning on the right.", "TNR R"),
    ("Turn left at the third set of traffic lights.", "TNL TNL TL"),
    ("For parents driving to the concert: from the school gate, turn left, then take the second right, turn left at the traffic lights, go past the first two turnings on the right and take the third, then turn left at the end of the road.", "L NR R TL NR NR R L"),
    # 44. Courier, Munich, Germany, learner.
    ("You drive through the first two traffic lights and at the third one you turn left.", "TNL TNL TL"),
    ("Then you take the second street right.", "NR R"),
    ("Turn left and directly the first right.", "L R"),
    ("Go straight over three crossings, then turn right.", "NR NR NR R"),
    ("Junction number three, right.", "NR NR R"),
    # 45. University student, Singapore, typed.
    ("from PGP take first left, then right at the traffic light, then 3rd left", "L TR NL NL L"),
    ("go straight past 2 junctions then turn right", "NR NR R"),
    ("turn right at the next 2 traffic lights", "TR TR"),
    ("skip the first left and take the 2nd one", "NL L"),
    # 46. High-school teacher, Sendai, Japan, learner, polite.
    ("Please go straight at the first signal, and turn left at the second signal.", "TNL TL"),
    ("Please turn right at the third intersection.", "NR NR R"),
    ("Turn left, and next, turn left, and next, turn right at the signal.", "L L TR"),
    ("Please do not turn at the first and second intersections, and turn left at the third intersection.", "NL NL L"),
    # 47. Taxi driver, Guangzhou, China, learner.
    ("You go straight, the second traffic light turn right.", "TNR TR"),
    ("First right, then first left, then first left.", "R L L"),
    ("Cross two intersections, turn left at the traffic light.", "NL NL TL"),
    ("OK, from airport: turn right at first traffic light, then second left, then go straight through two traffic lights, then turn left, then turn right at next traffic light, then third right.", "TR NL L TNL TNL L TR NR NR R"),
    # 48. Nurse, Belo Horizonte, Brazil, learner.
    ("Turn left in the second traffic light.", "TNL TL"),
    ("You pass the first street on the right and turn in the second.", "NR R"),
    ("Turn left, after right, after right again.", "L R R"),
    ("Go straight in the next two crossings and turn left in the traffic light.", "NL NL TL"),
    # 49. Farmer, Andalusia, Spain, learner.
    ("You take the third road to the left and after the first to the right.", "NL NL L R"),
    ("In the traffic light you go straight and then turn to the left.", "TNL L"),
    ("Turn to the right two times.", "R R"),
    ("Don't take the first road to the left, take the next one.", "NL L"),
    # 50. Driving instructor, Bristol, UK, precise.
    ("At the end of the road, turn right; then take the second road on the left.", "R NL L"),
    ("At the traffic lights, go straight ahead; then take the next road on the right.", "TNR R"),
    ("Take the third road on the right, please, and then turn left at the lights.", "NR NR R TL"),
    ("Go straight ahead at the next two crossroads, then turn left at the traffic lights.", "NL NL TL"),
    ("Moving off now, take the first road on the left. Then take the second right, go straight ahead at the traffic lights and take the next left, then the third right, and then turn left at the end of the road.", "L NR R TNL L NR NR R L"),
    ("Don't turn left at these lights; go straight ahead and take the next left.", "TNL L"),
    # 51. Police officer, Chicago, USA, spoken.
    ("Take a left at the second light, then a right at the next light.", "TNL TL TR"),
    ("Go straight through three intersections and make a left at the fourth.", "NL NL NL L"),
    ("Make a right at the light and then your third left.", "TR NL NL L"),
    ("Okay ma'am, from here go through the next two lights, make a right at the third light, take your second left, go straight through the next intersection, take the next right, and then a left at the light.", "TNR TNR TR NL L NR R TL"),
    # 52. Sheep farmer, New South Wales, Australia, spoken.
    ("Go straight on for a good while and take the fourth left.", "NL NL NL L"),
    ("Right at the crossroads, then the first left.", "R L"),
    ("Go through two crossroads without turning and turn right at the third.", "NR NR R"),
    ("Turn left twice and you're at the shed.", "L L"),
    # 53. Courier, Port Harcourt, Nigeria, phone call.
    ("Take the first right, then the second left, then go straight at the traffic light.", "R NL L TNL"),
    ("Turn right at the traffic light, then turn left after the next traffic light.", "TR TNL L"),
    ("Don't take the first left, don't take the second left, take the third left.", "NL NL L"),
    ("Customer, listen: take the second right, then turn left at the first traffic light, then the third right, then go past two traffic lights and turn left at the third, then take the first right.", "NR R TL NR NR R TNL TNL TL R"),
    # 54. College student, Pune, India, typed in a hurry (Hinglish).
    ("2nd left then signal pe right", "NL L TR"),
    ("cross the signal and take first right", "TNR R"),
    ("take right, right again, then left at 2nd signal", "R R TNL TL"),
    ("skip 1st right and take the next right", "NR R"),
    # 55. Nurse, Kelowna, British Columbia, Canada.
    ("Take the next right, then left at the second set of lights.", "R TNL TL"),
    ("Go straight at the lights, then take the first right and then the first left.", "TNR R L"),
    ("Turn left at the third intersection, then right at the lights.", "NL NL L TR"),
    ("Take two lefts and then a right at the lights.", "L L TR"),
    # 56. Taxi driver, Galway, Ireland, spoken.
    ("Go on through the lights there and take your next left.", "TNL L"),
    ("Third left, then left at the lights, then second right.", "NL NL L TL NR R"),
    ("Out of the station, first left, straight through the next two sets of lights, right at the third set, then the second left, then the first right, and the hotel's on the corner.", "L TNR TNR TR NL L R"),
    ("Skip the first two rights and take the next one.", "NR NR R"),
    # 57. Courier, Edinburgh, Scotland, impatient.
    ("First right, first left, second right, go.", "R L NR R"),
    ("Left at the lights. Right at the next lights. Left at the next lights. Quick.", "TL TR TL"),
    ("Through the junction and right.", "NR R"),
    ("Look, left, left again, right at the lights, straight on at the next two junctions, then right, then left at the lights, then the third left and stop.", "L L TR NR NR R TL NL NL L"),
    ("Straight through the next three junctions.", "NL NL NL"),
    # 58. Mother, Savannah, Georgia, USA, spoken.
    ("Honey, y'all take the second left and then a right at the red light.", "NL L TR"),
    ("Go through the first light, then take a left at the second one.", "TNL TL"),
    ("Turn right, then right again, then left at the light, bless your heart.", "R R TL"),
    ("Skip the first two rights and take the third one, sugar.", "NR NR R"),
    # 59. Retired civil servant, Hamburg, Germany, very careful.
    ("Please turn left at the next junction, then right at the second junction after that.", "L NR R"),
    ("At the first traffic light you go straight, at the second traffic light you turn right.", "TNR TR"),
    ("Please do not turn at the next two intersections; turn left at the third.", "NL NL L"),
    ("Dear Mr. Brown, coming from the motorway, please turn left at the first traffic light, then take the third street on the right, then drive straight through two traffic lights, turn right at the third traffic light, and then take the second street on the left. Our house is number 12.", "TL NR NR R TNR TNR TR NL L"),
    ("Please go straight at the next junction, then ignore the first street on the left and turn right afterwards.", "NL NL R"),
    # 60. Nurse, Toulouse, France, learner.
    ("You turn at the left at the second crossroad.", "NL L"),
    ("After the traffic light, you take the first on the left.", "TNL L"),
    ("You go straight at the two next crossroads, and after you turn right.", "NR NR R"),
    ("At the traffic light to the right, and after, the first on the left.", "TR L"),
    # 61. Traffic police officer, Singapore, formal.
    ("Proceed through two signalised junctions and turn left at the third.", "TNL TNL TL"),
    ("Turn right at the traffic light, then take the second left.", "TR NL L"),
    ("Do not turn right at the first traffic light; turn right at the next one.", "TNR TR"),
    ("Go straight at the junction, then go straight at the traffic light, then turn right.", "NR TNR R"),
    ("Cross the junction, and at the traffic light do not turn left.", "NL TNL"),
    # 62. Taxi driver, Osaka, Japan, few words of English.
    ("Left, at signal.", "TL"),
    ("Second signal, right.", "TNR TR"),
    ("Two crossings straight, then right.", "NR NR R"),
    ("Third left, OK?", "NL NL L"),
    ("Junction number two, left.", "NL L"),
    # 63. PhD student from Wuhan, China, e-mail to a professor.
    ("Dear Professor, please turn left at the second traffic light, and then take the first right.", "TNL TL R"),
    ("Then please go straight through the next crossroad and turn left at the following one.", "NL L"),
    ("From the campus gate, please turn right, take the second left, turn right at the first traffic light, go straight through the next two traffic lights, turn left after them, then take the third right, and my apartment will be on the left.", "R NL L TR TNL TNL L NR NR R"),
    ("Alternatively, you can simply take the fifth left from the gate.", "NL NL NL NL L"),
    # 64. Dairy farmer, Devon, UK, spoken.
    ("Go down the lane and take the second left, then the first right, then left at the lights.", "NL L R TL"),
    ("Straight over the crossroads and take the next left, me 'ansum.", "NL L"),
    ("Turn right, then right again, and we're the farm on the left.", "R R"),
    ("Straight over at the crossroads, that's all.", "NL"),
    # 65. Taxi driver, Mumbai, India, spoken.
    ("Saab, go straight, third signal take left.", "TNL TNL TL"),
    ("Take first left, then second right, then at signal take right, then left.", "L NR R TR L"),
    ("Cross two signals, then take right.", "TNR TNR R"),
    ("From Dadar station take left, then at second signal take right, then leave two lefts and take the third left, then take right, then at the signal take right again, then go straight at next junction.", "L TNR TR NL NL L R TR NR"),
    # 66. Teacher, Enugu, Nigeria, spoken.
    ("Take the third turning on the left, then turn right at the traffic light.", "NL NL L TR"),
    ("Go past the first two traffic lights and turn left after the second one.", "TNL TNL L"),
    ("Turn left, turn right, turn left, turn right.", "L R L R"),
    ("Go straight at the first junction, turn right at the second.", "NR R"),
    # 67. Software developer, Seattle, USA, terse notes pasted into a chat.
    ("Route from the office: R, then 2nd L, then L at the light, then 3rd R, then straight through 2 lights, then L, then R at the light.", "R NL L TL NR NR R TNL TNL L TR"),
    ("Take the 1st right, 2nd left, 3rd right, 4th left.", "R NL L NR NR R NL NL NL L"),
    ("Turn left at the next three lights.", "TL TL TL"),
    ("Go through 3 intersections without turning, then right at the 4th.", "NR NR NR R"),
    # 68. University student, Sydney, Australia, spoken.
    ("Left at the lights, then straight through the next set, then right.", "TL TNR R"),
    ("Take the second right, then go through two sets of lights and turn left at the third.", "NR R TNL TNL TL"),
    ("Okay so, first left, first right, first left, first right, then left at the lights, then right at the next lights, then straight through the next lights, then first left.", "L R L R TL TR TNL L"),
    ("Keep straight.", "NL"),
    # 69. Courier, Toronto, Canada, reading off a delivery manifest.
    ("Stop one done. Now: first right, second left, third right, then left at the second light, then right, then through the next intersection, then left.", "R NL L NR NR R TNL TL R NL L"),
    ("Take the fourth right and then the fourth left.", "NR NR NR R NL NL NL L"),
    ("Right at the light, then two lefts.", "TR L L"),
    ("Go past the first, second and third lefts and take the fourth.", "NL NL NL L"),
    # 70. Professor, Hyderabad, India, formal e-mail.
    ("Kindly take the second left at the crossroad and then take a right at the next intersection followed by a left, and then the third right at the traffic signal.", "NL L R L TNR TNR TR"),
    ("Go straight through the first signal without turning right and take a right at the next signal.", "TNR TR"),
    ("Kindly skip the first two rights, take the third one, then turn left at the second signal, then take the first right, then left at the signal, then the second right.", "NR NR R TNL TL R TL NR R"),
    # 71. Bus conductor, Lagos, Nigeria, shouting to a new driver.
    ("Driver, go straight, for the second junction turn right, then for the light turn left.", "NR R TL"),
    ("Turn left, turn left again, then for the third junction turn right, then for the light go straight, then left.", "L L NR NR R TNL L"),
    ("Go straight, for the traffic light turn right.", "TR"),
    # 72. Taxi driver, Adelaide, Australia, spoken.
    ("Take the third left, then right at the lights, then through the next two sets of lights, then first left, then second right, then left at the lights.", "NL NL L TR TNL TNL L NR R TL"),
    ("Hang a right, then a left at the lights.", "R TL"),
    ("Straight through the lights and left, no worries.", "TNL L"),
    # 73. Grandmother, Liverpool, UK, spoken.
    ("Take the second left, love, then the second right, then the second left again, then right at the lights.", "NL L NR R NL L TR"),
    ("Go past the lights and take the next right.", "TNR R"),
    ("It's the third on the left, love.", "NL NL L"),
    # 74. Student, Beijing, China, typed on WeChat.
    ("turn right, then turn left at 3rd traffic light, then 2nd right, then 2nd left, then go straight 2 crossroads and turn right", "R TNL TNL TL NR R NL L NR NR R"),
    ("at traffic light go straight", "TNL"),
    ("turn left 3 times", "L L L"),
    # 75. Lawyer, Munich, Germany, careful e-mail.
    ("Please take the first street on the right, then the second on the left, pass the next three traffic lights without turning, turn right at the fourth traffic light, take the third street on the left and then the first on the right.", "R NL L TNR TNR TNR TR NL NL L R"),
    ("Alternatively, turn left at the second traffic light and then take the first street on the right.", "TNL TL R"),
    ("Please do not take the first street on the left; take the second one.", "NL L"),
    # 76. Police officer, Ottawa, Canada, radio-style.
    ("Proceed through the next intersection and take a left at the lights.", "NL TL"),
    ("Turn left at the fifth intersection.", "NL NL NL NL L"),
    ("Take a right at the second set of lights, a left at the third intersection after that, straight through the next two lights, right at the next one, and then the second left.", "TNR TR NL NL L TNR TNR TR NL L"),
    # 77. Student, Osaka, Japan, learner, written carefully.
    ("Please turn left at first signal, right at next signal, then take second left, then third right, then go straight at two signals, turn left at third signal, then turn right two times.", "TL TR NL L NR NR R TNL TNL TL R R"),
    ("Please skip first right and take next right.", "NR R"),
    ("Please turn left at next two signals.", "TL TL"),
    # 78. Motorcycle courier, Sao Paulo, Brazil, typed.
    ("left, 2nd right, left in the light, 3rd left, right, right, left in the light, 2nd right", "L NR R TL NL NL L R R TL NR R"),
    ("pass 2 lights and turn right in the 3rd", "TNR TNR TR"),
    ("right then left", "R L"),
    # 79. Nurse, Barcelona, Spain, learner.
    ("You take the fourth street to the right and then the second to the left.", "NR NR NR R NL L"),
    ("In the second traffic light you turn to the left and after in the first street to the right.", "TNL TL R"),
    ("Turn to the left three times.", "L L L"),
    # 80. Courier, Dublin, Ireland, quick phone call.
    ("Out the gate, left, left again, right at the lights, second left, straight on at the next lights, first right, third left, right at the lights, then left twice.", "L L TR NL L TNR R NL NL L TR L L"),
    ("Straight on at the lights and the first left.", "TNL L"),
    ("Second right, you can't miss it.", "NR R"),
    # 81. Food-delivery rider, Chennai, India, phone call.
    ("Sir take the first right, then the third left, then at the second signal take right, then leave the first left and take the second, then at the signal take left, then take right twice.", "R NL NL L TNR TR NL L TL R R"),
    ("Sir, take left at the signal, then first right.", "TL R"),
    ("Sir, cross the signal and take left.", "TNL L"),
    # 82. Teacher, Kano, Nigeria, dictating slowly to a class.
    ("Count carefully: take the fifth right, then the fifth left, then turn right at the fifth traffic light.", "NR NR NR NR R NL NL NL NL L TNR TNR TNR TNR TR"),
    ("Take the first left and then the second right.", "L NR R"),
    ("Go straight through two junctions and take a right at the third.", "NR NR R"),
]

HANDWRITTEN_V8_NO_BEHAVIOUR: list[str] = [
    "You have arrived at your destination.",
    "Your destination is on the right.",
    "Park on the left, just past the bakery.",
    "Thanks, see you soon!",
    "Um, hang on, let me check the map.",
    "Follow the road for a bit.",
    "Stay on this road for about two miles.",
    "Continue until the end of the road.",
    "Just follow the road until the junction, I'll tell you from there.",
    "asdf jkl qwerty",
    "Is this the right road for the airport?",
    "You're right, the traffic is awful today.",
    "I left my phone at the office.",
    "Right then, off we go.",
    "Please drive carefully, the roads are icy.",
    "Turn the music down a bit, would you?",
    "The hospital is the big building on your left.",
    "Stop here, please.",
    "Carry on, you're doing fine.",
    "Sorry, I have no idea where that is.",
    "Slow down, there's a speed camera ahead.",
    "Mind the cyclist on your right.",
]
