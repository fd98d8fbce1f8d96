# Session 7: the clauses config with fewer single clauses (45 %) and more 3-5 decision plans (35 %), for the
# joined straight-through clauses that the encoder reads as one; chosen against the shipped checkpoint on val only.
# NLE trained on clause-level data (kitti-lang train nle --config configs/nle/clauses.yaml).
# The encoder reads instructions clause by clause (kitti_lang/language/clauses.py); from epoch 2 on,
# 60 % of each epoch's fresh instructions are single clauses (one decision, sometimes two), drawn by the
# corpus generator with its training templates and constructions only. The corpus (seed 0) and so every
# evaluated split are those of the default config. Kept weights are chosen on the validation split only,
# read the way the encoder is used (val_clauses).
seed: 0
epochs: 20
lr_decay_start: 15
fresh_clause_share: 0.45
fresh_long_share: 0.35
fresh_long_plan_share: 0.02
val_clauses: true
threads: 1
max_minutes: 14.0
max_wall_minutes: 40.0
