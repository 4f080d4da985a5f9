"""Pure rules: schedule, early stopping, best epoch, tries, vocab, prompt prep."""

from __future__ import annotations

import itertools

import pytest

from mmframework.planner.backend import OneOf, TagSequence, TrainExample
from mmframework.planner.constraints import TokenTrie, TrieConstraint
from mmframework.planner.output_vocab import OutputVocab
from mmframework.planner.schedule import EtaEstimator, best_epoch_index, linear_warmup_decay, should_stop_early
from mmframework.planner.text_prep import (
    constant_lines,
    context_dependent_batches,
    encoder_text,
    token_accuracy,
)


def test_warmup_then_linear_decay_to_zero() -> None:
    values = [linear_warmup_decay(s, 4, 14) for s in range(15)]
    assert values[:4] == pytest.approx([0.2, 0.4, 0.6, 0.8])
    assert values[4] == pytest.approx(1.0)
    assert values[9] == pytest.approx(0.5)
    assert values[14] == 0.0
    assert all(a >= b for a, b in itertools.pairwise(values[4:]))


def test_early_stopping_needs_patience_flat_epochs() -> None:
    history = [3.0, 1.0, 0.5, 0.48, 0.47, 0.465]
    stops = [should_stop_early(history[: i + 1], 3, 0.05) for i in range(len(history))]
    # relative changes: 67%, 50%, 4%, 2.1%, 1.1% -> third flat change comes at epoch 6
    assert stops == [False, False, False, False, False, True]
    assert not should_stop_early([1.0, 0.99, 0.98, 0.97], 0, 0.05)
    assert not should_stop_early([1.0, 0.99, 0.5, 0.49, 0.48], 3, 0.05)


def test_early_stopping_threshold_is_relative_to_the_loss() -> None:
    # Thesis Table 1, epochs 4-10: every change is below 0.05 in absolute terms, yet the
    # thesis says the loss never went flat; relative to the loss only the last one is.
    thesis = [0.1106, 0.0815, 0.0678, 0.0575, 0.0500, 0.0442, 0.0423]
    assert not any(should_stop_early(thesis[: i + 1], 3, 0.05) for i in range(len(thesis)))
    tiny = [0.040, 0.0399, 0.0398, 0.0397]
    assert should_stop_early(tiny, 3, 0.05)
    assert not should_stop_early([0.040, 0.030, 0.0299, 0.0298], 3, 0.05)


def test_best_epoch_is_highest_sequence_accuracy_then_lowest_loss() -> None:
    assert best_epoch_index([0.3, 0.9, 0.8, 0.9], [1.0, 0.5, 0.1, 0.2]) == 3
    assert best_epoch_index([0.5, 0.5], [0.2, 0.2]) == 0
    with pytest.raises(ValueError):
        best_epoch_index([], [])


def test_trie_with_multi_token_separator() -> None:
    trie = TokenTrie()
    trie.add([5, 6], "a b")
    trie.add([5], "a")
    trie.add([7], "c")
    con = TrieConstraint(trie, eos_id=0, separator_ids=[1, 2], repeat=True)
    state = con.start()
    assert sorted(con.allowed(state)) == [5, 7]
    con.advance(state, 5)
    assert sorted(con.allowed(state)) == [0, 1, 6]
    for token in (6, 1):
        con.advance(state, token)
    assert con.allowed(state) == [2]
    con.advance(state, 2)
    con.advance(state, 7)
    con.advance(state, 0)
    assert state.done and con.text(state) == "a b, c"
    with pytest.raises(ValueError):
        con.advance(con.start(), 6)


def test_vocab_roundtrip_and_constraints() -> None:
    vocab = OutputVocab.build(["find yellow buoy", "pass through", "1.0", "0.0"])
    ids = vocab.encode("find yellow buoy, pass through")
    assert ids[-1] == vocab.eos_id and vocab.sep_id in ids
    assert vocab.decode(ids) == "find yellow buoy, pass through"
    one_of = vocab.constraint(OneOf(["1.0", "0.5", "0.0"]))  # "0.5" unknown: left out
    state = one_of.start()
    assert len(one_of.allowed(state)) == 2
    assert vocab.constraint(TagSequence(["pass through"])).repeat
    with pytest.raises(ValueError):
        vocab.constraint(OneOf(["nothing known"]))


def test_encoder_text_drops_operations_and_puts_context_first() -> None:
    prompt = "Available operations: a, b\nCommand: go\nCurrent knowledge: x.\nInstruction: do"
    assert encoder_text(prompt, {"Instruction: do"}) == "Current knowledge: x.\nCommand: go"
    prompts = [f"Instruction: do\nCommand: c{i}" for i in range(20)]
    assert constant_lines(prompts) == frozenset({"Instruction: do"})


def test_context_dependent_batches_and_token_accuracy() -> None:
    ex = [
        TrainExample("Current knowledge: 0\nCommand: cross", "x, x, p", "g0", "classic"),
        TrainExample("Current knowledge: 2\nCommand: cross", "p", "g2", "classic"),
        TrainExample("Command: surface", "surface", "s", "classic"),
    ]
    assert context_dependent_batches(ex) == {"g0", "g2"}
    assert token_accuracy("a b, c", "a b, c") == 1.0
    assert token_accuracy("a", "a b") == 0.5


def test_droppable_lines_keep_prompt_types_recognisable() -> None:
    from mmframework.planner.text_prep import droppable_lines

    plan = [TrainExample(f"Command: c{i}\nInstruction: do", "x", "b", "classic") for i in range(30)]
    reflect = [
        TrainExample(f"Command: c{i}\nInstruction: do\nPlan step: p{i}\nAnswer with:", "1.0", "b", "reflection")
        for i in range(30)
    ]
    repeat = [TrainExample(f"Command: c{i}\nRepeat mission: yes", "x", "b", "repeat") for i in range(30)]
    dropped = droppable_lines(plan + reflect + repeat)
    assert "Answer with:" in dropped and "Instruction: do" in dropped
    assert "Repeat mission: yes" not in dropped  # the only marker of its type


def test_command_span_covers_the_words_after_command() -> None:
    from mmframework.planner.text_prep import command_span

    text = "Current knowledge: nothing\n  Command: cross the gate  \nPlan: pass through"
    span = command_span(text)
    assert span is not None and text[span[0] : span[1]].strip() == "cross the gate"
    assert command_span("Current knowledge: nothing") is None


def test_eta_prices_the_full_steps_ahead_before_any_has_run() -> None:
    eta = EtaEstimator(cheap_steps=10, full_steps=10, full_to_cheap=5.0)
    assert eta.remaining() == 0.0
    for seconds in (9.0, 9.0, 1.0, 1.0, 1.0):  # the first WARMUP_STEPS of a kind do not set its rate
        eta.record(seconds, cheap=True)
    assert eta.remaining() == pytest.approx(5 * 1.0 + 10 * 5.0)  # 5 cheap left, 10 full at the prior
    for _ in range(5):
        eta.record(1.0, cheap=True)
    for seconds in (30.0, 30.0, 3.0):  # the switch's slow first full steps, then one measured
        eta.record(seconds, cheap=False)
    assert eta.remaining() == pytest.approx(7 * (20 * 5.0 + 3.0) / 21)  # the prior weighs PRIOR_STEPS (20) steps
    slow = EtaEstimator(cheap_steps=3, full_steps=203, full_to_cheap=5.0)
    for _ in range(3):
        slow.record(1.0, cheap=True)
    for _ in range(202):
        slow.record(3.0, cheap=False)
    assert slow.remaining() == pytest.approx((20 * 5.0 + 200 * 3.0) / 220)  # nearly its own 3 s by now
    full_only = EtaEstimator(cheap_steps=0, full_steps=4)
    for _ in range(3):
        full_only.record(2.0, cheap=False)
    assert full_only.remaining() == pytest.approx(1 * 2.0)  # measured alone: no prior to move from


def test_eta_prices_the_epoch_ends_apart_from_the_steps() -> None:
    eta = EtaEstimator(cheap_steps=20, full_steps=20, full_to_cheap=4.0, steps_per_epoch=10, validation_share=0.5)
    for _ in range(3):
        eta.record(1.0, cheap=True)
    # 17 cheap steps and 2 cheap epoch ends (half an epoch of steps each), 20 full steps and 2 full ends, at 4x
    assert eta.remaining() == pytest.approx(17 * 1.0 + 2 * 5.0 + 20 * 4.0 + 2 * 20.0)
    for _ in range(7):
        eta.record(1.0, cheap=True)
    eta.record_epoch_end(2.0, cheap=True)  # measured: the share gives way, for the cheap ends only
    assert eta.remaining() == pytest.approx(10 * 1.0 + 1 * 2.0 + 20 * 4.0 + 2 * 20.0)


def test_a_tag_repeats_no_more_than_max_repeat_times_in_a_row() -> None:
    trie = TokenTrie()
    trie.add([5, 6], "a b")  # "a" is a prefix of "a b"
    trie.add([5], "a")
    trie.add([7], "c")
    con = TrieConstraint(trie, eos_id=0, separator_ids=[1], repeat=True, max_repeat=2)
    state = con.start()
    for token in (5, 1, 5):
        con.advance(state, token)
    assert sorted(con.allowed(state)) == [0, 1, 6]  # "a, a" may end or go on
    con.advance(state, 1)
    assert sorted(con.allowed(state)) == [5, 7]  # 5 still leads to "a b"
    con.advance(state, 5)
    assert con.allowed(state) == [6]  # a third "a" cannot end here: only "a b" goes on
    con.advance(state, 6)
    con.advance(state, 1)
    assert sorted(con.allowed(state)) == [5, 7]
    con.advance(state, 5)
    assert sorted(con.allowed(state)) == [0, 1, 6]  # after "a b", "a" is allowed again
    only = TokenTrie()
    only.add([7], "c")
    single = TrieConstraint(only, eos_id=0, separator_ids=[1], repeat=True, max_repeat=1)
    state = single.start()
    single.advance(state, 7)
    assert single.allowed(state) == [0]  # no separator when nothing may follow
    unlimited = TrieConstraint(only, eos_id=0, separator_ids=[1], repeat=True)
    state = unlimited.start()
    unlimited.advance(state, 7)
    assert sorted(unlimited.allowed(state)) == [0, 1]


def test_plan_constraint_allows_the_longest_run_of_the_spec_plans() -> None:
    from mmframework.catalogue import longest_tag_run
    from mmframework.plugins import make_host

    host = make_host()
    rami = host.load_vehicle("rami_poc")
    assert longest_tag_run(rami) == 2  # find yellow buoy, find yellow buoy, pass through
    constraint = host.vehicle_for(rami).constraint()
    assert isinstance(constraint, TagSequence) and constraint.max_repeat == 2
    vocab = OutputVocab.build(list(constraint.tags))
    trie = vocab.constraint(constraint)
    state = trie.start()
    for word in ["find", "yellow", "buoy,", "find", "yellow", "buoy,", "find"]:
        trie.advance(state, vocab.encode(word.rstrip(","))[0])
        if word.endswith(","):
            trie.advance(state, vocab.sep_id)
    yellow = vocab.encode("yellow")[0]
    assert yellow not in trie.allowed(state)  # a third "find yellow buoy" is not allowed
