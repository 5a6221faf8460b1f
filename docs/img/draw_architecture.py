"""Draws docs/img/architecture.png, the pipeline picture of docs/architecture.md.

Run from the repository root: `python docs/img/draw_architecture.py`.
"""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyBboxPatch  # noqa: E402

STAGES = [  # (title, what it is, where it lives)
    ("text", ".uvm files\n(+ include)", "models/"),
    ("AST", "positioned nodes\n(frozen dataclasses)", "grammar/uvm.lark\ncompiler/parser.py"),
    ("Mission", "checked, typed;\ndurations in seconds", "compiler/checker.py\ncompiler/model.py"),
    ("state space", "one navigation family:\nnumbering, actions, export", "compiler/spaces/\ncompiler/variants.py"),
    ("TimedMDP", "CSR rows = choices,\ncolumns = (delay, target)", "compiler/build.py\nengine/timed.py"),
    ("results", "exact sweep, counts,\npolicies", "engine/"),
]
SIDE = [  # (title, text, under stage index)
    ("runtime: execution/", "policies, policy_file,\ncontrollers, world,\nsimulator, evaluate, forward", 4),
    ("answers & bounds", "answers.py: one Answer\nper property; bounded/:\ncertified intervals", 5),
    ("PRISM export", "spaces/prism_*.py\ntext: needs no build", 3),
    ("domain tools", "uvcheck/uv, maps, cleaning\nwrite .uvm text", 0),
    ("API, outputs, CLI", "api.py: jobs; outputs.py:\nfiles; cli.py: options,\nprinting; report/", 2),
]


def main() -> None:
    fig, ax = plt.subplots(figsize=(13.6, 4.6))
    ax.set_xlim(0, 13.6)
    ax.set_ylim(0, 4.6)
    ax.axis("off")
    width, gap = 1.8, 0.36
    for i, (title, what, where) in enumerate(STAGES):
        x = 0.3 + i * (width + gap)
        ax.add_patch(FancyBboxPatch((x, 2.6), width, 1.5, boxstyle="round,pad=0.05",
                                    fc="#e8f0fe", ec="#3b6fb6"))
        ax.text(x + width / 2, 3.85, title, ha="center", va="center", weight="bold")
        ax.text(x + width / 2, 3.35, what, ha="center", va="center", fontsize=7.5)
        ax.text(x + width / 2, 2.82, where, ha="center", va="center", fontsize=7,
                family="monospace", color="#444")
        if i + 1 < len(STAGES):
            ax.annotate("", xy=(x + width + gap - 0.04, 3.35), xytext=(x + width + 0.06, 3.35),
                        arrowprops={"arrowstyle": "->", "lw": 1.5})
    for title, text, under in SIDE:
        x = 0.3 + under * (width + gap)
        ax.add_patch(FancyBboxPatch((x, 0.4), width + 0.2, 1.3, boxstyle="round,pad=0.05",
                                    fc="#f4f4f4", ec="#888"))
        ax.text(x + width / 2 + 0.1, 1.45, title, ha="center", va="center", weight="bold",
                fontsize=9)
        ax.text(x + width / 2 + 0.1, 0.9, text, ha="center", va="center", fontsize=6.5,
                family="monospace")
        ax.annotate("", xy=(x + width / 2, 2.55), xytext=(x + width / 2, 1.8),
                    arrowprops={"arrowstyle": "<-" if under else "->", "lw": 1, "color": "#888"})
    ax.text(6.5, 4.45, "data flows left to right; engine/ imports nothing of the compiler, "
            "the compiler nothing of the API, CLI or domain tools", ha="center", fontsize=9,
            style="italic")
    out = Path(__file__).with_name("architecture.png")
    fig.savefig(out, dpi=110, bbox_inches="tight")


if __name__ == "__main__":
    main()
