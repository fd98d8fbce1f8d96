"""The training config of the NLE (:class:`NLETrainConfig`), dumped next to every checkpoint."""

from __future__ import annotations

from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field

from kitti_lang.language.corpus import CorpusConfig
from kitti_lang.language.model import NLEModelConfig


class NLETrainConfig(BaseModel):
    """Everything ``kitti-lang train nle`` depends on; dumped next to the checkpoint."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    seed: int = 0
    corpus: CorpusConfig = CorpusConfig()
    model: NLEModelConfig = NLEModelConfig()
    epochs: int = Field(14, ge=1, description="meant as a step budget that ends before max_minutes; it does "
                        "not fit: an epoch took 77-90 s of CPU on the shared machine (2026-12-17), so the guard "
                        "ended the shipped run after 9 and the result still depends on the load")
    batch_size: int = Field(32, ge=1, description="small batches: more updates for the same CPU time (training "
                            "is compute-bound, not bound by per-batch overhead)")
    lr: float = Field(2e-3, gt=0)
    lr_decay_start: int = Field(10, ge=1, description="halve the learning rate every epoch from this one on "
                                "(earlier on a slow machine, see train.decay_start)")
    clip: float = Field(5.0, gt=0)
    fresh_data: bool = Field(True, description="from epoch 2 on, train each epoch on n_train new generated "
                             "instructions (training templates only, none equal to an evaluated text)")
    fresh_long_share: float = Field(0.3, ge=0, le=1, description="share of the fresh instructions drawn with "
                                    "3-5 decisions more often (corpus.LONG_PLAN_STEPS_WEIGHTS)")
    fresh_long_plan_share: float = Field(0.1, ge=0, le=1, description="share of the fresh instructions with "
                                         "10-15 tokens (corpus.LONG_PLAN_TOKENS)")
    fresh_clause_share: float = Field(0.0, ge=0, le=1, description="share of the fresh instructions that are "
                                      "one clause: one decision or two, as one clause of a longer instruction says "
                                      "them (corpus.CLAUSE_PLAN_STEPS_WEIGHTS); the encoder reads instructions "
                                      "clause by clause (language/clauses.py)")
    val_clauses: bool = Field(False, description="validate (and choose the kept weights) with the encoder as it is "
                              "used: clause by clause, with its refusal checks (NaturalLanguageEncoder); False: "
                              "the bare model reading each validation instruction whole")
    label_smoothing: float = Field(0.0, ge=0, lt=1)
    word_dropout: float = Field(0.1, ge=0, lt=1, description="chance a non-keyword source word becomes <unk>")
    min_word_count: int = Field(2, ge=1)
    canonical_nouns: bool = Field(True, description="merge junction / signal noun phrases before the model")
    threads: int = Field(1, ge=1, description="torch CPU threads; 1 is fastest on a shared machine")
    max_minutes: float = Field(14.0, gt=0, description="no new epoch is started when, at the pace of the last "
                               "one, it would end after this much CPU time of the training process (minutes): "
                               "the wall time of the same run on an idle machine, whatever the load")
    max_wall_minutes: float | None = Field(None, gt=0, description="and none that would end after this wall time "
                                           "(minutes since the start): a bound on a heavily shared machine; off by "
                                           "default, since it makes the result depend on the load")
    max_steps: int | None = Field(None, ge=1, description="stop after this many updates (smoke tests)")


def check_config_file(path: str | Path) -> NLETrainConfig:
    """Read a training config (YAML or JSON) -> NLETrainConfig; errors name the file."""
    from kitti_lang.config import read_yaml, validate

    p = Path(path)
    raw = read_yaml(p)
    if isinstance(raw, dict) and "config" in raw and "provenance" in raw:
        raw = raw["config"]  # a config.json written next to a checkpoint
    return validate(NLETrainConfig, raw or {}, p)
