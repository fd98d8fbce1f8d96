"""Language stage: instruction corpus, NLE seq2seq model, rule-based reference parser, encode.

Modules (torch is imported only by ``model`` and, through it, ``train``; ``encode`` loads it lazily):

    tokens   the eight Table I tokens and every convention for producing them
    text     normalisation shared by parser and model (numerals, typos, <unk>)
    corpus   seeded instruction generator with a held-out template split
    rules    rule-based reference parser (baseline and no-behaviour check)
    model    two-layer LSTM encoder-decoder with Luong local attention (torch)
    train    training, checkpoint I/O, evaluation
    encode   NaturalLanguageEncoder: instruction -> tokens, or a NoBehaviourError
    people   a small hand-written check set outside the templates
"""

from kitti_lang.language.encode import EncodeResult, NaturalLanguageEncoder, NoBehaviourError
from kitti_lang.language.tokens import MEANING, TOKENS, Step, steps_to_tokens

__all__ = ["MEANING", "TOKENS", "EncodeResult", "NaturalLanguageEncoder", "NoBehaviourError", "Step", "steps_to_tokens"]
