"""A flat explicit MDP as the files other model checkers load without building anything:
Storm's DRN text, PRISM's explicit files (.tra, .sta, .lab, .trew) and the UMB archive.

The writers know nothing of missions: they take an `ExplicitFile` (a `FlatMDP`, a boolean
label per state, a reward per choice and structure, an integer valuation per state and
variable) and give the files' contents. Text is made with numpy's string functions over
blocks of states, so a model of millions of states costs no Python loop per state or
transition; the blocks are yielded in turn (`OutputSet.add` writes them one by one).

>>> import numpy as np, scipy.sparse as sp
>>> from uvcheck.engine.explicit import FlatMDP
>>> flat = FlatMDP(sp.csr_matrix(np.array([[0, 0.5, 0.5], [0, 1, 0], [0, 0, 1.0]])),
...                np.array([0, 1, 2, 3]), action_names=("go", "end"),
...                choice_actions=np.array([0, 1, 1]))
>>> model = ExplicitFile(flat, {"goal": np.array([False, True, False])},
...                      {"r": np.array([2.5, 0, 0])}, {"x": np.array([0, 1, 2])})
>>> print(b"".join(drn_text(model)).decode().split("@model\\n")[1].splitlines()[:5])
['state 0 init', '//[x=0]', '\\taction go [2.5]', '\\t\\t1 : 0.5', '\\t\\t2 : 0.5']
"""
from __future__ import annotations

import io
import json
import re
import tarfile
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from .explicit import FlatMDP

__all__ = ["ExplicitFile", "drn_text", "label_name", "prism_lab", "prism_sta", "prism_tra",
           "prism_trew", "umb_bytes"]

BLOCK_STATES = 1 << 14  # states formatted at once: a few MB of text per block


@dataclass(frozen=True, eq=False)
class ExplicitFile:
    """What the formats carry: `flat`'s transitions, choices and action names (one per
    action id, `flat.choice_actions`), `labels` (a bool per state; names that are
    identifiers, `label_name`), `rewards` (per choice, earned by taking it) and `valuations`
    (an integer per state per variable, in order). `comments`: lines for the head of the
    text formats that say what the integers mean."""

    flat: FlatMDP
    labels: dict[str, np.ndarray]
    rewards: dict[str, np.ndarray]
    valuations: dict[str, np.ndarray]
    comments: tuple[str, ...] = ()

    @property
    def n_states(self) -> int:
        return self.flat.n_states

    @property
    def n_choices(self) -> int:
        return int(self.flat.transitions.shape[0])

    def action_labels(self) -> list[str]:
        """The action names as one word each (DRN and PRISM split a line on spaces)."""
        return [re.sub(r"\s+", "_", name.strip()) for name in self.flat.action_names]


def label_name(text: str) -> str:
    """`text` as a label or reward name both PRISM and Storm accept: an identifier.

    >>> label_name("p all-treated"), label_name('Pmax=? [ F<=50 s at shelf1 ]')
    ('p_all_treated', 'Pmax_F_50_s_at_shelf1')
    """
    name = re.sub(r"\W+", "_", text).strip("_") or "_"
    return name if re.match(r"[A-Za-z_]", name) else f"_{name}"


def _blocks(model: ExplicitFile) -> Iterator[tuple[int, int, int, int, int, int]]:
    """(first state, end state, first choice, end choice, first entry, end entry) of each
    block of states."""
    starts, indptr = model.flat.choice_starts, model.flat.transitions.indptr
    for a in range(0, model.n_states, BLOCK_STATES):
        b = min(a + BLOCK_STATES, model.n_states)
        ka, kb = int(starts[a]), int(starts[b])
        yield a, b, ka, kb, int(indptr[ka]), int(indptr[kb])


def join_columns(*columns) -> np.ndarray:
    """Elementwise concatenation of columns (arrays of numbers or of text, or one string
    for all) into one bytes array: the formatting of every writer, in numpy.

    >>> join_columns("s", np.array([0, 12]), ":", np.array([0.5, 1.0])).tolist()
    [b's0:0.5', b's12:1.0']
    """
    out = _text(columns[0])
    for column in columns[1:]:
        out = np.strings.add(out, _text(column))
    return out


def _text(values) -> np.ndarray:
    """A column as bytes: numbers in their shortest round-trip text (`7`, `0.1`, `1.0`),
    each distinct value formatted once (a model has few distinct probabilities, levels
    and times); many distinct whole numbers (state numbers) digit by digit."""
    if isinstance(values, str):
        return np.array(values.encode())
    values = np.asarray(values)
    if values.dtype.kind in "SO":
        return values.astype("S") if values.dtype.kind == "O" else values
    if values.dtype.kind == "U":
        return np.strings.encode(values)
    if values.dtype.kind == "b":
        values = values.astype(np.int64)
    if values.dtype.kind in "iu" and len(values):
        low, high = int(values.min()), int(values.max())
        if 4 * (high - low) < len(values) + 256:  # few values: a table of the range
            table = np.strings.encode(np.arange(low, high + 1).astype(str))
            return table[values.astype(np.int64) - low]
        if low >= 0:
            return _digits(values.astype(np.int64))
    distinct, inverse = np.unique(values, return_inverse=True)
    return np.strings.encode(distinct.astype(str))[inverse.ravel()]


def _digits(values: np.ndarray) -> np.ndarray:
    """Non-negative integers as decimal bytes, by their digits (no per-value formatting)."""
    width = len(str(int(values.max())))
    powers = 10 ** np.arange(width - 1, -1, -1, dtype=np.int64)
    digits = (values[:, None] // powers % 10 + ord("0")).astype(np.uint8)
    text = np.strings.lstrip(np.ascontiguousarray(digits).view(f"S{width}").ravel(), b"0")
    return np.where(values == 0, b"0", text)


def _lines(lines: np.ndarray) -> bytes:
    return b"\n".join(lines.tolist()) + b"\n" if len(lines) else b""


def _labels_per_state(model: ExplicitFile, a: int, b: int, lead: str = " ") -> np.ndarray:
    """`' init goal ...'`: the labels of states a..b-1 after their state number."""
    out = np.where(np.arange(a, b) == model.flat.initial, f"{lead}init".encode(), b"")
    for name, bits in model.labels.items():
        out = np.strings.add(out, np.where(bits[a:b], f"{lead}{name}".encode(), b""))
    return out


def _valuation_text(model: ExplicitFile, a: int, b: int, sep: str, assign: bool) -> np.ndarray:
    names = list(model.valuations)
    out = np.full(b - a, b"", dtype="S1")
    for i, name in enumerate(names):
        head = (sep if i else "") + (f"{name}=" if assign else "")
        out = join_columns(out, head, model.valuations[name][a:b])
    return out


# ---- Storm's DRN -----------------------------------------------------------------------
def drn_text(model: ExplicitFile) -> Iterator[bytes]:
    """The model in Storm's explicit DRN format, block by block: each state with its labels
    and its valuation (a comment line, as Storm writes it), each choice with its action name
    and its rewards, each transition `target : probability`."""
    flat, rewards = model.flat, list(model.rewards)
    head = [*(f"// {line}" for line in model.comments), "@type: MDP", "@value_type: double",
            "@parameters", "", "@reward_models", " ".join(rewards), "@nr_states",
            str(model.n_states), "@nr_choices", str(model.n_choices), "@model"]
    yield ("\n".join(head) + "\n").encode()
    starts, matrix = flat.choice_starts, flat.transitions
    names = _names(model)
    for a, b, ka, kb, ea, eb in _blocks(model):
        states = np.arange(a, b)
        per_state = np.diff(starts[a:b + 1])
        per_choice = np.diff(matrix.indptr[ka:kb + 1])
        # Line numbers within the block: a state and its valuation, then each choice
        # followed by its entries.
        state_line = 2 * (states - a) + (starts[a:b] - ka) + (matrix.indptr[starts[a:b]] - ea)
        choice_line = np.repeat(state_line + 2, per_state) + \
            (np.arange(ka, kb) - np.repeat(starts[a:b], per_state)) + \
            (matrix.indptr[ka:kb] - np.repeat(matrix.indptr[starts[a:b]], per_state))
        entry_line = np.repeat(choice_line + 1, per_choice) + \
            (np.arange(ea, eb) - np.repeat(matrix.indptr[ka:kb], per_choice))
        lines = np.empty(2 * (b - a) + (kb - ka) + (eb - ea), dtype=object)
        lines[state_line] = join_columns("state ", states,
                                         _labels_per_state(model, a, b)).tolist()
        lines[state_line + 1] = join_columns("//[", _valuation_text(model, a, b, " & ", True),
                                             "]").tolist()
        choice_text = join_columns("\taction ", names[flat.choice_actions[ka:kb]])
        if rewards:
            choice_text = join_columns(choice_text, " [",
                                       _comma([model.rewards[r][ka:kb] for r in rewards]), "]")
        lines[choice_line] = choice_text.tolist()
        lines[entry_line] = join_columns("\t\t", matrix.indices[ea:eb], " : ",
                                         matrix.data[ea:eb]).tolist()
        yield _lines(lines)


def _names(model: ExplicitFile) -> np.ndarray:
    return np.array([name.encode() for name in model.action_labels()], dtype=object)


def _comma(columns: list[np.ndarray]) -> np.ndarray:
    out = _text(columns[0])
    for column in columns[1:]:
        out = join_columns(out, ", ", column)
    return out


# ---- PRISM's explicit files ------------------------------------------------------------
def _transition_columns(model: ExplicitFile, ka: int, kb: int):
    """Per entry of choices ka..kb-1: (source state, local choice index, entries' choice)."""
    starts, matrix = model.flat.choice_starts, model.flat.transitions
    owner = np.searchsorted(starts, np.arange(ka, kb), side="right") - 1
    local = np.arange(ka, kb) - starts[owner]
    per_choice = np.diff(matrix.indptr[ka:kb + 1])
    return np.repeat(owner, per_choice), np.repeat(local, per_choice), \
        np.repeat(np.arange(ka, kb), per_choice)


def prism_tra(model: ExplicitFile) -> Iterator[bytes]:
    """PRISM's explicit transitions: `states choices transitions`, then one line
    `source choice target probability action` per transition."""
    matrix = model.flat.transitions
    yield f"{model.n_states} {model.n_choices} {matrix.nnz}\n".encode()
    names = _names(model)
    for _, _, ka, kb, ea, eb in _blocks(model):
        source, local, choice = _transition_columns(model, ka, kb)
        yield _lines(join_columns(source, " ", local, " ", matrix.indices[ea:eb], " ",
                                  matrix.data[ea:eb], " ",
                                  names[model.flat.choice_actions[choice]]))


def prism_trew(model: ExplicitFile, reward: str) -> Iterator[bytes]:
    """One reward structure as PRISM's transition rewards: a choice's reward on each of its
    transitions (the expected reward of taking it is the same), zero lines left out."""
    matrix, per_choice = model.flat.transitions, model.rewards[reward]
    earning = np.repeat(per_choice, np.diff(matrix.indptr)) != 0
    yield f"{model.n_states} {model.n_choices} {int(earning.sum())}\n".encode()
    for _, _, ka, kb, ea, eb in _blocks(model):
        source, local, choice = _transition_columns(model, ka, kb)
        keep = earning[ea:eb]
        yield _lines(join_columns(source[keep], " ", local[keep], " ",
                                  matrix.indices[ea:eb][keep], " ", per_choice[choice[keep]]))


def prism_sta(model: ExplicitFile) -> Iterator[bytes]:
    """PRISM's state file: `(var1,var2,...)`, then `state:(v1,v2,...)` per state."""
    yield ("(" + ",".join(model.valuations) + ")\n").encode()
    for a, b, *_ in _blocks(model):
        yield _lines(join_columns(np.arange(a, b), ":(",
                                  _valuation_text(model, a, b, ",", False), ")"))


def prism_lab(model: ExplicitFile) -> Iterator[bytes]:
    """PRISM's label file: `0="init" 1="deadlock" 2="name" ...`, then `state: i j ...` for
    each state with a label (`init` is label 0; no state is a deadlock)."""
    names = ["init", "deadlock", *model.labels]
    yield (" ".join(f'{i}="{name}"' for i, name in enumerate(names)) + "\n").encode()
    for a, b, *_ in _blocks(model):
        out = np.where(np.arange(a, b) == model.flat.initial, b" 0", b"")
        for i, bits in enumerate(model.labels.values(), start=2):
            out = np.strings.add(out, np.where(bits[a:b], f" {i}".encode(), b""))
        some = np.strings.str_len(out) > 0
        yield _lines(join_columns(np.arange(a, b)[some], ":", out[some]))


# ---- UMB -------------------------------------------------------------------------------
def umb_bytes(model: ExplicitFile) -> bytes:
    """The model as a UMB archive (a tar file of little-endian arrays and an index.json),
    as Storm reads it: the CSR arrays of states → choices → branches, the branches'
    targets and probabilities, the choices' action names, the labels as bit vectors, the
    rewards per choice and the valuations, one 32-bit integer per variable and state."""
    flat, matrix = model.flat, model.flat.transitions
    names = model.action_labels()
    order = sorted(range(len(names)), key=names.__getitem__)  # the strings sorted, as Storm
    rank = np.empty(len(names), np.uint32)
    rank[order] = np.arange(len(names), dtype=np.uint32)
    strings = "".join(names[i] for i in order).encode()
    offsets = np.concatenate([[0], np.cumsum([len(names[i].encode()) for i in order])])
    files: dict[str, bytes] = {
        "state-to-choices.bin": np.asarray(flat.choice_starts, "<u8").tobytes(),
        "state-is-initial.bin": _bits(np.arange(model.n_states) == flat.initial),
        "choice-to-branches.bin": np.asarray(matrix.indptr, "<u8").tobytes(),
        "branch-to-target.bin": np.asarray(matrix.indices, "<u8").tobytes(),
        "branch-to-probability.bin": np.asarray(matrix.data, "<f8").tobytes(),
        "actions/choices/values.bin": rank[flat.choice_actions].astype("<u4").tobytes(),
        "actions/choices/string-mapping.bin": offsets.astype("<u8").tobytes(),
        "actions/choices/strings.bin": strings,
    }
    aps, rewards = {}, {}
    for name, bits in model.labels.items():
        files[f"annotations/aps/{name}/states/values.bin"] = _bits(bits)
        aps[name] = {"alias": name, "applies-to": ["states"],
                     "type": {"size": 1, "type": "bool"}}
    for name, values in model.rewards.items():
        files[f"annotations/rewards/{name}/choices/values.bin"] = \
            np.asarray(values, "<f8").tobytes()
        rewards[name] = {"alias": name, "applies-to": ["choices"],
                         "type": {"size": 64, "type": "double"}}
    record = np.empty(model.n_states, [(name, "<i4") for name in model.valuations])
    for name, values in model.valuations.items():
        record[name] = values
    files["valuations/states/valuations.bin"] = record.tobytes()
    index = {
        "format-version": 1, "format-revision": 0,
        "file-data": {"tool": "uvcheck"},
        "transition-system": {
            "time": "discrete", "#players": 1, "#states": model.n_states,
            "#initial-states": 1, "#choices": model.n_choices, "#choice-actions": len(names),
            "#branches": int(matrix.nnz), "#branch-actions": 0, "#observations": 0,
            "branch-probability-type": {"size": 64, "type": "double"}},
        "annotations": {"aps": aps, "rewards": rewards},
        "valuations": {"states": {"unique": False, "classes": [{"variables": [
            {"name": name, "type": {"size": 32, "type": "int"}}
            for name in model.valuations]}]}},
    }
    buffer = io.BytesIO()
    with tarfile.open(fileobj=buffer, mode="w:gz", compresslevel=1) as archive:
        for name, data in {"index.json": json.dumps(index, indent=1).encode(),
                           **files}.items():
            entry = tarfile.TarInfo(name)
            entry.size = len(data)
            archive.addfile(entry, io.BytesIO(data))
    return buffer.getvalue()


def _bits(mask: np.ndarray) -> bytes:
    """A bit vector as UMB stores it: 64-bit words, bit i of the vector at bit i % 64 of
    word i // 64 (little-endian)."""
    packed = np.packbits(np.asarray(mask, bool), bitorder="little")
    return np.pad(packed, (0, -len(packed) % 8)).tobytes()
