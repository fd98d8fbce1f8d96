"""``reports/nle.md`` from the metrics of ``kitti-lang nle-eval`` and the checkpoint's ``config.json``
(and, when given, the JSON of ``benchmarks/bench_nle.py``).

Everything between ``<!-- notes:start -->`` and ``<!-- notes:end -->`` in an existing report is kept when
the report is regenerated (the hand-written analysis, which names no measured number); the rest is made
from the results.
"""

from __future__ import annotations

import re
from pathlib import Path

NOTES_RE = re.compile(r"<!-- notes:start -->.*?<!-- notes:end -->", re.S)

def _validation_entries(version: str, writer: str) -> dict[str, tuple[str, None]]:
    """The :data:`SPLITS` rows of hand-written validation set ``version`` (with its no-behaviour list)."""
    return {f"handwritten_{version}": (
                f"**validation**: hand-written {version} ({writer}; independent of the generator and of the other "
                f"hand-written sets, `language/handwritten_{version}.py`; settings were chosen on this)", None),
            f"handwritten_{version}_no_behaviour": (
                f"**validation**: hand-written {version}, no behaviour (must be refused)", None)}


#: split -> (what it is, target exact match or None)
SPLITS: dict[str, tuple[str, float | None]] = {
    "val": ("**validation**: generated, like test (settings were chosen on this)", None),
    "val_long_plans": ("**validation**: generated like training, 10-15 tokens (settings were chosen on this)", None),
    "handwritten_val": ("**validation**: hand-written v3-val (written independently of the generator, "
                        "`language/handwritten_val.py`; settings were chosen on this)", None),
    "handwritten_val_no_behaviour": ("**validation**: hand-written v3-val, no behaviour (must be refused)", None),
    "handwritten_v4": ("**validation**: hand-written v4 (a second writer, independent of the generator and of "
                       "v3-val, `language/handwritten_v4.py`; settings were chosen on this)", None),
    "handwritten_v4_no_behaviour": ("**validation**: hand-written v4, no behaviour (must be refused)", None),
    "handwritten_v5": ("**validation**: hand-written v5 (a third writer, independent of the generator and of "
                       "v3-val and v4, `language/handwritten_v5.py`; settings were chosen on this)", None),
    "handwritten_v5_no_behaviour": ("**validation**: hand-written v5, no behaviour (must be refused)", None),
    "handwritten_v6": ("**validation**: hand-written v6 (a fourth writer, sentence structures; independent of the "
                       "generator and of v3-val, v4 and v5, `language/handwritten_v6.py`; settings were chosen on this)",
                       None),
    "handwritten_v6_no_behaviour": ("**validation**: hand-written v6, no behaviour (must be refused)", None),
    "handwritten_v7": ("**validation**: hand-written v7 (a fifth writer, passengers of a self-driving car; independent "
                       "of the generator and of v3-val to v6, `language/handwritten_v7.py`; settings were chosen on this)",
                       None),
    "handwritten_v7_no_behaviour": ("**validation**: hand-written v7, no behaviour (must be refused)", None),
    "handwritten_v8": ("**validation**: hand-written v8 (a sixth writer, 82 imagined people of many regions; independent "
                       "of the generator and of v3-val to v7, `language/handwritten_v8.py`; settings were chosen on this)",
                       None),
    "handwritten_v8_no_behaviour": ("**validation**: hand-written v8, no behaviour (must be refused)", None),
    "handwritten_v9": ("**validation**: hand-written v9 (a seventh writer, text messages; independent of the generator "
                       "and of v3-val to v8, `language/handwritten_v9.py`; settings were chosen on this)", None),
    "handwritten_v9_no_behaviour": ("**validation**: hand-written v9, no behaviour (must be refused)", None),
    **{name: entry for version, writer in {
        "v10": "an eighth writer, locals giving directions on the phone or at the roadside",
        "v11": "a ninth writer, written directions: e-mails, route sheets, forum posts",
        "v12": "a tenth writer, learners, older people and children, dictation to a phone",
        "v13": "a twelfth writer, people talking to a self-driving taxi or a voice assistant, in many Englishes",
        "v14": "an eleventh writer, experimenters writing the paper's kind of instruction",
        "v15": "a thirteenth writer, German speakers in Karlsruhe giving directions in English",
        "v16": "a fourteenth writer, crowd workers describing a route seen on a map",
        "v17": "a fifteenth writer, driving instructors and examiners, and learners repeating the route back",
        "v18": "a sixteenth writer, American drivers: blocks, stoplights, hang a left",
        "v19": "a seventeenth writer, annotators of vision-and-language navigation datasets: paragraphs full of landmarks",
        "v20": "an eighteenth writer, turn-by-turn directions of map apps and satnavs",
        "v21": "a nineteenth writer, South Asian, Nigerian, Singaporean and Filipino Englishes",
        "v22": "a twentieth writer, engineers writing for a robot car: steps, key-value lines, JSON and CSV",
        "v23": "a twenty-first writer, back-seat passengers in real time: this one, these lights, here",
        "v24": "a twenty-second writer, speakers of other languages writing English: semaphore, direct, turn to the left",
        "v25": "a twenty-third writer, the route told in the past tense or as a habit",
        "v26": "a twenty-fourth writer, dispatchers and drivers on the radio",
        "v27": "a twenty-fifth writer, polite, indirect and hedged requests",
        "v28": "a twenty-sixth writer, Scottish, Irish, Welsh, Australian, New Zealand, South African and Caribbean drivers",
    }.items() for name, entry in _validation_entries(version, writer).items()},
    "test": ("generated, templates and constructions seen in training", 0.997),
    "heldout_templates": ("generated, one step template per instruction never used in training", None),
    "heldout_constructions": ("generated, one construction per instruction never used in training "
                              "(repeat at signals, 'left number three', lists of passed junctions)", 0.97),
    "long_plans": ("generated, 10-15 tokens per instruction", 0.97),
    "no_behaviour": ("generated, names no behaviour (must be refused)", None),
    "paper_examples": ("the paper's examples (Section III.A, Table II)", 1.0),
    "handwritten": ("hand-written v1 (written with the generator, `language/people.py`)", None),
    "handwritten_no_behaviour": ("hand-written v1, no behaviour (must be refused)", None),
    "handwritten_v2": ("hand-written v2 (written independently of the generator, `language/handwritten.py`)", 0.98),
    "handwritten_v2_no_behaviour": ("hand-written v2, no behaviour (must be refused)", None),
}


def _pct(x: float | None) -> str:
    return "–" if x is None else f"{100 * x:.2f} %"


def _how_made(metrics: dict, meta: dict) -> list[str]:
    prov = meta.get("provenance", {})
    cfg = meta.get("config", {})
    model = cfg.get("model", {})
    L = ["## How these numbers were made", ""]
    L.append(f"- Checkpoint `{metrics['checkpoint']}`: made by `{prov.get('command')}` at commit "
             f"`{prov.get('git_commit')}` ({prov.get('created')}, {prov.get('platform')}); python "
             f"{prov.get('python')}, torch {prov.get('torch')}.")
    L.append(f"- Training: {meta.get('train_seconds')} s wall, {meta.get('train_cpu_seconds')} s CPU, "
             f"{meta.get('threads')} thread, on a machine shared with other jobs; {len([h for h in meta.get('history', []) if isinstance(h.get('epoch'), int)])} "
             f"of {cfg.get('epochs')} epochs (stopped by: {meta.get('stopped')}), learning-rate decay from epoch "
             f"{meta.get('lr_decay_from_epoch')}; kept weights: {meta.get('chosen_weights')} (validation exact match "
             f"{_pct(meta.get('val_exact_match'))}).")
    L.append(f"- Model: embedding {model.get('embedding_dim')}, hidden {model.get('hidden_size')}, "
             f"{model.get('num_layers')} layers, {'bidirectional' if model.get('bidirectional_encoder') else 'unidirectional'} "
             f"encoder, attention {model.get('attention')} (D = {model.get('window')}), input feeding "
             f"{'on' if model.get('input_feeding') else 'off'}; {meta.get('parameters'):,} parameters, vocabulary "
             f"{meta.get('vocab_size')} words.")
    how = "clause by clause (`language/clauses.py`)" if metrics.get("clauses") else "whole instructions"
    L.append(f"- Evaluation: `kitti-lang nle-eval` at commit `{metrics.get('git_commit')}`, greedy (beam "
             f"{metrics['beam']}), {how}, corpus regenerated from the checkpoint's config (seed {metrics['corpus_seed']}).")
    L.append("")
    return L


def _accuracy_table(metrics: dict) -> list[str]:
    L = ["## Accuracy", "",
         "Measured on **generated** instructions (the corpus generator's test, held-out and long-plan splits) and on "
         "**hand-written** instructions (two sets, never read by training). Exact match = the whole encoding is right; "
         "token accuracy = matching positions / max(len(gold), len(predicted)); a refused instruction counts as an "
         "empty prediction, so on the no-behaviour rows exact match is the share correctly refused. Disagreement = "
         "the share of instructions where the model's encoding differs from the rule parser's (the flag "
         "`disagrees_with_rules` of `kitti-lang encode --json`, recorded by the replay).", "",
         "`whole` = the same model reading each instruction as one source (the encoder before the clause split, "
         "`NaturalLanguageEncoder(clauses=False)`).", "",
         f"`encoder` = the encoder as shipped (`kitti-lang encode`, the replay): the model, and the rule parser's "
         f"encoding where the two differ and either the model's probability of its whole encoding is below "
         f"{metrics.get('fallback_below', 0):g} (`encode.RULES_FALLBACK_BELOW`, chosen on the validation splits) "
         + ("or the model, reading the instruction whole, agrees with the rule parser (two readings of three; "
            "`vote_whole`) " if metrics.get("vote_whole") else "")
         + "or the instruction holds an ordinal or count the model's vocabulary lacks (\"the sixth left\"); it "
         "refuses where the rule parser reads no junction decision, only a side named in passing; `by rules` = the "
         "share answered by the rule parser. `model alone` = the same model with none of these "
         "(`fallback_below=0, vote_whole=False`); `whole` has none either. The targets apply to the encoder.", "",
         "| split | what | n | encoder EM | encoder token acc | model alone EM | whole EM | rules EM | disagreement "
         "| by rules | target |",
         "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for name, m in metrics["splits"].items():
        what, target = SPLITS.get(name, ("", None))
        em = m["model"]["exact_match"]
        tgt = "–" if target is None else f"≥ {_pct(target)}: {'met' if em >= target - 1e-12 else '**not met**'}"
        L.append(f"| {name} | {what} | {m['model']['n']} | **{_pct(em)}** | {_pct(m['model']['token_accuracy'])} | "
                 f"{_pct(m.get('model_alone', {}).get('exact_match'))} | "
                 f"{_pct(m.get('model_whole', {}).get('exact_match'))} | {_pct(m['rules']['exact_match'])} | "
                 f"{_pct(m.get('disagreement'))} | {_pct(m.get('answered_by_rules'))} | {tgt} |")
    L.append("")
    by = metrics.get("heldout_by_construction")
    if by:
        L += ["Held-out constructions, by the construction each instruction was generated with (one per instruction; "
              "the rest of the instruction is made of training templates):", "",
              "| construction | n | encoder EM |", "|---|---:|---:|"]
        L += [f"| {c} | {v['n']} | {_pct(v['exact_match'])} |" for c, v in by.items()]
        L.append("")
    return L + _fallback(metrics)


def _fallback(metrics: dict) -> list[str]:
    rows = metrics.get("fallback_sweep")
    if not rows:
        return []
    names = list(rows[0]["correct"])
    shipped, chosen = metrics.get("fallback_below"), metrics.get("fallback_chosen")
    L = ["### The rule fallback's threshold, on the validation splits", "",
         "Exact matches of the encoder on the validation splits " + ", ".join(f"`{n}`" for n in names) + " (the "
         "hand-written one with its no-behaviour list) at each threshold (0 = the model alone). The threshold is the "
         "one with the highest mean exact match over these splits, the smallest of a tie (`evaluate.choose_fallback`): "
         f"**{chosen:g}**; the encoder ships with {shipped:g}"
         + ("." if chosen == shipped else " (**differs**: set `encode.RULES_FALLBACK_BELOW` to the chosen one).")
         + " No test, held-out or hand-written test split is read for it.", "",
         "| threshold | " + " | ".join(names) + " | mean |", "|---:|" + "---:|" * (len(names) + 1)]
    for r in rows:
        cells = [f"{r['correct'][n]} / {r['n'][n]} ({_pct(r['correct'][n] / max(r['n'][n], 1))})" for n in names]
        mark = "**" if r["fallback_below"] == chosen else ""
        L.append(f"| {mark}{r['fallback_below']:g}{mark} | " + " | ".join(cells) + f" | {mark}{_pct(r['score'])}{mark} |")
    L.append("")
    return L


def _errors(metrics: dict) -> list[str]:
    L = ["## Encoder errors", "",
         "Every error of the encoder on the hand-written sets and the paper's examples, and the first ones of the "
         "generated splits (instruction, gold, the encoder's answer and whose reading it is, the rule parser's).", ""]
    for name, m in metrics["splits"].items():
        errs = m.get("errors", [])
        if not errs:
            continue
        shown = errs if name.startswith(("handwritten", "paper")) else errs[:8]
        L.append(f"### {name} ({len(errs)}{'+' if len(errs) >= 40 else ''} errors)")
        L.append("")
        L.append("| instruction | gold | encoder | from | rules |")
        L.append("|---|---|---|---|---|")
        for e in shown:
            model = " ".join(e["model"]) if isinstance(e["model"], list) else f"refused: {e['model']}"
            L.append(f"| {e['instruction'].replace('|', '/')} | {e['gold']} | {model} | {e.get('from') or '–'} | "
                     f"{e['rules']} |")
        L.append("")
    return L


def _history(meta: dict) -> list[str]:
    L = ["## Training history", "", "| epoch | train loss | val EM | elapsed |", "|---|---:|---:|---:|"]
    for h in meta.get("history", []):
        loss = f"{h['train_loss']:.4f}" if "train_loss" in h else "–"
        el = f"{h['elapsed_s']:.0f} s" if "elapsed_s" in h else "–"
        L.append(f"| {h['epoch']} | {loss} | {_pct(h.get('val_exact_match'))} | {el} |")
    L.append("")
    return L


def _bench(bench: dict | None) -> list[str]:
    if not bench:
        return ["## Inference", "", "_(no benchmark given: `kitti-lang nle-eval --report ... --bench FILE` with the "
                "JSON of `python benchmarks/bench_nle.py --json FILE`)_", ""]
    L = ["## Inference (benchmarks/bench_nle.py)", "", f"`{bench['command']}`: {bench['n']} test instructions (mean "
         f"{bench['mean_words']:.1f} words), {bench['threads']} thread, load average before {bench['load_before']}, "
         f"after {bench['load_after']}; median of {bench['repeat']} passes [fastest].", "",
         "| decoder | batch | wall ms/instr | CPU ms/instr |", "|---|---:|---:|---:|"]
    for r in bench["rows"]:
        L.append(f"| {r['decoder']} | {r['batch']} | {r['wall_ms']:.3f} [{r['wall_ms_min']:.3f}] | "
                 f"{r['cpu_ms']:.3f} [{r['cpu_ms_min']:.3f}] |")
    L.append("")
    if "compiled" in bench:  # benchmarks since the numba decoder (language/compiled.py)
        how = f"compiled with numba {bench['numba']}" if bench["compiled"] else "numpy (numba did not import)"
        L += [f"Greedy decoding one at a time (\"model greedy\", \"greedy, whole\"): {how}; \"greedy (numpy)\" is the "
              "numpy decoder it compiles.", ""]
    if bench.get("first_call_s"):
        L += ["First `encode_many` after loading the encoder, in a fresh process each (s): "
              + ", ".join(f"{k} {v:.2f}" for k, v in bench["first_call_s"].items()) + ".", ""]
    return L


def write_report(metrics: dict, meta: dict, path: str | Path, bench: dict | None = None) -> Path:
    path = Path(path)
    old = path.read_text() if path.is_file() else ""
    m = NOTES_RE.search(old)
    notes = m.group(0) if m else "<!-- notes:start -->\n_(analysis to be written)_\n<!-- notes:end -->"
    L = ["# Natural Language Encoder: measured results", "",
         "Generated by `kitti-lang nle-eval --record --report reports/nle.md --bench outputs/bench_nle.json` "
         "(after `python benchmarks/bench_nle.py --n 300 --repeat 3 --json outputs/bench_nle.json`) from the shipped "
         "checkpoint and its `config.json`; the notes section at the end is hand-written.", "",
         "> **What this page measures.** How well the Natural Language Encoder turns instructions into tokens "
         "(exact match, token accuracy), how often it and the rule parser disagree, and its inference time; no "
         "driving is involved.",
         ">",
         "> - **Data:** instructions from the corpus generator (regenerated from the checkpoint's config) and "
         "hand-written sets that no training reads; no KITTI data.",
         "> - **Protocol:** the checkpoint and its settings were chosen on the `val` splits only; the test, held-out "
         "and hand-written splits are reported as they come out.",
         f"> - **Commit:** `{metrics.get('git_commit') or 'unknown'}` (the evaluation).", ""]
    L += _how_made(metrics, meta) + _accuracy_table(metrics) + _bench(bench) + _errors(metrics) + _history(meta)
    L += ["## Notes", "", notes, ""]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(L))
    return path
