"""The examples in README and docs run, and the documented log columns are the real ones."""

import re
from pathlib import Path

import pytest

from mpc.run.log import COLUMN_NAMES

ROOT = Path(__file__).resolve().parents[1]


def python_blocks(path: Path) -> list[tuple[str, str]]:
    """Each python example with what it must print: the regular expression of the
    ``<!-- prints: REGEX -->`` line under it (a full match of its whole output)."""
    return re.findall(
        r"```python\n(.*?)```\n(?:<!-- prints: (.*?) -->\n)?", path.read_text(), flags=re.S
    )


@pytest.mark.parametrize("doc", ["README.md", "docs/api.md"])
def test_examples_run_and_print_what_they_say(doc, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # an example may write a file (the video)
    blocks = python_blocks(ROOT / doc)
    assert blocks, f"{doc} has no python example"
    for code, expected in blocks:
        assert expected, f"{doc}: an example without a '<!-- prints: ... -->' line"
        exec(compile(code, doc, "exec"), {})
        printed = capsys.readouterr().out.strip()
        assert re.fullmatch(expected, printed), (doc, code.splitlines()[0], printed)


def test_every_column_is_documented():
    text = (ROOT / "docs/cli.md").read_text()
    missing = [c for c in COLUMN_NAMES if f"`{c}`" not in text]
    assert not missing


def test_readme_quick_start_matches_ci():
    readme = (ROOT / "README.md").read_text()
    ci = (ROOT / ".ci/run").read_text()
    test_cmd = (
        'python3 -m venv .venv && .venv/bin/pip install -e ".[test]" && .venv/bin/python -m pytest'
    )
    assert test_cmd in readme and test_cmd in ci


# The README is a newcomer's page: figures go to docs/results.md, history to CHANGELOG.md.
README_MAX_LINES = 150


def test_readme_is_short():
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) < README_MAX_LINES, f"README.md has {len(lines)} lines"


@pytest.mark.parametrize(
    "doc", ["README.md", "CHANGELOG.md", *sorted(p.name for p in (ROOT / "docs").glob("*.md"))]
)
def test_relative_links_point_at_files_that_exist(doc):
    path = ROOT / doc if (ROOT / doc).is_file() else ROOT / "docs" / doc
    for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", path.read_text()):
        if "://" in target:
            continue
        assert (path.parent / target).exists(), f"{doc}: broken link {target}"
