"""Markdown and plotting helpers shared by the scripts that write documents and figures: docs/validation.md
(tools/validation/report.py, tools/validation/waves_report.py), docs/benchmarks.md (tools/benchmarks/report.py)
and the plots of tools/compare.py and tools/plot_frame.py. One wording for a target's outcome, one way to make
and save a figure.

Importable as `report_helpers` by every script that has tools/ on sys.path (the scripts in tools/ have it as
their own directory; tools/validate, tools/bench and tests/integration/*.py add it).
"""
import os

# The style of the validation figures: a small font and a light grid.
FIGURE_STYLE = {"font.size": 9, "axes.grid": True, "grid.alpha": 0.3}


def pyplot(style=None):
    """matplotlib.pyplot on the Agg backend (files only: the scripts run without a display), with the rc
    settings `style` (e.g. FIGURE_STYLE) applied."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if style:
        plt.rcParams.update(style)
    return plt


def save(fig, path, dpi=90, bbox_inches="tight"):
    """Write a figure to `path` (creating its directory) and close it, so that a script making many figures does
    not keep them all in memory."""
    if os.path.dirname(path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=dpi, bbox_inches=bbox_inches)
    import matplotlib.pyplot as plt
    plt.close(fig)


def write_text(path, text):
    """Write a generated document, creating its directory."""
    if os.path.dirname(path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def status(ok):
    """The outcome of an asserted target, in every generated document: plain when met, bold when missed so that
    a miss stands out in a table."""
    return "met" if ok else "**missed**"


def pct(x, digits=3):
    """A fraction as a percentage: pct(0.00866) is '0.866%'."""
    return f"{100.0 * x:.{digits}f}%"


def sci(x, digits=2):
    return f"{x:.{digits}e}"


def commands_block(intro, commands):
    """Markdown lines: `intro`, then the shell commands in a ```sh block."""
    return [intro, "", "```sh", *commands, "```", ""]
