"""The paper's numbers that our reports print beside ours ("Talk to the Vehicle", IROS 2019), in one place."""

PAPER_TABLE_VI = {0: 100.0, 10: 95.8, 20: 93.3, 30: 88.3, 40: 85.0, 50: 79.1, 60: 79.1}  # CNN-D, % correct per |yaw|
PAPER_TABLES_IV_V = {  # successes out of 40 / 20 / 10 routes with 1 / 2 / 3 turns
    "town1": {"ed-nosem": (30, 7, 0), "ed": (37, 18, 7), "cnn-d": (40, 20, 8)},
    "town2": {"ed-nosem": (27, 5, 0), "ed": (35, 17, 8), "cnn-d": (40, 19, 8)},
}
PAPER_NAMES = {"ed-nosem": "Baseline 1", "ed": "Baseline 2", "cnn-d": "Ours (CNN-D)"}  # the paper's model names
