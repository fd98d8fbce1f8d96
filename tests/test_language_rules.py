"""The rule-based reference parser on the paper's examples and the token conventions."""

from __future__ import annotations

import pytest

from kitti_lang.language.people import NO_BEHAVIOUR, PAPER_EXAMPLES, PEOPLE_DEV
from kitti_lang.language.rules import parse

PAPER = list(PAPER_EXAMPLES)

CONVENTIONS = [
    ("take the third left", "NL NL L"),
    ("take the second left at the traffic lights", "TNL TL"),
    ("turn left at the second traffic light", "TNL TL"),
    ("Continue until the end of the road and turn right", "R"),
    ("take the first right and your destination is on the right", "R"),
    ("skip the first right and take the second", "NR R"),
    ("go straight at the next junction", "NL"),
    ("go straight at the signal, then turn left", "TNL L"),
    ("go straight, then turn left", "L"),
    ("go straight", "NL"),
    ("turn left after the lights", "TNL L"),
    ("don't turn left at the lights", "TNL"),
    ("pass two sets of lights and turn left at the third", "TNL TNL TL"),
]


@pytest.mark.parametrize("text,gold", PAPER + CONVENTIONS)
def test_paper_examples_and_conventions(text, gold):
    assert " ".join(parse(text).tokens) == gold


@pytest.mark.parametrize("text", NO_BEHAVIOUR + ("what is left", "is this the right car", "park on the left"))
def test_no_behaviour_is_not_invented(text):
    r = parse(text)
    assert r.tokens == ()
    assert not r.mentions_behaviour


def test_handwritten_set_mostly_parsed():
    ok = sum(" ".join(parse(t).tokens) == g for t, g in PEOPLE_DEV)
    assert ok / len(PEOPLE_DEV) >= 0.9


# issue 19: constructions beyond the templates (repetitions, ordinals as numbers, passes, "without turning")
CONSTRUCTIONS = [
    ("turn left twice", "L L"),
    ("turn right twice and then left", "R R L"),
    ("go past the first left and the second left and then turn at the third left", "NL NL L"),
    ("drive through the first signal without turning right and take a right at the next signal", "TNR TR"),
    ("take two lefts", "L L"),
    ("turn left three times", "L L L"),
    ("take the next three rights", "R R R"),
    ("turn left at the next two junctions", "L L"),
    ("at the next two sets of lights, turn right", "TR TR"),
    ("take a left at the lights, two times", "TL TL"),
    ("take left number three", "NL NL L"),
    ("turn right at junction number 2", "NR R"),
    ("skip two junctions then turn left", "NL NL L"),
    ("don't take the first left, take the third", "NL NL L"),
    ("go through the first and second junctions and turn right at the third", "NR NR R"),
    ("pass the first, second and third lefts and take the fourth", "NL NL NL L"),
    ("go through two intersections without turning, then turn right", "NR NR R"),
    ("cross the junction without turning left", "NL"),
    ("turn right at the lights after next", "TNR TR"),
    ("turn left, then left again", "L L"),
]


@pytest.mark.parametrize("text,gold", CONSTRUCTIONS)
def test_constructions(text, gold):
    assert " ".join(parse(text).tokens) == gold


def test_a_long_list_of_turns_is_parsed_in_full():
    text = ", ".join(["left", "right"] * 10)  # 20 decisions
    assert len(parse(text).tokens) == 20


def test_rule_parser_on_generated_splits():
    """The reference parser on a small regenerated corpus (measured when written: test 98.8 %, held-out
    templates 99.8 %, held-out constructions 99.8 %, long plans 95.3 %, on 400 each)."""
    from kitti_lang.language.corpus import CorpusConfig, generate

    c = generate(CorpusConfig(seed=1, n_train=10, n_val=10, n_test=300, n_heldout=300, n_heldout_constructions=300,
                              n_long=150, n_null_train=10, n_null_eval=10))
    for split, floor in (("test", 0.97), ("heldout", 0.97), ("heldout_constructions", 0.97), ("long", 0.90)):
        ok = sum(parse(e.text).tokens == e.tokens for e in c[split])
        assert ok / len(c[split]) >= floor, split


# ---- readings found on the hand-written validation set v3-val (language/handwritten_val.py) ----------------------

@pytest.mark.parametrize("text,gold", [
    ("It's the fourth right.", "NR NR NR R"),
    ("Follow this road till the lights, turn right there, and then it's the second left.", "TR NL L"),
    ("turn left and it's the third house on the right", "L"),  # an arrival: a house, not a turn
    ("2nd L then R at lights", "NL L TR"),
    ("L, then R @ 2nd lights", "L TNR TR"),
    ("Turn left at the second junction and then go straight through the next two.", "NL L NL NL"),
    ("Cross three intersections, turn right, cross two more, turn left.", "NR NR NR R NL NL L"),
    ("Turn left at the lights. Sorry, I mean right at the lights.", "TR"),
    ("Take the first left, no wait, the first right.", "R"),
    ("Turn right at the second light - sorry, the third light.", "TNR TNR TR"),
    ("take the second left, sorry, right", "NR R"),
    ("Turn right after the second set of lights.", "TNR TNR R"),
    ("the second right is the one you want", "NR R"),
    ("Take the third right... no sorry, the second right.", "NR R"),
    ("Take the second left, right? And then right at the lights.", "NL L TR"),
    ("Right, you turn left out of the station, go along to the lights and turn right", "L TR"),
    ("Turn left, then it's the fourth on the right.", "L NR NR NR R"),
    ("Go right at the light, yeah, and then, um, I think it's left twice.", "TR L L"),
    ("In 400 feet, turn right onto Maple Avenue, then turn left onto 5th Street.", "R L"),
    # from val_long_plans' errors
    ("then immediately once you cross the junction veer right", "NR R"),
    ("then you left twice, then so go to the right when you reach the four way", "L L R"),
    ("steer right and then right again then right again next after the four way take the next right", "R R R NR R"),
    ("Then you have to after the corner, take next left", "NL L"),
    ("Now go past the next 2 junctions and head left in two hundred yards.", "NL NL L"),  # a distance, not a count
    ("don't turn at the first set of lights bear right at the second", "TNR TR"),
    ("grab a right at the traffic signals followed by right at the red light park on the left", "TR TR"),
    ("Oh I should have said, turn left at the lights, not right. Then the first right.", "TL R"),
    ("its like left left right left", "L L R L"),
    ("Turn left at the lights, and again at the next lights.", "TL TL"),  # convention 9: the turn once more
    ("Take a right, then do it two more times.", "R R R"),
    ("take a right at the cross street followed by a left at the post office", "R L"),  # a landmark, not an arrival
])
def test_rules_read_people_phrasings(text, gold):
    assert " ".join(parse(text).tokens) == gold


def test_its_direction_and_side_letters():
    from kitti_lang.language.text import its_direction, split_words

    assert its_direction(split_words("it's the second turning on the right")) == 1
    assert its_direction("it is the next left".split()) == 2
    assert split_words("it is the next left") == ["it's", "the", "next", "left"]  # said as "it's the ..."
    assert its_direction(split_words("it's the third house on the right")) == 0
    assert its_direction(split_words("it's on the left")) == 0
    assert split_words("L at lights, 1st R") == ["left", "at", "lights", ",", "first", "right"]
    assert split_words("l, r, TURN LEFT, R&B") == ["left", ",", "right", ",", "turn", "left", ",", "r", "b"]
    assert split_words("u r nearly there") == ["you", "r", "nearly", "there"]
    assert split_words("continue for 1.2 km, then turn left onto 5th street") == [
        "continue", "for", "<num>", "km", ",", "then", "turn", "left", "onto", "<num>", "street"]
    assert split_words("take the 2nd street on the left, then straight away right")[:4] == ["take", "the", "second", "street"]
    assert split_words("then straight away right") == ["then", "immediately", "right"]


def test_corrections_replace_the_corrected_direction_only():
    from kitti_lang.language.repairs import corrections
    from kitti_lang.language.text import split_words

    def fix(t):
        return " ".join(corrections(split_words(t)))

    assert fix("turn left, no wait, turn right") == "turn right"
    assert fix("turn left, sorry for the confusion") == "turn left , sorry for the confusion"  # no direction after
    assert fix("turn left then, i mean, take the second right") == "turn left then , i mean , take the second right"
    assert fix("sorry, turn left") == "sorry , turn left"  # nothing before to correct
    assert fix("take the third right, not the first two") == "take the third right , not the first two"


@pytest.mark.parametrize("text", ["The hotel is just past the bakery on the left.", "The left lane is closed, drive carefully.",
                                  "my house is on the right", "it is the shop to your left",
                                  "Left my phone in the car, be there in a sec", "Is that right?"])
def test_where_the_goal_is_names_no_behaviour(text):
    assert not parse(text).tokens


def test_typos_of_sequencing_words_stay_sequencing_words():
    # "hten" is "then" (a swap), not the count "ten" (a letter dropped): it once made "go through the next
    # junction" pass ten junctions
    assert parse("take your first right, hten go through the next junction without turning left").tokens == (
        "R", "NL")
    assert parse("turn right at the lights after whihc continue to the signal, then turn off right").tokens == ("TR", "TR")


@pytest.mark.parametrize("text,gold", [
    ("Go straight and don't take the right, and next follow this road", "NR"),
    ("don't turn right at the next four way, next so, pass one signal and turn right at the signal", "NR TNR TR"),
])
def test_discourse_and_travel_after_next_add_nothing(text, gold):
    assert " ".join(parse(text).tokens) == gold


def test_session9_word_readings():
    from kitti_lang.language.text import split_words

    assert split_words("go left at the robot") == ["go", "left", "at", "the", "traffic", "light"]  # South African English
    assert split_words("3 rights n a left")[:4] == ["three", "rights", "and", "a"]
    assert split_words("the right after next") == ["the", "second", "right"]
    assert split_words("left at the junction, then right at the one after that")[-3:] == ["the", "next", "one"]
    assert split_words("drive for ten minutes, then turn left")[:5] == ["drive", "for", "<num>", "minutes", ","]
    assert split_words("we have three minutes left") == ["we", "have", "<num>", "minutes", "remaining"]
    assert split_words("first right - no, first left") == ["first", "right", ",", "no", ",", "first", "left"]
    assert split_words("left at the lights right at the junction") == [
        "left", "at", "the", "lights", ",", "right", "at", "the", "junction"]
    assert split_words("turn left at the lights right after the bridge")[4:6] == ["lights", "right"]  # not a turn


def test_doubts_corrections_and_confirmations():
    from kitti_lang.language.repairs import corrections, question_tags
    from kitti_lang.language.text import split_words

    def fix(t):
        return " ".join(corrections(question_tags(split_words(t))))

    assert fix("take the second, no, the third right") == "the third right"
    assert fix("take the second right, no, not the first one") == "take the second right , no , not the first one"
    assert fix("right at the lights. or is it left? no, right") == "right at the lights"
    assert fix("take the fourth right. fourth right, yes.") == "take the fourth right ."
    assert fix("the second left. yeah, the second left") == "the second left ."
    assert fix("turn left, yes, then left again") == "turn left , yes , then left again"  # a repetition in words
    assert fix("take the second left. yes, then the first right") == "take the second left . yes , then the first right"


@pytest.mark.parametrize("text,gold", [
    ("Take the seventh right.", "NR NR NR NR NR NR R"),  # beyond the generator's "fifth": the rule parser reads it
    ("we are the second house on the left", ""),
    ("turn right at the lights and we're the first house on the left, thanks", "TR"),
])
def test_rules_read_counts_beyond_the_generator_and_arrivals_of_the_speaker(text, gold):
    assert " ".join(parse(text).tokens) == gold


def test_spelling_repair_prefers_the_first_letter_the_parsers_words_and_the_phrase():
    from kitti_lang.language.text import SpellFixer

    fixer = SpellFixer({"arrive": 100, "drive": 50, "first": 100, "fast": 50, "then": 100, "ten": 100, "right": 300,
                        "light": 100, "eight": 100})
    assert fixer.fix("drrive") == "drive"  # typos seldom hit the first letter
    assert fixer.fix("frst") == "first"  # the more frequent of two as close
    assert fixer.fix("hten") == "then"  # of two as frequent, the one of the same length
    assert fixer.fix("ight") == "right" and fixer.fix("ight", before="traffic") == "light"


@pytest.mark.parametrize("text,gold", [
    ("drrive through two junctions without turning", "NL NL"),
    ("turn right at the lights, after which you left two times", "TR L L"),
    ("we need to swing left when you see the post office", "L"),
    ("turn right at the lights, then go into second street to your right", "TR NR R"),
    ("take a right at the traffic ight", "TR"),
])
def test_rules_read_typos_and_sides_after_you(text, gold):
    assert " ".join(parse(text).tokens) == gold


@pytest.mark.parametrize("text,gold", [
    ("steer left drive past two lefts", "L NL NL"),
    ("turn right at the red light carry straight on", "TR"),
    ("take the first left turn at the junction", "L"),  # "left turn": a noun, no new direction
])
def test_rules_cut_unpunctuated_directions(text, gold):
    assert " ".join(parse(text).tokens) == gold


def test_list_marks_sets_distances_and_questions():
    from kitti_lang.language.repairs import question_tags
    from kitti_lang.language.text import split_words

    assert split_words("1) left at the junction 2) second right") == [
        ",", "left", "at", "the", "junction", ",", "second", "right"]
    assert split_words("turn right at junction number 2. Then left")[:6] == ["turn", "right", "at", "junction", "number", "two"]
    assert split_words("firstly turn left, secondly the second right")[:4] == [",", "turn", "left", ","]
    assert split_words("left at the third set, then right") == [
        "left", "at", "the", "third", "set", "of", "lights", ",", "then", "right"]
    assert split_words("only two miles left to go") == ["only", "<num>", "miles", "remaining", "to", "go"]  # a distance
    assert split_words("drive two miles, left at the lights")[3:5] == [",", "left"]  # a turn after a distance
    assert "right" not in question_tags(split_words("is this the right street?"))
    assert "left" in question_tags(split_words("is it the second left?"))  # names an ordinal: kept


@pytest.mark.parametrize("text,gold", [
    ("1) right at the lights 2) second left 3) left", "TR NL L L"),
    ("go straight through two sets of lights and turn left at the third set", "TNL TNL TL"),
    ("Is this the right road?", ""),
])
def test_rules_read_lists_and_sets(text, gold):
    assert " ".join(parse(text).tokens) == gold


def test_sides_said_twice_again_and_in_front():
    from kitti_lang.language.text import split_words

    assert split_words("left left then right")[:3] == ["left", ",", "left"]
    assert split_words("take the left left lane")[2:4] == ["left", "left"]  # not after "the": no second turn
    assert split_words("right at the lights, and again at the next lights")[6:8] == ["right", "again"]
    assert "left" not in split_words("go straight at the junction, and again at the one after")[6:]
    assert split_words("it's right in front of you")[:2] == ["it's", "just"]


def test_rules_read_forget_and_its_the_nth_set():
    assert parse("Forget the first left, take the next one.").tokens == ("NL", "L")
    assert parse("it's the second set of lights, and you go right there").tokens[:1] == ("TNR",)


def test_session9_v7_readings():
    from kitti_lang.language.repairs import corrections, question_tags
    from kitti_lang.language.text import split_words

    def fix(t):
        return " ".join(corrections(question_tags(split_words(t))))

    assert split_words("go str8 at the xroads")[:2] == ["go", "straight"]
    assert split_words("meet at the corner of fifth and main")[-3:] == ["<num>", "and", "main"]
    assert split_words("turn onto 2nd st, then right at the lights")[2] == "<num>"  # a side later is no ordinal's
    assert split_words("turn left right after the church")[:3] == ["turn", "left", "just"]
    assert split_words("go through the lights turn left")[4] == ","
    assert split_words("you'll see some lights, go straight through them")[-3:] == ["through", "the", "lights"]
    assert fix("go right at the junction, actually no, left at the junction") == "left at the junction"
    assert fix("take the second right? thanks") == "take the second right ? thanks"  # a turn asked for, no tag
    assert fix("the third left, i repeat, the third left") == "the third left ,"
    assert split_words("plenty of time left")[-1] == "remaining"


def test_after_the_nth_place_and_straight_at_two_places():
    from kitti_lang.language.text import split_words

    # convention 2: "after" passes the places first
    assert split_words("after the second set of lights, turn left") == [
        "pass", "two", "sets", "of", "lights", ",", "turn", "left"]
    assert split_words("then after the third junction go right")[:5] == ["then", "pass", "three", "junctions", ","]
    assert split_words("take the first left after the second junction")[4:7] == ["after", "the", "second"]  # a count
    assert split_words("go straight at the lights and at the next junction, then left")[5:7] == ["and", "straight"]
    assert "straight" not in split_words("go through the lights and at the junction, don't turn left")[5:]
    assert split_words("straight on at the next junction and the next lights, then left")[6:9] == ["and", "straight", "at"]
    assert parse("After the second traffic light, turn right.").tokens == ("TNR", "TNR", "R")


def test_a_turn_described_then_referred_to():
    from kitti_lang.language.text import split_words

    assert " ".join(split_words("The second left is closed, so skip it and take the next left.")) == (
        "skip the second left and take the next left .")
    assert " ".join(split_words("There's a right coming up. Ignore it. Then the next right.")) == (
        "ignore the first right . then the next right .")
    assert " ".join(split_words("The first right is a dead end, so take the third.")) == "take the third right ."
    assert split_words("your destination is on the right")[-1] == "right"  # an arrival, no description of a turn
    assert parse("There'll be a road on your right. Take it.").tokens == ("R",)


def test_v8_readings():
    from kitti_lang.language.text import split_words

    assert split_words("2nd left den right") == ["second", "left", "then", "right"]
    assert split_words("left right left") == ["left", ",", "right", ",", "left"]
    assert split_words("go right right away")[1:] == ["right", "right", "away"]  # an adverb, no second turn
    assert " ".join(split_words("skip the first left, skip the second left, take the third")) == (
        "skip the first left and the second left , take the third")
    assert " ".join(split_words("don't take the first right, don't take the second right")) == (
        "don't take the first right and the second right")
    assert split_words("Right, at the lights.")[:2] == ["right", "at"]
    assert split_words("at the lights turn right, and at the next one, left")[-4:] == ["at", "the", "next", "lights"]
    assert split_words("ignore the first left and turn left at the next one")[-1] == "one"  # the next left


@pytest.mark.parametrize("text,gold", [
    # places named first, counted on (convention 3)
    ("At the first lights, go straight. At the second lights, turn left.", "TNL TL"),
    ("First crossroads, straight over. Second crossroads, left.", "NL L"),
    ("Pass two red lights, and at the third, turn right.", "TNR TNR TR"),
    ("go straight at the first crossing, go straight at the second crossing, turn right at the third crossing",
     "NR NR R"),
    ("Drive through the first lights without turning, then left at the second.", "TNL TL"),
    # abbreviations of written directions, numbered lists, brackets
    ("1) L at T-jn. 2) SO x-rds. 3) R at lights. 4) 2nd L.", "L NR TR NL L"),
    ("Straight over x2, then L.", "NL NL L"),
    ("R at the 2nd lights (edit: make that the 3rd), then 1st L.", "TNR TNR TR L"),
    # spoken repairs: restatements, hesitations, corrections
    ("Take the second left, I said the second left.", "NL L"),
    ("Turn right at the crossroads. I'll say that again: right at the crossroads. Then left.", "R L"),
    ("Take the third right, erm, actually no, the second right.", "NR R"),
    ("Take the first left, no, the one after.", "NL L"),
    # landmarks, bends, arrivals: no decision
    ("Keep on this road past the school, past the playing fields, and then it's a left.", "L"),
    ("The road bends to the right, just follow it round and take the first left.", "L"),
    ("Turn left at the junction and stop at the second house on the left.", "L"),
    ("left at the crossroads, then we're the second house on the right.", "L"),
    # other phrasings
    ("The next but one street right.", "NR R"),
    ("Once you've passed two sets of lights, take the next left.", "TNL TNL L"),
    ("At the lights, go straight on rather than turning right.", "TNR"),
    ("Take the right just before the lights.", "R"),
    ("Turn left at the second set of lights and then right after the next lights.", "TNL TL TNR R"),
    ("Go through five sets and turn left at the sixth.", "TNL TNL TNL TNL TNL TL"),
    ("There are four sets of lights; at the last one, turn left.", "TNL TNL TNL TL"),
    ("Don’t take the first left, take the second.", "NL L"),  # a curly apostrophe
    ("turn write at the next junction", "R"),  # dictation
])
def test_session10_readings(text, gold):
    assert " ".join(parse(text).tokens) == gold


@pytest.mark.parametrize("text,gold", [
    # American blocks and slang; map-app steps; road names and numbers
    ("Go two blocks and take a left.", "NL L"),
    ("Hang a right, then go 2 blocks and hang another right.", "R NR R"),
    ("hang a louie at the stoplite", "TL"),
    ("Turn left > 2nd right > left at lights", "L NR R TL"),
    ("Head north on Elm St toward 2nd St\nTurn right onto 3rd St\nTurn left at the 3rd cross street onto Oak Ave", "R NL NL L"),
    ("In 1 km turn right onto A4. At the 2nd lights turn right.", "R TNR TR"),
    # a landmark beside the car, bends, arrivals: positions, no decision
    ("Begin with the lake to your left. Don't take the first right; take the second one.", "NR R"),
    ("Make your way down the street, you'll see a dry cleaner and a nail salon on the left. Turn right at the second "
     "traffic light.", "TNR TR"),
    ("Follow the road round to the left and take the next right.", "R"),
    ("The road will bend to the right and then to the left. After the bends, take the first left.", "L"),
    ("Take your second left and it'll be the third house on the right.", "NL L"),
    ("take the second left, it's right after the gas station", "NL L"),
    # driving lessons, read-backs, numbered turns, crossings of landmarks
    ("Mirrors, signal, and take the next right when it's safe to do so.", "R"),
    ("So it's left, right, left and then right?", "L R L R"),
    ("Your first turn is a right at the lights. Your second turn is a right at the next lights.", "TR TR"),
    ("proceed forward and cross the bridge. After the bridge, take the first right.", "R"),
    # skips counted on; skip lists
    ("Skip the first left. Skip the next left too. Turn at the third left.", "NL NL L"),
    ("Go to the traffic light and continue straight. Continue straight at the next traffic light. Turn right at the "
     "third traffic light.", "TNR TNR TR"),
    ("Don't take the first left, and don't take the second either – take the third.", "NL NL L"),
    ("Don't turn right at the first set of lights, or the second, but at the third.", "TNR TNR TR"),
    ("Right at the crossroads, sorry, I always mix them up, left at the crossroads.", "L"),
    # other Englishes and other languages' habits
    ("after crossing two signals take right, then take the third left", "TNR TNR R NL NL L"),
    ("In the second semaphore turn to the left", "TNL TL"),
    ("go direct in two semaphores and in the third semaphore turn to the left", "TNL TNL TL"),
    ("at crossroad no turn left, go straight, at next crossroad turn left", "NL L"),
    ("Turn on the right twice, then on the left", "R R L"),
    ("Och, dinnae take the first left, it's the next one ye want.", "NL L"),
    # plans written as fields or tables
    ("At intersection 1: proceed straight. At intersection 2: turn left.", "NL L"),
    ("Location: first crossroads. Action: go straight. Location: second crossroads. Action: turn left.", "NL L"),
    ('[{"turn": "left", "at": "2nd intersection"}, {"turn": "right", "at": "next traffic light"}]', "NL L TR"),
    ("step,action,location\n1,left,3rd junction\n2,right,2nd signal", "NL NL L TNR TR"),
    # as the car goes; told afterwards; said politely
    ("straight over this junction and then right", "NR R"),
    ("go through these lights and take the next left", "TNL L"),
    ("we passed two turnings on the right and took the third", "NR NR R"),
    ("would you mind skipping the first two lefts and taking the third", "NL NL L"),
    ("you might want to skip the first left and take the next one", "NL L"),
    ("then straight through the lights and right after the lights", "TNR R"),
    ("Unit four-one, take the third right, over.", "NR NR R"),
])
def test_session11_readings(text, gold):
    assert " ".join(parse(text).tokens) == gold
