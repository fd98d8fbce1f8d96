"""Language stage: instruction corpus, NLE seq2seq model, rule-based reference parser, encode.

Modules (torch is imported by ``model`` and the modules that use it: ``checkpoint``, ``decode``,
``settings``, ``train``; ``encode`` and ``evaluate`` load it lazily):

    tokens         the eight Table I tokens and every convention for producing them
    text           normalisation shared by parser and model (numerals, typos, <unk>, the readings of phrasings)
    repairs        spoken repairs of the word list: corrections, confirmations, restatements, question tags
    corpus_text    the generator's own frozen copy of ``text`` (so the corpus never moves with the readings)
    constructions  repetitions, ordinals as numbers, passed-turn lists, "without turning" (some held out)
    corpus         seeded instruction generator: templates + constructions, held-out and long-plan splits
    rules          rule-based reference parser (baseline, no-behaviour check, disagreement signal)
    clauses        an instruction cut into clauses, which the model reads one by one
    model          two-layer LSTM encoder-decoder with Luong local attention (torch), numpy greedy decoder
    compiled       the greedy decoder compiled with numba (the only module importing numba; numpy without it)
    settings       NLETrainConfig
    checkpoint     the source vocabulary, checkpoint I/O
    decode         batched torch decoding
    train          training
    evaluate       metrics per split, model and rules, disagreement
    report         reports/nle.md from the metrics
    encode         NaturalLanguageEncoder: instruction -> tokens, or a refusal (no behaviour / too long); the rule
                   fallback and the second reading
    people         a small hand-written check set, written with the generator
    handwritten    hand-written test set v2 (170+ instructions), written independently of the generator
    handwritten_val, handwritten_v4 .. handwritten_v14
                   hand-written validation sets v3-val and v4-v14 (settings are chosen on them)
"""

from kitti_lang.language.encode import EncodeResult, InstructionTooLongError, NaturalLanguageEncoder, NoBehaviourError
from kitti_lang.language.tokens import MEANING, TOKENS, Step, steps_to_tokens

__all__ = ["MEANING", "TOKENS", "EncodeResult", "InstructionTooLongError", "NaturalLanguageEncoder", "NoBehaviourError",
           "Step", "steps_to_tokens"]
