# Session 7: the clauses config with 24 epochs (decay from 18), within the same 14 min CPU guard.
# NLE trained on clause-level data (kitti-lang train nle --config configs/nle/clauses.yaml).
# The encoder reads instructions clause by clause (kitti_lang/language/clauses.py); from epoch 2 on,
# 60 % of each epoch's fresh instructions are single clauses (one decision, sometimes two), drawn by the
# corpus generator with its training templates and constructions only. The corpus (seed 0) and so every
# evaluated split are those of the default config. Kept weights are chosen on the validation split only,
# read the way the encoder is used (val_clauses).
seed: 0
epochs: 24
lr_decay_start: 18
fresh_clause_share: 0.6
fresh_long_share: 0.2
fresh_long_plan_share: 0.02
val_clauses: true
threads: 1
max_minutes: 14.0
max_wall_minutes: 40.0
