"""Hand-written validation set v15: 326 route instructions with gold Table I encodings, and 21 that name no
junction decision (must be refused).

A **validation split**, like v3-val and the other hand-written validation sets: the encoder's settings may be chosen on it and its errors may guide
the reading; the hand-written test set v2 stays a test split.

It was written by a helper engineer in session 10 from the conventions of :mod:`kitti_lang.language.tokens` and the
paper alone, without seeing any other hand-written set or project file, as German speakers give directions in
English in Karlsruhe, where KITTI was recorded. It was measured once, with the gold as written, before anything was
changed for it (notes of session 10).

The writer's own notes follow.

Hand-written validation set v15 (draft).

Author: a helper session of kitti-lang, 2026-12-22.

Style: German speakers giving directions in English in Karlsruhe (where KITTI was
recorded), with German-influenced English ("at the second crossing you drive right",
"then you go over the traffic light", "by the lights left", "the next but one street",
verb-second and verb-final order, "then" used often, "over" for "through/across"),
mixed with fluent speakers. Lengths run from 1 to 15 decisions, most 1-6; plain
junctions and traffic signals are mixed.

Rules this set was written under
--------------------------------
* Sources read: only the module docstring of kitti_lang/language/tokens.py (the eight
  tokens L R NL NR TL TR TNL TNR and conventions 1-10) and the paper "Talk to the
  Vehicle" (Tables I and II, Section III.A). No other hand-written set, encoder,
  parser, corpus, test or report was opened, and no encoder, model or parser of the
  project was run on these sentences. Python was used only to check token spelling,
  the 1-15 length range and duplicate texts.
* Every gold was worked out by hand, decision by decision, under the conventions.
* Only items a careful reader would be sure about. Roundabouts, U-turns, forks and
  lanes are left out, and so is every sentence whose encoding could be disputed
  under the conventions (see the choices below for the patterns avoided).
* Landmarks (church, bakery, bridge, petrol station, tram stop, ...) never count as
  junctions; distances and times are travel and emit nothing; arrival remarks
  ("the destination is on the right", "park on the left", "the third house on the
  right") emit nothing even when they name a side or an ordinal.
* HANDWRITTEN_V15_NO_BEHAVIOUR holds instructions that name no junction decision at
  all (travel, arrival, filler only); the encoder must refuse them (convention 7).
  None of them is a bare "go straight" (convention 5's exception).

Convention choices (where the docstring leaves room)
----------------------------------------------------
C1  Counts restart after every turn. An ordinal that follows a turn counts from that
    turn: "first right, then the second left" = R NL L (as the paper's
    "take second right and then third left" = NR R NL NL L and
    "first left ... followed by the third right" = L NR NR R).
C2  Signal ordinals for the right side mirror convention 2: "right at the Nth traffic
    light" = "the Nth right at the lights" = (N-1) x TNR, then TR.
C3  "Turn X after the Nth lights" (also "behind the lights", German "hinter der
    Ampel") passes N signals first: N x TN?, then the plain X ("after the second
    traffic light the next right" = TNR TNR R). "Go over the lights, then (turn)
    left" likewise gives TNL L: the turn after a passed signal is a plain junction
    turn unless the sentence names lights for it.
C4  "There" after a travel phrase refers to the junction the travel ended at: "drive
    straight on until the lights and there left" = TL; "until the end of the road and
    there right" = R; "until the second crossing and there right" = NR R (as
    "right at the second crossing", convention 1).
C5  "After the Nth junction comes a traffic light, there you turn left" passes the N
    junctions first: N x N? (side by convention 4), then TL = NL NL TL for N = 2.
C6  German-influenced forms read as: "drive / go / bend / turn off left" = turn left;
    "the next possibility right" = the first right; "the next but one" = the second;
    "on / by the crossing" = at the crossing; "by the lights" = at the lights;
    "over / across the crossing / lights" = straight through it; "left number two" =
    the second left (convention 10). Verb-second / verb-final word order changes
    nothing.
C7  A side named only in an arrival remark is not a side for convention 4 either:
    "the first right, then straight over the crossing, and the hotel is on the left"
    = R NR (nearest side before); "go over the crossing and your destination is on
    the right" = NL (convention 4's default).
C8  A turn "at" a landmark is the turn at the junction by that landmark ("at the
    bakery turn left" = L); an ordinal "after" a landmark counts from the landmark
    ("after the church the second right" = NR R).
C9  "At the next two crossings left" = L L, the plain-junction counterpart of
    convention 9's "turn right at the next two sets of lights" = TR TR.
Patterns left out because a reader could dispute them:
    - "at the Nth crossing" after an earlier turn in the same sentence (absolute vs.
      counted-from-the-turn); after a turn only "the Nth left / right / street" and
      "the next ..." are used;
    - "at the Nth lights" (N > 1) after a signal named earlier in the same sentence;
    - a plain ordinal > 1 right after passing a signal straight ("over the lights,
      then the second left"), where it is unclear whether the passed signal
      junction is counted among the lefts (a signal ordinal after passing plain
      junctions is kept: a plain junction is never one of the lights);
    - "pass two crossings, then take the second left" (counting from the start vs.
      from the passed ones), "two crossings later", "the next one" with two possible
      referents.
"""

from __future__ import annotations

#: its texts (normalised, :func:`~kitti_lang.language.corpus._key`) that the shipped checkpoint's training split also holds
IN_TRAINING_SPLIT: frozenset[str] = frozenset({
    'take the first left', 'thank you very much', 'turn right twice',
})

HANDWRITTEN_V15: list[tuple[str, str]] = [
    # --- single turns at plain junctions -------------------------------------
    ("The next street right.", "R"),
    ("At the next crossing you drive left.", "L"),
    ("Then you turn right at the crossing.", "R"),
    ("The next possibility left.", "L"),
    ("At the next possibility to the right, please.", "R"),
    ("On the crossing left.", "L"),
    ("At the next junction you bend right.", "R"),
    ("There in front at the crossing you go left.", "L"),
    ("Right into the Kaiserstraße.", "R"),
    ("Turn left into the Moltkestraße.", "L"),
    ("At the intersection please turn right.", "R"),
    ("Then left.", "L"),
    ("The first street on the left you take.", "L"),
    ("When you come to the junction, then you turn left.", "L"),
    ("At the end of the street right.", "R"),
    ("Drive until the end of the road and there left.", "L"),
    ("You follow the street until it ends and then you turn right.", "R"),
    ("Go down the road and take the next right.", "R"),
    ("At the T-junction you must turn left.", "L"),
    ("Turn right at the next intersection.", "R"),
    ("Take a left at the junction.", "L"),
    ("Then come you to a crossing, there go you left.", "L"),
    ("Just turn left at the next road.", "L"),
    ("Turn off right at the next street.", "R"),

    # --- ordinals at plain junctions -----------------------------------------
    ("At the second crossing you drive right.", "NR R"),
    ("The second street left.", "NL L"),
    ("Take the third street on the right.", "NR NR R"),
    ("At the third crossing left.", "NL NL L"),
    ("The next but one street right.", "NR R"),
    ("You take the fourth right.", "NR NR NR R"),
    ("At the 2nd intersection turn left.", "NL L"),
    ("Turn right at the fifth junction.", "NR NR NR NR R"),
    ("Left number two.", "NL L"),
    ("The third possibility to the right you take.", "NR NR R"),
    ("Go straight on and at the second crossing left.", "NL L"),
    ("Drive until the second crossing and there right.", "NR R"),
    ("Drive straight on until the third junction, then you turn left.", "NL NL L"),
    ("Into the fourth street on the left.", "NL NL NL L"),
    ("Please take the 3rd left.", "NL NL L"),
    ("At the sixth crossing you turn right.", "NR NR NR NR NR R"),
    ("Junction number three, right.", "NR NR R"),
    ("It is the fifth street on the left that you must take.", "NL NL NL NL L"),
    ("At the seventh crossing left.", "NL NL NL NL NL NL L"),
    ("Right number four.", "NR NR NR R"),

    # --- traffic signals -------------------------------------------------------
    ("By the lights left.", "TL"),
    ("At the traffic light you drive right.", "TR"),
    ("Drive straight on until the lights and there left.", "TL"),
    ("At the next lights turn right.", "TR"),
    ("At the second traffic light left.", "TNL TL"),
    ("By the third lights you turn right.", "TNR TNR TR"),
    ("Go up to the lights and there right.", "TR"),
    ("When you come to the traffic light, there you bend left.", "TL"),
    ("Take the first left at the traffic signal.", "TL"),
    ("Take the second right at the lights.", "TNR TR"),
    ("Turn left at the fourth traffic light.", "TNL TNL TNL TL"),
    ("Keep going until you see the lights, and there left.", "TL"),
    ("Follow the road till the traffic light and turn right.", "TR"),
    ("At the 2nd set of lights turn right.", "TNR TR"),
    ("Turn left at the third set of lights.", "TNL TNL TL"),
    ("Drive to the second traffic light and turn there right.", "TNR TR"),
    ("At the signal turn left.", "TL"),
    ("Right at the next signal.", "TR"),
    ("At the fifth lights left.", "TNL TNL TNL TNL TL"),
    ("When you at the lights are, turn right.", "TR"),
    ("At the lights turn you left.", "TL"),
    ("Traffic light number two, left.", "TNL TL"),
    ("At the big traffic light in front you turn left.", "TL"),
    ("Take the third left at the signal.", "TNL TNL TL"),
    ("Right at the sixth traffic light.", "TNR TNR TNR TNR TNR TR"),

    # --- through, over and after the lights -----------------------------------
    ("Then you go over the traffic light and take the next left.", "TNL L"),
    ("Over the lights and then right.", "TNR R"),
    ("Turn right after the lights.", "TNR R"),
    ("Behind the traffic light the first left.", "TNL L"),
    ("At the lights straight on.", "TNL"),
    ("Then you go over the traffic light.", "TNL"),
    ("By the lights straight, then left at the next crossing.", "TNL L"),
    ("Over the first traffic light and at the second right.", "TNR TR"),
    ("Drive over two traffic lights and at the third you turn left.", "TNL TNL TL"),
    ("Go through the lights without turning right.", "TNR"),
    ("Pass the first two sets of lights and turn right at the third.", "TNR TNR TR"),
    ("After the second traffic light the next right.", "TNR TNR R"),
    ("After the lights comes a crossing, there you go left.", "TNL L"),
    ("Over the lights, and at the next lights left.", "TNL TL"),
    ("Go over the next two lights, then turn right.", "TNR TNR R"),
    ("At the lights you don't turn, you go straight, and then the first right.", "TNR R"),
    ("The first traffic light straight on, at the second left.", "TNL TL"),
    ("After the third lights left.", "TNL TNL TNL L"),
    ("Straight over three lights and then left at the fourth.", "TNL TNL TNL TL"),
    ("Go across the lights and turn right at the next street.", "TNR R"),
    ("Through the lights without turning, then left.", "TNL L"),
    ("Drive through the first signal without turning left.", "TNL"),
    ("Behind the second traffic light you take the next street right.", "TNR TNR R"),
    ("Over two traffic lights.", "TNL TNL"),

    # --- skips and corrections -------------------------------------------------
    ("Not the first right, the second.", "NR R"),
    ("The first left you leave out, the next one you take.", "NL L"),
    ("Ignore the first two crossings and at the third turn right.", "NR NR R"),
    ("Don't take the first street left, take the second.", "NL L"),
    ("You must take the third right, not the second.", "NR NR R"),
    ("Leave the first right out and take the second one.", "NR R"),
    ("Don't turn left at the first lights, only at the second.", "TNL TL"),
    ("The first two lefts you miss out, then you take the third.", "NL NL L"),
    ("Pass the first right.", "NR"),
    ("Don't take the first left.", "NL"),
    ("Skip the next two rights.", "NR NR"),
    ("Drive past the first and the second left street and take the third.", "NL NL L"),
    ("At the first lights not right, at the second lights right.", "TNR TR"),
    ("Not at the first crossing left, but at the second.", "NL L"),
    ("Miss the first right, then take the next right.", "NR R"),
    ("Ignore the first traffic light and turn left at the next one.", "TNL TL"),
    ("Skip three rights and then take the next one.", "NR NR NR R"),
    ("Don't turn right at the lights, but at the crossing after them.", "TNR R"),
    ("You take the second left, not already the first.", "NL L"),
    ("Let the first three lefts go and take the fourth.", "NL NL NL L"),
    ("Don't take the next two lefts, take the one after.", "NL NL L"),
    ("At the first two lights you don't turn right, at the third you do.", "TNR TNR TR"),
    ("Skip the first left at the lights and take the second one.", "TNL TL"),
    ("Not at the first crossing, but at the second crossing you turn right.", "NR R"),
    ("Pass the first two lights without turning left.", "TNL TNL"),

    # --- straight through junctions (side by convention 4) --------------------
    ("On the crossing straight, then right.", "NR R"),
    ("At the first crossing straight and at the second left.", "NL L"),
    ("Over the crossing and then left.", "NL L"),
    ("Go straight over two crossings and then turn right.", "NR NR R"),
    ("At the next junction straight, then at the lights left.", "NL TL"),
    ("First over the crossing, then by the lights right.", "NR TR"),
    ("Straight over the junction, then at the second lights left.", "NL TNL TL"),
    ("Turn right, then drive straight over the next crossing.", "R NR"),
    ("Turn left at the lights and then go straight over the next two junctions.", "TL NL NL"),
    ("Cross the intersection and turn left at the next one.", "NL L"),
    ("Over the first three crossings straight, then right.", "NR NR NR R"),
    ("Straight over the crossing, then left, then straight over the lights, then right.", "NL L TNR R"),
    ("Turn right, over the lights, and then left.", "R TNL L"),
    ("Go straight at the next intersection.", "NL"),
    ("Over the next two crossings.", "NL NL"),
    ("Just straight on.", "NL"),
    ("Straight over the traffic lights and over the next crossing, then left.", "TNL NL L"),
    ("Over the crossing, and by the lights not right.", "NR TNR"),
    ("Drive through two crossings without turning and then at the traffic light right.", "NR NR TR"),
    ("Left at the crossing and then straight over the lights.", "L TNL"),
    ("At the lights right and then over two crossings straight.", "TR NR NR"),
    ("Through the next junction, then left, then straight over the next one, then right.", "NL L NR R"),
    ("At the crossing you go straight over, at the next crossing you go right.", "NR R"),
    ("Straight over the lights and straight over the crossing after that.", "TNL NL"),
    ("Then you drive over the crossing, then over the lights, and then right.", "NR TNR R"),
    ("Over the crossing and then not left at the lights.", "NL TNL"),
    ("Keep straight over the next three junctions and then turn left at the lights.", "NL NL NL TL"),
    ("Go right and then straight over the next two lights.", "R TNR TNR"),
    ("Turn left, and at the next crossing straight on.", "L NL"),

    # --- travel, distances, times and landmarks --------------------------------
    ("After 200 metres turn left.", "L"),
    ("Drive about one kilometre and then turn right at the lights.", "TR"),
    ("After five minutes comes a big crossing, there you go right.", "R"),
    ("After the church you take the second right.", "NR R"),
    ("At the bakery turn left.", "L"),
    ("Drive past the petrol station and then turn left.", "L"),
    ("Follow the Kriegsstraße for about 500 metres and at the lights turn left.", "TL"),
    ("Past the castle, then right at the next crossing.", "R"),
    ("Behind the bridge the first street right.", "R"),
    ("Go straight on for two kilometres and then the third left.", "NL NL L"),
    ("Drive along the tram tracks until the lights, there right.", "TR"),
    ("After the second junction comes a traffic light, there you turn left.", "NL NL TL"),
    ("Drive on, after about 300 metres comes a crossing, there left, and after that the first right.", "L R"),
    ("Drive past the school and at the next lights turn left.", "TL"),
    ("In about 100 metres the second street on the right.", "NR R"),
    ("Drive ten minutes straight on and then at the traffic light right.", "TR"),
    ("After the supermarket come the lights, there straight over and then left.", "TNL L"),
    ("Over the bridge and then right at the crossing.", "R"),
    ("Past the zoo, then at the third lights left.", "TNL TNL TL"),
    ("Go past the Schloss and then at the second crossing right.", "NR R"),
    ("From the tram stop you take the next street left.", "L"),
    ("If you see the church, take the next left.", "L"),
    ("After the petrol station the third street left.", "NL NL L"),
    ("Follow the road for a few minutes until you come to a traffic light, and there you turn right.", "TR"),
    ("After about one kilometre comes a crossing, there you go straight, and at the next crossing left.", "NL L"),
    ("Go past the university and the stadium, then left at the lights.", "TL"),
    ("Three hundred metres after the bridge you turn right.", "R"),
    ("Drive under the railway bridge and then take the second left.", "NL L"),
    ("At the crossing with the big church you drive left.", "L"),
    ("At the lights by the post office left.", "TL"),
    ("Drive along the Rhine for a while, then at the third traffic light right.", "TNR TNR TR"),
    ("After half a kilometre the next but one street left.", "NL L"),

    # --- repetition --------------------------------------------------------------
    ("Two times left.", "L L"),
    ("Turn right twice.", "R R"),
    ("Three times right.", "R R R"),
    ("At the next two crossings left.", "L L"),
    ("At the next two lights right.", "TR TR"),
    ("Right, left, right.", "R L R"),
    ("First left, then right, then again left.", "L R L"),
    ("At the next three traffic lights you turn left.", "TL TL TL"),
    ("Take two rights and then a left.", "R R L"),
    ("Two times right and then at the lights left.", "R R TL"),
    ("Left, left, and at the lights right.", "L L TR"),
    ("Turn left and then immediately left again.", "L L"),
    ("Right, right, left, left.", "R R L L"),
    ("At the lights left, and at the next lights again left.", "TL TL"),

    # --- routes of two to six decisions ----------------------------------------
    ("First left, then the second right.", "L NR R"),
    ("The second left and then the first right.", "NL L R"),
    ("First right, then the second left, then by the lights right.", "R NL L TR"),
    ("At the crossing left, then you go over the traffic light, and then the next right.", "L TNR R"),
    ("You drive straight on until the lights and there left, then the third street right.", "TL NR NR R"),
    ("The next street right and then the second left.", "R NL L"),
    ("At the second crossing you drive right and then directly left.", "NR R L"),
    ("Then you take the first left, and after that at the lights right.", "L TR"),
    ("By the lights right, then the next but one left.", "TR NL L"),
    ("After the lights the first right, then the second left.", "TNR R NL L"),
    ("At the first crossing left, at the next crossing right, at the lights left.", "L R TL"),
    ("Turn right at the traffic light, then take the second left and then the first right.", "TR NL L R"),
    ("Go left at the junction and then right at the second lights.", "L TNR TR"),
    ("On the crossing straight, by the lights left, then right.", "NL TL R"),
    ("The third street left and then straight over two crossings, then right.", "NL NL L NR NR R"),
    ("Right at the T-junction, then the first left, then at the third lights right.", "R L TNR TNR TR"),
    ("Left into the Ritterstraße and then at the end of the street right.", "L R"),
    ("Take the second right, then over the lights and then left.", "NR R TNL L"),
    ("After the second traffic light you turn right and then the next left.", "TNR TNR R L"),
    ("At the crossing right, then comes a traffic light, there you go straight, and at the next lights left.", "R TNL TL"),
    ("First the second left, then the third right.", "NL L NR NR R"),
    ("Take the first right, then the second left and then the third right.", "R NL L NR NR R"),
    ("At the lights left and then immediately the first right.", "TL R"),
    ("Drive right at the second crossing, then left at the lights, then right at the next crossing.", "NR R TL R"),
    ("Turn off left at the lights, after that you take the second street right.", "TL NR R"),
    ("Go right, then the third left.", "R NL NL L"),
    ("Then you drive over the traffic light, and by the next traffic light you turn right.", "TNR TR"),
    ("You go left at the second lights, then right at the next street.", "TNL TL R"),
    ("Over the crossing straight on, then the next right, and then by the lights left.", "NR R TL"),
    ("At the second lights you bend left, and then you take the fourth street right.", "TNL TL NR NR NR R"),
    ("Straight on until the end of the street, there right, and then at the lights left.", "R TL"),
    ("At the end of the road left, then the next but one right.", "L NR R"),
    ("Take the right at the crossing, then go over two lights and turn left at the third.", "R TNL TNL TL"),
    ("Turn left, drive straight on until the traffic light and there right.", "L TR"),
    ("When you come to the lights you turn right, then you drive over the next crossing and turn left.", "TR NL L"),
    ("The next possibility right, then the second possibility left.", "R NL L"),
    ("By the third traffic light right and then the first left.", "TNR TNR TR L"),
    ("Turn right at the junction, then left at the lights, then left again at the next lights.", "R TL TL"),
    ("Turn left into the Kaiserallee, then at the third lights right.", "L TNR TNR TR"),
    ("Drive left, then the second street right, then straight over the lights and then left.", "L NR R TNL L"),
    ("Right at the second crossing, then over the lights, then right again.", "NR R TNR R"),
    ("At the lights you go straight over, then comes a junction, there right.", "TNR R"),
    ("Take the first left after the church and then the next right.", "L R"),
    ("The second left and then at the traffic light right.", "NL L TR"),
    ("Go straight over the lights, turn left at the next crossing and then right at the next lights.", "TNL L TR"),
    ("Then the third street right, and then you come to the lights, there left.", "NR NR R TL"),
    ("You go over the first crossing, at the second you turn left, and at the lights right.", "NL L TR"),
    ("First right, then straight over two crossings and at the third left.", "R NL NL L"),
    ("At the crossing you go right and then you come to a traffic light, there you go left.", "R TL"),
    ("Then you drive the second street left and after that the first right.", "NL L R"),
    ("The next crossing right, and then the next but one left, and then by the lights right.", "R NL L TR"),
    ("Drive straight on, over the lights, and at the next crossing right.", "TNR R"),
    ("First you turn left at the lights, then the second right, then left by the next lights.", "TL NR R TL"),
    ("Over the crossing, over the traffic light, and then left.", "NL TNL L"),
    ("Go straight at the first two crossings and turn right at the third, then left at the lights.", "NR NR R TL"),
    ("Turn right and take the third left after that.", "R NL NL L"),
    ("Go left at the traffic light and after that take the next right and the next left.", "TL R L"),
    ("Left at the lights and then the second right.", "TL NR R"),
    ("The second right and then straight on until the lights, there left.", "NR R TL"),
    ("Right, then at the lights straight over, then the next left.", "R TNL L"),
    ("At the third crossing right, then at the next lights left, then the first right.", "NR NR R TL R"),
    ("First left, then at the second traffic light right.", "L TNR TR"),
    ("Go over the traffic light, then the next right, then the next left.", "TNR R L"),
    ("Take the fourth left and after that the second right.", "NL NL NL L NR R"),
    ("By the lights left, then over the next crossing, then right.", "TL NR R"),
    ("Drive to the end of the street and there left, then at the second lights right.", "L TNR TR"),
    ("You go right at the lights, then left, then again right.", "TR L R"),
    ("The next left, then two times right.", "L R R"),
    ("At the second crossing left and then until the end of the road and there right.", "NL L R"),
    ("Turn right at the next crossing, then keep going until the lights and turn left there.", "R TL"),
    ("At the crossing after the lights left, then the next but one right.", "TNL L NR R"),
    ("Then you go left, over two traffic lights, and at the third lights right.", "L TNR TNR TR"),
    ("First the third left, then right at the lights, then straight over the next crossing and left.", "NL NL L TR NL L"),
    ("Take the second street on the left, then the first on the right, then over the lights straight, then left.", "NL L R TNL L"),
    ("At the next lights right and then straight on until the T-junction, there left.", "TR L"),
    ("Right at the crossing, then you come over a bridge, after the bridge the second left.", "R NL L"),
    ("Left at the second junction, then right at the lights, and then the third right.", "NL L TR NR NR R"),
    ("Go over the crossing, then turn right, then go over the lights, then turn right again.", "NR R TNR R"),
    ("By the first traffic light left, then the next right, and at the next lights left again.", "TL R TL"),
    ("Turn left, then the next but one street right, then over the lights.", "L NR R TNR"),
    ("Drive right, then you go over three crossings, and then left.", "R NL NL NL L"),
    ("The second right, then at the end of the road left, then the first right.", "NR R L R"),
    ("At the lights left, then straight over the next two crossings, then the next left.", "TL NL NL L"),
    ("Through the first lights, at the second lights left, then the second street right.", "TNL TL NR R"),
    ("At the crossing straight on, then behind the lights the next right.", "NR TNR R"),
    ("Left, then by the lights right, then the third street left.", "L TR NL NL L"),
    ("At the second traffic light you drive right, and then you take the first left and the first right.", "TNR TR L R"),

    # --- longer routes (seven to fifteen decisions) ----------------------------
    ("First the second street right, then at the lights left, then the third left, and then at the end of the road right.",
     "NR R TL NL NL L R"),
    ("At the second crossing you drive right, then over the lights, then the next left, then the second right, and by the next lights left.",
     "NR R TNL L NR R TL"),
    ("Take the third right, then the second left, then the first right, then the second left, then at the lights right.",
     "NR NR R NL L R NL L TR"),
    ("At the first traffic light right, then the next left, then the third right, then over two crossings straight, and then left, and at the next lights right.",
     "TR L NR NR R NL NL L TR"),
    ("You turn left at the lights, then you take the second right, then you go straight over the next crossing and turn right, then the third left, and at the end of the street left again.",
     "TL NR R NR R NL NL L L"),
    ("Take the second right, then the third left, then the second right, then the fourth left, then by the lights right, then the second left and at the end of the road right.",
     "NR R NL NL L NR R NL NL NL L TR NL L R"),
    ("At the third crossing left, then the third street right, then the third street left, then by the third lights right.",
     "NL NL L NR NR R NL NL L TNR TNR TR"),
    ("Right, then left, then right, then left, then right, then left, then right.",
     "R L R L R L R"),
    ("Go over two traffic lights, at the third right, then the next left, then over the crossing and then right, then the second left.",
     "TNR TNR TR L NR R NL L"),
    ("Follow the road to the lights and go right there, then take the second left, go straight over the next junction and turn right at the one after, and at the next lights turn left.",
     "TR NL L NR R TL"),
    ("You drive right at the second crossing, then straight over three crossings, then left, then over the lights, then right, then the second left, then by the lights right.",
     "NR R NL NL NL L TNR R NL L TR"),
    ("Left at the lights, left at the next lights, right at the next crossing, then the second left, then the third right, then straight over the lights and the next left.",
     "TL TL R NL L NR NR R TNL L"),
    ("At the crossing right, then the next but one left, then by the lights straight, then the next right, then the next but one right, then two times left.",
     "R NL L TNR R NR R L L"),
    ("Take the first left, the second right, the third left, the second right and the first left.",
     "L NR R NL NL L NR R L"),
    ("Drive straight on until the lights, there right, then after 200 metres the second street left, then over the next two lights, and then right, and then the third left, and then at the end of the street right.",
     "TR NL L TNR TNR R NL NL L R"),
    ("First right, then the fourth left, then over the lights, then left, then the fourth right, then at the next lights left, then the second right.",
     "R NL NL NL L TNL L NR NR NR R TL NR R"),
    ("At the second traffic light left, then the third street right, then the second left, then straight over a crossing and then left, and at the end of the street right.",
     "TNL TL NR NR R NL L NL L R"),
    ("Turn right twice, then left twice, then by the lights right, then over the next crossing, then left.",
     "R R L L TR NL L"),
    ("The second right, the second left, the second right, the second left, the second right, and then by the lights left.",
     "NR R NL L NR R NL L NR R TL"),
    ("At the first crossing straight, at the second crossing straight, at the third crossing right, then the next left, then at the lights straight, then the next right, then at the end of the road left.",
     "NR NR R L TNR R L"),
    ("Take the first right, then over three traffic lights, at the fourth lights left, then the second right, then left at the T-junction.",
     "R TNL TNL TNL TL NR R L"),
    ("At the lights left, at the next lights right, at the next lights left, at the next lights right, and then the next street left.",
     "TL TR TL TR L"),
    ("Go right at the crossing, then over the lights and left, then the second right, then at the lights right, then the second left, then over two crossings and at the third right.",
     "R TNL L NR R TR NL L NR NR R"),
    ("You go left by the second lights, then you take the second street right, then you drive over the next crossing and then left, and then right by the next lights, and then the next but one left, and there you are.",
     "TNL TL NR R NL L TR NL L"),
    ("Turn right at the fourth crossing, then the third street left, then right at the lights, then the second street left, then right at the end of the road.",
     "NR NR NR R NL NL L TR NL L R"),
    ("Take the second left, then go over two lights, turn right at the next crossing, take the third left, go over the lights, and turn right at the next street.",
     "NL L TNR TNR R NL NL L TNR R"),
    ("Over the crossing, over the next crossing, over the lights, then right, then the next left, then over the lights, then right, then left at the end of the road.",
     "NR NR TNR R L TNR R L"),
    ("Then you drive left, then by the lights right, then the second left, then again by the lights right, then the second left, then by the lights right, then left.",
     "L TR NL L TR NL L TR L"),

    # --- turns with arrival remarks (the remark emits nothing) ------------------
    ("At the second crossing right, and then the destination is on the left.", "NR R"),
    ("By the lights left and then you are already there, on the right side.", "TL"),
    ("Take the next left and park on the right.", "L"),
    ("Turn right at the lights, then the second left, and then it's the third house on the right.", "TR NL L"),
    ("The first right, then straight over the crossing, and the hotel is on the left.", "R NR"),
    ("Left at the end of the street, then stop on the right.", "L"),
    ("Over the lights and then the next right, there you can park on the left side.", "TNR R"),
    ("At the third lights left, then you see the station on your right.", "TNL TNL TL"),
    ("Go right, then left, and then the building is directly in front of you.", "R L"),
    ("After the bridge the second street left, and the kindergarten is then on the right.", "NL L"),
    ("Turn left at the junction and stop at the second house on the left.", "L"),
    ("Go over the crossing and your destination is on the right.", "NL"),
    ("At the end of the street you drive right, then the first left, and there is already the destination.", "R L"),
    ("Left at the lights, thank you.", "TL"),
    ("Please the second right and then you are there.", "NR R"),
    ("Right at the next crossing, and after 50 metres it is on the left side.", "R"),
    ("Turn left after the lights, the car park is then on the right.", "TNL L"),
    ("At the second traffic light right, and then you can stop.", "TNR TR"),
]

HANDWRITTEN_V15_NO_BEHAVIOUR: list[str] = [
    "Just follow this street for a while.",
    "Drive about two kilometres on the Kriegsstraße.",
    "Then you are there.",
    "The destination is on the right side.",
    "Park on the left, please.",
    "Thank you very much!",
    "Drive ten minutes, then you are at the Schloss.",
    "Follow the tram line until the end of the road and then you have arrived.",
    "Please stop here.",
    "It is the third house on the left.",
    "Drive past the church and the bakery, then you see it on the right.",
    "Um, so, yes, well.",
    "Just drive on for another 500 metres.",
    "Then stop directly behind the bus stop.",
    "The parking place is on the right after the bakery.",
    "Drive on the Adenauerring, it takes about five minutes.",
    "Please, thanks.",
    "Wait here for a moment.",
    "Keep following the road until you reach the university.",
    "Almost there, it's on your left.",
    "You can let me out on the right side of the street.",
]
